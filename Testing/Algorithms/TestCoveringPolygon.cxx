// The exact method's covering polygon: the projected hull of a tetrahedron
// grown by a margin. It must contain the hull and every point within the
// margin of it (where corners are not sharper than the mitre limit), stay
// within the mitre limit of it, and be convex and counter-clockwise, also
// for hulls of no area.
#include "ptCoveringPolygon.h"
#include "ptTestUtilities.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace
{
double Cross(const double o[2], const double a[2], const double b[2])
{
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

double SegmentDistance(const double p[2], const double a[2], const double b[2])
{
  const double d[2] = { b[0] - a[0], b[1] - a[1] };
  const double len2 = d[0] * d[0] + d[1] * d[1];
  double t = len2 > 0 ? ((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / len2 : 0.0;
  t = std::min(1.0, std::max(0.0, t));
  return std::hypot(p[0] - a[0] - t * d[0], p[1] - a[1] - t * d[1]);
}

// Distance from p to the convex hull of the four points, from first
// principles: the hull is the union of the four triangles of three points.
double HullDistance(const double pts[4][2], const double p[2])
{
  static const int tri[4][3] = { { 0, 1, 2 }, { 0, 1, 3 }, { 0, 2, 3 }, { 1, 2, 3 } };
  double best = 1e300;
  for (const auto& t : tri)
  {
    const double* a = pts[t[0]];
    const double* b = pts[t[1]];
    const double* c = pts[t[2]];
    const double s0 = Cross(a, b, p), s1 = Cross(b, c, p), s2 = Cross(c, a, p);
    const bool inside = (s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0);
    if (inside && std::fabs(Cross(a, b, c)) > 0)
    {
      return 0.0;
    }
    best = std::min({ best, SegmentDistance(p, a, b), SegmentDistance(p, b, c),
      SegmentDistance(p, c, a) });
  }
  return best;
}

// The smallest interior angle of the hull's corners (radians), pi for a hull of no area.
double SharpestCorner(const double pts[4][2])
{
  double hull[4][2];
  const int n = pt::CoveringPolygon(pts, 0.0, hull, 1.0);
  double sharpest = M_PI;
  for (int i = 0; i < n; ++i)
  {
    const double* prev = hull[(i + n - 1) % n];
    const double* q = hull[i];
    const double* next = hull[(i + 1) % n];
    const double u[2] = { prev[0] - q[0], prev[1] - q[1] };
    const double v[2] = { next[0] - q[0], next[1] - q[1] };
    const double nu = std::hypot(u[0], u[1]), nv = std::hypot(v[0], v[1]);
    if (nu > 0 && nv > 0)
    {
      sharpest = std::min(sharpest, std::acos(std::max(-1.0, std::min(1.0,
        (u[0] * v[0] + u[1] * v[1]) / (nu * nv)))));
    }
  }
  return sharpest;
}

void CheckPolygon(const double pts[4][2], double margin, std::mt19937& rng, int line)
{
  const double mitre = 16.0;
  double out[4][2];
  const int n = pt::CoveringPolygon(pts, margin, out, mitre);
  pttest::Check(n == 3 || n == 4, "3 or 4 vertices", line);
  for (int i = 0; i < n; ++i)
  {
    pttest::Check(Cross(out[i], out[(i + 1) % n], out[(i + 2) % n]) > 0, "convex, counter-clockwise",
      line);
    pttest::Check(HullDistance(pts, out[i]) <= mitre * margin * (1 + 1e-9) + 1e-12,
      "within the mitre limit of the hull", line);
  }
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const bool wellShaped = SharpestCorner(pts) > 2.0 * std::asin(1.0 / mitre) * 1.01;
  double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
  for (int v = 0; v < 4; ++v)
  {
    for (int k = 0; k < 2; ++k)
    {
      lo[k] = std::min(lo[k], pts[v][k] - 2 * margin);
      hi[k] = std::max(hi[k], pts[v][k] + 2 * margin);
    }
  }
  int missed = 0, missedNear = 0;
  for (int s = 0; s < 2000; ++s)
  {
    // Convex combinations (inside the hull), and points scattered around it.
    double p[2];
    if (s % 2 == 0)
    {
      double w[4], sum = 0;
      for (double& x : w)
      {
        x = -std::log(1.0 - unit(rng));
        sum += x;
      }
      p[0] = p[1] = 0;
      for (int v = 0; v < 4; ++v)
      {
        p[0] += w[v] / sum * pts[v][0];
        p[1] += w[v] / sum * pts[v][1];
      }
    }
    else
    {
      p[0] = lo[0] + unit(rng) * (hi[0] - lo[0]);
      p[1] = lo[1] + unit(rng) * (hi[1] - lo[1]);
    }
    const double d = HullDistance(pts, p);
    const bool inside = pt::InsideConvexPolygon(out, n, p);
    missed += d == 0.0 && !inside;
    missedNear += wellShaped && d <= 0.999 * margin && !inside;
  }
  pttest::Check(missed == 0, "every point of the hull is covered", line);
  pttest::Check(missedNear == 0, "every point within the margin is covered", line);
}
// CoveringTriangle on a covering quadrilateral: counter-clockwise, it holds
// the quad (its vertices and random points inside it), and its area is at
// most `factor` times the quad's.
void CheckTriangle(const double quad[4][2], double factor, std::mt19937& rng, int line)
{
  double tri[3][2];
  if (!pt::CoveringTriangle(quad, tri))
  {
    pttest::Check(false, "a convex quadrilateral has a covering triangle", line);
    return;
  }
  const double triArea = 0.5 * Cross(tri[0], tri[1], tri[2]);
  const double quadArea = 0.5 * (Cross(quad[0], quad[1], quad[2]) + Cross(quad[0], quad[2], quad[3]));
  pttest::Check(triArea > 0.0, "the triangle is counter-clockwise", line);
  pttest::Check(triArea <= factor * quadArea * (1.0 + 1e-12), "the triangle is small", line);
  // Inside within rounding: each vertex's distance outside an edge is
  // below 1e-12 of the triangle's size.
  const double size = std::max(std::fabs(tri[1][0] - tri[0][0]) + std::fabs(tri[2][0] - tri[0][0]),
    std::fabs(tri[1][1] - tri[0][1]) + std::fabs(tri[2][1] - tri[0][1]));
  auto inside = [&](const double p[2]) {
    for (int i = 0; i < 3; ++i)
    {
      const double* a = tri[i];
      const double* b = tri[(i + 1) % 3];
      if (Cross(a, b, p) < -1e-12 * size * std::hypot(b[0] - a[0], b[1] - a[1]))
      {
        return false;
      }
    }
    return true;
  };
  int outside = 0;
  for (int v = 0; v < 4; ++v)
  {
    outside += !inside(quad[v]);
  }
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < 200; ++k)
  {
    // A random point of triangle 0 1 2 or 0 2 3 of the quad.
    const int t = k % 2;
    double r1 = unit(rng), r2 = unit(rng);
    if (r1 + r2 > 1.0)
    {
      r1 = 1.0 - r1;
      r2 = 1.0 - r2;
    }
    const double* a = quad[0];
    const double* b = quad[1 + t];
    const double* c = quad[2 + t];
    const double p[2] = { a[0] + r1 * (b[0] - a[0]) + r2 * (c[0] - a[0]),
      a[1] + r1 * (b[1] - a[1]) + r2 * (c[1] - a[1]) };
    outside += !inside(p);
  }
  pttest::Check(outside == 0, "the triangle holds the quadrilateral", line);
}
} // namespace

int main()
{
  std::mt19937 rng(20261214);
  const double margin = 1.0 / 32.0;

  // A triangle with a vertex inside (class 1) and a quadrilateral (class 2).
  const double class1[4][2] = { { 0, 0 }, { 10, 0 }, { 0, 10 }, { 2, 2 } };
  const double class2[4][2] = { { 0, 0 }, { 10, 0 }, { 10, 10 }, { 0, 10 } };
  double out[4][2];
  PT_CHECK(pt::CoveringPolygon(class1, margin, out) == 3);
  PT_CHECK(pt::CoveringPolygon(class2, margin, out) == 4);
  // A square's corners move diagonally by margin * sqrt(2).
  for (int i = 0; i < 4; ++i)
  {
    PT_NEAR(std::fabs(out[i][0] - 5.0), 5.0 + margin, 1e-12);
    PT_NEAR(std::fabs(out[i][1] - 5.0), 5.0 + margin, 1e-12);
  }
  CheckPolygon(class1, margin, rng, __LINE__);
  CheckPolygon(class2, margin, rng, __LINE__);

  // The case that motivated the margin: a flat cell seen face on, its fourth
  // vertex 1/1000 pixel outside the big face's outline.
  const double sliver[4][2] = { { 0, 0 }, { 40, 0 }, { 0, 30 }, { 20.0006, 15.0008 } };
  CheckPolygon(sliver, margin, rng, __LINE__);
  const double justOutside[2] = { 20.0 + 0.02 * 0.6, 15.0 + 0.02 * 0.8 };
  PT_CHECK(pt::CoveringPolygon(sliver, margin, out) >= 3 &&
    pt::InsideConvexPolygon(out, pt::CoveringPolygon(sliver, margin, out), justOutside));

  // Hulls of no area: collinear points, a repeated point, one point.
  const double collinear[4][2] = { { 0, 0 }, { 1, 1 }, { 3, 3 }, { 2, 2 } };
  const double repeated[4][2] = { { 1, 2 }, { 1, 2 }, { 5, 2 }, { 1, 6 } };
  const double point[4][2] = { { 3, 3 }, { 3, 3 }, { 3, 3 }, { 3, 3 } };
  PT_CHECK(pt::CoveringPolygon(collinear, margin, out) == 4);
  CheckPolygon(collinear, margin, rng, __LINE__);
  CheckPolygon(repeated, margin, rng, __LINE__);
  PT_CHECK(pt::CoveringPolygon(point, margin, out) == 4);
  CheckPolygon(point, margin, rng, __LINE__);

  // Random hulls, thin and sharp ones among them.
  std::uniform_real_distribution<double> coord(-50.0, 50.0);
  std::uniform_real_distribution<double> tiny(-1e-3, 1e-3);
  for (int t = 0; t < 300; ++t)
  {
    double pts[4][2];
    for (auto& p : pts)
    {
      p[0] = coord(rng);
      p[1] = coord(rng);
    }
    if (t % 3 == 1) // nearly collinear
    {
      for (int v = 2; v < 4; ++v)
      {
        const double s = coord(rng) / 50.0;
        pts[v][0] = pts[0][0] + s * (pts[1][0] - pts[0][0]) + tiny(rng);
        pts[v][1] = pts[0][1] + s * (pts[1][1] - pts[0][1]) + tiny(rng);
      }
    }
    CheckPolygon(pts, margin, rng, __LINE__);
  }
  // CoveringTriangle: a square and any parallelogram need twice their area,
  // this trapezoid 1.5 times; every covering quadrilateral of a random hull has one.
  const double square[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  const double skewed[4][2] = { { 0, 0 }, { 4, 1 }, { 5, 3 }, { 1, 2 } };
  const double trapezoid[4][2] = { { 0, 0 }, { 4, 0 }, { 3, 1 }, { 1, 1 } };
  CheckTriangle(square, 2.0, rng, __LINE__);
  CheckTriangle(skewed, 2.0, rng, __LINE__);
  CheckTriangle(trapezoid, 1.5, rng, __LINE__);
  double tri[3][2];
  const double flat[4][2] = { { 0, 0 }, { 1, 0 }, { 2, 0 }, { 3, 0 } };
  PT_CHECK(!pt::CoveringTriangle(flat, tri));
  int quads = 0;
  for (int t = 0; t < 300; ++t)
  {
    double pts[4][2];
    for (auto& p : pts)
    {
      p[0] = coord(rng);
      p[1] = coord(rng);
    }
    if (pt::CoveringPolygon(pts, margin, out) == 4)
    {
      CheckTriangle(out, 1e300, rng, __LINE__);
      ++quads;
    }
  }
  PT_CHECK(quads > 50);
  return pttest::Finish("TestCoveringPolygon");
}
