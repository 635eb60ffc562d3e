#include "vtkPTMPVOSort.h"

#include "ptFaceAdjacency.h"
#include "ptMPVOOrdering.h"
#include "ptTetrahedralMesh.h"

#include "ptViewpoint.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataSet.h"
#include "vtkIdTypeArray.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <new>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

struct vtkPTMPVOSort::vtkInternals
{
  std::vector<double> Points;  // 3 per point, data coordinates
  std::vector<vtkIdType> Tets; // 4 per cell
  pt::TetFaceAdjacency Adjacency;
  pt::MPVOOrdering Ordering;

  vtkWeakPointer<vtkDataSet> Input; // whose adjacency this is
  vtkMTimeType GeometryTime = 0;
  vtkIdType NumberOfCells = -1;
  vtkIdType NumberOfPoints = -1;
  bool Built = false;
  bool Refused = false;
  std::string RefusedMessage;
  bool CycleWarned = false;

  bool HaveOrder = false; // Ordering holds an order for LastEye & settings
  double LastEye[4] = { 0, 0, 0, 0 };
  int LastPolicy = -1;
  double LastTolerance = 0;
  int OrderDirection = vtkVisibilitySort::BACK_TO_FRONT;

  // BeginTraversal's Kahn pass: its thread, and the number of cells it has
  // placed so far, under Mutex (Placed notifies).
  std::thread Pass;
  std::mutex Mutex;
  std::condition_variable Placed;
  vtkIdType PlacedCells = 0;
  bool Pending = false; // a pass begun and not yet finished
  bool PassFailed = false;
  std::chrono::steady_clock::time_point Start;
  double PassTime = 0; // Prepare and the pass, seconds
};

namespace
{
/// Modification time of what the adjacency depends on: the data set, its
/// points, cells and cell types (not its point or cell data).
vtkMTimeType GeometryTime(vtkDataSet* input)
{
  vtkMTimeType t = input->vtkObject::GetMTime();
  if (auto* ps = vtkPointSet::SafeDownCast(input))
  {
    if (ps->GetPoints())
    {
      t = std::max(t, ps->GetPoints()->GetMTime());
    }
    if (auto* ug = vtkUnstructuredGrid::SafeDownCast(input))
    {
      if (ug->GetCells())
      {
        t = std::max(t, ug->GetCells()->GetMTime());
      }
      if (ug->GetCellTypesArray())
      {
        t = std::max(t, ug->GetCellTypesArray()->GetMTime());
      }
    }
    else
    {
      t = std::max(t, input->GetMTime());
    }
  }
  else
  {
    t = std::max(t, input->GetMTime());
  }
  return t;
}

double Seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}
} // namespace

vtkStandardNewMacro(vtkPTMPVOSort);

vtkPTMPVOSort::vtkPTMPVOSort()
  : Internals(new vtkInternals)
{
}

vtkPTMPVOSort::~vtkPTMPVOSort()
{
  this->FinishTraversal();
}

