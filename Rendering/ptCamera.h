/**
 * @file   ptCamera.h
 * @brief  A camera as plain values with vtkCamera's semantics: the one
 *         camera type of camera.json, ptrender and the reference renderer.
 *
 * README.md, "Scene files": view_angle is the full vertical angle in
 * degrees; parallel_scale half the viewport height in world units; the
 * aspect ratio is that of the image. A camera.json may leave the clipping
 * range out (HasClippingRange false): VTK then resets it to the data's
 * bounds; the reference renderer needs one and is always given one.
 */
#ifndef ptCamera_h
#define ptCamera_h

#include "vtkPTRenderingModule.h" // For export macro

#include <array>

class vtkCamera;

namespace pt
{

struct VTKPTRENDERING_EXPORT Camera
{
  std::array<double, 3> Position = { { 0.0, 0.0, 1.0 } };
  std::array<double, 3> FocalPoint = { { 0.0, 0.0, 0.0 } };
  std::array<double, 3> ViewUp = { { 0.0, 1.0, 0.0 } };
  double ViewAngle = 30.0; ///< full vertical angle, degrees
  bool ParallelProjection = false;
  double ParallelScale = 1.0; ///< half the viewport height, world units
  bool HasClippingRange = true;
  std::array<double, 2> ClippingRange = { { 0.01, 1000.01 } };

  /// The values of a vtkCamera (its clipping range included).
  static Camera FromVTK(vtkCamera* camera);
  /// Sets them on a vtkCamera (the clipping range only when HasClippingRange).
  void ToVTK(vtkCamera* camera) const;
};

} // namespace pt

#endif
