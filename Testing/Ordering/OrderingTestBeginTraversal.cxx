// vtkPTMPVOSort::BeginTraversal, the Kahn pass on a thread of its own while
// the mapper draws the first batches (WaitForCells, FinishTraversal).
// Asserted, for a convex checkerboard of 40,000 tetrahedra (more than two
// of the pass's reports of progress), a U shape and two bodies (non-convex),
// every queue order, perspective and parallel views:
// - every prefix WaitForCells(n) returns is already the final one: equal to
//   the same entries of InitTraversal's order, read while the pass runs;
// - after FinishTraversal the whole order and the traversal's statistics
//   (sources, edge-on faces, cycles, broken constraints, queue order used)
//   equal InitTraversal's, and GetNextCells gives the same cells;
// - FRONT_TO_BACK begun is InitTraversal's reverse order, at once;
// - an unchanged camera reuses the order (GetLastOrderReused) after a
//   begun traversal as after InitTraversal;
// - a traversal begun and never finished is finished by the next
//   BeginTraversal, by InitTraversal, and by the destructor (no hang).
#include "ptOrderingTestUtilities.h"

#include "vtkPTMPVOSort.h"

#include <cstdio>

using ptorder::Check;

namespace
{

struct Traversal
{
  std::vector<vtkIdType> Order;
  vtkIdType Sources, EdgeOn, Cycles, CellsInCycles, Broken;
  int QueueOrder;
};

Traversal Results(vtkPTMPVOSort* mpvo)
{
  Traversal t;
  t.Order.assign(mpvo->GetOrder(), mpvo->GetOrder() + mpvo->GetOrderSize());
  t.Sources = mpvo->GetNumberOfSources();
  t.EdgeOn = mpvo->GetNumberOfEdgeOnFaces();
  t.Cycles = mpvo->GetNumberOfCycles();
  t.CellsInCycles = mpvo->GetNumberOfCellsInCycles();
  t.Broken = mpvo->GetNumberOfBrokenConstraints();
  t.QueueOrder = mpvo->GetLastQueueOrder();
  return t;
}

bool SameStatistics(const Traversal& a, const Traversal& b)
{
  return a.Sources == b.Sources && a.EdgeOn == b.EdgeOn && a.Cycles == b.Cycles &&
    a.CellsInCycles == b.CellsInCycles && a.Broken == b.Broken && a.QueueOrder == b.QueueOrder;
}

void RunView(const ptorder::Mesh& mesh, const ptorder::View& view, int policy)
{
  const std::string what = mesh.Name + ", " + view.Label + ", queue order " +
    std::to_string(policy);
  vtkNew<vtkCamera> camera;
  ptorder::SetCamera(camera, view);

  vtkNew<vtkPTMPVOSort> reference;
  reference->SetQueueOrder(policy);
  reference->SetInput(mesh.Grid);
  reference->SetCamera(camera);
  reference->SetDirectionToBackToFront();
  reference->InitTraversal();
  const Traversal expected = Results(reference);
  const vtkIdType n = static_cast<vtkIdType>(expected.Order.size());
  Check(n == mesh.NumberOfCells(), what + ": InitTraversal orders every cell");

  vtkNew<vtkPTMPVOSort> mpvo;
  mpvo->SetQueueOrder(policy);
  mpvo->SetInput(mesh.Grid);
  mpvo->SetCamera(camera);
  mpvo->SetDirectionToBackToFront();
  mpvo->BeginTraversal();
  const vtkIdType* order = mpvo->GetOrder();
  Check(order != nullptr && mpvo->GetOrderSize() == n, what + ": the order is there at once");
  bool prefixesFinal = order != nullptr;
  const vtkIdType step = std::max<vtkIdType>(1, n / 7);
  for (vtkIdType count = step; prefixesFinal && count < n + step; count += step)
  {
    const vtkIdType upTo = std::min(count, n);
    mpvo->WaitForCells(upTo);
    prefixesFinal = std::equal(order, order + upTo, expected.Order.begin());
  }
  Check(prefixesFinal, what + ": each prefix WaitForCells returns is final");
  mpvo->FinishTraversal();
  const Traversal begun = Results(mpvo);
  Check(begun.Order == expected.Order, what + ": the finished order is InitTraversal's");
  Check(SameStatistics(begun, expected), what + ": the statistics are InitTraversal's");
  std::vector<vtkIdType> batches;
  while (vtkIdTypeArray* batch = mpvo->GetNextCells())
  {
    batches.insert(batches.end(), batch->GetPointer(0),
      batch->GetPointer(0) + batch->GetNumberOfTuples());
  }
  Check(batches == expected.Order, what + ": GetNextCells gives the same cells");

  // The same camera again: reused, as after InitTraversal.
  mpvo->BeginTraversal();
  mpvo->FinishTraversal();
  Check(mpvo->GetLastOrderReused() && Results(mpvo).Order == expected.Order,
    what + ": an unchanged camera reuses the order");

  // Front to back, begun: InitTraversal's reverse.
  vtkNew<vtkPTMPVOSort> reversed;
  reversed->SetQueueOrder(policy);
  reversed->SetInput(mesh.Grid);
  reversed->SetCamera(camera);
  reversed->SetDirectionToFrontToBack();
  reversed->BeginTraversal();
  const std::vector<vtkIdType> backwards(expected.Order.rbegin(), expected.Order.rend());
  Check(std::equal(backwards.begin(), backwards.end(), reversed->GetOrder()),
    what + ": FRONT_TO_BACK begun is the reverse, at once");
}

} // namespace

