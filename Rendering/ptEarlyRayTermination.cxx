#include "ptEarlyRayTermination.h"

#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"

// Shaders, embedded at build time from glsl/.
#include "ptEarlyRayTerminationFS.h"

#include <sstream>

namespace pt
{

thread_local const EarlyRayTermination* EarlyRayTermination::Active = nullptr;

//------------------------------------------------------------------------------
// Atomic counter binding 2 in the fragment shader, beside the order
// check's (binding 1): two counter buffers there.
bool EarlyRayTermination::IsSupported()
{
  if (!GLEW_VERSION_4_3 || !GLEW_EXT_shader_framebuffer_fetch)
  {
    return false;
  }
  GLint bindings = 0, fragmentBuffers = 0;
  glGetIntegerv(GL_MAX_ATOMIC_COUNTER_BUFFER_BINDINGS, &bindings);
  glGetIntegerv(GL_MAX_FRAGMENT_ATOMIC_COUNTER_BUFFERS, &fragmentBuffers);
  return bindings >= 3 && fragmentBuffers >= 2;
}

void EarlyRayTermination::Begin(vtkOpenGLState* ostate)
{
  this->Skipped.Begin();
  // The shader composites; the state's scope (RenderTarget::DrawScope)
  // restores blending after the frame, Finish before it.
  ostate->vtkglDisable(GL_BLEND);
  Active = this;
}

std::uint64_t EarlyRayTermination::Finish(vtkOpenGLState* ostate)
{
  if (Active == this)
  {
    Active = nullptr;
  }
  ostate->vtkglEnable(GL_BLEND);
  return this->Skipped.Finish();
}

//------------------------------------------------------------------------------
std::string EarlyRayTermination::GetDefines()
{
  std::ostringstream defines;
  defines.precision(9);
  defines << "\n#define PT_FRONT_TO_BACK 1\n#define PT_SATURATED_ALPHA " << std::fixed
          << SaturatedAlpha;
  return defines.str();
}

const char* EarlyRayTermination::GetDeclarations()
{
  return ptEarlyRayTerminationFS;
}

void EarlyRayTermination::BindOutput(std::string& vertex, std::string& fragment) const
{
  vtkShaderProgram::Substitute(vertex, "//VTK::System::Dec", "#version 430 core");
  vtkShaderProgram::Substitute(fragment, "//VTK::System::Dec",
    "#version 430 core\n#extension GL_EXT_shader_framebuffer_fetch : require" + GetDefines());
  vtkShaderProgram::Substitute(fragment, "//PT::Output::Dec", ptEarlyRayTerminationFS);
}

void EarlyRayTermination::ReleaseGraphicsResources()
{
  if (Active == this)
  {
    Active = nullptr;
  }
  this->Skipped.Release();
}

} // namespace pt
