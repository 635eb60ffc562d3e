/**
 * @file ptOrderCheck.h
 * @brief Verified cell order: a per-pixel check, in the same pass as the
 * blending, that a drawing in MPVO(NC) order composited every pixel back to
 * front.
 *
 * A back-to-front order is right at a pixel iff each new fragment lies
 * entirely in front of every fragment already composited there: its exit
 * depth is at most the nearest entry depth so far (front to back, the
 * mirror: its entry at least the farthest exit so far). Between Begin and
 * Finish every blending drawing (ABuffer::ReadyProgram binds PT_OUTPUT to
 * "blend + check", glsl/ptOrderCheckFS.glsl) keeps that nearest entry
 * depth per pixel; a fragment whose exit depth lies behind it by more than
 * half the fragment's own length is out of order (a fragment truly out of
 * order lies at least its whole length behind: the half absorbs rounding
 * on shared faces). Depths are linear, distances along the view
 * direction (not window z, which compresses far away). Putting the fragments found out of order
 * back in their places changes a pixel by at most the sum of their
 * opacities, also kept per pixel; an atomic counter counts the pixels where
 * that sum passes 0.5/255, the violations. Fragments whose output is
 * exactly zero cannot change the image and are not checked. Finish returns
 * the count: zero means the frame's image is within 0.5/255 of the one an
 * exact visibility order gives, so the A-buffer is not needed. Memory: 8
 * bytes a pixel.
 *
 * The check is sound only where a pixel's fragments run their check in
 * primitive order (a false positive costs time, a false negative would be a
 * wrong image), so GetGuarantee says whether and how this context gives
 * that order, which also decides where the two per-pixel values live:
 *  - GL_EXT_shader_framebuffer_fetch (Mesa's llvmpipe has it): in a second
 *    colour attachment of the bound float target (RG32F), read and written
 *    by each fragment as framebuffer data, which the extension orders as
 *    blending is. The cheapest: image atomics cost llvmpipe as much as the
 *    rest of the classic fragment.
 *  - GL_ARB_fragment_shader_interlock (pixel_interlock_ordered), or Mesa's
 *    llvmpipe without framebuffer fetch, which shades each tile on one
 *    thread in primitive order (see ptOrderCheck.cxx): in two r32ui images
 *    (imageAtomicMin of the depth's bits mapped so that they order as the
 *    floats do; imageAtomicAdd of the opacity in fixed point).
 * Elsewhere the mapper keeps the A-buffer. Needs OpenGL 4.3 and texture
 * clearing (4.4 or ARB_clear_texture). Raw OpenGL, as ptABuffer. Internal
 * to the mapper.
 */
#ifndef ptOrderCheck_h
#define ptOrderCheck_h

#include "ptAtomicCounter.h"

#include "vtk_glew.h"

#include <cstdint>
#include <string>

class vtkObject;

namespace pt
{

class OrderCheck
{
public:
  /// Why a pixel's fragments run in primitive order on this context, if they do.
  enum class Guarantee
  {
    None,             // no guarantee: the check would not be sound
    FramebufferFetch, // GL_EXT_shader_framebuffer_fetch: ordered as blending
    Interlock,        // GL_ARB_fragment_shader_interlock, pixel_interlock_ordered
    Llvmpipe          // Mesa's llvmpipe: each tile on one thread, in primitive order
  };
  /// The current context's guarantee (None below OpenGL 4.3).
  static Guarantee GetGuarantee();
  static const char* GetGuaranteeName(Guarantee guarantee);

  /**
   * Before a drawing into the bound width x height float target: the
   * per-pixel values cleared (for FramebufferFetch an attachment of that
   * target, drawn to as its second buffer until Finish), the counter
   * zeroed, both bound, and this check active, so that the blending
   * programs made until Finish check (GetActive). False when guarantee is
   * None, and when OpenGL cannot allocate the per-pixel values: then with
   * an error on owner (ptGLError.h) and TakeFailure() true, and the frame
   * must not be drawn.
   */
  bool Begin(int width, int height, Guarantee guarantee, vtkObject* owner);
  /// True once after a Begin that failed on an OpenGL error (reported); then false again.
  bool TakeFailure()
  {
    const bool failed = this->Failed;
    this->Failed = false;
    return failed;
  }
  /// After the drawing: the number of order violations counted; inactive again.
  std::uint32_t Finish();
  /**
   * After a Finish that counted violations: the smallest box (x, y, width,
   * height) holding every pixel counted, read back from the per-pixel
   * opacities (8 or 4 bytes a pixel: only frames with violations pay it).
   */
  void GetViolationRegion(int region[4]) const;
  /// The opacity out of order above which a pixel is a violation (glsl/ptOrderCheckFS.glsl).
  static constexpr double ViolationOpacity = 0.5 / 255.0;

  /// The check between Begin and Finish, if any (ABuffer::ReadyProgram asks).
  static const OrderCheck* GetActive() { return Active; }
  /**
   * PT_OUTPUT in fragment (and the GLSL version in both) bound to blending
   * and checking; with frontToBack (framebuffer fetch only) to compositing
   * under and checking the mirrored order, and PT_SKIP_SATURATED to its
   * skip of fragments in order on saturated pixels (ptEarlyRayTermination.h).
   */
  void BindOutput(std::string& vertex, std::string& fragment, bool frontToBack) const;

  void ReleaseGraphicsResources();

private:
  void ReleaseStorage();

  static thread_local const OrderCheck* Active;
  // Per pixel the nearest entry depth so far (front to back the farthest
  // exit) and the opacity found out of order: r32ui images (Interlock, Llvmpipe), or one RG32F texture
  // attached to the target (FramebufferFetch).
  GLuint Images[2] = { 0, 0 };
  GLuint FetchTexture = 0;
  bool BlendWasOn = false; // on the second draw buffer, before Begin
  AtomicCounter Violations{ 1 }; // binding 1: the A-buffer's counters use 0
  int Size[2] = { 0, 0 };
  Guarantee Kind = Guarantee::None;
  bool Failed = false;
};

} // namespace pt

#endif
