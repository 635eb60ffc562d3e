/**
 * @file ptRenderTarget.h
 * @brief The off-screen float buffer the volume is composited into
 * (section 2.6), and its composite over the render window.
 *
 * The paper warns that 8-bit alpha ruins small opacities: the cells are
 * blended into a 32-bit float RGBA colour buffer of the renderer's tiled
 * size, depth tested against a copy of the opaque scene's depth (blitted
 * from the framebuffer the renderer draws into, section 4).
 *
 * During interaction the buffer may be coarser than the viewport (the
 * mapper's image sample distance k: (W/k) x (H/k) pixels, the projection
 * unchanged). The scene's depth is then taken at that resolution too: the
 * viewport's depth is copied at full size and each coarse pixel keeps the
 * nearest depth over the viewport pixels whose centres it covers, so that
 * the volume drawn there stops at the nearest opaque surface of its block
 * and never lies in front of opaque geometry that hides any of it. The
 * composite scales the coarse image up with bilinear weights, leaving out
 * each coarse pixel whose volume reaches deeper than the opaque surface of
 * the window pixel being composited (joint, depth-aware upsampling): no
 * volume from behind an opaque object spills over its edge. A frame:
 *   Begin (bind it, copy the scene's depth) -> DrawScope (the blending
 *   state, cleared) -> the passes draw -> ReadVolumeImage (optional) ->
 *   End (the renderer's framebuffers again) -> Composite.
 * Internal to the mapper.
 */
#ifndef ptRenderTarget_h
#define ptRenderTarget_h

#include "vtkNew.h"
#include "vtkOpenGLState.h"

class vtkImageData;
class vtkObject;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkTextureObject;
class vtkWindow;

namespace pt
{

class RenderTarget
{
public:
  RenderTarget();
  ~RenderTarget();

  /**
   * Binds the float buffer for drawing, (re)made for size and the scene's
   * depth format, and copies the renderer's depth (the viewport of
   * viewportSize at origin) into it: as it is when size is viewportSize,
   * else reduced to size as the file comment says. With
   * depthAsTexture the depth is left detached, to be read as a texture
   * (GetSceneDepth) rather than tested against. The previous framebuffer
   * bindings are pushed: End pops them. False, with an error on owner (and
   * nothing pushed), when the buffer cannot be made.
   */
  bool Begin(vtkOpenGLRenderWindow* renWin, const int size[2], const int viewportSize[2],
    const int origin[2], bool depthAsTexture, vtkObject* owner);

  /**
   * While alive: the state the cells are blended with (premultiplied
   * "over", C_new = alpha C + (1 - alpha) C_old, depth never written, the
   * whole buffer as viewport), the buffer cleared to transparent black; the
   * window's state as it was afterwards.
   */
  class DrawScope
  {
  public:
    DrawScope(vtkOpenGLState* ostate, const int size[2]);

  private:
    vtkOpenGLState::ScopedglViewport Viewport;
    vtkOpenGLState::ScopedglClearColor ClearColor;
    vtkOpenGLState::ScopedglEnableDisable Scissor;
    vtkOpenGLState::ScopedglEnableDisable DepthTest;
    vtkOpenGLState::ScopedglEnableDisable Blend;
    vtkOpenGLState::ScopedglEnableDisable Cull;
    vtkOpenGLState::ScopedglBlendFuncSeparate BlendFunc;
    vtkOpenGLState::ScopedglDepthMask DepthMask;
    vtkOpenGLState::ScopedglDepthFunc DepthFunc;
  };

  /**
   * CaptureVolumeImage: the float buffer, bound as the read framebuffer
   * while Begin still holds it (the A-buffer resolve's memory barrier
   * covers reads through the framebuffer), into image as "VolumeRGBA".
   */
  void ReadVolumeImage(vtkImageData* image, vtkObject* owner);
  /// The renderer's framebuffer bindings again.
  void End(vtkOpenGLRenderWindow* renWin);
  /**
   * The buffer, premultiplied, over the render window's viewport at origin
   * (viewportSize, as given to Begin): texel for pixel when the buffer has
   * the viewport's size, else scaled up as the file comment says.
   */
  bool Composite(vtkOpenGLRenderWindow* renWin, const int viewportSize[2], const int origin[2],
    vtkObject* owner);

  vtkTextureObject* GetColor();
  vtkTextureObject* GetSceneDepth() { return this->SceneDepth; }

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  // A reduced frame: the viewport's depth at full size, then its nearest
  // value per coarse pixel into SceneDepth (our framebuffer bound).
  bool CopyViewportDepth(vtkOpenGLRenderWindow* renWin, const int viewportSize[2],
    const int origin[2], int depthFormat, unsigned int sceneFramebuffer, vtkObject* owner);
  bool ReduceDepth(vtkOpenGLRenderWindow* renWin, vtkObject* owner);

  vtkNew<vtkOpenGLFramebufferObject> Framebuffer;
  vtkNew<vtkTextureObject> SceneDepth; // the opaque scene's depth on our grid
  vtkNew<vtkOpenGLVertexArrayObject> FullScreenVAO;
  int Size[2] = { 0, 0 };
  int DepthFormat = -1;
  bool DepthAttached = false;
  // Reduced frames only: the viewport's depth at its own size.
  vtkNew<vtkOpenGLFramebufferObject> ViewportDepthFramebuffer;
  vtkNew<vtkTextureObject> ViewportDepth;
  int ViewportDepthSize[2] = { 0, 0 };
  int ViewportDepthFormat = -1;
  bool Reduced = false; // the last Begin's size differs from its viewport's
};

} // namespace pt

#endif
