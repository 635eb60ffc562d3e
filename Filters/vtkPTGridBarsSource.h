/**
 * @class   vtkPTGridBarsSource
 * @brief   Grid bars (Shirley & Tuchman 1990, section 4): thin opaque boxes
 *          along a bounding box and evenly spaced planes.
 *
 * "Grid bars are long thin opaque cylinders or rectangular parallelepipeds
 * embedded in a volume. A few bars are usually defined evenly spaced along
 * each axis of the cartesian coordinate system, forming a bounding box of
 * the original grid." This source makes them as polygons, for any renderer
 * (vtkPTVolumeMapper draws them itself with SetGridBars, through the same
 * opaque-geometry path as any actor, so that the volume ends at their
 * surfaces).
 *
 * Along each axis a, NumberOfPlanes + 2 positions evenly spaced from
 * Bounds[2a] to Bounds[2a + 1]: the box's two faces and NumberOfPlanes
 * planes between them. The bars are the grid lines of those planes: for
 * every pair of positions on the other two axes, one bar parallel to a
 * across the whole box, 3 (NumberOfPlanes + 2)^2 bars in all (12, the box's
 * edges, with no plane between the faces). An axis with zero extent has one
 * position and no bars along it, so a flat box gives the grid of its
 * rectangle, 2 (NumberOfPlanes + 2) bars.
 *
 * Each bar is a rectangular parallelepiped with a square cross section of
 * side Width x the bounds' diagonal, centred on its grid line and reaching
 * half a side past the box at both ends, so that bars meeting at a corner
 * close it. Six quadrilaterals a bar, each with its own four points and the
 * face's outward normal as point normals ("Normals", flat shading), wound
 * counter-clockwise seen from outside. Points in double precision.
 *
 * Bounds that are not finite or not ordered (xmin > xmax, ...), or a Width
 * of 0, give an empty output; the former with an error.
 */
#ifndef vtkPTGridBarsSource_h
#define vtkPTGridBarsSource_h

#include "vtkPTFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class VTKPTFILTERS_EXPORT vtkPTGridBarsSource : public vtkPolyDataAlgorithm
{
public:
  static vtkPTGridBarsSource* New();
  vtkTypeMacro(vtkPTGridBarsSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The box (xmin, xmax, ymin, ymax, zmin, zmax); default the unit cube.
  vtkSetVector6Macro(Bounds, double);
  vtkGetVector6Macro(Bounds, double);

  /// Planes between the box's two faces along each axis (default 2, at most 100).
  vtkSetClampMacro(NumberOfPlanes, int, 0, 100);
  vtkGetMacro(NumberOfPlanes, int);

  /// A bar's side as a fraction of the bounds' diagonal (default 0.005, in [0, 1]).
  vtkSetClampMacro(Width, double, 0.0, 1.0);
  vtkGetMacro(Width, double);

  /// The bars the output has: 3 (NumberOfPlanes + 2)^2 for a box with extent along every axis
  /// (see the class comment); 0 for bounds that are not valid, a zero Width or a point.
  vtkIdType GetNumberOfBars();

protected:
  vtkPTGridBarsSource();
  ~vtkPTGridBarsSource() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Bounds[6] = { 0, 1, 0, 1, 0, 1 };
  int NumberOfPlanes = 2;
  double Width = 0.005;

private:
  vtkPTGridBarsSource(const vtkPTGridBarsSource&) = delete;
  void operator=(const vtkPTGridBarsSource&) = delete;
};

#endif
