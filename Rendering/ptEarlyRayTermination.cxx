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
  if (!this->Counter)
  {
    glGenBuffers(1, &this->Counter);
    glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, this->Counter);
    glBufferData(GL_ATOMIC_COUNTER_BUFFER, sizeof(GLuint), nullptr, GL_DYNAMIC_READ);
  }
  const GLuint zero = 0;
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, this->Counter);
  glBufferSubData(GL_ATOMIC_COUNTER_BUFFER, 0, sizeof(zero), &zero);
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, 0);
  glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, 2, this->Counter);
  glMemoryBarrier(GL_ATOMIC_COUNTER_BARRIER_BIT);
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
  glMemoryBarrier(GL_ATOMIC_COUNTER_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  GLuint skipped = 0;
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, this->Counter);
  glGetBufferSubData(GL_ATOMIC_COUNTER_BUFFER, 0, sizeof(skipped), &skipped);
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, 0);
  glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, 2, 0);
  return skipped;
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
  if (this->Counter)
  {
    glDeleteBuffers(1, &this->Counter);
    this->Counter = 0;
  }
}

} // namespace pt
