#include "ptIntensityResolve.h"

#include "ptGLError.h"
#include "ptMeshCache.h"

#include "vtkObject.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

// Shaders, embedded at build time from glsl/.
#include "ptFullScreenVS.h"
#include "ptIntensityResolveFS.h"

#include <algorithm>
#include <vector>

namespace pt
{

IntensityResolve::IntensityResolve() = default;
IntensityResolve::~IntensityResolve() = default;

//------------------------------------------------------------------------------
// Every colour and opacity node (and the opacity's clamp kinks,
// TransferFunction::LinearPieceBreaks), colour and opacity clamped to [0, 1]
// there: between consecutive nodes both are linear. A sampled colour's 4096
// nodes cost a binary search of 12 steps a pixel, once.
bool IntensityResolve::Upload(vtkOpenGLRenderWindow* renWin, const MeshCache& mesh,
  double origin, double scale, vtkObject* owner)
{
  const TransferFunction& tf = mesh.Transfer;
  std::vector<double> nodes = tf.LinearPieceBreaks();
  if (nodes.empty())
  {
    nodes.push_back(0.0);
  }
  std::vector<float> scalars, values;
  for (double x : nodes)
  {
    double rgb[3];
    tf.Color(x, rgb);
    scalars.push_back(
      static_cast<float>(std::min(std::max((x - origin) * scale, -3.0e38), 3.0e38)));
    values.push_back(static_cast<float>(rgb[0]));
    values.push_back(static_cast<float>(rgb[1]));
    values.push_back(static_cast<float>(rgb[2]));
    values.push_back(static_cast<float>(std::min(std::max(tf.Opacity(x), 0.0), 1.0)));
  }
  this->ScalarTexture->SetContext(renWin);
  this->ValueTexture->SetContext(renWin);
  if (!this->ScalarBuffer->Upload(scalars, vtkOpenGLBufferObject::TextureBuffer) ||
    !this->ScalarTexture->CreateTextureBuffer(
      static_cast<unsigned int>(scalars.size()), 1, VTK_FLOAT, this->ScalarBuffer) ||
    !this->ValueBuffer->Upload(values, vtkOpenGLBufferObject::TextureBuffer) ||
    !this->ValueTexture->CreateTextureBuffer(
      static_cast<unsigned int>(scalars.size()), 4, VTK_FLOAT, this->ValueBuffer))
  {
    vtkErrorWithObjectMacro(owner, "Could not upload the intensity modes' transfer function.");
    this->BuiltFrom = 0;
    return false;
  }
  if (!CheckGLErrors(owner, "uploading the intensity modes' transfer function",
        (scalars.size() + values.size()) * sizeof(float)))
  {
    this->BuiltFrom = 0;
    return false;
  }
  this->Count = static_cast<int>(scalars.size());
  this->BuiltFrom = mesh.ColorsBuiltFrom;
  this->Mapping[0] = origin;
  this->Mapping[1] = scale;
  return true;
}

bool IntensityResolve::Draw(vtkOpenGLRenderWindow* renWin, const MeshCache& mesh,
  vtkTextureObject* intensity, int blend, double origin, double scale, vtkObject* owner)
{
  if (this->BuiltFrom != mesh.ColorsBuiltFrom || this->Mapping[0] != origin ||
    this->Mapping[1] != scale)
  {
    if (!this->Upload(renWin, mesh, origin, scale, owner))
    {
      return false;
    }
  }
  vtkOpenGLState* ostate = renWin->GetState();
  vtkOpenGLState::ScopedglEnableDisable savedBlend(ostate, GL_BLEND);
  ostate->vtkglDisable(GL_BLEND);
  vtkShaderProgram* program =
    renWin->GetShaderCache()->ReadyShaderProgram(ptFullScreenVS, ptIntensityResolveFS, "");
  if (!program)
  {
    vtkErrorWithObjectMacro(owner, "Could not compile the intensity modes' resolve shader.");
    return false;
  }
  intensity->Activate();
  program->SetUniformi("intensity", intensity->GetTextureUnit());
  program->SetUniformi("blendMode", blend);
  this->ScalarTexture->Activate();
  program->SetUniformi("tfScalars", this->ScalarTexture->GetTextureUnit());
  this->ValueTexture->Activate();
  program->SetUniformi("tfValues", this->ValueTexture->GetTextureUnit());
  program->SetUniformi("tfCount", this->Count);
  this->FullScreenVAO->Bind();
  glDrawArrays(GL_TRIANGLES, 0, 3);
  this->FullScreenVAO->Release();
  this->ValueTexture->Deactivate();
  this->ScalarTexture->Deactivate();
  intensity->Deactivate();
  return true;
}

void IntensityResolve::ReleaseGraphicsResources(vtkWindow* window)
{
  this->ScalarBuffer->ReleaseGraphicsResources();
  this->ScalarTexture->ReleaseGraphicsResources(window);
  this->ValueBuffer->ReleaseGraphicsResources();
  this->ValueTexture->ReleaseGraphicsResources(window);
  this->FullScreenVAO->ReleaseGraphicsResources();
  this->BuiltFrom = 0;
}

} // namespace pt
