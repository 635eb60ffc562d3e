/**
 * @file ptReferenceRenderer.h
 * @brief The exact image (README.md, "Scene files and the exact image"), by
 *        ray casting on the CPU.
 *
 * The ground truth every method of the project is measured against. Plain
 * C++ (no OpenGL), multithreaded with vtkSMPTools.
 *
 * One ray per pixel centre: from the eye under perspective (vtkCamera
 * semantics: ViewAngle the full vertical angle, aspect = width / height,
 * view up orthogonalized), or parallel to the direction of projection under
 * parallel projection (ParallelScale half the viewport height). Row 0 of the
 * image is the top. The ray is clipped to the clipping range [near, far],
 * measured along the direction of projection as VTK does (planes
 * perpendicular to it), so a perspective ray o + t d with d . dop = 1 has
 * t in [near, far]; a camera inside the mesh sees the mesh from its near
 * plane on.
 *
 * Each tetrahedron is intersected exactly with the ray by its four face
 * planes. Robustness: a face's plane is computed from its three points taken
 * in increasing point id, so the two tetrahedra sharing a face compute
 * bit-identical plane values along the ray with opposite signs; their
 * segments abut exactly at one shared parameter, and a ray lying in the
 * shared plane (plane value exactly 0 along the ray) is given to exactly one
 * of the two by a symbolic perturbation (the sign of the face normal's first
 * non-zero component). Zero-length segments are empty. Scalars at the
 * segment ends are barycentric (from the same plane values), so the scalar
 * is linear along each segment. All segments of a ray (non-convex meshes
 * give several) are sorted by ray parameter and composited front to back:
 * dC = T tau c dt, dT = -T tau dt; pixel = C + T * background.
 *
 * Each segment is split at the transfer function's control points (colour
 * and opacity) and where the opacity reaches its clamps (0, and 1 - 1e-6
 * under model "vtk", 1 under "linear-tau"); on each piece colour and
 * opacity are linear in the ray parameter, and
 *  - the optical depth D(u) is in closed form (quadratic under
 *    "linear-tau"; the integral of -ln(1 - a)/d under "vtk"), so the
 *    transmittance T = exp(-D(l)) is exact;
 *  - integrating by parts, the premultiplied colour of the piece is
 *      C = c0 (1 - T) + c' K  or  C = c1 (1 - T) - c' J,
 *    with c' the slope of the colour, J = int (1 - exp(-D)),
 *    K = int (exp(-D) - T): both forms are sums of non-negative terms (the
 *    first is used where c' > 0, the second where c' < 0); J and K are the
 *    only quadratures, by adaptive Gauss-Kronrod (3/7 points) to a relative
 *    error estimate below RelativeTolerance (1e-8 by default). Constant
 *    colour needs no quadrature at all.
 *
 * Opaque geometry (optional, SetPixelDepthLimits / SetPixelBackground): a
 * per-pixel depth at which an opaque surface ends the ray (segments are
 * clipped there, as at the far plane) and a per-pixel colour that replaces
 * the background (the surface's colour, over which the volume in front of it
 * is composited).
 *
 * Blend modes (SetBlendMode, the semantics of VTK's GPU ray cast mapper for
 * vtkVolumeMapper's blend modes, README "Blend modes"): instead of
 * compositing, a pixel's segments are reduced. The scalar is linear along
 * each segment, so its extremes are at the segment's ends, exactly:
 *  - Maximum (Minimum): s = the largest (smallest) scalar on the ray;
 *    premultiplied colour c(s) a(s), alpha a(s), with a the scalar opacity
 *    clamped to [0, 1] (no unit distance: it is not an integral);
 *  - Average: the mean over the ray's length where the scalar lies in
 *    SetAverageRange of a(s) n(s), n(s) the scalar normalized over the
 *    mesh's (finite) scalar range, clamped to [0, 1]; grey and opaque,
 *    (v, v, v, 1). a n is piecewise quadratic along a segment (split at the
 *    opacity's control points), so Simpson's rule is exact on each piece.
 * A ray that meets no cell (Average: no length in the range) gives the
 * background with alpha 0; the result is composited over the background
 * like the composite image: RGB = C + (1 - A) background.
 *
 * Shading (SetShading, ptShading.h): under the composite mode, each
 * segment's premultiplied colour C and transmittance T become
 * Scale C + Offset (1 - T), the colour's affine map from the cell's
 * gradient (in double, from the four vertices), the lights and the pixel's
 * unit ray: exact, as the map is constant on the segment.
 *
 * Isosurfaces (SetIsosurfaces, ptIsosurfaces.h): under the composite
 * mode, a segment whose scalar crosses isovalues is split at each crossing
 * (the scalar is linear along it, so the crossing's parameter is exact),
 * its pieces integrated as above and each surface composited over what is
 * behind it at its crossing, C += T a c, T *= 1 - a; shading maps the
 * whole segment afterwards (the map is linear in C and 1 - T).
 *
 * Acceleration: tetrahedra are binned into 16 x 16 pixel tiles by the
 * screen bounding box of their part between the near and far planes (so a
 * tetrahedron partly behind the eye has a bounded box); each pixel tests the
 * candidates of its tile.
 *
 * Cost: a pixel tests its tile's candidates; each segment it keeps costs two
 * binary searches of the transfer function's N split scalars and one step
 * of a table of their colours and opacities a piece, a piece one
 * Gauss-Kronrod rule (at most 4096 bisections); a ray stops once its
 * transmittance is 0. So a ray costs O(candidates + segments log N +
 * pieces), its pieces being its segments plus the split scalars their
 * scalar ranges hold: what exact integration of a piecewise-linear function
 * needs, with no factor N of its own (TestReferenceTransferNodes counts
 * them). Progress and abort between chunks: SetProgressCallback.
 */