bool vtkPTMPVOSort::BuildAdjacency()
{
  vtkInternals& impl = *this->Internals;
  vtkDataSet* input = this->Input;
  const auto start = std::chrono::steady_clock::now();
  impl.Input = input;
  impl.GeometryTime = GeometryTime(input);
  impl.NumberOfCells = input->GetNumberOfCells();
  impl.NumberOfPoints = input->GetNumberOfPoints();
  impl.Built = true;
  impl.Refused = false;
  impl.RefusedMessage.clear();
  impl.CycleWarned = false;
  impl.HaveOrder = false;
  ++this->NumberOfAdjacencyBuilds;

  double fraction = 0.0;
  this->InvokeEvent(vtkCommand::ProgressEvent, &fraction);

  const vtkIdType numCells = impl.NumberOfCells;

  // Copies: 4 point ids per cell (only tetrahedra, with valid ids), points as doubles.
  const pt::TetrahedraCheck check = pt::CopyTetrahedra(input, impl.Tets);
  if (!check)
  {
    impl.RefusedMessage = "vtkPTMPVOSort orders tetrahedra only, but " + check.Describe() +
      (check.Problem == pt::TetrahedraCheck::Problems::NotTetrahedra
          ? ": tetrahedralize the input first (vtkPTTetrahedralize)."
          : ": the input's cells are corrupt.");
  }
  else
  {
    pt::CopyPoints(input, impl.Points);
  }

  if (!impl.RefusedMessage.empty())
  {
    impl.Refused = true;
    impl.Points.clear();
    impl.Tets.clear();
    impl.Adjacency = pt::TetFaceAdjacency();
    vtkErrorMacro(<< impl.RefusedMessage);
    fraction = 1.0;
    this->InvokeEvent(vtkCommand::ProgressEvent, &fraction);
    this->LastAdjacencyBuildTime = Seconds(start);
    return false;
  }

  fraction = 0.1;
  this->InvokeEvent(vtkCommand::ProgressEvent, &fraction);
  pt::BuildTetFaceAdjacency(impl.Tets.data(), numCells, impl.Points.data(), impl.Adjacency,
    [this](double f) {
      double mapped = 0.1 + 0.9 * f;
      this->InvokeEvent(vtkCommand::ProgressEvent, &mapped);
    });
  if (impl.Adjacency.NonManifoldFaces > 0)
  {
    vtkWarningMacro(<< impl.Adjacency.NonManifoldFaces
                    << " faces of the input are shared by three or more tetrahedra "
                       "(overlapping or non-manifold mesh); they are treated as boundary faces.");
  }
  this->LastAdjacencyBuildTime = Seconds(start);
  return true;
}

void vtkPTMPVOSort::InitTraversal()
{
  this->StartTraversal(false);
  this->FinishTraversal();
}

void vtkPTMPVOSort::BeginTraversal()
{
  if (this->Direction == vtkVisibilitySort::BACK_TO_FRONT)
  {
    this->StartTraversal(true);
  }
  else
  {
    this->InitTraversal(); // the reverse of a finished order
  }
}

void vtkPTMPVOSort::StartTraversal(bool onThread)
{
  vtkInternals& impl = *this->Internals;
  this->FinishTraversal();
  this->NextCell = 0;
  this->LastOrderReused = false;
  if (!this->Input || !this->Camera)
  {
    vtkErrorMacro("InitTraversal needs an input and a camera.");
    impl.HaveOrder = false;
    impl.Ordering = pt::MPVOOrdering();
    return;
  }
  vtkDataSet* input = this->Input;
  if (!impl.Built || impl.Input.GetPointer() != input || GeometryTime(input) != impl.GeometryTime ||
    input->GetNumberOfCells() != impl.NumberOfCells ||
    input->GetNumberOfPoints() != impl.NumberOfPoints)
  {
    impl.Ordering = pt::MPVOOrdering(); // release the previous input's buffers
    this->BuildAdjacency();
  }
  else if (impl.Refused)
  {
    vtkErrorMacro(<< impl.RefusedMessage);
  }
  if (impl.Refused)
  {
    impl.HaveOrder = false;
    return;
  }

  // Eye (perspective) or direction towards the viewer (parallel) in data
  // coordinates, through the inverse model transform.
  double eye[4];
  pt::ViewpointInDataCoordinates(this->Camera, this->InverseModelTransform, eye);

  if (impl.HaveOrder && std::equal(eye, eye + 4, impl.LastEye) &&
    impl.LastPolicy == this->QueueOrder && impl.LastTolerance == this->EdgeOnTolerance)
  {
    if (impl.OrderDirection != this->Direction)
    {
      impl.Ordering.Reverse();
      impl.OrderDirection = this->Direction;
    }
    this->LastOrderReused = true;
    this->LastTraversalTime = 0;
    return;
  }

  impl.Start = std::chrono::steady_clock::now();
  impl.HaveOrder = false; // Prepare overwrites the order
  int policy = this->QueueOrder;
  if (policy == AUTOMATIC)
  {
    policy = impl.Adjacency.IsConvex() ? FARTHEST_SOURCES_FIRST : FARTHEST_READY_FIRST;
  }
  this->LastQueueOrder = policy;
  impl.Ordering.Prepare(impl.Points.data(), impl.Tets.data(), impl.Adjacency, eye,
    policy == SOURCES_IN_ID_ORDER   ? pt::QueuePolicy::SourcesInIdOrder
      : policy == FARTHEST_READY_FIRST ? pt::QueuePolicy::FarthestReady
                                       : pt::QueuePolicy::FarthestSources,
    this->EdgeOnTolerance);
  std::copy(eye, eye + 4, impl.LastEye);
  impl.LastPolicy = this->QueueOrder;
  impl.LastTolerance = this->EdgeOnTolerance;
  impl.Pending = true;
  impl.PlacedCells = 0;
  impl.PassFailed = false;
  auto pass = [&impl]() {
    try
    {
      impl.Ordering.Traverse([&impl](vtkIdType placed) {
        {
          std::lock_guard<std::mutex> lock(impl.Mutex);
          impl.PlacedCells = placed;
        }
        impl.Placed.notify_all();
      });
    }
    catch (const std::bad_alloc&)
    {
      // What was placed stays; waiters are let go, FinishTraversal reports it.
      {
        std::lock_guard<std::mutex> lock(impl.Mutex);
        impl.PassFailed = true;
        impl.PlacedCells = static_cast<vtkIdType>(impl.Ordering.GetOrder().size());
      }
      impl.Placed.notify_all();
    }
    impl.PassTime = Seconds(impl.Start);
  };
  if (onThread)
  {
    impl.Pass = std::thread(pass);
  }
  else
  {
    pass();
  }
}

