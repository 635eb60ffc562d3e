// Tetrahedralization for the projected-tetrahedra method, Shirley & Tuchman
// (1990) section 2.1. See the header for the contract; the comments here say
// how each part keeps it.
#include "vtkPTTetrahedralize.h"

#include "ptCellSplitter.h"
#include "ptCheckerboard.h"

#include "vtkArrayDispatch.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCellTypes.h"
#include "vtkDataArrayRange.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkRectilinearGrid.h"
#include "vtkMatrix3x3.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <atomic>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkPTTetrahedralize);

namespace
{
using pt::ArrayPointReader;
using pt::CellSplitter;
using pt::DataSetPointReader;
using pt::SignedVolume6;

// ---------------------------------------------------------------------------
// Work in batches so that progress and abort are handled on the calling
// (main) thread only, between vtkSMPTools::For calls: about 1/100 of the
// work per batch, fewer batches for small inputs.
template <typename Functor>
bool ForWithProgress(
  vtkAlgorithm* self, vtkIdType n, double p0, double p1, bool serial, const Functor& functor)
{
  const vtkIdType batches = std::max<vtkIdType>(1, std::min<vtkIdType>(100, n / 10000));
  for (vtkIdType b = 0; b < batches; ++b)
  {
    const vtkIdType begin = n * b / batches;
    const vtkIdType end = n * (b + 1) / batches;
    if (serial)
    {
      functor(begin, end);
    }
    else
    {
      vtkSMPTools::For(begin, end, functor);
    }
    self->UpdateProgress(p0 + (p1 - p0) * static_cast<double>(b + 1) / static_cast<double>(batches));
    if (self->CheckAbort())
    {
      return false;
    }
  }
  return true;
}

// ---------------------------------------------------------------------------
// Cell data: output cell o gets the tuple of input cell parent(o).
struct GatherWorker
{
  template <typename SrcArray, typename DstArray, typename ParentFn>
  void operator()(SrcArray* src, DstArray* dst, vtkIdType numOut, const ParentFn& parent) const
  {
    const vtkIdType nc = src->GetNumberOfComponents();
    const auto in = vtk::DataArrayValueRange(src);
    auto out = vtk::DataArrayValueRange(dst);
    vtkSMPTools::For(0, numOut, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType o = begin; o < end; ++o)
      {
        const vtkIdType p = parent(o);
        for (vtkIdType c = 0; c < nc; ++c)
        {
          out[o * nc + c] = in[p * nc + c];
        }
      }
    });
  }
};

template <typename ParentFn>
void GatherCellData(vtkCellData* inCD, vtkCellData* outCD, vtkIdType numOut, const ParentFn& parent)
{
  for (int a = 0; a < inCD->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* src = inCD->GetAbstractArray(a);
    if (!src)
    {
      continue;
    }
    vtkSmartPointer<vtkAbstractArray> dst = vtk::TakeSmartPointer(src->NewInstance());
    dst->SetName(src->GetName());
    dst->SetNumberOfComponents(src->GetNumberOfComponents());
    dst->CopyComponentNames(src);
    dst->SetNumberOfTuples(numOut);
    vtkDataArray* srcData = vtkDataArray::FastDownCast(src);
    vtkDataArray* dstData = vtkDataArray::FastDownCast(dst);
    if (srcData && dstData)
    {
      GatherWorker worker;
      if (!vtkArrayDispatch::Dispatch2SameValueType::Execute(
            srcData, dstData, worker, numOut, parent))
      {
        worker(srcData, dstData, numOut, parent); // generic vtkDataArray API
      }
    }
    else
    {
      for (vtkIdType o = 0; o < numOut; ++o) // e.g. vtkStringArray: serial
      {
        dst->SetTuple(o, parent(o), src);
      }
    }
    const int index = outCD->AddArray(dst);
    const int attribute = inCD->IsArrayAnAttribute(a);
    if (attribute >= 0)
    {
      outCD->SetActiveAttribute(index, attribute);
    }
  }
}

