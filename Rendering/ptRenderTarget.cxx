#include "ptRenderTarget.h"

#include "ptGLError.h"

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
#include "ptDepthReduceFS.h"
#include "ptFullScreenVS.h"

namespace pt
{

RenderTarget::RenderTarget() = default;
RenderTarget::~RenderTarget() = default;

//------------------------------------------------------------------------------
bool RenderTarget::Begin(vtkOpenGLRenderWindow* renWin, const int size[2],
  const int viewportSize[2], const int origin[2], bool depthAsTexture, vtkObject* owner)
{
  vtkOpenGLState* ostate = renWin->GetState();
  const int width = size[0], height = size[1];
  // The frame's OpenGL errors are checked where they can arise (ptGLError.h);
  // what the scene's other renderers left is not the volume's.
  ClearGLErrors();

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
  this->Reduced = size[0] != viewportSize[0] || size[1] != viewportSize[1];
  if (this->Reduced &&
    !this->CopyViewportDepth(renWin, viewportSize, origin, depthFormat,
      static_cast<unsigned int>(sceneFramebuffer), owner))
  {
    ostate->PopFramebufferBindings();
    return false;
  }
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
    // (VTK reads and reports a failed allocation's OpenGL error itself, so
    // the framebuffer's completeness says whether the depth got its storage.)
    const bool allocated = this->SceneDepth->AllocateDepth(width, height, depthFormat);
    this->Framebuffer->AddDepthAttachment(this->SceneDepth);
    this->Framebuffer->Bind(GL_DRAW_FRAMEBUFFER);
    const char* status = "";
    if (!allocated || !vtkOpenGLFramebufferObject::GetFrameBufferStatus(GL_DRAW_FRAMEBUFFER, status))
    {
      ostate->PopFramebufferBindings();
      this->ReleaseGraphicsResources(renWin);
      vtkErrorWithObjectMacro(owner, "Could not create the volume's depth buffer of "
          << width << " x " << height << " (" << status << "): the frame is not drawn.");
      return false;
    }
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
  if (!this->Reduced)
  {
    ostate->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<unsigned int>(sceneFramebuffer));
    ostate->vtkglBlitFramebuffer(origin[0], origin[1], origin[0] + width, origin[1] + height, 0, 0,
      width, height, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  }
  else if (!this->ReduceDepth(renWin, owner))
  {
    ostate->PopFramebufferBindings();
    return false;
  }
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
// A reduced frame, step 1: the viewport's depth copied at its own size (a
// blit may resolve a multisampled depth buffer but not scale it).
bool RenderTarget::CopyViewportDepth(vtkOpenGLRenderWindow* renWin, const int viewportSize[2],
  const int origin[2], int depthFormat, unsigned int sceneFramebuffer, vtkObject* owner)
{
  vtkOpenGLState* ostate = renWin->GetState();
  const int width = viewportSize[0], height = viewportSize[1];
  this->ViewportDepthFramebuffer->SetContext(renWin);
  this->ViewportDepthFramebuffer->Bind(GL_DRAW_FRAMEBUFFER);
  if (this->ViewportDepthSize[0] != width || this->ViewportDepthSize[1] != height ||
    this->ViewportDepthFormat != depthFormat)
  {
    this->ViewportDepthFramebuffer->RemoveDepthAttachment(); // as for SceneDepth in Begin
    this->ViewportDepth->ReleaseGraphicsResources(renWin);
    this->ViewportDepth->SetContext(renWin);
    if (!this->ViewportDepth->AllocateDepth(width, height, depthFormat))
    {
      vtkErrorWithObjectMacro(
        owner, "Could not create a depth texture of " << width << " x " << height);
      return false;
    }
    this->ViewportDepthFramebuffer->AddDepthAttachment(this->ViewportDepth);
    this->ViewportDepthSize[0] = width;
    this->ViewportDepthSize[1] = height;
    this->ViewportDepthFormat = depthFormat;
  }
  this->ViewportDepthFramebuffer->Bind(GL_DRAW_FRAMEBUFFER);
  this->ViewportDepthFramebuffer->DeactivateDrawBuffers(); // depth only
  ostate->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, sceneFramebuffer);
  ostate->vtkglBlitFramebuffer(origin[0], origin[1], origin[0] + width, origin[1] + height, 0, 0,
    width, height, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  return true;
}

// A reduced frame, step 2, into our (bound) framebuffer's depth: each coarse
// pixel the nearest depth of the viewport pixels whose centres it covers
// (ptDepthReduceFS), written whatever was there, colour untouched.
bool RenderTarget::ReduceDepth(vtkOpenGLRenderWindow* renWin, vtkObject* owner)
{
  vtkOpenGLState* ostate = renWin->GetState();
  vtkOpenGLState::ScopedglViewport savedViewport(ostate);
  vtkOpenGLState::ScopedglEnableDisable savedScissor(ostate, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedDepthTest(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedBlend(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable savedCull(ostate, GL_CULL_FACE);
  vtkOpenGLState::ScopedglDepthFunc savedDepthFunc(ostate);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(ostate);
  vtkOpenGLState::ScopedglColorMask savedColorMask(ostate);
  ostate->vtkglViewport(0, 0, this->Size[0], this->Size[1]);
  ostate->vtkglDisable(GL_SCISSOR_TEST);
  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglDisable(GL_CULL_FACE);
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_ALWAYS);
  ostate->vtkglDepthMask(GL_TRUE);
  ostate->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  vtkShaderProgram* reduce =
    renWin->GetShaderCache()->ReadyShaderProgram(ptFullScreenVS, ptDepthReduceFS, "");
  if (!reduce)
  {
    vtkErrorWithObjectMacro(owner, "Could not compile the depth reduction shader.");
    return false;
  }
  this->ViewportDepth->Activate();
  reduce->SetUniformi("viewportDepth", this->ViewportDepth->GetTextureUnit());
  reduce->SetUniform2i("viewportSize", this->ViewportDepthSize);
  reduce->SetUniform2i("reducedSize", this->Size);
  this->FullScreenVAO->Bind();
  glDrawArrays(GL_TRIANGLES, 0, 3);
  this->FullScreenVAO->Release();
  this->ViewportDepth->Deactivate();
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
bool RenderTarget::Composite(
  vtkOpenGLRenderWindow* renWin, const int viewportSize[2], const int origin[2], vtkObject* owner)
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
  composite->SetUniformi("reduced", this->Reduced ? 1 : 0);
  if (this->Reduced)
  {
    // The depth each coarse pixel's volume stopped at, and the window's.
    this->SceneDepth->Activate();
    this->ViewportDepth->Activate();
    composite->SetUniformi("volumeDepth", this->SceneDepth->GetTextureUnit());
    composite->SetUniformi("viewportDepth", this->ViewportDepth->GetTextureUnit());
    composite->SetUniform2i("volumeSize", this->Size);
    composite->SetUniform2i("viewportSize", viewportSize);
  }
  this->FullScreenVAO->Bind();
  glDrawArrays(GL_TRIANGLES, 0, 3);
  this->FullScreenVAO->Release();
  if (this->Reduced)
  {
    this->ViewportDepth->Deactivate();
    this->SceneDepth->Deactivate();
  }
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
  this->ViewportDepthFramebuffer->ReleaseGraphicsResources(window);
  this->ViewportDepth->ReleaseGraphicsResources(window);
  this->ViewportDepthSize[0] = this->ViewportDepthSize[1] = 0;
  this->ViewportDepthFormat = -1;
  this->Reduced = false;
  this->Size[0] = this->Size[1] = 0;
  this->DepthFormat = -1;
  this->DepthAttached = false;
}

} // namespace pt
