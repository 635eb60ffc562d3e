// Shared by the reference renderer's analytic tests: meshes built by hand,
// and expected values computed independently of ptReferenceRenderer (pixel
// rays from vtkCamera's own projection matrix, chords by Moeller-Trumbore or
// slabs, ray integrals by RK4 with an independently coded transfer function).
#ifndef ptReferenceTestHelpers_h
#define ptReferenceTestHelpers_h

#include "../Algorithms/ptTestUtilities.h"
#include "ptReferenceRenderer.h"
#include "ptTransferFunction.h"

#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

namespace reftest
{
using Vec = std::array<double, 3>;

inline Vec Sub(const Vec& a, const Vec& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
inline double DotV(const Vec& a, const Vec& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline Vec CrossV(const Vec& a, const Vec& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
inline double Norm(const Vec& a)
{
  return std::sqrt(DotV(a, a));
}

//------------------------------------------------------------------------------
// Meshes.

// Cube [lo, hi]^3 corners: bit 0 -> x, bit 1 -> y, bit 2 -> z.
inline void AddCubePoints(pt::ReferenceMesh& mesh, const Vec& lo, const Vec& hi,
  const std::function<double(const Vec&)>& field)
{
  for (int c = 0; c < 8; ++c)
  {
    const Vec p = { (c & 1) ? hi[0] : lo[0], (c & 2) ? hi[1] : lo[1], (c & 4) ? hi[2] : lo[2] };
    mesh.Points.push_back(p);
    mesh.Scalars.push_back(field(p));
  }
}

// Five tetrahedra of a cube with corner ids base + (0..7); `flip` picks the
// other diagonal set (for the checkerboard).
inline void AddCube5(pt::ReferenceMesh& mesh, const std::int64_t v[8], bool flip)
{
  if (!flip)
  {
    // Corner tets at 1, 2, 4, 7 and the central tet 0-3-5-6... use the
    // even-parity central tet {0, 3, 5, 6}.
    mesh.Tetrahedra.push_back({ v[1], v[0], v[3], v[5] });
    mesh.Tetrahedra.push_back({ v[2], v[0], v[6], v[3] });
    mesh.Tetrahedra.push_back({ v[4], v[0], v[5], v[6] });
    mesh.Tetrahedra.push_back({ v[7], v[3], v[6], v[5] });
    mesh.Tetrahedra.push_back({ v[0], v[3], v[5], v[6] });
  }
  else
  {
    // Central tet {1, 2, 4, 7}, corners at 0, 3, 5, 6.
    mesh.Tetrahedra.push_back({ v[0], v[1], v[2], v[4] });
    mesh.Tetrahedra.push_back({ v[3], v[1], v[7], v[2] });
    mesh.Tetrahedra.push_back({ v[5], v[1], v[4], v[7] });
    mesh.Tetrahedra.push_back({ v[6], v[2], v[7], v[4] });
    mesh.Tetrahedra.push_back({ v[1], v[2], v[4], v[7] });
  }
}

// Six tetrahedra around the main diagonal 0-7 (Kuhn / Freudenthal): paths
// 0 -> 0+e_a -> 0+e_a+e_b -> 7 over the permutations (a, b, c).
inline void AddCube6(pt::ReferenceMesh& mesh, const std::int64_t v[8])
{
  const int perms[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 },
    { 2, 1, 0 } };
  for (const auto& p : perms)
  {
    const int a = 1 << p[0];
    const int b = a | (1 << p[1]);
    mesh.Tetrahedra.push_back({ v[0], v[a], v[b], v[7] });
  }
}

// An n x n x n grid of cubes on [lo, hi]^3, split into 5 (checkerboard) or
// 6 tetrahedra per cube; conforming. `move` may displace the points.
inline pt::ReferenceMesh GridMesh(int nx, int ny, int nz, const Vec& lo, const Vec& hi, int split,
  const std::function<double(const Vec&)>& field,
  const std::function<Vec(const Vec&, int, int, int)>& move = nullptr)
{
  pt::ReferenceMesh mesh;
  auto id = [&](int i, int j, int k) { return static_cast<std::int64_t>((k * (ny + 1) + j) * (nx + 1) + i); };
  for (int k = 0; k <= nz; ++k)
  {
    for (int j = 0; j <= ny; ++j)
    {
      for (int i = 0; i <= nx; ++i)
      {
        Vec p = { lo[0] + (hi[0] - lo[0]) * i / nx, lo[1] + (hi[1] - lo[1]) * j / ny,
          lo[2] + (hi[2] - lo[2]) * k / nz };
        if (move)
        {
          p = move(p, i, j, k);
        }
        mesh.Points.push_back(p);
        mesh.Scalars.push_back(field(p));
      }
    }
  }
  for (int k = 0; k < nz; ++k)
  {
    for (int j = 0; j < ny; ++j)
    {
      for (int i = 0; i < nx; ++i)
      {
        std::int64_t v[8];
        for (int c = 0; c < 8; ++c)
        {
          v[c] = id(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
        }
        if (split == 5)
        {
          AddCube5(mesh, v, ((i + j + k) & 1) != 0);
        }
        else
        {
          AddCube6(mesh, v);
        }
      }
    }
  }
  return mesh;
}

//------------------------------------------------------------------------------
// Independent camera: the segment of a pixel's ray between the near and far
// clipping planes, from vtkCamera's composite projection (NDC z = -1 and 1).
struct CameraRays
{
  vtkNew<vtkMatrix4x4> Inverse;
  int W = 1, H = 1;

  void Set(vtkCamera* camera, int w, int h)
  {
    this->W = w;
    this->H = h;
    vtkMatrix4x4::Invert(
      camera->GetCompositeProjectionTransformMatrix(static_cast<double>(w) / h, -1, 1),
      this->Inverse);
  }
  Vec Unproject(double x, double y, double z) const
  {
    const double in[4] = { x, y, z, 1.0 };
    double out[4];
    this->Inverse->MultiplyPoint(in, out);
    return { out[0] / out[3], out[1] / out[3], out[2] / out[3] };
  }
  // Near and far points of pixel (column, row), row 0 at the top.
  void Pixel(int column, int row, Vec& nearPoint, Vec& farPoint) const
  {
    const double x = (column + 0.5) / this->W * 2.0 - 1.0;
    const double y = 1.0 - (row + 0.5) / this->H * 2.0;
    nearPoint = this->Unproject(x, y, -1.0);
    farPoint = this->Unproject(x, y, 1.0);
  }
};

/// The renderer set up for one test image: mesh (kept by pointer), transfer
/// function, the VTK camera's view, size and background colour.
inline void Configure(pt::ReferenceRenderer& r, const pt::ReferenceMesh& mesh,
  const pt::TransferFunction& tf, vtkCamera* camera, int width, int height, double bgR, double bgG,
  double bgB)
{
  r.SetMesh(&mesh);
  r.SetTransferFunction(tf);
  r.SetCamera(pt::Camera::FromVTK(camera));
  r.SetSize(width, height);
  r.SetBackground(bgR, bgG, bgB);
}

// Chord of segment [p0, p1] inside a tetrahedron: parameters where the line
// crosses the four triangles (Moeller-Trumbore), clipped to [0, 1]; length.
inline double TetraChord(const Vec& p0, const Vec& p1, const Vec v[4])
{
  const Vec dir = Sub(p1, p0);
  std::vector<double> ts;
  const int faces[4][3] = { { 1, 2, 3 }, { 0, 2, 3 }, { 0, 1, 3 }, { 0, 1, 2 } };
  for (const auto& f : faces)
  {
    const Vec e1 = Sub(v[f[1]], v[f[0]]);
    const Vec e2 = Sub(v[f[2]], v[f[0]]);
    const Vec pv = CrossV(dir, e2);
    const double det = DotV(e1, pv);
    if (std::fabs(det) < 1e-300)
    {
      continue;
    }
    const Vec tv = Sub(p0, v[f[0]]);
    const double u = DotV(tv, pv) / det;
    const Vec qv = CrossV(tv, e1);
    const double w = DotV(dir, qv) / det;
    if (u < 0.0 || w < 0.0 || u + w > 1.0)
    {
      continue;
    }
    ts.push_back(DotV(e2, qv) / det);
  }
  if (ts.size() < 2)
  {
    return 0.0;
  }
  const double lo = std::max(0.0, *std::min_element(ts.begin(), ts.end()));
  const double hi = std::min(1.0, *std::max_element(ts.begin(), ts.end()));
  return hi > lo ? (hi - lo) * Norm(dir) : 0.0;
}

// Parameters [t0, t1] of segment p0 + t (p1 - p0) inside an axis-aligned box (slabs).
inline bool BoxInterval(const Vec& p0, const Vec& p1, const Vec& lo, const Vec& hi, double& t0, double& t1)
{
  t0 = 0.0;
  t1 = 1.0;
  for (int i = 0; i < 3; ++i)
  {
    const double d = p1[i] - p0[i];
    if (d == 0.0)
    {
      if (p0[i] < lo[i] || p0[i] > hi[i])
      {
        return false;
      }
      continue;
    }
    double a = (lo[i] - p0[i]) / d;
    double b = (hi[i] - p0[i]) / d;
    if (a > b)
    {
      std::swap(a, b);
    }
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t1 > t0;
}

//------------------------------------------------------------------------------
// An independently coded piecewise-linear transfer function.
struct PiecewiseTF
{
  std::vector<double> CS;
  std::vector<Vec> CV;
  std::vector<double> OS;
  std::vector<double> OV;
  double D = 1.0;
  bool LinearTau = false;

  // Linear search and weights: (index, fraction) with the value at s being
  // y[i] (1 - f) + y[i + 1] f, clamped at the ends.
  static void Locate(const std::vector<double>& xs, double s, std::size_t& i, double& f)
  {
    i = 0;
    f = 0.0;
    if (xs.size() < 2 || s <= xs.front())
      return;
    if (s >= xs.back())
    {
      i = xs.size() - 2;
      f = 1.0;
      return;
    }
    while (s > xs[i + 1])
      ++i;
    f = (s - xs[i]) / (xs[i + 1] - xs[i]);
  }
  static double Lerp(const std::vector<double>& xs, const std::vector<double>& ys, double s)
  {
    std::size_t i;
    double f;
    Locate(xs, s, i, f);
    return xs.size() < 2 ? ys.front() : ys[i] * (1.0 - f) + ys[i + 1] * f;
  }
  Vec Color(double s) const
  {
    if (this->CS.size() < 2)
      return this->CV.front();
    std::size_t i;
    double f;
    Locate(this->CS, s, i, f);
    Vec c;
    for (int k = 0; k < 3; ++k)
      c[k] = this->CV[i][k] * (1.0 - f) + this->CV[i + 1][k] * f;
    return c;
  }
  double Tau(double s) const
  {
    const double a = std::min(std::max(Lerp(this->OS, this->OV, s), 0.0), 1.0);
    if (this->LinearTau)
      return a / this->D;
    return -std::log1p(-std::min(a, 1.0 - 1e-6)) / this->D;
  }
  pt::TransferFunction ToPT() const
  {
    pt::TransferFunction tf;
    std::vector<std::array<double, 3>> cv(this->CV.begin(), this->CV.end());
    tf.SetColorPoints(this->CS, cv);
    tf.SetOpacityPoints(this->OS, this->OV);
    tf.SetUnitDistance(this->D);
    tf.SetOpacityModel(this->LinearTau ? pt::OpacityModel::LinearTau : pt::OpacityModel::Vtk);
    return tf;
  }
};

// Front-to-back RK4 of dC/du = T tau c, dT/du = -T tau over u in [0, L] with
// the scalar s(u) given; composites onto (C, T).
inline void RK4(const PiecewiseTF& tf, const std::function<double(double)>& scalar, double L,
  int steps, double C[3], double& T)
{
  const double h = L / steps;
  auto deriv = [&](double u, const double y[4], double dy[4]) {
    const double s = scalar(u);
    const double tau = tf.Tau(s);
    const Vec c = tf.Color(s);
    for (int k = 0; k < 3; ++k)
      dy[k] = y[3] * tau * c[k];
    dy[3] = -y[3] * tau;
  };
  double y[4] = { C[0], C[1], C[2], T };
  for (int i = 0; i < steps; ++i)
  {
    const double u = i * h;
    double k1[4], k2[4], k3[4], k4[4], tmp[4];
    deriv(u, y, k1);
    for (int j = 0; j < 4; ++j)
      tmp[j] = y[j] + 0.5 * h * k1[j];
    deriv(u + 0.5 * h, tmp, k2);
    for (int j = 0; j < 4; ++j)
      tmp[j] = y[j] + 0.5 * h * k2[j];
    deriv(u + 0.5 * h, tmp, k3);
    for (int j = 0; j < 4; ++j)
      tmp[j] = y[j] + h * k3[j];
    deriv(u + h, tmp, k4);
    for (int j = 0; j < 4; ++j)
      y[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
  }
  C[0] = y[0];
  C[1] = y[1];
  C[2] = y[2];
  T = y[3];
}

// The expected pixel of a ray along the z axis through a slab whose scalar
// depends on z alone: the chord from zFront to zBack, `length` long,
// integrated by RK4 in `steps` steps, over background bg (A = 1 - T).
inline void ChordAlongZ(const PiecewiseTF& tf, const std::function<double(double)>& scalarAtZ,
  double zFront, double zBack, double length, int steps, const double bg[3], double rgba[4])
{
  double C[3] = { 0, 0, 0 }, T = 1.0;
  if (length > 0.0)
  {
    RK4(tf, [&](double u) { return scalarAtZ(zFront + (zBack - zFront) * u / length); }, length,
      steps, C, T);
  }
  for (int k = 0; k < 3; ++k)
  {
    rgba[k] = C[k] + T * bg[k];
  }
  rgba[3] = 1.0 - T;
}

// Largest absolute difference between two images' RGBA.
inline double MaxDiff(const std::vector<double>& a, const std::vector<double>& b)
{
  if (a.size() != b.size())
    return INFINITY;
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    m = std::max(m, std::fabs(a[i] - b[i]));
  return m;
}

inline bool Render(pt::ReferenceRenderer& r, int line)
{
  std::string error;
  const bool ok = r.Render(error);
  if (!ok)
    std::printf("Render failed (line %d): %s\n", line, error.c_str());
  pttest::Check(ok, "Render()", line);
  return ok;
}
} // namespace reftest

#define REF_RENDER(r) reftest::Render((r), __LINE__)

#endif