/// Output cell array of numTets tetrahedra: offsets 0, 4, 8, ... are filled
/// here, connectivity is left to the caller.
struct TetArrays
{
  vtkNew<vtkIdTypeArray> Offsets;
  vtkNew<vtkIdTypeArray> Connectivity;
  vtkNew<vtkUnsignedCharArray> Types;

  explicit TetArrays(vtkIdType numTets)
  {
    this->Offsets->SetNumberOfValues(numTets + 1);
    this->Connectivity->SetNumberOfValues(4 * numTets);
    this->Types->SetNumberOfValues(numTets);
    vtkIdType* off = this->Offsets->GetPointer(0);
    unsigned char* types = this->Types->GetPointer(0);
    vtkSMPTools::For(0, numTets + 1, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType t = begin; t < end; ++t)
      {
        off[t] = 4 * t;
      }
      std::fill(types + begin, types + std::min(end, numTets), static_cast<unsigned char>(VTK_TETRA));
    });
  }

  void SetOutput(vtkUnstructuredGrid* output)
  {
    vtkNew<vtkCellArray> cells;
    cells->SetData(this->Offsets, this->Connectivity);
    output->SetCells(this->Types, cells);
  }
};

// ---------------------------------------------------------------------------
// Structured input: the checkerboard of 5-tetrahedra splits (section 2.1).

struct GridShape
{
  vtkIdType NX, NY;     // points along i and j
  vtkIdType CX, CY, CZ; // cells along i, j, k
  int I0, J0, K0;       // extent minimum (global index of local 0)
};

/// Writes the 5 tetrahedra of visible cells [begin, end). flip(i, j, k, ids)
/// (ids: the cell's 5 x 4 point ids) says whether the cell is negatively
/// oriented in world space (left-handed grid or inverted curvilinear cell):
/// then two vertices of each of its tetrahedra are swapped, which keeps
/// their faces and so the crack-free split. The decision is per cell, so a
/// tetrahedron inverted inside a badly warped cell stays visible as such
/// (negative volume) rather than being folded over its neighbours.
template <typename FlipFn>
void WriteStructuredTets(const GridShape& g, const vtkIdType* visible, vtkIdType begin,
  vtkIdType end, vtkIdType* conn, const FlipFn& flip)
{
  const vtkIdType nxy = g.NX * g.NY;
  const vtkIdType corner[8] = { 0, 1, g.NX, g.NX + 1, nxy, nxy + 1, nxy + g.NX, nxy + g.NX + 1 };
  for (vtkIdType o = begin; o < end; ++o)
  {
    const vtkIdType c = visible ? visible[o] : o;
    const vtkIdType i = c % g.CX;
    const vtkIdType j = (c / g.CX) % g.CY;
    const vtkIdType k = c / (g.CX * g.CY);
    const vtkIdType base = i + j * g.NX + k * nxy;
    const int state = ptCheckerboard::State(i + g.I0, j + g.J0, k + g.K0);
    vtkIdType* out = conn + 20 * o;
    for (int t = 0; t < ptCheckerboard::NumberOfTetrahedra; ++t)
    {
      const int* local = ptCheckerboard::Tetrahedra[state][t];
      for (int v = 0; v < 4; ++v)
      {
        out[4 * t + v] = base + corner[local[v]];
      }
    }
    if (flip(i, j, k, out))
    {
      for (int t = 0; t < ptCheckerboard::NumberOfTetrahedra; ++t)
      {
        std::swap(out[4 * t + 1], out[4 * t + 2]);
      }
    }
  }
}

/// Curvilinear grids: orientation tested per cell on the real points (the
/// sign of the sum of its 5 tetrahedra's volumes).
struct CurvilinearWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* points, vtkAlgorithm* self, const GridShape& g, const vtkIdType* visible,
    vtkIdType numVisible, vtkIdType* conn, bool& completed) const
  {
    const ArrayPointReader<ArrayT> reader(points);
    auto flip = [&reader](vtkIdType, vtkIdType, vtkIdType, const vtkIdType* tets) {
      double sum = 0.0;
      for (int t = 0; t < ptCheckerboard::NumberOfTetrahedra; ++t)
      {
        double p[4][3];
        for (int v = 0; v < 4; ++v)
        {
          reader.Get(tets[4 * t + v], p[v]);
        }
        sum += SignedVolume6(p[0], p[1], p[2], p[3]);
      }
      return sum < 0.0;
    };
    completed = ForWithProgress(self, numVisible, 0.1, 0.9, false,
      [&](vtkIdType b, vtkIdType e) { WriteStructuredTets(g, visible, b, e, conn, flip); });
  }
};

