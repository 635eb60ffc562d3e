// The smoothed per-point gradient (ptPointGradients.h): a linear field gives
// every point exactly its gradient; a point of one cell gets that cell's;
// the volume weighting of two cells; flat cells weigh nothing; the
// barycentric interpolation inside a cell.
#include "ptPointGradients.h"
#include "ptTestUtilities.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace
{
// The points of a cube [0,1]^3 cut into 6 tetrahedra (Kuhn), and a ninth
// point at the centre shared by nothing.
const double Cube[9][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 }, { 0, 0, 1 },
  { 1, 0, 1 }, { 0, 1, 1 }, { 1, 1, 1 }, { 0.5, 0.5, 0.5 } };
const std::int64_t Kuhn[6][4] = { { 0, 1, 3, 7 }, { 0, 1, 5, 7 }, { 0, 2, 3, 7 }, { 0, 2, 6, 7 },
  { 0, 4, 5, 7 }, { 0, 4, 6, 7 } };

void Add(pt::PointGradientAccumulator& acc, const std::int64_t ids[4], const double (*pts)[3],
  const std::vector<double>& s)
{
  double p[4][3], sv[4];
  for (int v = 0; v < 4; ++v)
  {
    for (int k = 0; k < 3; ++k)
    {
      p[v][k] = pts[ids[v]][k];
    }
    sv[v] = s[static_cast<std::size_t>(ids[v])];
  }
  acc.AddCell(ids, p, sv);
}
}

