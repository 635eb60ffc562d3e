/**
 * @file ptABuffer.h
 * @brief The order-independent mode's A-buffer (the paper's section 2
 * mentions it): per-pixel fragment lists in OpenGL 4.3 storage buffers.
 *
 * A drawing of the cells with PT_OUTPUT bound to appending (FragmentSource)
 * puts every fragment in its pixel's list; Resolve then sorts each list by
 * depth and composites it front to back into the float render target with a
 * compute shader (glsl/ptABufferResolveCS.glsl). The lists live in at most
 * the mapper's ABufferMemoryBudget MiB: a frame whose lists outgrow the
 * storage is begun again with more, and one that cannot fit is drawn in
 * cell order instead (the mapper decides; Resolve warns). In raw OpenGL:
 * VTK 9.2's shader classes have no compute stage. Internal to the mapper.
 */
#ifndef ptABuffer_h
#define ptABuffer_h

#include "vtk_glew.h"

#include <cstddef>
#include <cstdint>

class vtkObject;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;

namespace pt
{

class ABuffer
{
public:
  /// Bytes of one fragment node: ptFragment in glsl/ptABufferDec.glsl.
  static constexpr std::size_t NodeBytes = 32;

  /**
   * The program of a pass's shaders, bound, with the fragment shader's
   * PT_OUTPUT(colour, key, entry, exit, depthError) bound to appending to the A-buffer
   * (abuffer; needs GLSL 4.30), else to blending into the colour buffer,
   * and checking the order too while an OrderCheck is begun
   * (ptOrderCheck.h), front to back while an EarlyRayTermination is
   * (ptEarlyRayTermination.h); nullptr when it does not build.
   */
  static vtkShaderProgram* ReadyProgram(
    vtkOpenGLRenderWindow* renWin, const char* vertex, const char* fragment, bool abuffer);

  /**
   * Before a drawing into the lists: storage for a width x height target,
   * at least the last frame's fragments (lastFragments) within budgetMiB,
   * empty lists, zero counters, bound to their binding points. region (x,
   * y, width, height), when given, is the part of the target that Resolve
   * writes (the caller scissors the drawing to it); else the whole target.
   * False, with an error on owner, when OpenGL cannot allocate the storage
   * (GL_OUT_OF_MEMORY, ptGLError.h): the frame cannot be drawn through the
   * lists, and the next Begin tries the allocation again.
   */
  bool Begin(int width, int height, int budgetMiB, std::size_t lastFragments, vtkObject* owner,
    const int region[4] = nullptr);
  /// The uniforms a drawing into the lists needs (its program bound).
  void SetUniforms(vtkShaderProgram* program) const;

  enum class Outcome
  {
    Resolved, // the lists are composited into the target
    Grow,     // they outgrew the storage: Begin again grows it (from GetFragments)
    FallBack, // they cannot be resolved within the budget: draw in cell order (warned)
    Failed    // the resolve shader could not be built, or an OpenGL error (error reported)
  };
  /**
   * After the drawing: sort and composite every pixel's list in the region
   * into color (the float render target's colour texture; the pixels
   * outside the region are left as they are). owner reports warnings and
   * errors.
   */
  Outcome Resolve(vtkOpenGLRenderWindow* renWin, vtkTextureObject* color, int budgetMiB,
    vtkObject* owner);
  /// The fragments the last Resolve found (whether they fitted or not).
  std::size_t GetFragments() const { return this->Fragments; }

  /**
   * After an overflow (Outcome::FallBack) the next frames of the same mesh
   * and transfer function (ids such as their build times: transparent cells
   * draw no fragment), target size and budget do not try the
   * lists again: they would overflow again, and each try costs a drawing
   * through the lists (2 to 3 times a drawing in cell order) before the
   * frame is drawn again in cell order. The fragment count follows the view
   * too, which is not part of that key, so every RetryInterval-th such
   * frame tries again: at most one wasted drawing in 32 frames (under 10%
   * of their time), and a view that fits again (a zoom out) gets the lists
   * back within 32 frames. ShouldTry says whether this frame tries;
   * NoteOverflow remembers an overflow, ForgetOverflow a success.
   */
  bool ShouldTry(std::uint64_t mesh, std::uint64_t colors, int width, int height, int budgetMiB);
  void NoteOverflow(std::uint64_t mesh, std::uint64_t colors, int width, int height, int budgetMiB);
  void ForgetOverflow();
  static constexpr int RetryInterval = 32;

  void ReleaseGraphicsResources();

private:
  struct Overflow
  {
    bool Valid = false;
    std::uint64_t Mesh = 0;
    std::uint64_t Colors = 0;
    int Size[2] = { 0, 0 };
    int Budget = 0;
    int FramesSince = 0;
  };
  Overflow LastOverflow;

  static std::size_t BudgetNodes(int budgetMiB);
  void ForgetStorage();
  bool BuildResolveProgram(vtkObject* owner);

  // Per-pixel list heads, three counters, fragment nodes.
  GLuint Heads = 0;
  GLuint Counters = 0;
  GLuint Nodes = 0;
  std::size_t Capacity = 0; // nodes
  int Size[2] = { 0, 0 };
  int Region[4] = { 0, 0, 0, 0 }; // x, y, width, height Resolve writes
  GLuint ResolveProgram = 0;
  std::size_t Fragments = 0;
};

} // namespace pt

#endif