template <typename T>
vtkSmartPointer<vtkPoints> NewPoints(vtkIdType n, T*& data)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataType(std::is_same<T, double>::value ? VTK_DOUBLE : VTK_FLOAT);
  points->SetNumberOfPoints(n);
  data = vtkAOSDataArrayTemplate<T>::FastDownCast(points->GetData())->GetPointer(0);
  return points;
}

/// Points of an image (origin, spacing and direction through the
/// index-to-physical matrix) or of a rectilinear grid (coordinate arrays),
/// in VTK point order, rows in parallel.
template <typename T>
bool ComputeGridPoints(vtkAlgorithm* self, vtkImageData* image, vtkRectilinearGrid* rect,
  const int ext[6], vtkPoints*& result, vtkSmartPointer<vtkPoints>& holder)
{
  const vtkIdType nx = ext[1] - ext[0] + 1, ny = ext[3] - ext[2] + 1, nz = ext[5] - ext[4] + 1;
  T* data = nullptr;
  holder = NewPoints<T>(nx * ny * nz, data);
  result = holder;
  double m[16] = { 0 };
  std::vector<double> xc, yc, zc;
  if (image)
  {
    vtkImageData::ComputeIndexToPhysicalMatrix(
      image->GetOrigin(), image->GetSpacing(), image->GetDirectionMatrix()->GetData(), m);
  }
  else
  {
    vtkDataArray* arrays[3] = { rect->GetXCoordinates(), rect->GetYCoordinates(),
      rect->GetZCoordinates() };
    std::vector<double>* coords[3] = { &xc, &yc, &zc };
    const vtkIdType dims[3] = { nx, ny, nz };
    for (int a = 0; a < 3; ++a)
    {
      coords[a]->resize(static_cast<std::size_t>(dims[a]));
      for (vtkIdType i = 0; i < dims[a]; ++i)
      {
        (*coords[a])[i] = arrays[a]->GetComponent(i, 0);
      }
    }
  }
  return ForWithProgress(self, ny * nz, 0.0, 0.1, false, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType row = begin; row < end; ++row)
    {
      const vtkIdType j = row % ny, k = row / ny;
      T* out = data + 3 * row * nx;
      for (vtkIdType i = 0; i < nx; ++i, out += 3)
      {
        if (image)
        {
          const double I = static_cast<double>(i + ext[0]);
          const double J = static_cast<double>(j + ext[2]);
          const double K = static_cast<double>(k + ext[4]);
          out[0] = static_cast<T>(m[0] * I + m[1] * J + m[2] * K + m[3]);
          out[1] = static_cast<T>(m[4] * I + m[5] * J + m[6] * K + m[7]);
          out[2] = static_cast<T>(m[8] * I + m[9] * J + m[10] * K + m[11]);
        }
        else
        {
          out[0] = static_cast<T>(xc[i]);
          out[1] = static_cast<T>(yc[j]);
          out[2] = static_cast<T>(zc[k]);
        }
      }
    }
  });
}

// ---------------------------------------------------------------------------
// Unstructured input: the min-id rule (ptCellSplitter.h), in two passes.

/// The two passes over the cells of an unstructured input, for one point
/// reader type.
struct UnstructuredWorker
{
  vtkAlgorithm* Self;
  vtkDataSet* Input;
  vtkUnstructuredGrid* Grid; // Input as an unstructured grid, or null
  bool Subdivide;
  bool Serial;
  const unsigned char* Ghosts; // null when no hidden cell

  // Results.
  bool Completed = false;
  bool Invalid = false;
  vtkIdType InvalidCell = -1;
  vtkIdType Dropped = 0;
  std::vector<vtkIdType> Start; // first output tetrahedron of each cell
  std::unique_ptr<TetArrays> Arrays;
  std::vector<vtkIdType> Parent; // input cell of each output tetrahedron

