#include "ptReferenceRenderer.h"

#include "ptPointGradients.h"

#include "vtkMath.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace pt
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr int TileSize = 16;

/// Makes v unit length; false (v unchanged) when its length is zero or not finite.
inline bool Normalize(double v[3])
{
  const double n = vtkMath::Norm(v);
  if (!(n > 0.0) || !std::isfinite(n))
  {
    return false;
  }
  v[0] /= n;
  v[1] /= n;
  v[2] /= n;
  return true;
}

//------------------------------------------------------------------------------
// ((1 + x) ln(1 + x) - x) / x, accurate near 0: the mean of ln(1 + y) for y
// in [0, x] (x > -1).
inline double MeanLog1p(double x)
{
  if (std::fabs(x) < 1e-2)
  {
    // sum_{n>=2} (-1)^n x^(n-1) / (n (n-1))
    return x *
      (1.0 / 2.0 +
        x *
          (-1.0 / 6.0 +
            x *
              (1.0 / 12.0 +
                x * (-1.0 / 20.0 + x * (1.0 / 30.0 + x * (-1.0 / 42.0 + x * (1.0 / 56.0)))))));
  }
  return ((1.0 + x) * std::log1p(x) - x) / x;
}

// Optical depth from the start of a piece over which the opacity is linear
// (a0 at u = 0, a1 at u = length), for either model.
struct DepthFunction
{
  bool LinearTau = false;
  double InvD = 1.0;
  double A0 = 0.0;
  double Slope = 0.0;  // LinearTau: (a1 - a0) / (2 length); Vtk: -(a1 - a0) / (length (1 - a0))
  double MinusLogB0 = 0.0; // Vtk: -ln(1 - a0)

  void Set(bool linearTau, double d, double a0, double a1, double length)
  {
    this->LinearTau = linearTau;
    this->InvD = 1.0 / d;
    this->A0 = a0;
    if (linearTau)
    {
      this->Slope = (a1 - a0) / (2.0 * length);
    }
    else
    {
      this->Slope = -(a1 - a0) / (length * (1.0 - a0));
      this->MinusLogB0 = -std::log1p(-a0);
    }
  }

  double operator()(double u) const
  {
    if (this->LinearTau)
    {
      return u * (this->A0 + this->Slope * u) * this->InvD;
    }
    // (1/d) int_0^u -ln(1 - a(v)) dv = (u/d) (-ln b0 - mean of ln(1 + x v/u))
    return u * (this->MinusLogB0 - MeanLog1p(this->Slope * u)) * this->InvD;
  }
};

// Gauss-Kronrod 3/7 on [-1, 1]: Kronrod nodes, Kronrod weights, Gauss weights
// (the Gauss nodes are Kronrod nodes 0, 2 and 4 of the ordering below).
constexpr double KronrodNodes[4] = { 0.0, 0.4342437493468025580020715, 0.7745966692414833770358531,
  0.9604912687080202834235071 };
constexpr double KronrodWeights[4] = { 0.4509165386584741423451091, 0.4013974147759622229050518,
  0.2684880898683334407285692, 0.1046562260264672651938239 };
constexpr double GaussWeights[4] = { 0.8888888888888888888888889, 0.0, 0.5555555555555555555555556,
  0.0 };

struct JK
{
  double J = 0.0;
  double K = 0.0;
};

// J = int (1 - exp(-D)), K = int (exp(-D) - exp(-DL)) over [a, b].
void GaussKronrod(const DepthFunction& depth, double emL, double a, double b, JK& value, JK& error)
{
  const double c = 0.5 * (a + b);
  const double h = 0.5 * (b - a);
  double kJ = 0.0, kK = 0.0, gJ = 0.0, gK = 0.0;
  for (int i = 0; i < 4; ++i)
  {
    const int sides = (i == 0) ? 1 : 2;
    for (int side = 0; side < sides; ++side)
    {
      const double u = (side == 0) ? c + h * KronrodNodes[i] : c - h * KronrodNodes[i];
      const double em = std::expm1(-depth(u));
      const double f1 = -em;
      const double f2 = em - emL;
      kJ += KronrodWeights[i] * f1;
      kK += KronrodWeights[i] * f2;
      gJ += GaussWeights[i] * f1;
      gK += GaussWeights[i] * f2;
    }
  }
  value.J = h * kJ;
  value.K = h * kK;
  error.J = std::fabs(h * (kJ - gJ));
  error.K = std::fabs(h * (kK - gK));
}

// Recursive bisection until each part meets its share of the tolerance;
// `budget` bounds the number of parts (a safety net: the integrands are
// non-negative, so rounding noise stays far below any tolerance >= 1e-14).
void Adaptive(const DepthFunction& depth, double emL, double a, double b, const JK& value,
  const JK& error, double tolJ, double tolK, int level, int& budget, JK& sum)
{
  if ((error.J <= tolJ && error.K <= tolK) || level >= 40 || budget <= 0)
  {
    sum.J += value.J;
    sum.K += value.K;
    return;
  }
  const double m = 0.5 * (a + b);
  JK v0, e0, v1, e1;
  GaussKronrod(depth, emL, a, m, v0, e0);
  GaussKronrod(depth, emL, m, b, v1, e1);
  --budget;
  Adaptive(depth, emL, a, m, v0, e0, 0.5 * tolJ, 0.5 * tolK, level + 1, budget, sum);
  Adaptive(depth, emL, m, b, v1, e1, 0.5 * tolJ, 0.5 * tolK, level + 1, budget, sum);
}

//------------------------------------------------------------------------------
// Plane values with the exact sign. The decisions of the intersection (is the
// ray on the inner side of a face plane it is parallel to; is it entering or
// leaving) must follow one geometry for all faces, or a ray within rounding
// of an edge is claimed by two tetrahedra or by none. A dot product is
// evaluated in floating point when it is clearly away from 0, and otherwise
// exactly (error-free transformations summed into a floating-point
// expansion), so its sign is exact and its value accurate.
inline void TwoSum(double a, double b, double& s, double& e)
{
  s = a + b;
  const double bb = s - a;
  e = (a - (s - bb)) + (b - bb);
}

inline void TwoProduct(double a, double b, double& p, double& e)
{
  p = a * b;
  e = std::fma(a, b, -p);
}

