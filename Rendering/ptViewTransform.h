/**
 * @file ptViewTransform.h
 * @brief Section 2.3: world coordinates to perspective (view) coordinates and back.
 *
 * The paper maps the viewing frustum to a rectangular parallelepiped with
 * V = T R P (its appendix) and needs V^-1 to take points found in view
 * coordinates back to the world. VTK's camera already provides the same
 * projective map (world -> clip coordinates, then divide by w gives
 * normalized device coordinates, NDC); we use it so that our depths agree
 * with the depth buffer of the opaque geometry VTK draws. The projective map
 * takes lines to lines, so intersections found in NDC map back to the exact
 * world-space points (section 2.4).
 */
#ifndef ptViewTransform_h
#define ptViewTransform_h

#include "vtkPTRenderingModule.h" // For export macro

namespace pt
{

class VTKPTRENDERING_EXPORT ViewTransform
{
public:
  /**
   * worldToClip is a row-major 4x4 matrix acting on column vectors
   * (x, y, z, 1), as vtkMatrix4x4 stores it. Returns false when it is
   * singular.
   */
  bool SetWorldToClip(const double worldToClip[16]);

  /**
   * The eye in homogeneous world coordinates: (x, y, z, 1) under
   * perspective; under parallel projection (dx, dy, dz, 0), the direction
   * from the scene towards the viewer. This is what classification tests
   * face planes against (section 2.2).
   */
  void SetEye(const double eye[4]);
  const double* GetEye() const { return this->Eye; }
  bool IsParallel() const { return this->Eye[3] == 0.0; }

  /// World point to NDC (x, y, z in [-1, 1] inside the frustum); returns clip w.
  double Project(const double world[3], double ndc[3]) const;
  /**
   * The clip-space outcode of a world point: one bit for each frustum plane
   * it lies outside of (x < -w, x > w, y < -w, y > w, z < -w, z > w). A cell
   * whose vertices all share a bit lies outside the view frustum.
   */
  unsigned char Outcode(const double world[3]) const;
  /// World point to clip coordinates (x, y, z, w), before the divide.
  void ToClip(const double world[3], double clip[4]) const;
  /// The outcode (as Outcode) of a point already in clip coordinates.
  static unsigned char ClipOutcode(const double clip[4]);

  /// NDC point back to world coordinates (V^-1).
  void Unproject(const double ndc[3], double world[3]) const;

  const double* GetWorldToClip() const { return this->M; }

private:
  double M[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  double Inverse[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  double Eye[4] = { 0, 0, 1, 0 };
};

} // namespace pt

#endif