  template <typename ArrayT>
  void operator()(ArrayT* points)
  {
    const ArrayPointReader<ArrayT> reader(points);
    this->Run(reader);
  }

  template <typename Reader>
  void Run(const Reader& reader)
  {
    const vtkIdType numCells = this->Input->GetNumberOfCells();
    this->Start.assign(static_cast<std::size_t>(numCells) + 1, 0);
    std::atomic<vtkIdType> dropped(0);
    std::atomic<vtkIdType> invalidCell(-1);

    auto cellPoints = [this](vtkIdType c, vtkIdList* scratch, vtkIdType& npts, const vtkIdType*& pts) {
      if (this->Grid)
      {
        this->Grid->GetCells()->GetCellAtId(c, npts, pts, scratch);
      }
      else
      {
        this->Input->GetCellPoints(c, scratch);
        npts = scratch->GetNumberOfIds();
        pts = scratch->GetPointer(0);
      }
    };
    auto hidden = [this](vtkIdType c) {
      return this->Ghosts && (this->Ghosts[c] & vtkDataSetAttributes::HIDDENCELL);
    };

    // Pass 1: how many tetrahedra each cell makes; validity.
    vtkIdType* start = this->Start.data();
    if (!ForWithProgress(this->Self, numCells, 0.0, 0.4, this->Serial,
          [&](vtkIdType begin, vtkIdType end) {
            CellSplitter<Reader> splitter(this->Input, this->Grid, this->Subdivide, reader, false);
            vtkNew<vtkIdList> scratch;
            vtkIdType localDropped = 0;
            for (vtkIdType c = begin; c < end; ++c)
            {
              start[c] = 0;
              if (hidden(c))
              {
                continue;
              }
              vtkIdType npts = 0;
              const vtkIdType* pts = nullptr;
              cellPoints(c, scratch, npts, pts);
              switch (splitter.Split(c, this->Input->GetCellType(c), npts, pts))
              {
                case CellSplitter<Reader>::SPLIT:
                  start[c] = static_cast<vtkIdType>(splitter.Tets.size() / 4);
                  break;
                case CellSplitter<Reader>::DROPPED:
                  ++localDropped;
                  break;
                case CellSplitter<Reader>::INVALID:
                {
                  vtkIdType expected = -1;
                  invalidCell.compare_exchange_strong(expected, c);
                  break;
                }
                default:
                  break;
              }
            }
            dropped += localDropped;
          }))
    {
      return;
    }
    this->Dropped = dropped;
    if (invalidCell >= 0)
    {
      this->Invalid = true;
      this->InvalidCell = invalidCell;
      return;
    }

    // Exclusive scan: output range of each cell.
    vtkIdType total = 0;
    for (vtkIdType c = 0; c <= numCells; ++c)
    {
      const vtkIdType n = start[c];
      start[c] = total;
      total += n;
    }

    // Pass 2: write them, positively oriented.
    this->Arrays.reset(new TetArrays(total));
    this->Parent.resize(static_cast<std::size_t>(total));
    vtkIdType* conn = this->Arrays->Connectivity->GetPointer(0);
    vtkIdType* parent = this->Parent.data();
    std::atomic<bool> mismatch(false);
    this->Completed = ForWithProgress(this->Self, numCells, 0.4, 0.9, this->Serial,
      [&](vtkIdType begin, vtkIdType end) {
        CellSplitter<Reader> splitter(this->Input, this->Grid, this->Subdivide, reader, true);
        vtkNew<vtkIdList> scratch;
        for (vtkIdType c = begin; c < end; ++c)
        {
          const vtkIdType count = start[c + 1] - start[c];
          if (count == 0)
          {
            continue;
          }
          vtkIdType npts = 0;
          const vtkIdType* pts = nullptr;
          cellPoints(c, scratch, npts, pts);
          splitter.Split(c, this->Input->GetCellType(c), npts, pts);
          if (static_cast<vtkIdType>(splitter.Tets.size()) != 4 * count)
          {
            mismatch = true; // cannot happen: both passes split alike
            continue;
          }
          std::copy(splitter.Tets.begin(), splitter.Tets.end(), conn + 4 * start[c]);
          std::fill(parent + start[c], parent + start[c + 1], c);
        }
      });
    if (mismatch)
    {
      this->Invalid = true;
    }
  }
};