int main()
{
  // A linear field: every point of a cell gets exactly its gradient.
  {
    const double a[3] = { 0.25, -2.0, 3.5 };
    std::vector<double> s(9);
    for (int i = 0; i < 9; ++i)
    {
      s[i] = 1.0 + a[0] * Cube[i][0] + a[1] * Cube[i][1] + a[2] * Cube[i][2];
    }
    pt::PointGradientAccumulator acc;
    acc.Reset(9);
    for (const auto& tet : Kuhn)
    {
      Add(acc, tet, Cube, s);
    }
    std::vector<double> g;
    acc.Finish(g);
    PT_CHECK(g.size() == 27);
    for (int i = 0; i < 8; ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        PT_NEAR(g[3 * i + k], a[k], 1e-14);
      }
    }
    // The centre belongs to no cell: zero.
    PT_NEAR(g[24], 0.0, 0.0);
    PT_NEAR(g[25], 0.0, 0.0);
    PT_NEAR(g[26], 0.0, 0.0);
  }

  // Two cells sharing a face, fields of different gradients: a point of one
  // cell only gets that cell's; the shared points the volume-weighted mean.
  {
    // Cell A: (0,0,0) (1,0,0) (0,1,0) (0,0,1), volume 1/6; cell B: the
    // shared face (points 1, 2, 3) and (1,1,2), on the other side.
    const double pts[5][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 1, 2 } };
    // Scalars: A's gradient from 0 -> (1, 2, 3) at points 1..3; B takes
    // the shared face's scalars and 10 at point 4.
    const std::vector<double> s = { 0.0, 1.0, 2.0, 3.0, 10.0 };
    const std::int64_t a[4] = { 0, 1, 2, 3 };
    const std::int64_t b[4] = { 1, 2, 3, 4 };
    pt::PointGradientAccumulator acc;
    acc.Reset(5);
    Add(acc, a, pts, s);
    Add(acc, b, pts, s);
    std::vector<double> g;
    acc.Finish(g);
    // Point 0: cell A's gradient (1, 2, 3).
    PT_NEAR(g[0], 1.0, 1e-14);
    PT_NEAR(g[1], 2.0, 1e-14);
    PT_NEAR(g[2], 3.0, 1e-14);
    // Cell B's gradient, from point 1: gB.(-1,1,0) = 1, gB.(-1,0,1) = 2,
    // gB.(0,1,2) = 9, so gB = (t, 1 + t, 2 + t) with 3 t + 5 = 9.
    const double gB[3] = { 4.0 / 3.0, 7.0 / 3.0, 10.0 / 3.0 };
    PT_NEAR(g[12], gB[0], 1e-13);
    PT_NEAR(g[13], gB[1], 1e-13);
    PT_NEAR(g[14], gB[2], 1e-13);
    // Volumes: A 1/6; B |(-1,1,0) . ((-1,0,1) x (0,1,2))| / 6 =
    // |(-1,1,0) . (-1,2,-1)| / 6 = 3/6. Shared points: (gA + 3 gB) / 4.
    const double gA[3] = { 1.0, 2.0, 3.0 };
    for (int p = 1; p <= 3; ++p)
    {
      for (int k = 0; k < 3; ++k)
      {
        PT_NEAR(g[3 * p + k], (gA[k] + 3.0 * gB[k]) / 4.0, 1e-13);
      }
    }
  }

  // A flat cell weighs nothing: a point of flat cells only is zero, and a
  // point shared with a cell of volume keeps that cell's gradient.
  {
    const double pts[5][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 1, 0 } };
    const std::vector<double> s = { 0.0, 1.0, 2.0, 3.0, 7.0 };
    const std::int64_t good[4] = { 0, 1, 2, 3 };
    const std::int64_t flat[4] = { 0, 1, 2, 4 }; // four points in z = 0
    pt::PointGradientAccumulator acc;
    acc.Reset(5);
    Add(acc, good, pts, s);
    Add(acc, flat, pts, s);
    std::vector<double> g;
    acc.Finish(g);
    PT_NEAR(g[0], 1.0, 1e-14);
    PT_NEAR(g[4], 2.0, 1e-14);
    PT_NEAR(g[12], 0.0, 0.0);
    PT_NEAR(g[13], 0.0, 0.0);
    PT_NEAR(g[14], 0.0, 0.0);
    for (double v : g)
    {
      PT_CHECK(std::isfinite(v));
    }
  }

  // Barycentric interpolation: at a vertex its point's gradient, at the
  // centroid the mean.
  {
    const double g0[3] = { 1, 0, 0 }, g1[3] = { 0, 1, 0 }, g2[3] = { 0, 0, 1 },
                 g3[3] = { 1, 1, 1 };
    const double* g[4] = { g0, g1, g2, g3 };
    const double vertex[4] = { 0, 0, 1, 0 };
    const double centroid[4] = { 0.25, 0.25, 0.25, 0.25 };
    double out[3];
    pt::InterpolateGradient(vertex, g, out);
    PT_NEAR(out[0], 0.0, 0.0);
    PT_NEAR(out[2], 1.0, 0.0);
    pt::InterpolateGradient(centroid, g, out);
    PT_NEAR(out[0], 0.5, 1e-15);
    PT_NEAR(out[1], 0.5, 1e-15);
    PT_NEAR(out[2], 0.5, 1e-15);
  }
  // Barycentric coordinates: a vertex, the centroid, a point outside;
  // ComputePointGradients on flat arrays is the accumulator's.
  {
    const double p[4][3] = { { 1, 0, 0 }, { 3, 0, 0 }, { 1, 2, 0 }, { 1, 0, 4 } };
    double lambda[4];
    const double vertex[3] = { 1, 2, 0 };
    PT_CHECK(pt::BarycentricCoordinates(p, vertex, lambda));
    PT_NEAR(lambda[2], 1.0, 1e-15);
    PT_NEAR(lambda[0], 0.0, 1e-15);
    const double centroid[3] = { 1.5, 0.5, 1.0 };
    PT_CHECK(pt::BarycentricCoordinates(p, centroid, lambda));
    for (int k = 0; k < 4; ++k)
    {
      PT_NEAR(lambda[k], 0.25, 1e-15);
    }
    const double outside[3] = { 5, 0, 0 }; // p1 + (p1 - p0)
    PT_CHECK(pt::BarycentricCoordinates(p, outside, lambda));
    PT_NEAR(lambda[0], -1.0, 1e-15);
    PT_NEAR(lambda[1], 2.0, 1e-15);
    const double flat[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 } };
    PT_CHECK(!pt::BarycentricCoordinates(flat, outside, lambda));
    PT_NEAR(lambda[3], 0.25, 0.0);

    const double points[5][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 1, 2 } };
    const long long cells[8] = { 0, 1, 2, 3, 1, 2, 3, 4 };
    const double s[5] = { 0.0, 1.0, 2.0, 3.0, 10.0 };
    std::vector<double> g;
    // (s - 1) * 2: every gradient doubled.
    pt::ComputePointGradients(&points[0][0], 5, cells, 2, s, 1.0, 2.0, g);
    PT_CHECK(g.size() == 15);
    PT_NEAR(g[0], 2.0, 1e-14);
    PT_NEAR(g[14], 20.0 / 3.0, 1e-13);
  }
  return pttest::Finish("TestPointGradients");
}
