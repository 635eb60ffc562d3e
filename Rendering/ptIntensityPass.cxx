#include "ptIntensityPass.h"

#include "ptExactPass.h"
#include "ptFrameState.h"
#include "ptGLError.h"
#include "ptMeshCache.h"

#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

// Shaders, embedded at build time from glsl/.
#include "ptIntensityFS.h"

#include <algorithm>
#include <cmath>

namespace pt
{

namespace
{
// A mapped scalar for the GPU: within single precision's range.
float ToGPU(double v)
{
  return static_cast<float>(std::min(std::max(v, -3.0e38), 3.0e38));
}
}

IntensityPass::IntensityPass(ExactPass& exact)
  : Exact(exact)
{
}

IntensityPass::~IntensityPass() = default;

void IntensityPass::FiniteRange(const std::vector<double>& scalars, double range[2])
{
  double lo = VTK_DOUBLE_MAX, hi = -VTK_DOUBLE_MAX;
  for (double v : scalars)
  {
    if (std::isfinite(v))
    {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  range[0] = lo <= hi ? lo : 0.0;
  range[1] = lo <= hi ? hi : 0.0;
}

void IntensityPass::ProjectPoints(const MeshCache& mesh, const FrameState& frame)
{
  this->Exact.ProjectPoints(mesh, frame);
}

bool IntensityPass::MakeBatch(const MeshCache& mesh, FrameState& frame, vtkIdType first, vtkIdType last)
{
  return this->Exact.MakeBatch(mesh, frame, first, last);
}

bool IntensityPass::DrawBatch(vtkShaderProgram* program, const ABuffer* abuffer, vtkObject* owner)
{
  return this->Exact.DrawBatch(program, abuffer, owner);
}

//------------------------------------------------------------------------------
// The opacity's control points and the scalars where it crosses 0 and 1 (its
// clamp's kinks): between consecutive ones the clamped opacity is linear.
bool IntensityPass::UploadOpacity(
  vtkOpenGLRenderWindow* renWin, const MeshCache& mesh, vtkObject* owner)
{
  const TransferFunction& tf = mesh.Transfer;
  const std::vector<double>& s = tf.GetOpacityScalars();
  const std::vector<double>& a = tf.GetOpacityValues();
  std::vector<double> nodes(s.begin(), s.end());
  for (std::size_t i = 0; i + 1 < s.size(); ++i)
  {
    for (double level : { 0.0, 1.0 })
    {
      const double d0 = a[i] - level, d1 = a[i + 1] - level;
      if ((d0 < 0.0 && d1 > 0.0) || (d0 > 0.0 && d1 < 0.0))
      {
        nodes.push_back(s[i] + (s[i + 1] - s[i]) * (d0 / (d0 - d1)));
      }
    }
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  if (nodes.empty())
  {
    nodes.push_back(0.0);
  }
  const double origin = this->Exact.GetScalarOrigin();
  const double scale = this->Exact.GetScalarScale();
  std::vector<float> scalars, values;
  for (double x : nodes)
  {
    scalars.push_back(ToGPU((x - origin) * scale));
    values.push_back(static_cast<float>(std::min(std::max(tf.Opacity(x), 0.0), 1.0)));
  }
  this->OpacityScalarTexture->SetContext(renWin);
  this->OpacityValueTexture->SetContext(renWin);
  if (!this->OpacityScalarBuffer->Upload(scalars, vtkOpenGLBufferObject::TextureBuffer) ||
    !this->OpacityScalarTexture->CreateTextureBuffer(
      static_cast<unsigned int>(scalars.size()), 1, VTK_FLOAT, this->OpacityScalarBuffer) ||
    !this->OpacityValueBuffer->Upload(values, vtkOpenGLBufferObject::TextureBuffer) ||
    !this->OpacityValueTexture->CreateTextureBuffer(
      static_cast<unsigned int>(values.size()), 1, VTK_FLOAT, this->OpacityValueBuffer))
  {
    vtkErrorWithObjectMacro(owner, "Could not upload the intensity modes' opacity.");
    this->OpacityBuiltFrom = 0;
    return false;
  }
  if (!CheckGLErrors(owner, "uploading the intensity modes' opacity",
        (scalars.size() + values.size()) * sizeof(float)))
  {
    this->OpacityBuiltFrom = 0;
    return false;
  }
  this->OpacityCount = static_cast<int>(scalars.size());
  this->OpacityBuiltFrom = mesh.ColorsBuiltFrom;
  this->OpacityMapping[0] = origin;
  this->OpacityMapping[1] = scale;
  return true;
}

//------------------------------------------------------------------------------
vtkShaderProgram* IntensityPass::Begin(vtkOpenGLRenderWindow* renWin, const MeshCache& mesh,
  const FrameState& frame, vtkTextureObject* sceneDepth, const ABuffer*, vtkObject* owner)
{
  vtkOpenGLState* ostate = renWin->GetState();
  // The pass's own target: 32-bit float, the frame's size.
  ostate->PushFramebufferBindings();
  this->Framebuffer->SetContext(renWin);
  this->Framebuffer->Bind(GL_DRAW_FRAMEBUFFER);
  if (this->Size[0] != frame.Size[0] || this->Size[1] != frame.Size[1])
  {
    if (!this->Framebuffer->PopulateFramebuffer(
          frame.Size[0], frame.Size[1], true, 1, VTK_FLOAT, false, 0, 0))
    {
      ostate->PopFramebufferBindings();
      vtkErrorWithObjectMacro(owner, "Could not create the intensity modes' float framebuffer of "
          << frame.Size[0] << " x " << frame.Size[1]);
      this->Size[0] = this->Size[1] = 0;
      return nullptr;
    }
    this->Size[0] = frame.Size[0];
    this->Size[1] = frame.Size[1];
  }
  this->Framebuffer->Bind(GL_DRAW_FRAMEBUFFER);
  this->Framebuffer->ActivateDrawBuffers(1);
  this->Context = renWin;
  this->Bound = true;
  const bool average = this->Blend == AverageIntensity;
  // Nothing yet: the maximum's identity (the minimum's, as the maximum of
  // -s), "not covered"; the sums' zero.
  ostate->vtkglClearColor(average ? 0.0f : -3.0e38f, 0.0f, 0.0f, 0.0f);
  ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
  ostate->vtkglEnable(GL_BLEND);
  ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
  ostate->vtkglBlendEquation(average ? GL_FUNC_ADD : GL_MAX);

  this->Exact.SetFragmentShader(ptIntensityFS);
  vtkShaderProgram* program = this->Exact.Begin(renWin, mesh, frame, sceneDepth, nullptr, owner);
  this->Exact.SetFragmentShader(nullptr);
  if (!program)
  {
    this->RestoreState(); // the exact pass said why
    return nullptr;
  }
  const double origin = this->Exact.GetScalarOrigin();
  const double scale = this->Exact.GetScalarScale();
  if (this->OpacityBuiltFrom != mesh.ColorsBuiltFrom || this->OpacityMapping[0] != origin ||
    this->OpacityMapping[1] != scale)
  {
    if (!this->UploadOpacity(renWin, mesh, owner))
    {
      this->Exact.End();
      this->RestoreState();
      return nullptr;
    }
  }
  if (this->RangeBuiltFrom != mesh.MeshBuiltFrom)
  {
    FiniteRange(mesh.Scalars, this->Range);
    this->RangeBuiltFrom = mesh.MeshBuiltFrom;
  }
  program->SetUniformi("blendMode", this->Blend);
  const double lo = std::min(this->AverageRange[0], this->AverageRange[1]);
  const double hi = std::max(this->AverageRange[0], this->AverageRange[1]);
  const float range[2] = { ToGPU((lo - origin) * scale), ToGPU((hi - origin) * scale) };
  program->SetUniform2f("averageRange", range);
  // n = (s - lo) / (hi - lo) with s = mapped / scale + origin.
  const double width = this->Range[1] - this->Range[0];
  const double inverse = width > 0.0 ? 1.0 / width : 1.0;
  const float normalization[2] = { static_cast<float>(inverse / scale),
    static_cast<float>((origin - this->Range[0]) * inverse) };
  program->SetUniform2f("normalization", normalization);
  this->OpacityScalarTexture->Activate();
  program->SetUniformi("opacityScalars", this->OpacityScalarTexture->GetTextureUnit());
  this->OpacityValueTexture->Activate();
  program->SetUniformi("opacityValues", this->OpacityValueTexture->GetTextureUnit());
  program->SetUniformi("opacityCount", this->OpacityCount);
  return program;
}

void IntensityPass::End()
{
  if (!this->Bound)
  {
    return;
  }
  this->Exact.End();
  this->OpacityScalarTexture->Deactivate();
  this->OpacityValueTexture->Deactivate();
  this->RestoreState();
}

// What Begin changed: the blend equation, the framebuffer bindings (the
// caller's scope restores the rest of the blending state).
void IntensityPass::RestoreState()
{
  vtkOpenGLState* ostate = this->Context->GetState();
  ostate->vtkglBlendEquation(GL_FUNC_ADD);
  ostate->PopFramebufferBindings();
  this->Bound = false;
}

vtkTextureObject* IntensityPass::GetIntensity()
{
  return this->Framebuffer->GetColorAttachmentAsTextureObject(0);
}

void IntensityPass::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Framebuffer->ReleaseGraphicsResources(window);
  this->Size[0] = this->Size[1] = 0;
  this->OpacityScalarBuffer->ReleaseGraphicsResources();
  this->OpacityScalarTexture->ReleaseGraphicsResources(window);
  this->OpacityValueBuffer->ReleaseGraphicsResources();
  this->OpacityValueTexture->ReleaseGraphicsResources(window);
  this->OpacityBuiltFrom = 0;
  this->RangeBuiltFrom = 0;
}

} // namespace pt