/// Min and max of a cell array's connectivity, in parallel (read only).
struct ConnectivityRange
{
  template <typename ArrayT>
  void operator()(ArrayT* array, vtkIdType& lo, vtkIdType& hi) const
  {
    const auto values = vtk::DataArrayValueRange<1>(array);
    const vtkIdType n = values.size();
    vtkSMPThreadLocal<std::pair<vtkIdType, vtkIdType>> local(
      std::make_pair(VTK_ID_MAX, static_cast<vtkIdType>(-1)));
    vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
      auto& r = local.Local();
      for (vtkIdType i = begin; i < end; ++i)
      {
        const vtkIdType v = static_cast<vtkIdType>(values[i]);
        r.first = std::min(r.first, v);
        r.second = std::max(r.second, v);
      }
    });
    lo = VTK_ID_MAX;
    hi = -1;
    for (const auto& r : local)
    {
      lo = std::min(lo, r.first);
      hi = std::max(hi, r.second);
    }
  }
};

bool HasHiddenCells(vtkDataSet* input)
{
  vtkUnsignedCharArray* ghosts = input->GetCellGhostArray();
  if (!ghosts)
  {
    return false;
  }
  const unsigned char* g = ghosts->GetPointer(0);
  return std::any_of(g, g + ghosts->GetNumberOfValues(),
    [](unsigned char v) { return (v & vtkDataSetAttributes::HIDDENCELL) != 0; });
}

} // namespace

// ---------------------------------------------------------------------------
vtkPTTetrahedralize::vtkPTTetrahedralize() = default;
vtkPTTetrahedralize::~vtkPTTetrahedralize() = default;

int vtkPTTetrahedralize::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

void vtkPTTetrahedralize::ReportDroppedCells()
{
  if (this->NumberOfDroppedCells > 0)
  {
    vtkWarningMacro(<< "Dropped " << this->NumberOfDroppedCells
                    << " cells of dimension lower than 3 (vertices, lines, polygons): "
                       "projected tetrahedra need 3-D cells.");
  }
}

int vtkPTTetrahedralize::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  this->NumberOfDroppedCells = 0;
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output.");
    return 0;
  }
  output->Initialize();
  if (input->GetNumberOfCells() == 0 || input->GetNumberOfPoints() == 0)
  {
    return 1; // empty in, empty out
  }

  int result = 0;
  if (auto image = vtkImageData::SafeDownCast(input))
  {
    result = this->TetrahedralizeStructured(input, image->GetExtent(), output);
  }
  else if (auto rect = vtkRectilinearGrid::SafeDownCast(input))
  {
    result = this->TetrahedralizeStructured(input, rect->GetExtent(), output);
  }
  else if (auto grid = vtkStructuredGrid::SafeDownCast(input))
  {
    result = this->TetrahedralizeStructured(input, grid->GetExtent(), output);
  }
  else
  {
    bool invalid = false;
    auto ug = vtkUnstructuredGrid::SafeDownCast(input);
    if (ug && this->PassThroughTetrahedra(ug, output, invalid))
    {
      result = 1;
    }
    else
    {
      result = invalid ? 0 : this->TetrahedralizeCells(input, output);
    }
  }
  if (!result)
  {
    output->Initialize();
  }
  return result;
}

