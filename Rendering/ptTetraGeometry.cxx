#include "ptTetraGeometry.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace pt
{
namespace
{
/// Heights below this many float steps of the cell's size are flat.
constexpr double FlatTolerance = 8.0 * FLT_EPSILON;
} // namespace

bool ComputeTetraGeometry(const double p[4][3], const double s[4], TetraGeometry& out)
{
  // Edge vectors from vertex 0 and the volume (times 6).
  double e[3][3];
  for (int i = 0; i < 3; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      e[i][k] = p[i + 1][k] - p[0][k];
    }
  }
  const double c12[3] = { e[1][1] * e[2][2] - e[1][2] * e[2][1], e[1][2] * e[2][0] - e[1][0] * e[2][2],
    e[1][0] * e[2][1] - e[1][1] * e[2][0] };
  const double det = e[0][0] * c12[0] + e[0][1] * c12[1] + e[0][2] * c12[2];
  if (det == 0.0 || !std::isfinite(det))
  {
    return false;
  }

  // The cell's size: its vertices' largest coordinate (p is relative to a
  // nearby origin, the cell's centroid in the mapper) or edge.
  double scale = 0.0;
  for (int v = 0; v < 4; ++v)
  {
    for (int k = 0; k < 3; ++k)
    {
      scale = std::max(scale, std::fabs(p[v][k]));
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      scale = std::max(scale, std::fabs(e[i][k]));
    }
  }

  for (int f = 0; f < 4; ++f)
  {
    const double* a = p[TetraFaceVertices[f][0]];
    const double* b = p[TetraFaceVertices[f][1]];
    const double* c = p[TetraFaceVertices[f][2]];
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] };
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len == 0.0)
    {
      return false;
    }
    n[0] /= len;
    n[1] /= len;
    n[2] /= len;
    double w = -(n[0] * a[0] + n[1] * a[1] + n[2] * a[2]);
    // Outward: the opposite vertex must be on the negative side.
    const double* opposite = p[f];
    if (n[0] * opposite[0] + n[1] * opposite[1] + n[2] * opposite[2] + w > 0.0)
    {
      n[0] = -n[0];
      n[1] = -n[1];
      n[2] = -n[2];
      w = -w;
    }
    // A vertex within a few float steps of its opposite face: the planes,
    // rounded to float, cannot tell the cell's sides apart (a nearly flat
    // cell's faces can all end up facing one way, the cell unbounded along
    // the ray). Its volume is beyond single precision: flat.
    if (-(n[0] * opposite[0] + n[1] * opposite[1] + n[2] * opposite[2] + w) <=
      FlatTolerance * scale)
    {
      return false;
    }
    out.Planes[f][0] = static_cast<float>(n[0]);
    out.Planes[f][1] = static_cast<float>(n[1]);
    out.Planes[f][2] = static_cast<float>(n[2]);
    out.Planes[f][3] = static_cast<float>(w);
  }

  // Gradient: solve E g = (s1 - s0, s2 - s0, s3 - s0) by Cramer's rule.
  const double ds[3] = { s[1] - s[0], s[2] - s[0], s[3] - s[0] };
  // Inverse of E (rows e0, e1, e2) = adjugate / det; columns of the inverse
  // are the cross products e1 x e2, e2 x e0, e0 x e1.
  const double c20[3] = { e[2][1] * e[0][2] - e[2][2] * e[0][1], e[2][2] * e[0][0] - e[2][0] * e[0][2],
    e[2][0] * e[0][1] - e[2][1] * e[0][0] };
  const double c01[3] = { e[0][1] * e[1][2] - e[0][2] * e[1][1], e[0][2] * e[1][0] - e[0][0] * e[1][2],
    e[0][0] * e[1][1] - e[0][1] * e[1][0] };
  double g[3];
  for (int k = 0; k < 3; ++k)
  {
    g[k] = (c12[k] * ds[0] + c20[k] * ds[1] + c01[k] * ds[2]) / det;
  }
  out.Gradient[0] = static_cast<float>(g[0]);
  out.Gradient[1] = static_cast<float>(g[1]);
  out.Gradient[2] = static_cast<float>(g[2]);
  out.Gradient[3] = static_cast<float>(s[0] - (g[0] * p[0][0] + g[1] * p[0][1] + g[2] * p[0][2]));
  return true;
}

} // namespace pt
