#include "ptMeshCache.h"

#include "vtkMatrix4x4.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>

namespace pt
{

//------------------------------------------------------------------------------
bool MeshCache::UpdateColors(vtkVolumeProperty* property, vtkMTimeType stamp, OpacityModel model,
  std::string& error, bool everyFiniteCell)
{
  if (this->ColorsBuiltFrom != 0 && this->ColorsBuiltFrom >= stamp)
  {
    return true;
  }
  if (!this->Transfer.FromVolumeProperty(property, 0, error))
  {
    return false;
  }
  this->Transfer.SetOpacityModel(model);
  const vtkIdType numPoints = static_cast<vtkIdType>(this->Scalars.size());
  this->PointColor.resize(3 * static_cast<std::size_t>(numPoints));
  this->PointTau.resize(static_cast<std::size_t>(numPoints));
  const TransferFunction& tf = this->Transfer;
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    double rgb[3];
    for (vtkIdType i = begin; i < end; ++i)
    {
      tf.Color(this->Scalars[i], rgb);
      this->PointColor[3 * i + 0] = static_cast<float>(rgb[0]);
      this->PointColor[3 * i + 1] = static_cast<float>(rgb[1]);
      this->PointColor[3 * i + 2] = static_cast<float>(rgb[2]);
      this->PointTau[i] = tf.Extinction(this->Scalars[i]);
    }
  });
  const vtkIdType numTets = static_cast<vtkIdType>(this->TetPoints.size() / 4);
  this->CellVisible.resize(static_cast<std::size_t>(numTets));
  vtkSMPTools::For(0, numTets, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType c = begin; c < end; ++c)
    {
      const vtkIdType* pts = &this->TetPoints[4 * c];
      double lo = this->Scalars[pts[0]], hi = lo;
      for (int v = 1; v < 4; ++v)
      {
        lo = std::min(lo, this->Scalars[pts[v]]);
        hi = std::max(hi, this->Scalars[pts[v]]);
      }
      if (everyFiniteCell)
      {
        bool finite = true;
        for (int v = 0; v < 4; ++v)
        {
          finite = finite && std::isfinite(this->Scalars[pts[v]]);
        }
        this->CellVisible[c] = finite;
        continue;
      }
      this->CellVisible[c] = tf.MaximumOpacityOver(lo, hi) > 0.0;
    }
  });
  this->ColorsBuiltFrom = stamp;
  return true;
}

//------------------------------------------------------------------------------
void MeshCache::ShowIsosurfaceCells(const std::vector<Isosurface>& surfaces)
{
  if (surfaces.empty() || this->IsosurfaceCellsFor == this->ColorsBuiltFrom)
  {
    return;
  }
  this->IsosurfaceCellsFor = this->ColorsBuiltFrom;
  const vtkIdType numTets = static_cast<vtkIdType>(this->CellVisible.size());
  vtkSMPTools::For(0, numTets, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType c = begin; c < end; ++c)
    {
      if (this->CellVisible[c])
      {
        continue;
      }
      const vtkIdType* pts = &this->TetPoints[4 * c];
      double lo = this->Scalars[pts[0]], hi = lo;
      bool finite = true;
      for (int v = 0; v < 4; ++v)
      {
        const double s = this->Scalars[pts[v]];
        finite = finite && std::isfinite(s);
        lo = std::min(lo, s);
        hi = std::max(hi, s);
      }
      std::size_t first = 0, last = 0;
      IsosurfaceCrossings(surfaces, lo, hi, first, last);
      this->CellVisible[c] = finite && last > first;
    }
  });
}

//------------------------------------------------------------------------------
void MeshCache::UpdateWorldPoints(vtkMatrix4x4* model)
{
  vtkUnstructuredGrid* tets = this->Tetrahedra;
  const vtkIdType numPoints = tets->GetNumberOfPoints();
  const vtkMTimeType worldStamp = std::max(model->GetMTime(), this->MeshBuiltFrom);
  if (this->WorldBuiltFrom != worldStamp ||
    this->World.size() != 3 * static_cast<std::size_t>(numPoints))
  {
    this->World.resize(3 * static_cast<std::size_t>(numPoints));
    vtkPoints* points = tets->GetPoints();
    double m[16];
    vtkMatrix4x4::DeepCopy(m, model);
    vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
      double p[3];
      for (vtkIdType i = begin; i < end; ++i)
      {
        points->GetPoint(i, p);
        double* w = &this->World[3 * i];
        const double h = m[12] * p[0] + m[13] * p[1] + m[14] * p[2] + m[15];
        for (int r = 0; r < 3; ++r)
        {
          w[r] = (m[4 * r] * p[0] + m[4 * r + 1] * p[1] + m[4 * r + 2] * p[2] + m[4 * r + 3]) / h;
        }
      }
    });
    this->WorldBuiltFrom = worldStamp;
  }
}

} // namespace pt
