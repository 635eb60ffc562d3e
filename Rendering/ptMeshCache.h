/**
 * @file ptMeshCache.h
 * @brief The mapper's input, kept between frames: the tetrahedra, their
 * point scalars, colours and extinction, and world coordinates.
 *
 * vtkPTVolumeMapper::UpdateMesh fills the mesh part (tetrahedra and point
 * scalars, section 2.1) once per input change; UpdateColors and
 * UpdateWorldPoints rebuild the rest when the property or the volume's
 * matrix change. The passes (ptClassicPass, ptExactPass) only read it. Each
 * part carries the stamp it was built from, so that a pass can keep its own
 * uploads while they are unchanged. Internal to the mapper.
 */
#ifndef ptMeshCache_h
#define ptMeshCache_h

#include "ptIsosurfaces.h"
#include "ptTransferFunction.h"

#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <string>
#include <vector>

class vtkDataSet;
class vtkMatrix4x4;
class vtkVolumeProperty;

namespace pt
{

struct MeshCache
{
  // --- Mesh (changes with the input; vtkPTVolumeMapper::UpdateMesh) ---
  vtkSmartPointer<vtkUnstructuredGrid> Tetrahedra;
  vtkMTimeType MeshBuiltFrom = 0; // input MTime the mesh was built from
  vtkDataSet* MeshInput = nullptr;
  std::vector<vtkIdType> TetPoints; // 4 point ids per tetrahedron
  std::vector<double> Scalars;      // one per point
  std::string ScalarKey;            // array selection the scalars came from

  // --- Colours (change with the property or the scalars) ---
  TransferFunction Transfer;
  vtkMTimeType ColorsBuiltFrom = 0;
  std::vector<float> PointColor; // rgb per point
  std::vector<double> PointTau;  // extinction per point
  // Cells whose whole scalar range maps to zero opacity cannot change the
  // image: they are neither decomposed nor drawn. (The intensity blend
  // modes see every cell whose scalars are finite: a transparent maximum
  // still decides a pixel.)
  std::vector<unsigned char> CellVisible;

  // --- World coordinates (change with the mesh or the model matrix) ---
  std::vector<double> World; // world coordinates per point
  vtkMTimeType WorldBuiltFrom = 0;

  vtkIdType GetNumberOfPoints() const { return this->Tetrahedra->GetNumberOfPoints(); }
  vtkIdType GetNumberOfCells() const { return this->Tetrahedra->GetNumberOfCells(); }

  /**
   * The transfer function (section 2.5's particle colour and density
   * tables): colour and extinction at every point, and which cells can be
   * seen at all, when stamp is newer than the last build. False, with the
   * reason in error, for a property that cannot be used. everyFiniteCell:
   * CellVisible is whether a cell's scalars are all finite (the intensity
   * blend modes), not whether its opacity can be above zero.
   */
  bool UpdateColors(vtkVolumeProperty* property, vtkMTimeType stamp, OpacityModel model,
    std::string& error, bool everyFiniteCell = false);

  /**
   * Cells an isosurface crosses (lo < v <= hi, ptIsosurfaces.h) are
   * visible however transparent their volume: once per UpdateColors build
   * (any change of the isovalues or their styles is one, through the
   * property's or the mapper's MTime).
   */
  void ShowIsosurfaceCells(const std::vector<Isosurface>& surfaces);
  vtkMTimeType IsosurfaceCellsFor = 0; // the ColorsBuiltFrom they were shown for

  /// World coordinates of the points through the volume's model matrix,
  /// kept while the mesh and the matrix are unchanged.
  void UpdateWorldPoints(vtkMatrix4x4* model);
};

} // namespace pt

#endif
