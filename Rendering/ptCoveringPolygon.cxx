#include "ptCoveringPolygon.h"

#include <algorithm>
#include <cmath>

namespace pt
{
namespace
{
double Cross(const double o[2], const double a[2], const double b[2])
{
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Andrew's monotone chain on four points: the hull's vertices,
// counter-clockwise, collinear and repeated points dropped.
int ConvexHull(const double points[4][2], double hull[4][2])
{
  int order[4] = { 0, 1, 2, 3 };
  std::sort(order, order + 4, [&](int a, int b) {
    return points[a][0] < points[b][0] || (points[a][0] == points[b][0] && points[a][1] < points[b][1]);
  });
  int chain[8];
  int k = 0;
  for (int i = 0; i < 4; ++i) // lower hull
  {
    while (k >= 2 && Cross(points[chain[k - 2]], points[chain[k - 1]], points[order[i]]) <= 0.0)
    {
      --k;
    }
    chain[k++] = order[i];
  }
  for (int i = 2, lower = k + 1; i >= 0; --i) // upper hull
  {
    while (k >= lower && Cross(points[chain[k - 2]], points[chain[k - 1]], points[order[i]]) <= 0.0)
    {
      --k;
    }
    chain[k++] = order[i];
  }
  const int n = std::max(k - 1, 1); // the last point repeats the first
  for (int i = 0; i < n && i < 4; ++i)
  {
    hull[i][0] = points[chain[i]][0];
    hull[i][1] = points[chain[i]][1];
  }
  return std::min(n, 4);
}
} // namespace

int CoveringPolygon(const double points[4][2], double margin, double out[4][2], double mitreLimit)
{
  double hull[4][2];
  const int n = ConvexHull(points, hull);
  double area = 0.0;
  for (int i = 0; i < n; ++i)
  {
    area += Cross(hull[0], hull[i], hull[(i + 1) % n]);
  }
  // The farthest pair, by squared distance: std::hypot, exact to the last
  // bit, cost 6% of the exact method's frame (perf, fertility at 512x512),
  // and these are pixel coordinates far from overflow.
  double extent2 = 0.0;
  int a = 0, b = 0;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i + 1; j < 4; ++j)
    {
      const double dx = points[j][0] - points[i][0], dy = points[j][1] - points[i][1];
      const double d2 = dx * dx + dy * dy;
      if (d2 > extent2)
      {
        extent2 = d2;
        a = i;
        b = j;
      }
    }
  }
  const double extent = std::sqrt(extent2);
  // No area to speak of: the hull is a segment (or a point); grow its rectangle.
  if (n < 3 || area <= 1e-12 * extent * extent || area <= 1e-24)
  {
    double u[2] = { 1.0, 0.0 };
    if (extent > 0.0)
    {
      u[0] = (points[b][0] - points[a][0]) / extent;
      u[1] = (points[b][1] - points[a][1]) / extent;
    }
    const double v[2] = { -u[1], u[0] };
    // Extents of all four points along u and v around points[a].
    double lo[2] = { 0.0, 0.0 }, hi[2] = { 0.0, 0.0 };
    for (int i = 0; i < 4; ++i)
    {
      const double d[2] = { points[i][0] - points[a][0], points[i][1] - points[a][1] };
      const double su = d[0] * u[0] + d[1] * u[1];
      const double sv = d[0] * v[0] + d[1] * v[1];
      lo[0] = std::min(lo[0], su);
      hi[0] = std::max(hi[0], su);
      lo[1] = std::min(lo[1], sv);
      hi[1] = std::max(hi[1], sv);
    }
    const double corner[4][2] = { { lo[0] - margin, lo[1] - margin },
      { hi[0] + margin, lo[1] - margin }, { hi[0] + margin, hi[1] + margin },
      { lo[0] - margin, hi[1] + margin } };
    for (int i = 0; i < 4; ++i)
    {
      out[i][0] = points[a][0] + corner[i][0] * u[0] + corner[i][1] * v[0];
      out[i][1] = points[a][1] + corner[i][0] * u[1] + corner[i][1] * v[1];
    }
    return 4;
  }
  // Outward unit normals of the edges (counter-clockwise hull: to the right).
  double normal[4][2];
  for (int i = 0; i < n; ++i)
  {
    const double* p = hull[i];
    const double* q = hull[(i + 1) % n];
    const double len = std::sqrt((q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]));
    normal[i][0] = (q[1] - p[1]) / len;
    normal[i][1] = -(q[0] - p[0]) / len;
  }
  // Each vertex moves by the mitre m, m . n_in = m . n_out = margin, along
  // the bisector of its two edges; shortened at sharp corners (a vertex
  // moved outward along its bisector keeps the old polygon inside).
  for (int i = 0; i < n; ++i)
  {
    const double* n0 = normal[(i + n - 1) % n];
    const double* n1 = normal[i];
    const double c = n0[0] * n1[0] + n0[1] * n1[1];
    double m[2] = { n0[0] + n1[0], n0[1] + n1[1] };
    const double len = std::sqrt(m[0] * m[0] + m[1] * m[1]);
    if (len <= 0.0)
    {
      out[i][0] = hull[i][0];
      out[i][1] = hull[i][1];
      continue;
    }
    double scale = margin / std::max(1.0 + c, 1e-300);
    if (len * scale > mitreLimit * margin || !std::isfinite(scale))
    {
      scale = mitreLimit * margin / len;
    }
    out[i][0] = hull[i][0] + scale * m[0];
    out[i][1] = hull[i][1] + scale * m[1];
  }
  return n;
}

bool CoveringTriangle(const double quad[4][2], double out[3][2])
{
  int best = -1;
  double bestArea = 0.0, bestT = 0.0;
  for (int a = 0; a < 4; ++a)
  {
    const double* A = quad[a];
    const double* B = quad[(a + 1) % 4];
    const double* C = quad[(a + 2) % 4];
    const double* D = quad[(a + 3) % 4];
    const double e1[2] = { B[0] - A[0], B[1] - A[1] };
    const double e2[2] = { D[0] - A[0], D[1] - A[1] };
    const double c[2] = { C[0] - A[0], C[1] - A[1] };
    const double det = e1[0] * e2[1] - e1[1] * e2[0]; // twice the area of A, B, D
    if (!(det > 0.0))
    {
      continue; // a corner of no area (or not counter-clockwise)
    }
    const double u = (c[0] * e2[1] - c[1] * e2[0]) / det;
    const double v = (e1[0] * c[1] - e1[1] * c[0]) / det;
    const double t = u + v;
    const double area = t * t * det; // twice the triangle's
    if (u >= 0.0 && v >= 0.0 && t >= 1.0 && std::isfinite(area) && (best < 0 || area < bestArea))
    {
      best = a;
      bestArea = area;
      bestT = t;
    }
  }
  if (best < 0)
  {
    return false;
  }
  const double* A = quad[best];
  const double* B = quad[(best + 1) % 4];
  const double* D = quad[(best + 3) % 4];
  for (int k = 0; k < 2; ++k)
  {
    out[0][k] = A[k];
    out[1][k] = A[k] + bestT * (B[k] - A[k]);
    out[2][k] = A[k] + bestT * (D[k] - A[k]);
  }
  return true;
}

bool InsideConvexPolygon(const double polygon[][2], int n, const double p[2])
{
  for (int i = 0; i < n; ++i)
  {
    if (Cross(polygon[i], polygon[(i + 1) % n], p) < 0.0)
    {
      return false;
    }
  }
  return true;
}

} // namespace pt