int main(int, char*[])
{
  ptorder::UseThreads();
  const double spacing[3] = { 1, 1, 1 };
  const ptorder::Mesh grid = ptorder::ImageCheckerboard(20, 20, 20, spacing, "checkerboard");
  const ptorder::Mesh a = ptorder::ImageCheckerboard(3, 3, 3, spacing, "a");
  const ptorder::Mesh bodies =
    ptorder::Append(ptorder::Translated(a, 6, 0, 0, "b"), a, "two bodies along x");
  const ptorder::Mesh u = ptorder::MaskedImage(
    7, 6, 2, [](int i, int j, int) { return j < 2 || i < 2 || i >= 5; }, "U shape");
  Check(grid.NumberOfCells() > 2 * 16384, "the grid outgrows two reports of the pass");

  const auto dirs = ptorder::RandomDirections(3, 5);
  for (const ptorder::Mesh* mesh : { &grid, &bodies, &u })
  {
    std::printf("%s: %lld tetrahedra\n", mesh->Name.c_str(), (long long)mesh->NumberOfCells());
    for (const auto& d : dirs)
    {
      double eye[3];
      for (int k = 0; k < 3; ++k)
      {
        eye[k] = mesh->Center[k] + 2.5 * mesh->Radius * d[k];
      }
      for (const auto& view : { ptorder::Perspective(eye, mesh->Center, "perspective"),
             ptorder::Parallel(d.data(), mesh->Center, "parallel") })
      {
        for (int policy = vtkPTMPVOSort::AUTOMATIC; policy <= vtkPTMPVOSort::FARTHEST_READY_FIRST;
             ++policy)
        {
          RunView(*mesh, view, policy);
        }
      }
    }
  }

  // Begun and left: the next begin, InitTraversal and the destructor finish it.
  {
    vtkNew<vtkCamera> camera;
    double eye[3];
    for (int k = 0; k < 3; ++k)
    {
      eye[k] = grid.Center[k] + 2.5 * grid.Radius * dirs[0][k];
    }
    ptorder::SetCamera(camera, ptorder::Perspective(eye, grid.Center, "left running"));
    vtkNew<vtkPTMPVOSort> reference;
    const std::vector<vtkIdType> expected = ptorder::Traverse(reference, grid.Grid, camera);
    auto* mpvo = vtkPTMPVOSort::New();
    mpvo->SetInput(grid.Grid);
    mpvo->SetCamera(camera);
    mpvo->SetDirectionToBackToFront();
    mpvo->BeginTraversal();
    camera->Azimuth(10);
    mpvo->BeginTraversal(); // finishes the first, begins another
    camera->Azimuth(-10);
    mpvo->InitTraversal(); // finishes the second, orders the first camera again
    Check(std::equal(expected.begin(), expected.end(), mpvo->GetOrder()) &&
        mpvo->GetOrderSize() == static_cast<vtkIdType>(expected.size()),
      "begun traversals left running are finished by the next ones");
    mpvo->BeginTraversal();
    camera->Azimuth(5);
    mpvo->BeginTraversal();
    mpvo->Delete(); // with a pass running
    std::printf("a sort deleted with its pass running: done\n");
  }
  return ptorder::ExitCode();
}
