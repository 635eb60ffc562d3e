/**
 * @file ptOrderCheck.h
 * @brief Verified cell order: a per-pixel check, in the same pass as the
 * blending, that a drawing in MPVO(NC) order composited every pixel back to
 * front.
 *
 * A back-to-front order is right at a pixel iff each new fragment lies
 * entirely in front of every fragment already composited there: its exit
 * depth is at most the nearest entry depth so far. Between Begin and Finish
 * every blending drawing (ABuffer::ReadyProgram binds PT_OUTPUT to "blend +
 * check", glsl/ptOrderCheckFS.glsl) keeps that nearest entry depth per pixel
 * in an r32ui image (imageAtomicMin of the depth's bits, mapped so that they
 * order as the floats do) and counts, with an atomic counter, the fragments
 * whose exit depth lies behind it. Depths are linear, distances along the
 * view direction (not window z, which compresses far away), and compared
 * with a tolerance that cannot hide a fragment out of order that could show:
 * half the fragment's own length, at least a length too short to hold
 * 0.5/255 of opacity (see ptOrderCheckFS.glsl). Fragments whose
 * output is exactly zero cannot change the image and are not checked.
 * Finish returns the count: zero means the frame's image is the one any
 * exact visibility order gives, so the A-buffer is not needed.
 *
 * The check is sound only where a pixel's fragments run their check in
 * primitive order (a false positive costs time, a false negative would be a
 * wrong image), so GetGuarantee says whether this context gives that order:
 * GL_ARB_fragment_shader_interlock (pixel_interlock_ordered), or Mesa's
 * llvmpipe, which shades each tile on one thread in primitive order (see
 * ptOrderCheck.cxx). Elsewhere the mapper keeps the A-buffer. Needs OpenGL
 * 4.3 and texture clearing (4.4 or ARB_clear_texture). Raw OpenGL, as
 * ptABuffer. Internal to the mapper.
 */
#ifndef ptOrderCheck_h
#define ptOrderCheck_h

#include "vtk_glew.h"

#include <cstdint>
#include <string>

namespace pt
{
class TransferFunction;

class OrderCheck
{
public:
  /// Why a pixel's fragments run in primitive order on this context, if they do.
  enum class Guarantee
  {
    None,      // no guarantee: the check would not be sound
    Interlock, // GL_ARB_fragment_shader_interlock, pixel_interlock_ordered
    Llvmpipe   // Mesa's llvmpipe: each tile on one thread, in primitive order
  };
  /// The current context's guarantee (None below OpenGL 4.3).
  static Guarantee GetGuarantee();
  static const char* GetGuaranteeName(Guarantee guarantee);

  /**
   * Before a drawing: the nearest-entry image for a width x height target
   * cleared, the counter zeroed, both bound, and this check active, so that
   * the blending programs made until Finish check (GetActive).
   * invisibleLength: a depth interval that cannot hold visible opacity
   * (InvisibleLength), the tolerance's floor. False when guarantee is None.
   */
  bool Begin(int width, int height, Guarantee guarantee, double invisibleLength);
  /// The length over which the transfer function's largest extinction gives opacity 0.5/255.
  static double InvisibleLength(const TransferFunction& tf);
  /// After the drawing: the number of order violations counted; inactive again.
  std::uint32_t Finish();

  /// The check between Begin and Finish, if any (ABuffer::ReadyProgram asks).
  static const OrderCheck* GetActive() { return Active; }
  /// PT_OUTPUT in fragment (and the GLSL version in both) bound to blending and checking.
  void BindOutput(std::string& vertex, std::string& fragment) const;

  void ReleaseGraphicsResources();

private:
  static thread_local const OrderCheck* Active;
  GLuint Image = 0;   // r32ui: per pixel the nearest entry depth so far
  GLuint Counter = 0; // atomic counter buffer: the violations
  GLuint Parameters = 0; // uniform buffer: ptInvisibleLength
  int Size[2] = { 0, 0 };
  Guarantee Kind = Guarantee::None;
};

} // namespace pt

#endif