void vtkPTMPVOSort::WaitForCells(vtkIdType count)
{
  vtkInternals& impl = *this->Internals;
  std::unique_lock<std::mutex> lock(impl.Mutex);
  impl.Placed.wait(lock, [&] { return !impl.Pending || impl.PlacedCells >= count; });
}

void vtkPTMPVOSort::FinishTraversal()
{
  vtkInternals& impl = *this->Internals;
  if (impl.Pass.joinable())
  {
    impl.Pass.join();
  }
  if (!impl.Pending)
  {
    return;
  }
  {
    std::lock_guard<std::mutex> lock(impl.Mutex);
    impl.Pending = false;
  }
  impl.Placed.notify_all();
  this->LastTraversalTime = impl.PassTime;
  if (impl.PassFailed)
  {
    vtkErrorMacro("Out of memory while ordering " << impl.NumberOfCells << " cells.");
    impl.HaveOrder = false;
    impl.Ordering = pt::MPVOOrdering();
    return;
  }
  impl.OrderDirection = vtkVisibilitySort::BACK_TO_FRONT;
  if (this->Direction == vtkVisibilitySort::FRONT_TO_BACK)
  {
    impl.Ordering.Reverse();
    impl.OrderDirection = vtkVisibilitySort::FRONT_TO_BACK;
  }
  impl.HaveOrder = true;

  const pt::MPVOStatistics& stats = impl.Ordering.GetStatistics();
  if (stats.CellsInCycles > 0 && !impl.CycleWarned)
  {
    impl.CycleWarned = true;
    vtkWarningMacro(<< "The behind relation of the input's faces has cycles from this viewpoint: "
                    << stats.CellsInCycles << " cells in " << stats.Cycles
                    << " cycle(s); they are drawn in an approximate order ("
                    << stats.BrokenConstraints
                    << " face constraints broken). Reported once per input; "
                       "GetNumberOfCellsInCycles() gives the count of every traversal.");
  }
}

vtkIdTypeArray* vtkPTMPVOSort::GetNextCells()
{
  this->FinishTraversal();
  const vtkIdType total = this->GetOrderSize();
  if (this->NextCell >= total)
  {
    return nullptr;
  }
  const vtkIdType count = std::min<vtkIdType>(this->MaxCellsReturned, total - this->NextCell);
  // A view into the order, no copy: valid until the next InitTraversal.
  this->Batch->SetArray(const_cast<vtkIdType*>(this->GetOrder()) + this->NextCell, count, 1);
  this->NextCell += count;
  return this->Batch;
}