bool vtkPTTetrahedralize::PassThroughTetrahedra(
  vtkUnstructuredGrid* input, vtkUnstructuredGrid* output, bool& invalid)
{
  invalid = false;
  vtkUnsignedCharArray* types = input->GetCellTypesArray();
  vtkCellArray* cells = input->GetCells();
  if (!types || !cells || !input->GetPoints())
  {
    return false;
  }
  const unsigned char* t = types->GetPointer(0);
  const vtkIdType numCells = input->GetNumberOfCells();
  if (!std::all_of(t, t + numCells, [](unsigned char v) { return v == VTK_TETRA; }) ||
    HasHiddenCells(input))
  {
    return false;
  }
  // Valid: 4 ids per cell, all in range (one parallel scan, no copy).
  if (cells->IsHomogeneous() != 4)
  {
    vtkErrorMacro("Input has VTK_TETRA cells that do not have 4 points.");
    invalid = true;
    return false;
  }
  vtkIdType lo = 0, hi = -1;
  ConnectivityRange range;
  if (cells->IsStorage64Bit())
  {
    range(cells->GetConnectivityArray64(), lo, hi);
  }
  else
  {
    range(cells->GetConnectivityArray32(), lo, hi);
  }
  if (lo < 0 || hi >= input->GetNumberOfPoints())
  {
    vtkErrorMacro("Input cells use point ids in [" << lo << ", " << hi << "] but there are only "
                                                   << input->GetNumberOfPoints() << " points.");
    invalid = true;
    return false;
  }
  output->ShallowCopy(input);
  this->UpdateProgress(1.0);
  return true;
}

