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
   * PT_OUTPUT bound to blending into the colour buffer, or to appending to
   * the A-buffer (which needs GLSL 4.30); nullptr when it does not build.
   */
  static vtkShaderProgram* ReadyProgram(
    vtkOpenGLRenderWindow* renWin, const char* vertex, const char* fragment, bool abuffer);

  /**
   * Before a drawing into the lists: storage for a width x height target,
   * at least the last frame's fragments (lastFragments) within budgetMiB,
   * empty lists, zero counters, bound to their binding points.
   */
  bool Begin(int width, int height, int budgetMiB, std::size_t lastFragments);
  /// The uniforms a drawing into the lists needs (its program bound).
  void SetUniforms(vtkShaderProgram* program) const;

  enum class Outcome
  {
    Resolved, // the lists are composited into the target
    Grow,     // they outgrew the storage: Begin again grows it (from GetFragments)
    FallBack, // they cannot be resolved within the budget: draw in cell order (warned)
    Failed    // the resolve shader could not be built (error reported)
  };
  /**
   * After the drawing: sort and composite every pixel's list into color
   * (the float render target's colour texture). owner reports warnings and
   * errors.
   */
  Outcome Resolve(vtkOpenGLRenderWindow* renWin, vtkTextureObject* color, int budgetMiB,
    vtkObject* owner);
  /// The fragments the last Resolve found (whether they fitted or not).
  std::size_t GetFragments() const { return this->Fragments; }

  void ReleaseGraphicsResources();

private:
  static std::size_t BudgetNodes(int budgetMiB);
  bool BuildResolveProgram(vtkObject* owner);

  // Per-pixel list heads, three counters, fragment nodes.
  GLuint Heads = 0;
  GLuint Counters = 0;
  GLuint Nodes = 0;
  std::size_t Capacity = 0; // nodes
  int Size[2] = { 0, 0 };
  GLuint ResolveProgram = 0;
  std::size_t Fragments = 0;
};

} // namespace pt

#endif