const vtkIdType* vtkPTMPVOSort::GetOrder() const
{
  const vtkInternals& impl = *this->Internals;
  return (impl.HaveOrder || impl.Pending) ? impl.Ordering.GetOrder().data() : nullptr;
}

vtkIdType vtkPTMPVOSort::GetOrderSize() const
{
  const vtkInternals& impl = *this->Internals;
  return (impl.HaveOrder || impl.Pending) ? static_cast<vtkIdType>(impl.Ordering.GetOrder().size())
                                          : 0;
}

vtkIdType vtkPTMPVOSort::GetNumberOfCellsInCycles() const
{
  return this->Internals->Ordering.GetStatistics().CellsInCycles;
}
vtkIdType vtkPTMPVOSort::GetNumberOfCycles() const
{
  return this->Internals->Ordering.GetStatistics().Cycles;
}
vtkIdType vtkPTMPVOSort::GetNumberOfBrokenConstraints() const
{
  return this->Internals->Ordering.GetStatistics().BrokenConstraints;
}
vtkIdType vtkPTMPVOSort::GetNumberOfSources() const
{
  return this->Internals->Ordering.GetStatistics().Sources;
}
vtkIdType vtkPTMPVOSort::GetNumberOfEdgeOnFaces() const
{
  return this->Internals->Ordering.GetStatistics().EdgeOnFaces;
}
vtkIdType vtkPTMPVOSort::GetNumberOfComponents() const
{
  return this->Internals->Adjacency.Components;
}
vtkIdType vtkPTMPVOSort::GetNumberOfReflexEdges() const
{
  return this->Internals->Adjacency.ReflexEdges;
}
bool vtkPTMPVOSort::GetMeshIsConvex() const
{
  return this->Internals->Adjacency.NumberOfCells > 0 && this->Internals->Adjacency.IsConvex();
}
vtkIdType vtkPTMPVOSort::GetNumberOfInteriorFaces() const
{
  return this->Internals->Adjacency.InteriorFaces;
}
vtkIdType vtkPTMPVOSort::GetNumberOfBoundaryFaces() const
{
  return this->Internals->Adjacency.BoundaryFaces;
}
vtkIdType vtkPTMPVOSort::GetNumberOfNonManifoldFaces() const
{
  return this->Internals->Adjacency.NonManifoldFaces;
}
vtkIdType vtkPTMPVOSort::GetNumberOfUnorderedFaces() const
{
  return this->Internals->Adjacency.UnorderedFaces;
}

unsigned long vtkPTMPVOSort::GetMemorySize() const
{
  const vtkInternals& impl = *this->Internals;
  return static_cast<unsigned long>(impl.Points.capacity() * sizeof(double) +
    impl.Tets.capacity() * sizeof(vtkIdType) + impl.Adjacency.GetMemorySize() +
    impl.Ordering.GetMemorySize());
}

void vtkPTMPVOSort::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const vtkInternals& impl = *this->Internals;
  os << indent << "QueueOrder: " << this->QueueOrder << " (last used " << this->LastQueueOrder
     << ")\n";
  os << indent << "EdgeOnTolerance: " << this->EdgeOnTolerance << "\n";
  os << indent << "Cells: " << impl.Adjacency.NumberOfCells << "\n";
  os << indent << "Faces: interior " << impl.Adjacency.InteriorFaces << ", boundary "
     << impl.Adjacency.BoundaryFaces << ", non-manifold " << impl.Adjacency.NonManifoldFaces
     << ", unordered " << impl.Adjacency.UnorderedFaces << "\n";
  os << indent << "Components: " << impl.Adjacency.Components
     << ", reflex boundary edges: " << impl.Adjacency.ReflexEdges << "\n";
  os << indent << "NumberOfAdjacencyBuilds: " << this->NumberOfAdjacencyBuilds << "\n";
  os << indent << "LastOrderReused: " << this->LastOrderReused << "\n";
  os << indent << "CellsInCycles: " << this->GetNumberOfCellsInCycles() << "\n";
  os << indent << "MemorySize: " << this->GetMemorySize() << "\n";
}
