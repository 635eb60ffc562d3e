#include "vtkPTGridBarsSource.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkPTGridBarsSource);

namespace
{
// The grid lines' positions along an axis: its two faces and `planes`
// evenly spaced between them; one position for an axis with zero extent.
std::vector<double> Positions(double lo, double hi, int planes)
{
  if (hi == lo)
  {
    return { lo };
  }
  std::vector<double> p;
  const int n = planes + 1;
  for (int i = 0; i <= n; ++i)
  {
    p.push_back(i == n ? hi : lo + (hi - lo) * i / n);
  }
  return p;
}

bool ValidBounds(const double b[6])
{
  for (int a = 0; a < 3; ++a)
  {
    if (!std::isfinite(b[2 * a]) || !std::isfinite(b[2 * a + 1]) || b[2 * a] > b[2 * a + 1])
    {
      return false;
    }
  }
  return true;
}

// One box [lo, hi]: six quadrilaterals with their own points and the face's
// outward normal, counter-clockwise seen from outside.
void AddBox(const double lo[3], const double hi[3], vtkPoints* points, vtkDoubleArray* normals,
  vtkCellArray* polys)
{
  for (int d = 0; d < 3; ++d)
  {
    const int u = (d + 1) % 3;
    const int v = (d + 2) % 3; // e_u x e_v = e_d
    for (int side = 0; side < 2; ++side)
    {
      const double uv[4][2] = { { lo[u], lo[v] }, { hi[u], lo[v] }, { hi[u], hi[v] },
        { lo[u], hi[v] } };
      double normal[3] = { 0, 0, 0 };
      normal[d] = side ? 1.0 : -1.0;
      vtkIdType ids[4];
      for (int k = 0; k < 4; ++k)
      {
        const int corner = side ? k : 3 - k; // reversed on the -e_d face
        double p[3];
        p[d] = side ? hi[d] : lo[d];
        p[u] = uv[corner][0];
        p[v] = uv[corner][1];
        ids[k] = points->InsertNextPoint(p);
        normals->InsertNextTuple(normal);
      }
      polys->InsertNextCell(4, ids);
    }
  }
}
} // namespace

vtkPTGridBarsSource::vtkPTGridBarsSource()
{
  this->SetNumberOfInputPorts(0);
}

vtkIdType vtkPTGridBarsSource::GetNumberOfBars()
{
  double diagonal = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    const double extent = this->Bounds[2 * a + 1] - this->Bounds[2 * a];
    diagonal += extent * extent;
  }
  if (!ValidBounds(this->Bounds) || !(this->Width * diagonal > 0.0))
  {
    return 0; // no bars: bad bounds, zero width, or a box that is a point
  }
  vtkIdType bars = 0;
  for (int a = 0; a < 3; ++a)
  {
    const int b = (a + 1) % 3;
    const int c = (a + 2) % 3;
    if (this->Bounds[2 * a] == this->Bounds[2 * a + 1])
    {
      continue; // no bars along an axis with zero extent
    }
    bars += static_cast<vtkIdType>(
              Positions(this->Bounds[2 * b], this->Bounds[2 * b + 1], this->NumberOfPlanes).size()) *
      static_cast<vtkIdType>(
        Positions(this->Bounds[2 * c], this->Bounds[2 * c + 1], this->NumberOfPlanes).size());
  }
  return bars;
}

int vtkPTGridBarsSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!output)
  {
    return 0;
  }
  output->Initialize();
  const double* bounds = this->Bounds;
  if (!ValidBounds(bounds))
  {
    vtkErrorMacro("Bounds must be finite and ordered (xmin <= xmax, ...), got "
      << bounds[0] << " " << bounds[1] << " " << bounds[2] << " " << bounds[3] << " " << bounds[4]
      << " " << bounds[5] << ".");
    return 1;
  }
  double diagonal = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    diagonal += (bounds[2 * a + 1] - bounds[2 * a]) * (bounds[2 * a + 1] - bounds[2 * a]);
  }
  const double half = 0.5 * this->Width * std::sqrt(diagonal);
  if (!(half > 0.0))
  {
    return 1; // zero width, or a box that is a point: no bars
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkCellArray> polys;
  const vtkIdType bars = this->GetNumberOfBars();
  points->Allocate(bars * 24);
  normals->Allocate(bars * 24 * 3);
  polys->AllocateEstimate(bars * 6, 4);
  for (int a = 0; a < 3; ++a)
  {
    const int b = (a + 1) % 3;
    const int c = (a + 2) % 3;
    if (bounds[2 * a] == bounds[2 * a + 1])
    {
      continue;
    }
    for (double pb : Positions(bounds[2 * b], bounds[2 * b + 1], this->NumberOfPlanes))
    {
      for (double pc : Positions(bounds[2 * c], bounds[2 * c + 1], this->NumberOfPlanes))
      {
        double lo[3], hi[3];
        lo[a] = bounds[2 * a] - half;
        hi[a] = bounds[2 * a + 1] + half;
        lo[b] = pb - half;
        hi[b] = pb + half;
        lo[c] = pc - half;
        hi[c] = pc + half;
        AddBox(lo, hi, points, normals, polys);
      }
    }
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetPointData()->SetNormals(normals);
  return 1;
}

void vtkPTGridBarsSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Bounds: " << this->Bounds[0] << " " << this->Bounds[1] << " " << this->Bounds[2]
     << " " << this->Bounds[3] << " " << this->Bounds[4] << " " << this->Bounds[5] << "\n";
  os << indent << "NumberOfPlanes: " << this->NumberOfPlanes << "\n";
  os << indent << "Width: " << this->Width << " (of the diagonal)\n";
}
