#include "ptCellPass.h"

#include "ptFrameState.h"
#include "ptGLError.h"

#include "vtkNew.h"
#include "vtkTimerLog.h"
#include "vtk_glew.h"

#include <algorithm>

namespace pt
{

// The frame's cells a batch at a time, in visibility order: MakeBatch fills
// the buffers with the primitives of slots [first, last) and says whether
// there is anything to draw; DrawBatch draws them, and the driver is let
// start on them while the next batch is made. Making counts to
// frame.BatchTime (the decompose stage); a batch whose slots the sort has
// not placed yet waits for them (frame.AwaitOrder).
bool CellPass::Draw(vtkOpenGLRenderWindow* renWin, const MeshCache& mesh, FrameState& frame,
  vtkTextureObject* sceneDepth, const ABuffer* abuffer, vtkObject* owner,
  const std::function<bool(vtkShaderProgram*, double)>& goOn)
{
  vtkShaderProgram* program = this->Begin(renWin, mesh, frame, sceneDepth, abuffer, owner);
  if (!program)
  {
    return false;
  }
  frame.Counts = CellCounts();
  const vtkIdType numCells = frame.NumberOfCells;
  vtkNew<vtkTimerLog> timer;
  for (vtkIdType first = 0; first < numCells; first += CellsPerBatch)
  {
    const vtkIdType last = std::min(numCells, first + CellsPerBatch);
    frame.AwaitOrder(last);
    timer->StartTimer();
    const bool any = this->MakeBatch(mesh, frame, first, last);
    timer->StopTimer();
    frame.BatchTime += timer->GetElapsedTime();
    if (any && !this->DrawBatch(program, abuffer, owner))
    {
      this->End();
      return false;
    }
    if (any)
    {
      glFlush();
    }
    if (!goOn(program, static_cast<double>(last) / static_cast<double>(numCells)) &&
      last < numCells)
    {
      break;
    }
  }
  this->End();
  // What the drawing's own calls set, if VTK's did not read it first.
  return CheckGLErrors(owner, "drawing the cells");
}

} // namespace pt
