// Marching tetrahedra (ptMarchingTetrahedron.h, the paper's section 4):
//  - every sign pattern of four vertices about v (16, and v at a vertex's
//    scalar): no polygon when all are on one side, a triangle for 1 + 3, a
//    quadrilateral for 2 + 2; each point on its edge, between an above and
//    a below vertex, where the linear scalar is v; the polygon planar,
//    consecutive points on a common face, the quadrilateral convex;
//  - a unit cube in six tetrahedra with s = x + 2 y + 3 z: the polygons of
//    a level set tile the plane's section of the cube, their areas summing
//    to it (computed independently by clipping the plane to the cube);
//  - NaN scalars: nothing.
#include "ptTestUtilities.h"

#include "ptMarchingTetrahedron.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace
{
using Vec = std::array<double, 3>;

Vec Sub(const double* a, const double* b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
Vec Cross(const Vec& a, const Vec& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
double Dot(const Vec& a, const Vec& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double Norm(const Vec& a)
{
  return std::sqrt(Dot(a, a));
}

// The area of a planar polygon in cyclic order.
double Area(const double pts[][3], int n)
{
  Vec sum = { 0, 0, 0 };
  for (int i = 1; i + 1 < n; ++i)
  {
    const Vec c = Cross(Sub(pts[i], pts[0]), Sub(pts[i + 1], pts[0]));
    for (int k = 0; k < 3; ++k)
    {
      sum[k] += c[k];
    }
  }
  return 0.5 * Norm(sum);
}

void Patterns()
{
  const double p[4][3] = { { 0.1, 0.0, 0.2 }, { 1.3, 0.2, -0.1 }, { 0.2, 1.1, 0.3 },
    { 0.4, 0.3, 1.2 } };
  const double v = 0.5;
  int checked = 0;
  for (int mask = 0; mask < 16; ++mask)
  {
    for (bool onVertex : { false, true })
    {
      double s[4];
      int na = 0;
      for (int k = 0; k < 4; ++k)
      {
        const bool above = (mask >> k) & 1;
        na += above;
        s[k] = above ? 0.9 + 0.3 * k : 0.1 - 0.05 * k;
      }
      if (onVertex)
      {
        // An above vertex exactly at v is still above.
        for (int k = 0; k < 4; ++k)
        {
          if ((mask >> k) & 1)
          {
            s[k] = v;
            break;
          }
        }
      }
      double out[4][3];
      int edges[4][2];
      const int n = pt::MarchingTetrahedron(p, s, v, out, edges);
      const int want = (na == 0 || na == 4) ? 0 : (na == 2 ? 4 : 3);
      PT_CHECK(n == want);
      for (int i = 0; i < n; ++i)
      {
        const int a = edges[i][0], b = edges[i][1];
        PT_CHECK(s[a] >= v && s[b] < v);
        // On the edge, where the scalar is v.
        const Vec ab = Sub(p[a], p[b]);
        const Vec bq = Sub(out[i], p[b]);
        const double t = Dot(bq, ab) / Dot(ab, ab);
        PT_CHECK(Norm(Cross(ab, bq)) < 1e-12);
        PT_NEAR(s[b] + t * (s[a] - s[b]), v, 1e-12);
        // Consecutive points share a face: their edges leave out a common vertex.
        const int j = (i + 1) % n;
        bool used[4] = { false, false, false, false };
        for (int e : { edges[i][0], edges[i][1], edges[j][0], edges[j][1] })
        {
          used[e] = true;
        }
        PT_CHECK(!(used[0] && used[1] && used[2] && used[3]));
      }
      if (n == 4 && !onVertex) // (with a vertex at v, two of its points are that vertex)
      {
        // Planar and convex: the two diagonals' triangles have normals alike.
        const Vec n012 = Cross(Sub(out[1], out[0]), Sub(out[2], out[0]));
        const Vec n023 = Cross(Sub(out[2], out[0]), Sub(out[3], out[0]));
        const Vec n123 = Cross(Sub(out[2], out[1]), Sub(out[3], out[1]));
        PT_CHECK(Dot(n012, n023) > 0.0 && Dot(n012, n123) > 0.0);
        PT_CHECK(std::fabs(Dot(Sub(out[3], out[0]), n012)) < 1e-12 * Norm(n012));
      }
      ++checked;
    }
  }
  PT_CHECK(checked == 32);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double sn[4] = { nan, 0.0, 1.0, 1.0 };
  double out[4][3];
  PT_CHECK(pt::MarchingTetrahedron(p, sn, v, out) == 0);
}

// The section of the unit cube by the plane n . x = c: the polygon of the
// cube's edge crossings, in order around the plane's normal.
double CubeSection(const Vec& n, double c)
{
  std::vector<Vec> pts;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int i = 0; i < 4; ++i)
    {
      Vec a = { 0, 0, 0 };
      a[(axis + 1) % 3] = i & 1;
      a[(axis + 2) % 3] = (i >> 1) & 1;
      Vec b = a;
      b[axis] = 1.0;
      const double fa = Dot(n, a) - c, fb = Dot(n, b) - c;
      if ((fa < 0) != (fb < 0))
      {
        const double t = fa / (fa - fb);
        pts.push_back({ a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]) });
      }
    }
  }
  Vec centre = { 0, 0, 0 };
  for (const Vec& q : pts)
  {
    for (int k = 0; k < 3; ++k)
    {
      centre[k] += q[k] / pts.size();
    }
  }
  const Vec u = Cross(n, std::fabs(n[0]) < 0.9 ? Vec{ 1, 0, 0 } : Vec{ 0, 1, 0 });
  const Vec w = Cross(n, u);
  std::sort(pts.begin(), pts.end(), [&](const Vec& a, const Vec& b) {
    const Vec da = Sub(a.data(), centre.data()), db = Sub(b.data(), centre.data());
    return std::atan2(Dot(da, w), Dot(da, u)) < std::atan2(Dot(db, w), Dot(db, u));
  });
  std::vector<std::array<double, 3>> poly(pts.begin(), pts.end());
  return Area(reinterpret_cast<const double(*)[3]>(poly.data()), static_cast<int>(poly.size()));
}

void Cube()
{
  // The cube [0, 1]^3 in six tetrahedra around the diagonal 0-6.
  const double corner[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
    { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
  const int tets[6][4] = { { 0, 1, 2, 6 }, { 0, 2, 3, 6 }, { 0, 3, 7, 6 }, { 0, 7, 4, 6 },
    { 0, 4, 5, 6 }, { 0, 5, 1, 6 } };
  const Vec n = { 1, 2, 3 };
  for (double v : { 0.3, 1.0, 2.5, 3.0, 5.9 })
  {
    double area = 0.0;
    int polygons = 0;
    for (const auto& t : tets)
    {
      double p[4][3], s[4];
      for (int k = 0; k < 4; ++k)
      {
        std::copy(corner[t[k]], corner[t[k]] + 3, p[k]);
        s[k] = Dot(n, { p[k][0], p[k][1], p[k][2] });
      }
      double out[4][3];
      const int m = pt::MarchingTetrahedron(p, s, v, out);
      polygons += m > 0;
      area += m > 0 ? Area(out, m) : 0.0;
    }
    const double want = CubeSection(n, v);
    std::printf("cube, s = x + 2y + 3z = %g: %d polygons, area %.12f (section %.12f)\n", v,
      polygons, area, want);
    PT_CHECK(polygons > 0);
    PT_NEAR(area, want, 1e-12);
  }
}
} // namespace

int main()
{
  Patterns();
  Cube();
  return pttest::Finish("TestMarchingTetrahedron");
}
