/**
 * @file ptCellPass.h
 * @brief What the classic and the exact method have in common: per-point
 * work once a frame, then the cells drawn in batches in visibility order.
 *
 * A method (ptClassicPass, ptExactPass) projects the points once a frame
 * (section 2.3), then for each drawing of the cells (one per frame, or
 * more when the A-buffer is begun again or falls back) sets up its shaders
 * (Begin), makes the primitives of a batch of cells at a time (MakeBatch,
 * the decompose stage) and draws them (DrawBatch), End undoing Begin.
 * Draw runs that sequence; its goOn reports progress after each batch and
 * says whether to go on. Internal to the mapper.
 */
#ifndef ptCellPass_h
#define ptCellPass_h

#include "vtkType.h"

#include <functional>

class vtkObject;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

namespace pt
{
class ABuffer;
struct FrameState;
struct MeshCache;

class CellPass
{
public:
  virtual ~CellPass() = default;

  /// Once a frame, before any drawing: what the cells' primitives are made of, per point.
  virtual void ProjectPoints(const MeshCache& mesh, const FrameState& frame) = 0;

  /**
   * Before a drawing: GL state, the program (bound; nullptr, with an error
   * on owner, when it cannot be built) and its uniforms. sceneDepth: the
   * opaque scene's depth (ptRenderTarget). abuffer: append every fragment
   * to it, else blend into the colour buffer.
   */
  virtual vtkShaderProgram* Begin(vtkOpenGLRenderWindow* renWin, const MeshCache& mesh,
    const FrameState& frame, vtkTextureObject* sceneDepth, const ABuffer* abuffer,
    vtkObject* owner) = 0;
  /// The primitives of the cells in slots [first, last) of the order; adds to
  /// frame.Counts; false when there is nothing to draw.
  virtual bool MakeBatch(const MeshCache& mesh, FrameState& frame, vtkIdType first,
    vtkIdType last) = 0;
  /// Draws what MakeBatch made; false, with an error on owner, when OpenGL
  /// could not take its buffers (ptGLError.h).
  virtual bool DrawBatch(vtkShaderProgram* program, const ABuffer* abuffer, vtkObject* owner) = 0;
  /// After the batches, stopped or not.
  virtual void End() {}

  virtual void ReleaseGraphicsResources(vtkWindow* window) = 0;

  /**
   * One drawing of the frame's cells: Begin, the batches with frame.Counts
   * started again, End. After each batch goOn(program, fraction of the
   * cells done) reports progress and, between two batches, says whether to
   * go on (abort). False when Begin failed or an OpenGL error was
   * reported (ptGLError.h: after each batch's upload, and after the
   * drawing): the frame's image is then not to be shown.
   */
  bool Draw(vtkOpenGLRenderWindow* renWin, const MeshCache& mesh, FrameState& frame,
    vtkTextureObject* sceneDepth, const ABuffer* abuffer, vtkObject* owner,
    const std::function<bool(vtkShaderProgram*, double)>& goOn);

  /**
   * Both methods make and draw the cells' primitives in batches of this
   * many cells (in visibility order), so that the per-frame buffers stay
   * the same size whatever the mesh's: classic 76 bytes a cell unshaded
   * (188 shaded; README, "Memory per cell"), 20 MB a batch, exact up to
   * 240, and as much again in the OpenGL driver's copy.
   */
  static constexpr vtkIdType CellsPerBatch = 1 << 18;
};

} // namespace pt

#endif
