/**
 * @file ptEarlyRayTermination.h
 * @brief The exact method drawn front to back, skipping the fragments of
 * pixels already saturated (issue #11 item 4).
 *
 * A pixel whose opacity so far, front to back, is at least SaturatedAlpha
 * (1 - 2^-14) can gain at most 2^-14 from everything behind it: a
 * 64th of an 8-bit level. Drawn in the reverse of the back-to-front
 * visibility order, each fragment of the exact method (glsl/ptExactFS.glsl)
 * reads its pixel's colour so far as framebuffer data
 * (GL_EXT_shader_framebuffer_fetch, which orders a pixel's reads and writes
 * as blending is; Mesa's llvmpipe has it), composites its segment under it
 * in the shader ("under", the mirror of section 2.6's "over": the same
 * premultiplied image), and right after finding its segment, before the
 * segment's integral, discards itself where the pixel is saturated, counted
 * by an atomic counter. Within the order check (ptOrderCheck.h) a fragment
 * is skipped only where it is also in order, so that a fragment in front of
 * what saturated its pixel is still drawn and found out of order.
 *
 * Why only the exact method: its fragment is most of the cost of its draw
 * (the integral), which a skip spares; the classic method's cost is its
 * triangles' setup (README, "Speed against accuracy"), which no fragment
 * test spares, and reading the colour costs it about a fifth more
 * (measured with the order check's framebuffer fetch). The A-buffer
 * does not order its fragments until its resolve, and the intensity blend
 * modes need every fragment. Elsewhere (no framebuffer fetch) the cells are
 * drawn back to front as before.
 *
 * Between Begin and Finish the exact programs made (ABuffer::ReadyProgram
 * asks GetActive) blend in the shader, so the colour buffer's blending is
 * off. When to draw so is the mapper's (vtkPTVolumeMapper::DrawCells: not
 * after a frame that skipped fewer fragments than it drew triangles).
 * Raw OpenGL, as ptOrderCheck. Internal to the mapper.
 */
#ifndef ptEarlyRayTermination_h
#define ptEarlyRayTermination_h

#include "ptAtomicCounter.h"

#include "vtk_glew.h"

#include <cstdint>
#include <string>

class vtkOpenGLState;

namespace pt
{

class EarlyRayTermination
{
public:
  /// Whether the current context can (OpenGL 4.3 and framebuffer fetch).
  static bool IsSupported();

  /// Before a front-to-back drawing of the exact method: the counter zeroed
  /// and bound, blending off, this active (GetActive).
  void Begin(vtkOpenGLState* ostate);
  /// After it: blending on again, inactive; the fragments skipped.
  std::uint64_t Finish(vtkOpenGLState* ostate);

  /// The opacity at which a pixel is saturated.
  static constexpr double SaturatedAlpha = 1.0 - 1.0 / 16384.0;

  /// Between Begin and Finish, the active one (ABuffer::ReadyProgram asks).
  static const EarlyRayTermination* GetActive() { return Active; }
  /**
   * The fragment shader's output (its //PT::Output::Dec and PT_OUTPUT)
   * bound to compositing under the pixel's colour, and its
   * PT_SKIP_SATURATED(entry, exit, depthError) to the skip (GLSL 4.30 in
   * both shaders).
   */
  void BindOutput(std::string& vertex, std::string& fragment) const;
  /**
   * For the order check's output (OrderCheck::BindOutput), which makes its
   * own front to back: the defines (PT_FRONT_TO_BACK, PT_SATURATED_ALPHA)
   * and the declarations it builds on (ptColor, the counter,
   * ptCompositeUnder).
   */
  static std::string GetDefines();
  static const char* GetDeclarations();

  void ReleaseGraphicsResources();

private:
  static thread_local const EarlyRayTermination* Active;
  AtomicCounter Skipped{ 2 }; // binding 2, beside the order check's 1
};

} // namespace pt

#endif