#ifndef ptReferenceRenderer_h
#define ptReferenceRenderer_h

#include "ptCamera.h"
#include "ptIsosurfaces.h"
#include "ptShading.h"
#include "ptTransferFunction.h"
#include "vtkPTRenderingModule.h" // For export macro

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace pt
{

/**
 * A ray o + t d. Under perspective d is not unit length: d . dop = 1, so t
 * is the depth along the direction of projection. The world length of
 * [t0, t1] is (t1 - t0) |d|.
 */
struct VTKPTRENDERING_EXPORT ReferenceRay
{
  double Origin[3];
  double Direction[3];
  double TMin; ///< the near plane
  double TMax; ///< the far plane
};

/// The camera frame for one image size; gives the ray of each pixel.
class VTKPTRENDERING_EXPORT ReferenceView
{
public:
  /// Returns false with `error` set for a degenerate camera or size.
  bool Set(const Camera& camera, int width, int height, std::string& error);
  /// The ray through the centre of pixel (column, row), row 0 at the top.
  void PixelRay(int column, int row, ReferenceRay& ray) const;
  /// The ray through normalized device coordinates (x, y) in [-1, 1].
  void NDCRay(double x, double y, ReferenceRay& ray) const;
  /// View coordinates: x along Right, y along Up, z the depth along the view direction.
  void ToView(const double world[3], double view[3]) const;

  bool IsParallel() const { return this->Parallel; }
  int GetWidth() const { return this->Width; }
  int GetHeight() const { return this->Height; }
  /// Half extents of the view at depth 1 (perspective) or of the viewport (parallel).
  double GetHalfWidth() const { return this->HalfWidth; }
  double GetHalfHeight() const { return this->HalfHeight; }
  double GetNear() const { return this->Near; }
  double GetFar() const { return this->Far; }
  const double* GetEye() const { return this->Eye; }
  const double* GetDirectionOfProjection() const { return this->Dop; }

private:
  double Eye[3] = { 0, 0, 1 };
  double Dop[3] = { 0, 0, -1 };
  double Right[3] = { 1, 0, 0 };
  double Up[3] = { 0, 1, 0 };
  double HalfWidth = 1.0;
  double HalfHeight = 1.0;
  double Near = 0.01;
  double Far = 1000.01;
  int Width = 1;
  int Height = 1;
  bool Parallel = false;
};

/// A tetrahedral mesh with one scalar per point.
struct VTKPTRENDERING_EXPORT ReferenceMesh
{
  std::vector<std::array<double, 3>> Points;
  std::vector<double> Scalars;
  std::vector<std::array<std::int64_t, 4>> Tetrahedra;

  /// Checks sizes and point ids; false with `error` set when inconsistent.
  bool Validate(std::string& error) const;
};

/**
 * Exact emission-absorption integral over one straight segment along which
 * the scalar varies linearly from s0 to s1 (the transfer function applied
 * to the interpolated scalar), split at the transfer function's control
 * points. Thread safe once set.
 */
class VTKPTRENDERING_EXPORT SegmentIntegrator
{
public:
  void SetTransferFunction(const TransferFunction& tf);
  const TransferFunction& GetTransferFunction() const { return this->TF; }

  /// Relative error target of each quadrature (the J and K integrals),
  /// clamped to [1e-14, 1e-5].
  void SetRelativeTolerance(double tolerance)
  {
    this->Tolerance = tolerance < 1e-14 ? 1e-14 : (tolerance > 1e-5 ? 1e-5 : tolerance);
  }
  double GetRelativeTolerance() const { return this->Tolerance; }

  /// The sorted split scalars: colour and opacity control points, clamp crossings.
  const std::vector<double>& GetSplitScalars() const { return this->Splits; }

  /**
   * Premultiplied colour `rgb` and transmittance `transmittance` of a
   * segment of world length `length`, scalar s0 at its front and s1 at its
   * back. Returns the number of pieces integrated. The work is two binary
   * searches of the splits (for s0 and s1) and one step a piece: colour and
   * opacity at every split are evaluated once, by SetTransferFunction, so a
   * transfer function of N control points costs O(log N) a segment plus its
   * pieces (one per split the segment's scalars cross: what exact
   * integration needs). `front`, the transmittance in front of the segment
   * (1 by default), stops the pieces once front * T is 0: none behind can
   * change the pixel, and the count returned is the pieces integrated.
   */
  int Integrate(double length, double s0, double s1, double rgb[3], double& transmittance,
    double front = 1.0) const;

  /// One piece: no split scalar strictly between s0 and s1.
  void IntegratePiece(double length, double s0, double s1, double rgb[3], double& transmittance) const;

private:
  struct NodeValue
  {
    double Color[3];
    double Opacity; // clamped (TransferFunction::ClampedOpacity)
  };
  void ValueAt(double s, std::size_t upper, NodeValue& value) const;
  void IntegrateValues(double length, const NodeValue& front, const NodeValue& back, double rgb[3],
    double& transmittance) const;

  TransferFunction TF;
  std::vector<double> Splits;
  std::vector<NodeValue> SplitValues; // colour and clamped opacity at each split
  double Tolerance = 1e-8;
};

/// How a pixel's segments become its colour (see the file comment).
enum class BlendMode
{
  Composite, ///< emission-absorption, front to back (default)
  Maximum,   ///< maximum intensity projection
  Minimum,   ///< minimum intensity projection
  Average    ///< average intensity projection
};

/// Counts from the last Render().
struct VTKPTRENDERING_EXPORT ReferenceStatistics
{
  std::int64_t Tetrahedra = 0;  ///< in the mesh
  std::int64_t Culled = 0;      ///< degenerate, or outside the view or the clipping range
  std::int64_t Candidates = 0;  ///< tile entries
  std::int64_t Segments = 0;    ///< ray-tetrahedron segments of positive length
  std::int64_t Pieces = 0;      ///< integrated pieces (segments split at control points)
  double Seconds = 0.0;         ///< wall time of Render()
  int Threads = 1;              ///< vtkSMPTools' estimated thread count during Render()
};

/**
 * The reference renderer. Set a mesh (kept by pointer: it must outlive
 * Render()), a transfer function, a camera, a size and a background, then
 * Render(). The image is H x W x 4 doubles, row 0 at the top, premultiplied
 * and composited over the background: RGB = C + T * background, A = 1 - T.
 */
class VTKPTRENDERING_EXPORT ReferenceRenderer
{
public:
  void SetMesh(const ReferenceMesh* mesh) { this->Mesh = mesh; }
  void SetTransferFunction(const TransferFunction& tf) { this->Integrator.SetTransferFunction(tf); }
  void SetCamera(const pt::Camera& camera) { this->Camera = camera; }
  const pt::Camera& GetCamera() const { return this->Camera; }
  void SetSize(int width, int height)
  {
    this->Width = width;
    this->Height = height;
  }
  void SetBackground(double r, double g, double b)
  {
    this->Background[0] = r;
    this->Background[1] = g;
    this->Background[2] = b;
  }
  void SetRelativeTolerance(double tolerance) { this->Integrator.SetRelativeTolerance(tolerance); }
  void SetBlendMode(BlendMode mode) { this->Blend = mode; }
  /// Shading of the composite mode (ptShading.h); default off.
  void SetShading(const ShadingModel& shading) { this->Shading = shading; }
  const ShadingModel& GetShading() const { return this->Shading; }
  /// Isosurfaces of the composite mode, sorted by value (MakeIsosurfaces); default none.
  void SetIsosurfaces(std::vector<Isosurface> surfaces) { this->Isosurfaces = std::move(surfaces); }
  const std::vector<Isosurface>& GetIsosurfaces() const { return this->Isosurfaces; }
  BlendMode GetBlendMode() const { return this->Blend; }
  /// Average: only scalars in [lo, hi] count (default: all).
  void SetAverageRange(double lo, double hi)
  {
    this->AverageRange[0] = lo;
    this->AverageRange[1] = hi;
  }

  /**
   * Per-pixel end of the rays (an opaque surface): H x W depths, row 0 at
   * the top, each measured along the direction of projection from the eye
   * (perspective) or from the eye plane (parallel), the same measure as the
   * clipping range; so the ray parameter t of ReferenceRay ends at
   * min(far, depth) / (d . dop). +infinity (or anything beyond the far plane)
   * leaves a pixel unclipped; NaN is refused by Render(). An empty vector
   * (default) removes the limits.
   */
  void SetPixelDepthLimits(std::vector<double> depths) { this->DepthLimits = std::move(depths); }
  const std::vector<double>& GetPixelDepthLimits() const { return this->DepthLimits; }
  /**
   * Per-pixel background: H x W x 3 colours, row 0 at the top, used instead
   * of SetBackground's single colour (pixel = C + T * background(pixel)). An
   * empty vector (default) goes back to the single colour.
   */
  void SetPixelBackground(std::vector<double> rgb) { this->PixelBackground = std::move(rgb); }
  const std::vector<double>& GetPixelBackground() const { return this->PixelBackground; }
  /// Threads for vtkSMPTools (0: all). When VTK's SMP backend is Sequential
  /// (Debian's default), Render() uses the STDThread backend in a local scope.
  void SetNumberOfThreads(int n) { this->Threads = n; }

  /**
   * Progress and abort. When set, the pixels are traced in about 100
   * chunks of tiles (fewer for small images: at least 16 tiles per thread a
   * chunk) and the callback is called on the thread that called Render(),
   * never on a worker: with 0 before the first chunk, then with the
   * fraction of the tiles done after each one (1 after the last). Returning
   * false stops the render before the next chunk: Render() then returns
   * false with `error` "aborted", WasAborted() is true and the image is
   * empty (no partial image). An empty callback (default) traces every tile
   * in one vtkSMPTools::For.
   */
  using ProgressCallback = std::function<bool(double fraction)>;
  void SetProgressCallback(ProgressCallback callback) { this->Progress = std::move(callback); }
  /// True when the last Render() was stopped by the progress callback.
  bool WasAborted() const { return this->Aborted; }

  /// Renders; false with `error` set on bad input or when aborted.
  bool Render(std::string& error);

  int GetWidth() const { return this->Width; }
  int GetHeight() const { return this->Height; }
  /// H x W x 4, row-major, row 0 at the top.
  const std::vector<double>& GetImage() const { return this->Image; }
  const double* GetPixel(int column, int row) const
  {
    return this->Image.data() + 4 * (static_cast<std::size_t>(row) * this->Width + column);
  }
  const ReferenceStatistics& GetStatistics() const { return this->Statistics; }

  /**
   * The same integral for one ray against every tetrahedron (no binning):
   * rgba as in the image. For tests; needs a mesh and a transfer function.
   */
  void TraceRay(const ReferenceRay& ray, double rgba[4]) const;

private:
  const ReferenceMesh* Mesh = nullptr;
  SegmentIntegrator Integrator;
  BlendMode Blend = BlendMode::Composite;
  ShadingModel Shading;
  std::vector<Isosurface> Isosurfaces;
  double AverageRange[2] = { -1e300, 1e300 };
  pt::Camera Camera;
  int Width = 0;
  int Height = 0;
  double Background[3] = { 0.0, 0.0, 0.0 };
  std::vector<double> DepthLimits;
  std::vector<double> PixelBackground;
  int Threads = 0;
  ProgressCallback Progress;
  bool Aborted = false;
  std::vector<double> Image;
  ReferenceStatistics Statistics;
};

} // namespace pt

#endif