int vtkPTTetrahedralize::TetrahedralizeStructured(
  vtkDataSet* input, const int extent[6], vtkUnstructuredGrid* output)
{
  GridShape g;
  g.NX = extent[1] - extent[0] + 1;
  g.NY = extent[3] - extent[2] + 1;
  const vtkIdType nz = extent[5] - extent[4] + 1;
  g.CX = g.NX - 1;
  g.CY = g.NY - 1;
  g.CZ = nz - 1;
  g.I0 = extent[0];
  g.J0 = extent[2];
  g.K0 = extent[4];
  if (g.CX <= 0 || g.CY <= 0 || g.CZ <= 0)
  {
    // 2-D, 1-D or 0-D grid: pixels, lines or a vertex, no 3-D cell.
    this->NumberOfDroppedCells = input->GetNumberOfCells();
    this->ReportDroppedCells();
    return 1;
  }
  const vtkIdType numCells = g.CX * g.CY * g.CZ;
  if (numCells != input->GetNumberOfCells())
  {
    vtkErrorMacro("Extent and number of cells disagree.");
    return 0;
  }
  auto image = vtkImageData::SafeDownCast(input);
  auto rect = vtkRectilinearGrid::SafeDownCast(input);
  auto curvilinear = vtkStructuredGrid::SafeDownCast(input);
  if (rect &&
    (!rect->GetXCoordinates() || !rect->GetYCoordinates() || !rect->GetZCoordinates() ||
      rect->GetXCoordinates()->GetNumberOfTuples() != g.NX ||
      rect->GetYCoordinates()->GetNumberOfTuples() != g.NY ||
      rect->GetZCoordinates()->GetNumberOfTuples() != nz))
  {
    vtkErrorMacro("Rectilinear grid coordinates do not match its extent.");
    return 0;
  }
  if (curvilinear && (!curvilinear->GetPoints() ||
                       curvilinear->GetNumberOfPoints() != g.NX * g.NY * nz))
  {
    vtkErrorMacro("Structured grid points do not match its extent.");
    return 0;
  }

  // Hidden (blanked) cells: a hidden cell flag, or a hidden corner point as
  // for vtkStructuredGrid::IsCellVisible.
  std::vector<vtkIdType> visible;
  const bool blanking = input->HasAnyBlankCells() || input->HasAnyBlankPoints();
  if (blanking)
  {
    vtkUnsignedCharArray* cellGhosts = input->GetCellGhostArray();
    vtkUnsignedCharArray* pointGhosts = input->GetPointGhostArray();
    const vtkIdType nxy = g.NX * g.NY;
    const vtkIdType corner[8] = { 0, 1, g.NX, g.NX + 1, nxy, nxy + 1, nxy + g.NX, nxy + g.NX + 1 };
    visible.reserve(static_cast<std::size_t>(numCells));
    for (vtkIdType c = 0; c < numCells; ++c)
    {
      bool hidden = cellGhosts && (cellGhosts->GetValue(c) & vtkDataSetAttributes::HIDDENCELL);
      if (!hidden && pointGhosts)
      {
        const vtkIdType i = c % g.CX, j = (c / g.CX) % g.CY, k = c / (g.CX * g.CY);
        const vtkIdType base = i + j * g.NX + k * nxy;
        for (int b = 0; b < 8 && !hidden; ++b)
        {
          hidden = (pointGhosts->GetValue(base + corner[b]) & vtkDataSetAttributes::HIDDENPOINT) != 0;
        }
      }
      if (!hidden)
      {
        visible.push_back(c);
      }
    }
  }
  const vtkIdType numVisible = blanking ? static_cast<vtkIdType>(visible.size()) : numCells;
  const vtkIdType* visibleIds = blanking ? visible.data() : nullptr;

  // Points.
  vtkSmartPointer<vtkPoints> newPoints;
  vtkPoints* points = nullptr;
  bool completed = true;
  if (curvilinear)
  {
    points = curvilinear->GetPoints(); // shared, not copied
  }
  else
  {
    bool useDouble = this->OutputPointsPrecision == vtkAlgorithm::DOUBLE_PRECISION;
    if (rect && this->OutputPointsPrecision == vtkAlgorithm::DEFAULT_PRECISION)
    {
      useDouble = rect->GetXCoordinates()->GetDataType() == VTK_DOUBLE ||
        rect->GetYCoordinates()->GetDataType() == VTK_DOUBLE ||
        rect->GetZCoordinates()->GetDataType() == VTK_DOUBLE;
    }
    completed = useDouble ? ComputeGridPoints<double>(this, image, rect, extent, points, newPoints)
                          : ComputeGridPoints<float>(this, image, rect, extent, points, newPoints);
  }
  if (!completed)
  {
    return 1; // aborted
  }

  // Cells: 5 per visible cell, written in place, in parallel.
  const vtkIdType numTets = ptCheckerboard::NumberOfTetrahedra * numVisible;
  if (numTets == 0)
  {
    return 1; // every cell hidden: empty output
  }
  TetArrays arrays(numTets);
  vtkIdType* conn = arrays.Connectivity->GetPointer(0);
  if (image)
  {
    // Handedness of index space in world space is global for an image.
    double m[16];
    vtkImageData::ComputeIndexToPhysicalMatrix(
      image->GetOrigin(), image->GetSpacing(), image->GetDirectionMatrix()->GetData(), m);
    const double det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
      m[2] * (m[4] * m[9] - m[5] * m[8]);
    const bool flipAll = det < 0.0;
    auto flip = [flipAll](vtkIdType, vtkIdType, vtkIdType, const vtkIdType*) { return flipAll; };
    completed = ForWithProgress(this, numVisible, 0.1, 0.9, false,
      [&](vtkIdType b, vtkIdType e) { WriteStructuredTets(g, visibleIds, b, e, conn, flip); });
  }
  else if (rect)
  {
    // Per cell: the product of the coordinate steps' signs.
    vtkDataArray* arrays3[3] = { rect->GetXCoordinates(), rect->GetYCoordinates(),
      rect->GetZCoordinates() };
    const vtkIdType cells3[3] = { g.CX, g.CY, g.CZ };
    std::vector<signed char> sign[3];
    for (int a = 0; a < 3; ++a)
    {
      sign[a].resize(static_cast<std::size_t>(cells3[a]));
      for (vtkIdType i = 0; i < cells3[a]; ++i)
      {
        sign[a][i] = arrays3[a]->GetComponent(i + 1, 0) < arrays3[a]->GetComponent(i, 0) ? -1 : 1;
      }
    }
    auto flip = [&sign](vtkIdType i, vtkIdType j, vtkIdType k, const vtkIdType*) {
      return sign[0][i] * sign[1][j] * sign[2][k] < 0;
    };
    completed = ForWithProgress(this, numVisible, 0.1, 0.9, false,
      [&](vtkIdType b, vtkIdType e) { WriteStructuredTets(g, visibleIds, b, e, conn, flip); });
  }
  else
  {
    CurvilinearWorker worker;
    using Reals = vtkArrayDispatch::DispatchByValueType<vtkArrayDispatch::Reals>;
    if (!Reals::Execute(points->GetData(), worker, this, g, visibleIds, numVisible, conn, completed))
    {
      worker(points->GetData(), this, g, visibleIds, numVisible, conn, completed);
    }
  }
  if (!completed)
  {
    return 1; // aborted
  }

  output->SetPoints(points);
  arrays.SetOutput(output);
  output->GetPointData()->PassData(input->GetPointData());
  output->GetFieldData()->PassData(input->GetFieldData());
  constexpr vtkIdType n5 = ptCheckerboard::NumberOfTetrahedra;
  if (visibleIds)
  {
    GatherCellData(input->GetCellData(), output->GetCellData(), numTets,
      [visibleIds](vtkIdType o) { return visibleIds[o / n5]; });
  }
  else
  {
    GatherCellData(input->GetCellData(), output->GetCellData(), numTets,
      [](vtkIdType o) { return o / n5; });
  }
  this->UpdateProgress(1.0);
  return 1;
}

