#include "ptRenderTarget.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkObject.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPointData.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

// Shaders, embedded at build time from glsl/.
#include "ptCompositeFS.h"
#include "ptFullScreenVS.h"

namespace pt
{

RenderTarget::RenderTarget() = default;
RenderTarget::~RenderTarget() = default;

//------------------------------------------------------------------------------
bool RenderTarget::Begin(vtkOpenGLRenderWindow* renWin, const int size[2], const int origin[2],
  bool depthAsTexture, vtkObject* owner)
{
  vtkOpenGLState* ostate = renWin->GetState();
  const int width = size[0], height = size[1];

  // The opaque scene's depth: blitted from the framebuffer the renderer
  // draws into (it may be multisampled, so no texture copy) into a depth
  // attachment of the same format, which then depth tests our triangles.
  GLint depthBits = 24, depthComponentType = GL_UNSIGNED_NORMALIZED;
  glGetFramebufferAttachmentParameteriv(GL_READ_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
    GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depthBits);
  glGetFramebufferAttachmentParameteriv(GL_READ_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
    GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &depthComponentType);
  int depthFormat = vtkTextureObject::Fixed24;
  if (depthComponentType == GL_FLOAT)
  {
    depthFormat = vtkTextureObject::Float32;
  }
  else if (depthBits == 32)
  {
    depthFormat = vtkTextureObject::Fixed32;
  }
  else if (depthBits == 16)
  {
    depthFormat = vtkTextureObject::Fixed16;
  }

  // The framebuffer the renderer draws into; PopulateFramebuffer below binds
  // ours to both targets, so the blit must name the scene's again.
  GLint sceneFramebuffer = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &sceneFramebuffer);
  ostate->PushFramebufferBindings();
  this->Framebuffer->SetContext(renWin);
  this->Framebuffer->Bind(GL_DRAW_FRAMEBUFFER);
  if (this->Size[0] != width || this->Size[1] != height || this->DepthFormat != depthFormat)
  {
    // 32-bit float colour: the paper warns that 8-bit alpha ruins small opacities.
    if (!this->Framebuffer->PopulateFramebuffer(width, height, true, 1, VTK_FLOAT, false, 0, 0))
    {
      ostate->PopFramebufferBindings();
      vtkErrorWithObjectMacro(
        owner, "Could not create a floating-point framebuffer of " << width << " x " << height);
      return false;
    }
    // Detached first: the framebuffer object takes a texture object it
    // already holds as attached, though its storage is new.
    this->Framebuffer->RemoveDepthAttachment();
    this->SceneDepth->ReleaseGraphicsResources(renWin);
    this->SceneDepth->SetContext(renWin);
    this->SceneDepth->AllocateDepth(width, height, depthFormat);
    this->Framebuffer->AddDepthAttachment(this->SceneDepth);
    this->DepthAttached = true;
    this->Size[0] = width;
    this->Size[1] = height;
    this->DepthFormat = depthFormat;
  }
  this->Framebuffer->Bind(GL_DRAW_FRAMEBUFFER);
  this->Framebuffer->ActivateDrawBuffers(1);
  if (!this->DepthAttached)
  {
    this->Framebuffer->AddDepthAttachment(this->SceneDepth);
    this->Framebuffer->Bind(GL_DRAW_FRAMEBUFFER);
    this->DepthAttached = true;
  }
  ostate->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<unsigned int>(sceneFramebuffer));
  ostate->vtkglBlitFramebuffer(origin[0], origin[1], origin[0] + width, origin[1] + height, 0, 0,
    width, height, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  if (depthAsTexture)
  {
    // The exact method reads the depth in its fragment shader: it must not
    // stay attached to the framebuffer being drawn.
    this->Framebuffer->RemoveDepthAttachment();
    this->Framebuffer->Bind(GL_DRAW_FRAMEBUFFER);
    this->DepthAttached = false;
  }
  return true;
}

//------------------------------------------------------------------------------
RenderTarget::DrawScope::DrawScope(vtkOpenGLState* ostate, const int size[2])
  : Viewport(ostate)
  , ClearColor(ostate)
  , Scissor(ostate, GL_SCISSOR_TEST)
  , DepthTest(ostate, GL_DEPTH_TEST)
  , Blend(ostate, GL_BLEND)
  , Cull(ostate, GL_CULL_FACE)
  , BlendFunc(ostate)
  , DepthMask(ostate)
  , DepthFunc(ostate)
{
  ostate->vtkglViewport(0, 0, size[0], size[1]);
  ostate->vtkglDisable(GL_SCISSOR_TEST);
  ostate->vtkglClearColor(0.f, 0.f, 0.f, 0.f);
  ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
  ostate->vtkglDepthMask(GL_FALSE);
  ostate->vtkglDisable(GL_CULL_FACE);
  ostate->vtkglEnable(GL_BLEND);
  // Premultiplied "over": C_new = alpha C + (1 - alpha) C_old.
  ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

//------------------------------------------------------------------------------
void RenderTarget::ReadVolumeImage(vtkImageData* image, vtkObject* owner)
{
  const int width = this->Size[0], height = this->Size[1];
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("VolumeRGBA");
  rgba->SetNumberOfComponents(4);
  if (!rgba->SetNumberOfValues(static_cast<vtkIdType>(width) * height * 4))
  {
    vtkErrorWithObjectMacro(
      owner, "Could not allocate the volume image of " << width << " x " << height);
    return;
  }
  this->Framebuffer->Bind(GL_READ_FRAMEBUFFER);
  this->Framebuffer->ActivateReadBuffer(0);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, rgba->GetPointer(0));
  image->SetDimensions(width, height, 1);
  image->GetPointData()->SetScalars(rgba);
}

void RenderTarget::End(vtkOpenGLRenderWindow* renWin)
{
  renWin->GetState()->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
// Composite over the render window (its viewport was restored by DrawScope).
bool RenderTarget::Composite(vtkOpenGLRenderWindow* renWin, const int origin[2], vtkObject* owner)
{
  vtkOpenGLState* ostate = renWin->GetState();
  vtkOpenGLState::ScopedglEnableDisable savedDepthTest(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedBlend(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglBlendFuncSeparate savedBlendFunc(ostate);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(ostate);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  ostate->vtkglDepthMask(GL_FALSE);
  ostate->vtkglEnable(GL_BLEND);
  ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  vtkShaderProgram* composite =
    renWin->GetShaderCache()->ReadyShaderProgram(ptFullScreenVS, ptCompositeFS, "");
  if (!composite)
  {
    vtkErrorWithObjectMacro(owner, "Could not compile the compositing shader.");
    return false;
  }
  vtkTextureObject* color = this->GetColor();
  color->Activate();
  composite->SetUniformi("volumeColor", color->GetTextureUnit());
  composite->SetUniform2i("viewportOrigin", origin);
  this->FullScreenVAO->Bind();
  glDrawArrays(GL_TRIANGLES, 0, 3);
  this->FullScreenVAO->Release();
  color->Deactivate();
  return true;
}

vtkTextureObject* RenderTarget::GetColor()
{
  return this->Framebuffer->GetColorAttachmentAsTextureObject(0);
}

void RenderTarget::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Framebuffer->ReleaseGraphicsResources(window);
  this->SceneDepth->ReleaseGraphicsResources(window);
  this->FullScreenVAO->ReleaseGraphicsResources();
  this->Size[0] = this->Size[1] = 0;
  this->DepthFormat = -1;
  this->DepthAttached = false;
}

} // namespace pt