// The exact sum of n <= 16 doubles, rounded (with its exact sign).
double ExactSum(const double* x, int n)
{
  double h[16];
  int m = 0;
  for (int i = 0; i < n; ++i)
  {
    // Grow-Expansion (Shewchuk) with zero elimination: h stays a
    // non-overlapping expansion in increasing magnitude.
    double q = x[i];
    int k = 0;
    for (int j = 0; j < m; ++j)
    {
      double s, e;
      TwoSum(q, h[j], s, e);
      q = s;
      if (e != 0.0)
      {
        h[k++] = e;
      }
    }
    if (q != 0.0)
    {
      h[k++] = q;
    }
    m = k;
  }
  if (m == 0)
  {
    return 0.0;
  }
  double sum = 0.0;
  for (int j = 0; j < m; ++j)
  {
    sum += h[j];
  }
  // Non-overlapping: the largest component has the sign of the sum.
  return (sum > 0.0) == (h[m - 1] > 0.0) && sum != 0.0 ? sum : h[m - 1];
}

constexpr double FilterRatio = 1e-6;

// M . (o - P)
inline double PlaneValue(const double M[3], const double o[3], const double P[3])
{
  const double d0 = o[0] - P[0], d1 = o[1] - P[1], d2 = o[2] - P[2];
  const double v = M[0] * d0 + M[1] * d1 + M[2] * d2;
  const double scale = std::fabs(M[0] * d0) + std::fabs(M[1] * d1) + std::fabs(M[2] * d2);
  if (std::fabs(v) > FilterRatio * scale)
  {
    return v;
  }
  double terms[12];
  for (int i = 0; i < 3; ++i)
  {
    double h, l;
    TwoSum(o[i], -P[i], h, l);
    TwoProduct(M[i], h, terms[4 * i], terms[4 * i + 1]);
    TwoProduct(M[i], l, terms[4 * i + 2], terms[4 * i + 3]);
  }
  return ExactSum(terms, 12);
}

// M . d
inline double PlaneRate(const double M[3], const double d[3])
{
  const double p0 = M[0] * d[0], p1 = M[1] * d[1], p2 = M[2] * d[2];
  const double v = p0 + p1 + p2;
  if (std::fabs(v) > FilterRatio * (std::fabs(p0) + std::fabs(p1) + std::fabs(p2)))
  {
    return v;
  }
  double terms[6];
  for (int i = 0; i < 3; ++i)
  {
    TwoProduct(M[i], d[i], terms[2 * i], terms[2 * i + 1]);
  }
  return ExactSum(terms, 6);
}

//------------------------------------------------------------------------------
// A tetrahedron ready for ray intersection. Face k is opposite vertex k; its
// plane is g_k(p) = n_k . (p - P_k) with n_k and P_k computed from the face's
// three points in increasing point id (identical in both tetrahedra sharing
// the face); M_k = sign * n_k points inwards. Along a ray o + t d,
// M_k . (o + t d - P_k) = A_k + B_k t is >= 0 inside, and the barycentric
// coordinate of vertex k is (A_k + B_k t) / V_k.
struct PreparedTet
{
  double M[4][3];
  double P[4][3];
  double W[4];     // scalar_k / V_k
  double Fixed[4]; // perspective: A_k for the eye; parallel: B_k for the view direction
  double SMin;
  double SMax;
  double Gradient[3]; // of the scalar (TetraScalarGradient)
  // The smoothed gradient (ptPointGradients.h), when Smooth: point k's g_p / V_k,
  // so that at t the interpolated gradient is sum_k (A_k + B_k t) GW[k].
  double GW[4][3];
  bool Smooth;
  int X0, X1, Y0, Y1; // pixel bounding box (inclusive); X0 > X1 when culled
  unsigned char Tie;  // bit k: inside when A_k = B_k = 0 exactly
};