int vtkPTTetrahedralize::TetrahedralizeCells(vtkDataSet* input, vtkUnstructuredGrid* output)
{
  auto ug = vtkUnstructuredGrid::SafeDownCast(input);
  auto pointSet = vtkPointSet::SafeDownCast(input);
  if (pointSet && !pointSet->GetPoints())
  {
    vtkErrorMacro("Input has cells but no points.");
    return 0;
  }
  const unsigned char* ghosts = nullptr;
  if (HasHiddenCells(input))
  {
    ghosts = input->GetCellGhostArray()->GetPointer(0);
  }

  UnstructuredWorker worker;
  worker.Self = this;
  worker.Input = input;
  worker.Grid = ug;
  worker.Subdivide = this->SubdivideQuadraticTetra;
  worker.Ghosts = ghosts;
  // Unstructured grids are read with thread-safe calls; anything else
  // (e.g. vtkPolyData) is walked serially.
  worker.Serial = ug == nullptr;
  if (!ug)
  {
    vtkNew<vtkIdList> warmUp; // builds lazily made cell structures
    input->GetCellPoints(0, warmUp);
  }
  if (pointSet)
  {
    vtkDataArray* coords = pointSet->GetPoints()->GetData();
    using Reals = vtkArrayDispatch::DispatchByValueType<vtkArrayDispatch::Reals>;
    if (!Reals::Execute(coords, worker))
    {
      worker(coords);
    }
  }
  else
  {
    worker.Serial = true;
    worker.Run(DataSetPointReader(input));
  }

  this->NumberOfDroppedCells = worker.Dropped;
  if (worker.Invalid)
  {
    vtkErrorMacro("Invalid cell " << worker.InvalidCell
                                  << ": point ids out of range or a size that does not fit its "
                                     "cell type.");
    return 0;
  }
  if (!worker.Completed)
  {
    return 1; // aborted
  }
  this->ReportDroppedCells();

  const vtkIdType numTets = static_cast<vtkIdType>(worker.Parent.size());
  if (numTets == 0)
  {
    return 1; // no 3-D cell: empty output
  }
  if (pointSet)
  {
    output->SetPoints(pointSet->GetPoints()); // shared, not copied
  }
  else
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(input->GetNumberOfPoints());
    for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
    {
      points->SetPoint(p, input->GetPoint(p));
    }
    output->SetPoints(points);
  }
  worker.Arrays->SetOutput(output);
  output->GetPointData()->PassData(input->GetPointData());
  output->GetFieldData()->PassData(input->GetFieldData());
  const vtkIdType* parent = worker.Parent.data();
  GatherCellData(input->GetCellData(), output->GetCellData(), numTets,
    [parent](vtkIdType o) { return parent[o]; });
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPTTetrahedralize::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfDroppedCells: " << this->NumberOfDroppedCells << "\n";
  os << indent << "SubdivideQuadraticTetra: " << (this->SubdivideQuadraticTetra ? "On" : "Off")
     << "\n";
  os << indent << "OutputPointsPrecision: " << this->OutputPointsPrecision << "\n";
}