// pointGradients: the mesh's smoothed gradients, 3 per point, or nullptr
// (the cell's constant gradient only).
bool PrepareTet(
  const ReferenceMesh& mesh, std::int64_t cell, PreparedTet& tet, const double* pointGradients)
{
  tet.Smooth = pointGradients != nullptr;
  const auto& ids = mesh.Tetrahedra[cell];
  const double* p[4];
  double s[4];
  for (int k = 0; k < 4; ++k)
  {
    p[k] = mesh.Points[ids[k]].data();
    s[k] = mesh.Scalars[ids[k]];
    if (!std::isfinite(s[k]) || !std::isfinite(p[k][0]) || !std::isfinite(p[k][1]) ||
      !std::isfinite(p[k][2]))
    {
      return false;
    }
  }
  tet.SMin = std::min(std::min(s[0], s[1]), std::min(s[2], s[3]));
  tet.SMax = std::max(std::max(s[0], s[1]), std::max(s[2], s[3]));
  // The cell's size, its longest edge component: a vertex within a few
  // rounding steps of it from its opposite face is flat (below), since the
  // rounding then decides which way the face looks, and a face looking the
  // wrong way leaves the cell unbounded along the ray.
  double size = 0.0;
  for (int k = 1; k < 4; ++k)
  {
    for (int j = 0; j < k; ++j)
    {
      for (int i = 0; i < 3; ++i)
      {
        size = std::max(size, std::fabs(p[k][i] - p[j][i]));
      }
    }
  }
  tet.Tie = 0;
  // The gradient from the scalars' differences (ptShading.h), so that a
  // constant scalar gives exactly zero (no normal), not rounding noise.
  {
    double q[4][3];
    for (int k = 0; k < 4; ++k)
    {
      std::copy(p[k], p[k] + 3, q[k]);
    }
    TetraScalarGradient(q, s, tet.Gradient);
  }
  for (int k = 0; k < 4; ++k)
  {
    int f[3];
    int m = 0;
    for (int j = 0; j < 4; ++j)
    {
      if (j != k)
      {
        f[m++] = j;
      }
    }
    // Canonical order: increasing point id (ties: the positions are equal
    // and the face is degenerate anyway).
    if (ids[f[1]] < ids[f[0]])
      std::swap(f[0], f[1]);
    if (ids[f[2]] < ids[f[1]])
      std::swap(f[1], f[2]);
    if (ids[f[1]] < ids[f[0]])
      std::swap(f[0], f[1]);
    const double* a = p[f[0]];
    const double* b = p[f[1]];
    const double* c = p[f[2]];
    const double ab[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double ac[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    double n[3];
    vtkMath::Cross(ab, ac, n);
    const double ak[3] = { p[k][0] - a[0], p[k][1] - a[1], p[k][2] - a[2] };
    const double g = vtkMath::Dot(n, ak);
    if (!(std::fabs(g) > 64.0 * std::numeric_limits<double>::epsilon() * size * vtkMath::Norm(n)) ||
      !std::isfinite(g))
    {
      return false; // degenerate: no volume (vertex k within 64 rounding steps of face k)
    }
    const double sign = g > 0.0 ? 1.0 : -1.0;
    for (int i = 0; i < 3; ++i)
    {
      tet.M[k][i] = sign * n[i];
      tet.P[k][i] = a[i];
    }
    tet.W[k] = s[k] / std::fabs(g);
    if (pointGradients)
    {
      for (int i = 0; i < 3; ++i)
      {
        tet.GW[k][i] = pointGradients[3 * ids[k] + i] / std::fabs(g);
      }
    }

    // Symbolic perturbation for a ray lying exactly in the plane: inside
    // for the tetrahedron whose inward normal is lexicographically
    // positive. The other tetrahedron of the face has the opposite normal.
    const double* mk = tet.M[k];
    const double first = (mk[0] != 0.0) ? mk[0] : ((mk[1] != 0.0) ? mk[1] : mk[2]);
    if (first > 0.0)
    {
      tet.Tie |= static_cast<unsigned char>(1u << k);
    }
  }
  return true;
}

struct Segment
{
  double T0, T1, S0, S1;
  double Snap; // within it of an isovalue an end is on it (IsosurfaceCrossings)
  const double* Gradient; // the cell's (PreparedTet), for shading
  double Smooth[3]; // the smoothed gradient at the segment's midpoint (PreparedTet::Smooth)
  bool operator<(const Segment& o) const { return this->T0 < o.T0 || (this->T0 == o.T0 && this->T1 < o.T1); }
};

// Intersect with plane values A_k + B_k t; [tmin, tmax] is the clipping range.
inline bool Intersect(const PreparedTet& tet, const double A[4], const double B[4], double tmin,
  double tmax, Segment& seg)
{
  double enter = tmin;
  double exit = tmax;
  for (int k = 0; k < 4; ++k)
  {
    if (B[k] > 0.0)
    {
      const double t = -A[k] / B[k];
      enter = t > enter ? t : enter;
    }
    else if (B[k] < 0.0)
    {
      const double t = -A[k] / B[k];
      exit = t < exit ? t : exit;
    }
    else if (A[k] < 0.0 || (A[k] == 0.0 && !(tet.Tie & (1u << k))))
    {
      return false;
    }
  }
  if (!(enter < exit))
  {
    return false;
  }
  double s0 = 0.0, s1 = 0.0;
  for (int k = 0; k < 4; ++k)
  {
    s0 += tet.W[k] * (A[k] + B[k] * enter);
    s1 += tet.W[k] * (A[k] + B[k] * exit);
  }
  seg.T0 = enter;
  seg.T1 = exit;
  seg.Gradient = tet.Gradient;
  if (tet.Smooth)
  {
    // The barycentric interpolation of the points' gradients at the
    // segment's midpoint (ptPointGradients.h).
    const double t = 0.5 * (enter + exit);
    seg.Smooth[0] = seg.Smooth[1] = seg.Smooth[2] = 0.0;
    for (int k = 0; k < 4; ++k)
    {
      const double lambda = A[k] + B[k] * t;
      for (int i = 0; i < 3; ++i)
      {
        seg.Smooth[i] += lambda * tet.GW[k][i];
      }
    }
  }
  seg.S0 = std::min(std::max(s0, tet.SMin), tet.SMax);
  seg.S1 = std::min(std::max(s1, tet.SMin), tet.SMax);
  seg.Snap = 1e-10 * std::max(std::fabs(tet.SMin), std::fabs(tet.SMax));
  return true;
}

// One segment of world length `length`, scalar s0 at its front and s1 at
// its back, with the isosurfaces it crosses (ptIsosurfaces.h): split at
// each crossing, the pieces integrated, each surface composited over what
// is behind it, C += T a c, T *= 1 - a. `front` as in Integrate.
int IntegrateWithIsosurfaces(const SegmentIntegrator& integrator,
  const std::vector<Isosurface>& surfaces, double length, double s0, double s1, double snap,
  double rgb[3], double& transmittance, double front)
{
  // Snapped within 1e-10 of the scalars' magnitude, far above the
  // rounding of the ends' barycentric interpolation (IsosurfaceCrossings).
  std::size_t first = 0, last = 0;
  IsosurfaceCrossings(surfaces, s0, s1, first, last, snap);
  if (first == last || !(length > 0.0))
  {
    return integrator.Integrate(length, s0, s1, rgb, transmittance, front);
  }
  rgb[0] = rgb[1] = rgb[2] = 0.0;
  double T = 1.0;
  double sA = s0;
  double uA = 0.0;
  int pieces = 0;
  const bool rising = s1 > s0;
  const std::size_t count = last - first;
  for (std::size_t i = 0; i <= count; ++i)
  {
    const Isosurface* iso = nullptr;
    double sB = s1;
    double uB = length;
    if (i < count)
    {
      iso = &surfaces[rising ? first + i : last - 1 - i];
      sB = iso->Value;
      uB = std::min(length, std::max(uA, length * ((sB - s0) / (s1 - s0))));
    }
    double c[3], t;
    pieces += integrator.Integrate(uB - uA, sA, sB, c, t, front * T);
    for (int k = 0; k < 3; ++k)
    {
      rgb[k] += T * c[k];
    }
    T *= t;
    if (iso)
    {
      for (int k = 0; k < 3; ++k)
      {
        rgb[k] += T * iso->Opacity * iso->Color[k];
      }
      T *= 1.0 - iso->Opacity;
    }
    if (front * T == 0.0)
    {
      break;
    }
    sA = sB;
    uA = uB;
  }
  transmittance = T;
  return pieces;
}

// Front-to-back compositing of the sorted segments of one ray (direction
// `direction`), with the isosurfaces they cross, lit by `shading` when it is on.
inline int Composite(const SegmentIntegrator& integrator, std::vector<Segment>& segs,
  double lengthScale, const double background[3], double rgba[4], const ShadingModel& shading,
  const double direction[3], const std::vector<Isosurface>& surfaces)
{
  double ray[3] = { direction[0], direction[1], direction[2] };
  Normalize(ray);
  std::sort(segs.begin(), segs.end());
  double C[3] = { 0.0, 0.0, 0.0 };
  double T = 1.0;
  int pieces = 0;
  for (const Segment& seg : segs)
  {
    double c[3];
    double t;
    pieces += IntegrateWithIsosurfaces(
      integrator, surfaces, (seg.T1 - seg.T0) * lengthScale, seg.S0, seg.S1, seg.Snap, c, t, T);
    if (shading.Enabled)
    {
      // The colour's affine map, constant on the segment (ptShading.h).
      double scale[3], offset[3];
      shading.Factors(shading.SmoothedGradient ? seg.Smooth : seg.Gradient, ray, scale, offset);
      for (int k = 0; k < 3; ++k)
      {
        c[k] = scale[k] * c[k] + offset[k] * (1.0 - t);
      }
    }
    C[0] += T * c[0];
    C[1] += T * c[1];
    C[2] += T * c[2];
    T *= t;
    if (T == 0.0)
    {
      break;
    }
  }
  rgba[0] = C[0] + T * background[0];
  rgba[1] = C[1] + T * background[1];
  rgba[2] = C[2] + T * background[2];
  rgba[3] = 1.0 - T;
  return pieces;
}

// The blend modes other than composite (see ptReferenceRenderer.h): the
// segments of one ray reduced to a colour, over the background.
struct IntensityParameters
{
  BlendMode Mode = BlendMode::Maximum;
  double RangeLo = -1e300, RangeHi = 1e300; // Average: scalars that count
  double NormOrigin = 0.0, NormScale = 1.0; // n(s) = (s - origin) * scale
};

inline double Clamp01(double v)
{
  return v < 0.0 ? 0.0 : (v > 1.0 ? 1.0 : v);
}

// The integral of a(s) n(s) ds over [lo, hi] (lo <= hi), split at the
// opacity's kinks (splits, sorted): exact by Simpson's rule on each piece.
double OpacityTimesNormIntegral(const TransferFunction& tf, const std::vector<double>& splits,
  const IntensityParameters& p, double lo, double hi)
{
  auto f = [&](double s) { return Clamp01(tf.Opacity(s)) * (s - p.NormOrigin) * p.NormScale; };
  double sum = 0.0;
  double a = lo;
  auto it = std::upper_bound(splits.begin(), splits.end(), lo);
  while (a < hi)
  {
    const double b = (it != splits.end() && *it < hi) ? *it++ : hi;
    sum += (b - a) * (f(a) + 4.0 * f(0.5 * (a + b)) + f(b)) / 6.0;
    a = b;
  }
  return sum;
}

inline void Project(const SegmentIntegrator& integrator, const IntensityParameters& p,
  const std::vector<Segment>& segs, double lengthScale, const double background[3], double rgba[4])
{
  const TransferFunction& tf = integrator.GetTransferFunction();
  double C[3] = { 0.0, 0.0, 0.0 };
  double A = 0.0;
  if (p.Mode == BlendMode::Average)
  {
    double weighted = 0.0, length = 0.0;
    for (const Segment& seg : segs)
    {
      const double L = (seg.T1 - seg.T0) * lengthScale;
      const double lo = std::max(std::min(seg.S0, seg.S1), p.RangeLo);
      const double hi = std::min(std::max(seg.S0, seg.S1), p.RangeHi);
      if (!(L > 0.0) || lo > hi)
      {
        continue;
      }
      if (seg.S0 == seg.S1)
      {
        length += L;
        weighted += L * Clamp01(tf.Opacity(seg.S0)) * (seg.S0 - p.NormOrigin) * p.NormScale;
        continue;
      }
      // The scalar is linear in the length: dx = L ds / |s1 - s0|.
      const double perScalar = L / std::fabs(seg.S1 - seg.S0);
      length += (hi - lo) * perScalar;
      weighted +=
        OpacityTimesNormIntegral(tf, integrator.GetSplitScalars(), p, lo, hi) * perScalar;
    }
    if (length > 0.0)
    {
      const double v = Clamp01(weighted / length);
      C[0] = C[1] = C[2] = v;
      A = 1.0;
    }
  }
  else if (!segs.empty())
  {
    const bool maximum = p.Mode == BlendMode::Maximum;
    double s = maximum ? -std::numeric_limits<double>::infinity()
                       : std::numeric_limits<double>::infinity();
    for (const Segment& seg : segs)
    {
      s = maximum ? std::max(s, std::max(seg.S0, seg.S1)) : std::min(s, std::min(seg.S0, seg.S1));
    }
    double c[3];
    tf.Color(s, c);
    A = Clamp01(tf.Opacity(s));
    for (int k = 0; k < 3; ++k)
    {
      C[k] = c[k] * A;
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    rgba[k] = C[k] + (1.0 - A) * background[k];
  }
  rgba[3] = A;
}
IntensityParameters MakeIntensityParameters(
  BlendMode mode, const double range[2], const ReferenceMesh* mesh)
{
  IntensityParameters p;
  p.Mode = mode;
  p.RangeLo = std::min(range[0], range[1]);
  p.RangeHi = std::max(range[0], range[1]);
  // n(s): the scalar over the mesh's finite scalar range, as VTK
  // normalizes a volume's scalars over the array's range.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  if (mesh)
  {
    for (double v : mesh->Scalars)
    {
      if (std::isfinite(v))
      {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
  }
  if (lo <= hi)
  {
    p.NormOrigin = lo;
    p.NormScale = hi > lo ? 1.0 / (hi - lo) : 1.0;
  }
  return p;
}
} // namespace

//------------------------------------------------------------------------------
bool ReferenceView::Set(const Camera& camera, int width, int height, std::string& error)
{
  if (width <= 0 || height <= 0)
  {
    error = "the image size must be positive";
    return false;
  }
  this->Width = width;
  this->Height = height;
  for (int i = 0; i < 3; ++i)
  {
    this->Eye[i] = camera.Position[i];
    this->Dop[i] = camera.FocalPoint[i] - camera.Position[i];
  }
  if (!Normalize(this->Dop))
  {
    error = "the camera's position and focal point coincide";
    return false;
  }
  vtkMath::Cross(this->Dop, camera.ViewUp.data(), this->Right);
  if (!Normalize(this->Right))
  {
    error = "the camera's view up is parallel to its direction of projection";
    return false;
  }
  vtkMath::Cross(this->Right, this->Dop, this->Up);
  Normalize(this->Up);
  const double aspect = static_cast<double>(width) / height;
  this->Parallel = camera.ParallelProjection;
  if (this->Parallel)
  {
    if (!(camera.ParallelScale > 0.0))
    {
      error = "the parallel scale must be positive";
      return false;
    }
    this->HalfHeight = camera.ParallelScale;
  }
  else
  {
    if (!(camera.ViewAngle > 0.0 && camera.ViewAngle < 180.0))
    {
      error = "the view angle must be in (0, 180) degrees";
      return false;
    }
    this->HalfHeight = std::tan(0.5 * camera.ViewAngle * Pi / 180.0);
  }
  this->HalfWidth = this->HalfHeight * aspect;
  this->Near = camera.ClippingRange[0];
  this->Far = camera.ClippingRange[1];
  if (!(this->Far > this->Near) || !std::isfinite(this->Far) || !std::isfinite(this->Near) ||
    (!this->Parallel && !(this->Near > 0.0)))
  {
    error = "the clipping range must satisfy 0 < near < far (near may be <= 0 only under "
            "parallel projection)";
    return false;
  }
  return true;
}

void ReferenceView::NDCRay(double x, double y, ReferenceRay& ray) const
{
  const double sx = x * this->HalfWidth;
  const double sy = y * this->HalfHeight;
  if (this->Parallel)
  {
    for (int i = 0; i < 3; ++i)
    {
      ray.Origin[i] = this->Eye[i] + sx * this->Right[i] + sy * this->Up[i];
      ray.Direction[i] = this->Dop[i];
    }
    ray.TMin = this->Near;
    ray.TMax = this->Far;
    return;
  }
  for (int i = 0; i < 3; ++i)
  {
    ray.Origin[i] = this->Eye[i];
    ray.Direction[i] = this->Dop[i] + sx * this->Right[i] + sy * this->Up[i];
  }
  const double depthRate = vtkMath::Dot(ray.Direction, this->Dop);
  ray.TMin = this->Near / depthRate;
  ray.TMax = this->Far / depthRate;
}

void ReferenceView::PixelRay(int column, int row, ReferenceRay& ray) const
{
  const double x = 2.0 * (column + 0.5) / this->Width - 1.0;
  const double y = 1.0 - 2.0 * (row + 0.5) / this->Height;
  this->NDCRay(x, y, ray);
}

void ReferenceView::ToView(const double world[3], double view[3]) const
{
  const double r[3] = { world[0] - this->Eye[0], world[1] - this->Eye[1], world[2] - this->Eye[2] };
  view[0] = vtkMath::Dot(r, this->Right);
  view[1] = vtkMath::Dot(r, this->Up);
  view[2] = vtkMath::Dot(r, this->Dop);
}

//------------------------------------------------------------------------------
bool ReferenceMesh::Validate(std::string& error) const
{
  if (this->Scalars.size() != this->Points.size())
  {
    std::ostringstream os;
    os << "the mesh has " << this->Points.size() << " points but " << this->Scalars.size()
       << " scalars";
    error = os.str();
    return false;
  }
  const std::int64_t n = static_cast<std::int64_t>(this->Points.size());
  for (std::size_t c = 0; c < this->Tetrahedra.size(); ++c)
  {
    for (std::int64_t id : this->Tetrahedra[c])
    {
      if (id < 0 || id >= n)
      {
        std::ostringstream os;
        os << "tetrahedron " << c << " refers to point " << id << " of " << n;
        error = os.str();
        return false;
      }
    }
  }
  return true;
}

//------------------------------------------------------------------------------
// The split scalars, with colour and clamped opacity evaluated there once:
// between consecutive splits both are linear, so the values anywhere are a
// lerp of two table entries, and the pieces of a segment need no search.
void SegmentIntegrator::SetTransferFunction(const TransferFunction& tf)
{
  this->TF = tf;
  this->Splits = tf.LinearPieceBreaks();
  this->SplitValues.resize(this->Splits.size());
  for (std::size_t k = 0; k < this->Splits.size(); ++k)
  {
    NodeValue& v = this->SplitValues[k];
    tf.Color(this->Splits[k], v.Color);
    v.Opacity = tf.ClampedOpacity(this->Splits[k]);
  }
}

// Colour and clamped opacity at s; `upper` is the index of the first split
// above s (std::upper_bound). Outside the splits both are constant.
void SegmentIntegrator::ValueAt(double s, std::size_t upper, NodeValue& value) const
{
  const std::size_t n = this->Splits.size();
  if (n == 0)
  {
    this->TF.Color(s, value.Color);
    value.Opacity = this->TF.ClampedOpacity(s);
    return;
  }
  if (upper == 0 || upper >= n || this->Splits[upper - 1] == s)
  {
    value = this->SplitValues[upper == 0 ? 0 : upper - 1];
    return;
  }
  const NodeValue& a = this->SplitValues[upper - 1];
  const NodeValue& b = this->SplitValues[upper];
  const double t = (s - this->Splits[upper - 1]) / (this->Splits[upper] - this->Splits[upper - 1]);
  for (int k = 0; k < 3; ++k)
  {
    value.Color[k] = a.Color[k] + t * (b.Color[k] - a.Color[k]);
  }
  value.Opacity = a.Opacity + t * (b.Opacity - a.Opacity);
}

void SegmentIntegrator::IntegratePiece(
  double length, double s0, double s1, double rgb[3], double& transmittance) const
{
  NodeValue v0, v1;
  this->TF.Color(s0, v0.Color);
  this->TF.Color(s1, v1.Color);
  v0.Opacity = this->TF.ClampedOpacity(s0);
  v1.Opacity = this->TF.ClampedOpacity(s1);
  this->IntegrateValues(length, v0, v1, rgb, transmittance);
}

void SegmentIntegrator::IntegrateValues(double length, const NodeValue& front,
  const NodeValue& back, double rgb[3], double& transmittance) const
{
  rgb[0] = rgb[1] = rgb[2] = 0.0;
  transmittance = 1.0;
  if (!(length > 0.0))
  {
    return;
  }
  const double a0 = front.Opacity;
  const double a1 = back.Opacity;
  if (a0 <= 0.0 && a1 <= 0.0)
  {
    return;
  }
  const double* c0 = front.Color;
  const double* c1 = back.Color;

  DepthFunction depth;
  depth.Set(this->TF.GetOpacityModel() == OpacityModel::LinearTau, this->TF.GetUnitDistance(), a0,
    a1, length);
  const double DL = depth(length);
  const double emL = std::expm1(-DL);
  transmittance = std::exp(-DL);
  const double oneMinusT = -emL;

  if (c0[0] == c1[0] && c0[1] == c1[1] && c0[2] == c1[2])
  {
    for (int i = 0; i < 3; ++i)
    {
      rgb[i] = c0[i] * oneMinusT;
    }
    return;
  }
  // C = int c tau exp(-D) = c0 (1 - T) + c' K = c1 (1 - T) - c' J.
  JK value, error, sum;
  GaussKronrod(depth, emL, 0.0, length, value, error);
  const double tiny = 1e-300;
  int budget = 4096;
  Adaptive(depth, emL, 0.0, length, value, error, this->Tolerance * value.J + tiny,
    this->Tolerance * value.K + tiny, 0, budget, sum);
  for (int i = 0; i < 3; ++i)
  {
    const double slope = (c1[i] - c0[i]) / length;
    rgb[i] = slope >= 0.0 ? c0[i] * oneMinusT + slope * sum.K : c1[i] * oneMinusT - slope * sum.J;
  }
}

// The pieces in order along the segment: two binary searches for its ends,
// then one step through the split table a piece (each split's values are
// the end of one piece and the start of the next). The walk stops once the
// transmittance in front of the segment times the segment's own so far is
// 0: nothing behind can show.
int SegmentIntegrator::Integrate(double length, double s0, double s1, double rgb[3],
  double& transmittance, double front) const
{
  rgb[0] = rgb[1] = rgb[2] = 0.0;
  transmittance = 1.0;
  if (!(length > 0.0))
  {
    return 0;
  }
  const double lo = std::min(s0, s1);
  const double hi = std::max(s0, s1);
  const auto begin = this->Splits.begin();
  const auto first = std::upper_bound(begin, this->Splits.end(), lo);
  const auto last = std::lower_bound(begin, this->Splits.end(), hi);
  NodeValue v0, v1;
  this->ValueAt(s0, static_cast<std::size_t>(std::upper_bound(begin, this->Splits.end(), s0) - begin), v0);
  this->ValueAt(s1, static_cast<std::size_t>(std::upper_bound(begin, this->Splits.end(), s1) - begin), v1);
  if (!(lo < hi) || first >= last)
  {
    this->IntegrateValues(length, v0, v1, rgb, transmittance);
    return 1;
  }
  const std::ptrdiff_t count = last - first;
  const std::ptrdiff_t firstIndex = first - begin;
  const bool rising = s0 < s1;
  double prevU = 0.0;
  NodeValue prev = v0;
  double T = 1.0;
  std::ptrdiff_t i = 0;
  for (; i <= count; ++i)
  {
    const NodeValue* next = &v1;
    double u = length;
    if (i < count)
    {
      const std::ptrdiff_t k = firstIndex + (rising ? i : count - 1 - i);
      next = &this->SplitValues[static_cast<std::size_t>(k)];
      u = length * ((this->Splits[static_cast<std::size_t>(k)] - s0) / (s1 - s0));
    }
    double c[3], t;
    this->IntegrateValues(u - prevU, prev, *next, c, t);
    for (int k = 0; k < 3; ++k)
    {
      rgb[k] += T * c[k];
    }
    T *= t;
    prev = *next;
    prevU = u;
    if (front * T == 0.0)
    {
      ++i;
      break;
    }
  }
  transmittance = T;
  return static_cast<int>(i);
}

//------------------------------------------------------------------------------
// The mesh's smoothed gradients (ptPointGradients.h) when the composite
// mode is lit by them, else none.
static std::vector<double> SmoothedGradients(
  const ReferenceMesh* mesh, const ShadingModel& shading, BlendMode blend)
{
  std::vector<double> gradients;
  if (!mesh || !shading.Enabled || !shading.SmoothedGradient || blend != BlendMode::Composite)
  {
    return gradients;
  }
  // The points and the cells as flat arrays (std::array holds its values
  // contiguously, without padding).
  static_assert(sizeof(std::array<double, 3>) == 3 * sizeof(double), "points are 3 doubles");
  static_assert(sizeof(std::array<std::int64_t, 4>) == 4 * sizeof(std::int64_t), "cells are 4 ids");
  ComputePointGradients(mesh->Points.empty() ? nullptr : mesh->Points.front().data(),
    static_cast<std::int64_t>(mesh->Points.size()),
    mesh->Tetrahedra.empty() ? nullptr : mesh->Tetrahedra.front().data(),
    static_cast<std::int64_t>(mesh->Tetrahedra.size()), mesh->Scalars.data(), 0.0, 1.0, gradients);
  return gradients;
}

void ReferenceRenderer::TraceRay(const ReferenceRay& ray, double rgba[4]) const
{
  std::vector<Segment> segs;
  std::vector<std::array<double, 3>> gradients;
  const std::vector<double> pointGradients =
    SmoothedGradients(this->Mesh, this->Shading, this->Blend);
  if (this->Mesh)
  {
    const std::int64_t n = static_cast<std::int64_t>(this->Mesh->Tetrahedra.size());
    // The segments' gradients outlive each tet here (no reallocation).
    gradients.reserve(static_cast<std::size_t>(n));
    for (std::int64_t c = 0; c < n; ++c)
    {
      PreparedTet tet;
      if (!PrepareTet(
            *this->Mesh, c, tet, pointGradients.empty() ? nullptr : pointGradients.data()))
      {
        continue;
      }
      double A[4], B[4];
      for (int k = 0; k < 4; ++k)
      {
        A[k] = PlaneValue(tet.M[k], ray.Origin, tet.P[k]);
        B[k] = PlaneRate(tet.M[k], ray.Direction);
      }
      Segment seg;
      if (Intersect(tet, A, B, ray.TMin, ray.TMax, seg))
      {
        gradients.push_back({ tet.Gradient[0], tet.Gradient[1], tet.Gradient[2] });
        seg.Gradient = gradients.back().data();
        segs.push_back(seg);
      }
    }
  }
  const double lengthScale = std::sqrt(vtkMath::Dot(ray.Direction, ray.Direction));
  if (this->Blend != BlendMode::Composite)
  {
    Project(this->Integrator, MakeIntensityParameters(this->Blend, this->AverageRange, this->Mesh), segs, lengthScale, this->Background, rgba);
    return;
  }
  Composite(this->Integrator, segs, lengthScale, this->Background, rgba, this->Shading,
    ray.Direction, this->Isosurfaces);
}


namespace
{
// The pixel bounding box of the part of a tetrahedron between the near and
// far planes; false when that part is empty or off screen.
bool PixelBounds(const ReferenceView& view, const ReferenceMesh& mesh, std::int64_t cell,
  PreparedTet& tet)
{
  double v[4][3];
  for (int k = 0; k < 4; ++k)
  {
    view.ToView(mesh.Points[mesh.Tetrahedra[cell][k]].data(), v[k]);
  }
  const double zn = view.GetNear();
  const double zf = view.GetFar();
  double pts[16][3];
  int count = 0;
  for (int k = 0; k < 4; ++k)
  {
    if (v[k][2] >= zn && v[k][2] <= zf)
    {
      std::copy(v[k], v[k] + 3, pts[count++]);
    }
  }
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i + 1; j < 4; ++j)
    {
      for (double z : { zn, zf })
      {
        const double di = v[i][2] - z;
        const double dj = v[j][2] - z;
        if ((di < 0.0 && dj > 0.0) || (di > 0.0 && dj < 0.0))
        {
          const double f = di / (di - dj);
          pts[count][0] = v[i][0] + f * (v[j][0] - v[i][0]);
          pts[count][1] = v[i][1] + f * (v[j][1] - v[i][1]);
          pts[count][2] = z;
          ++count;
        }
      }
    }
  }
  if (count == 0)
  {
    return false;
  }
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin;
  double ymin = xmin, ymax = -xmin;
  for (int i = 0; i < count; ++i)
  {
    double x = pts[i][0], y = pts[i][1];
    if (!view.IsParallel())
    {
      x /= pts[i][2];
      y /= pts[i][2];
    }
    xmin = std::min(xmin, x);
    xmax = std::max(xmax, x);
    ymin = std::min(ymin, y);
    ymax = std::max(ymax, y);
  }
  const int W = view.GetWidth();
  const int H = view.GetHeight();
  // Pixel centre (i, j) is at x = (2 (i + 0.5) / W - 1) hw, y = (1 - 2 (j + 0.5) / H) hh.
  const double margin = 1e-3;
  const double c0 = (xmin / view.GetHalfWidth() + 1.0) * 0.5 * W - 0.5 - margin;
  const double c1 = (xmax / view.GetHalfWidth() + 1.0) * 0.5 * W - 0.5 + margin;
  const double r0 = (1.0 - ymax / view.GetHalfHeight()) * 0.5 * H - 0.5 - margin;
  const double r1 = (1.0 - ymin / view.GetHalfHeight()) * 0.5 * H - 0.5 + margin;
  if (!(c1 >= 0.0 && c0 <= W - 1 && r1 >= 0.0 && r0 <= H - 1))
  {
    return false;
  }
  tet.X0 = static_cast<int>(std::ceil(std::max(c0, 0.0)));
  tet.X1 = static_cast<int>(std::floor(std::min(c1, W - 1.0)));
  tet.Y0 = static_cast<int>(std::ceil(std::max(r0, 0.0)));
  tet.Y1 = static_cast<int>(std::floor(std::min(r1, H - 1.0)));
  return tet.X0 <= tet.X1 && tet.Y0 <= tet.Y1;
}
} // namespace

bool ReferenceRenderer::Render(std::string& error)
{
  const auto start = std::chrono::steady_clock::now();
  this->Statistics = ReferenceStatistics();
  this->Aborted = false;
  if (!this->Mesh)
  {
    error = "no mesh";
    return false;
  }
  if (!this->Mesh->Validate(error))
  {
    return false;
  }
  if (!(this->Integrator.GetTransferFunction().GetUnitDistance() > 0.0))
  {
    error = "the scalar opacity unit distance must be positive";
    return false;
  }
  ReferenceView view;
  if (!view.Set(this->Camera, this->Width, this->Height, error))
  {
    return false;
  }
  const std::size_t numPixels = static_cast<std::size_t>(this->Width) * this->Height;
  const bool depthLimits = !this->DepthLimits.empty();
  const bool pixelBackground = !this->PixelBackground.empty();
  if (depthLimits)
  {
    if (this->DepthLimits.size() != numPixels)
    {
      std::ostringstream os;
      os << "the per-pixel depth limits have " << this->DepthLimits.size()
         << " values for an image of " << this->Width << " x " << this->Height << " pixels";
      error = os.str();
      return false;
    }
    for (double d : this->DepthLimits)
    {
      if (std::isnan(d))
      {
        error = "a per-pixel depth limit is NaN";
        return false;
      }
    }
  }
  if (pixelBackground && this->PixelBackground.size() != 3 * numPixels)
  {
    std::ostringstream os;
    os << "the per-pixel background has " << this->PixelBackground.size()
       << " values for an image of " << this->Width << " x " << this->Height
       << " pixels (3 per pixel)";
    error = os.str();
    return false;
  }
  const ReferenceMesh& mesh = *this->Mesh;
  const int W = this->Width;
  const int H = this->Height;
  const std::int64_t numTets = static_cast<std::int64_t>(mesh.Tetrahedra.size());
  const bool parallel = view.IsParallel();
  const double* eye = view.GetEye();
  const double* dop = view.GetDirectionOfProjection();

  const std::vector<double> pointGradients =
    SmoothedGradients(this->Mesh, this->Shading, this->Blend);
  const double* smoothed = pointGradients.empty() ? nullptr : pointGradients.data();
  std::vector<PreparedTet> tets(static_cast<std::size_t>(numTets));
  std::vector<unsigned char> keep(static_cast<std::size_t>(numTets), 0);
  this->Image.assign(static_cast<std::size_t>(W) * H * 4, 0.0);
  const int tilesX = (W + TileSize - 1) / TileSize;
  const int tilesY = (H + TileSize - 1) / TileSize;
  const int numTiles = tilesX * tilesY;
  std::vector<std::int64_t> tileStart(static_cast<std::size_t>(numTiles) + 1, 0);
  std::vector<std::int64_t> tileTets;
  std::atomic<std::int64_t> segments(0), pieces(0);
  const IntensityParameters intensity = MakeIntensityParameters(this->Blend, this->AverageRange, this->Mesh);

  auto work = [&]() {
    this->Statistics.Threads = vtkSMPTools::GetEstimatedNumberOfThreads();
    // 1. Prepare every tetrahedron and its pixel bounding box.
    vtkSMPTools::For(0, numTets, [&](std::int64_t begin, std::int64_t end) {
      for (std::int64_t c = begin; c < end; ++c)
      {
        PreparedTet& tet = tets[c];
        if (!PrepareTet(mesh, c, tet, smoothed) || !PixelBounds(view, mesh, c, tet))
        {
          continue;
        }
        for (int k = 0; k < 4; ++k)
        {
          tet.Fixed[k] = parallel ? PlaneRate(tet.M[k], dop) : PlaneValue(tet.M[k], eye, tet.P[k]);
        }
        keep[c] = 1;
      }
    });
    // 2. Bin them into tiles (serial, in cell order).
    for (std::int64_t c = 0; c < numTets; ++c)
    {
      if (!keep[c])
      {
        continue;
      }
      const PreparedTet& tet = tets[c];
      for (int ty = tet.Y0 / TileSize; ty <= tet.Y1 / TileSize; ++ty)
      {
        for (int tx = tet.X0 / TileSize; tx <= tet.X1 / TileSize; ++tx)
        {
          ++tileStart[ty * tilesX + tx + 1];
        }
      }
    }
    for (int i = 0; i < numTiles; ++i)
    {
      tileStart[i + 1] += tileStart[i];
    }
    tileTets.resize(static_cast<std::size_t>(tileStart[numTiles]));
    {
      std::vector<std::int64_t> fill(tileStart.begin(), tileStart.end() - 1);
      for (std::int64_t c = 0; c < numTets; ++c)
      {
        if (!keep[c])
        {
          continue;
        }
        const PreparedTet& tet = tets[c];
        for (int ty = tet.Y0 / TileSize; ty <= tet.Y1 / TileSize; ++ty)
        {
          for (int tx = tet.X0 / TileSize; tx <= tet.X1 / TileSize; ++tx)
          {
            tileTets[fill[ty * tilesX + tx]++] = c;
          }
        }
      }
    }
    // 3. Trace the pixels of each tile: in one go, or in chunks with the
    // progress callback between them, on this thread.
    auto trace = [&](int begin, int end) {
      std::vector<Segment> segs;
      std::int64_t localSegments = 0, localPieces = 0;
      for (int tile = begin; tile < end; ++tile)
      {
        const int tx = tile % tilesX;
        const int ty = tile / tilesX;
        const std::int64_t* cand = tileTets.data() + tileStart[tile];
        const std::int64_t numCand = tileStart[tile + 1] - tileStart[tile];
        for (int row = ty * TileSize; row < std::min(H, (ty + 1) * TileSize); ++row)
        {
          for (int col = tx * TileSize; col < std::min(W, (tx + 1) * TileSize); ++col)
          {
            ReferenceRay ray;
            view.PixelRay(col, row, ray);
            const std::size_t pixel = static_cast<std::size_t>(row) * W + col;
            if (depthLimits)
            {
              // An opaque surface at this depth along the view direction
              // ends the ray (t measures depth / (d . dop)).
              const double limit = this->DepthLimits[pixel] / vtkMath::Dot(ray.Direction, dop);
              ray.TMax = std::min(ray.TMax, limit);
            }
            segs.clear();
            for (std::int64_t i = 0; i < numCand; ++i)
            {
              const PreparedTet& tet = tets[cand[i]];
              if (col < tet.X0 || col > tet.X1 || row < tet.Y0 || row > tet.Y1)
              {
                continue;
              }
              double A[4], B[4];
              for (int k = 0; k < 4; ++k)
              {
                if (parallel)
                {
                  A[k] = PlaneValue(tet.M[k], ray.Origin, tet.P[k]);
                  B[k] = tet.Fixed[k];
                }
                else
                {
                  A[k] = tet.Fixed[k];
                  B[k] = PlaneRate(tet.M[k], ray.Direction);
                }
              }
              Segment seg;
              if (Intersect(tet, A, B, ray.TMin, ray.TMax, seg))
              {
                segs.push_back(seg);
              }
            }
            localSegments += static_cast<std::int64_t>(segs.size());
            double* px = this->Image.data() + 4 * pixel;
            const double* background =
              pixelBackground ? this->PixelBackground.data() + 3 * pixel : this->Background;
            const double lengthScale = std::sqrt(vtkMath::Dot(ray.Direction, ray.Direction));
            if (this->Blend != BlendMode::Composite)
            {
              Project(this->Integrator, intensity, segs, lengthScale, background, px);
            }
            else
            {
              localPieces += Composite(this->Integrator, segs, lengthScale, background, px,
                this->Shading, ray.Direction, this->Isosurfaces);
            }
          }
        }
      }
      segments += localSegments;
      pieces += localPieces;
    };
    if (!this->Progress)
    {
      vtkSMPTools::For(0, numTiles, 1, trace);
      return;
    }
    const int perChunk = 16 * std::max(1, this->Statistics.Threads);
    const int chunks = std::max(1, std::min(100, numTiles / perChunk));
    if (!this->Progress(0.0))
    {
      this->Aborted = true;
      return;
    }
    const auto tile = [&](int k) {
      return static_cast<int>(static_cast<std::int64_t>(numTiles) * k / chunks);
    };
    for (int k = 0; k < chunks; ++k)
    {
      vtkSMPTools::For(tile(k), tile(k + 1), 1, trace);
      if (!this->Progress(static_cast<double>(k + 1) / chunks) && k + 1 < chunks)
      {
        this->Aborted = true;
        return;
      }
    }
  };

  const std::string backend = vtkSMPTools::GetBackend() ? vtkSMPTools::GetBackend() : "";
  if (backend == "Sequential")
  {
    // Debian's VTK defaults to the sequential backend; use threads here
    // without changing the process-wide setting.
    vtkSMPTools::LocalScope(vtkSMPTools::Config(this->Threads, "STDThread", false), work);
  }
  else
  {
    vtkSMPTools::LocalScope(vtkSMPTools::Config(this->Threads, backend, false), work);
  }

  if (this->Aborted)
  {
    this->Image.clear();
    this->Statistics.Seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    error = "aborted";
    return false;
  }
  std::int64_t kept = 0;
  for (unsigned char k : keep)
  {
    kept += k;
  }
  this->Statistics.Tetrahedra = numTets;
  this->Statistics.Culled = numTets - kept;
  this->Statistics.Candidates = static_cast<std::int64_t>(tileTets.size());
  this->Statistics.Segments = segments;
  this->Statistics.Pieces = pieces;
  this->Statistics.Seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

} // namespace pt
