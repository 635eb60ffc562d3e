// The cull of cells that cover no pixel centre (ptPixelCentres.h): a box
// holds a centre exactly when counting the centres inside it says so, the
// margin and the target's edges included; and no cell whose projection
// contains a pixel centre is ever culled (random small cells, checked
// against every pixel centre of a small target).
#include "ptCoveringPolygon.h"
#include "ptPixelCentres.h"
#include "ptTestUtilities.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

namespace
{
// The pixel centres of a width x height target inside the box of the points grown by margin.
int CountCentresInBox(const double pts[][2], int n, int width, int height, double margin)
{
  double lo[2] = { pts[0][0], pts[0][1] }, hi[2] = { pts[0][0], pts[0][1] };
  for (int i = 1; i < n; ++i)
  {
    for (int k = 0; k < 2; ++k)
    {
      lo[k] = std::min(lo[k], pts[i][k]);
      hi[k] = std::max(hi[k], pts[i][k]);
    }
  }
  int count = 0;
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      const double x = i + 0.5, y = j + 0.5;
      count += x >= lo[0] - margin && x <= hi[0] + margin && y >= lo[1] - margin &&
        y <= hi[1] + margin;
    }
  }
  return count;
}

// The pixel centres inside the convex hull of the four points (a rasterizer's coverage).
int CountCentresInHull(const double pts[4][2], int width, int height)
{
  double hull[4][2];
  const int n = pt::CoveringPolygon(pts, 0.0, hull, 1.0);
  if (n < 3)
  {
    return 0;
  }
  int count = 0;
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      const double p[2] = { i + 0.5, j + 0.5 };
      count += pt::InsideConvexPolygon(hull, n, p);
    }
  }
  return count;
}
}

int main()
{
  using pt::BoxCoversPixelCentre;
  // Between the centres 0.5 and 1.5 in x: no centre, whatever y.
  {
    const double between[2][2] = { { 0.6, 0.2 }, { 1.4, 3.0 } };
    PT_CHECK(!BoxCoversPixelCentre(between, 2, 8, 8, 0.0));
    PT_CHECK(!BoxCoversPixelCentre(between, 2, 8, 8, 0.09));
    // The margin reaches the centre at 1.5.
    PT_CHECK(BoxCoversPixelCentre(between, 2, 8, 8, 0.1));
  }
  // A centre on the box's edge counts (the rasterizer's tie rule may light it).
  {
    const double edge[2][2] = { { 1.5, 1.5 }, { 1.9, 1.9 } };
    PT_CHECK(BoxCoversPixelCentre(edge, 2, 8, 8, 0.0));
  }
  // A point cell on a centre, and one between centres.
  {
    const double on[1][2] = { { 3.5, 2.5 } };
    const double off[1][2] = { { 3.0, 2.5 } };
    PT_CHECK(BoxCoversPixelCentre(on, 1, 8, 8, 0.0));
    PT_CHECK(!BoxCoversPixelCentre(off, 1, 8, 8, 0.0));
  }
  // The target's edges: centres run from 0.5 to size - 0.5.
  {
    const double left[2][2] = { { -5.0, 1.0 }, { 0.4, 2.0 } };
    const double right[2][2] = { { 7.6, 1.0 }, { 100.0, 2.0 } };
    const double top[2][2] = { { 1.0, 7.55 }, { 2.0, 9.0 } };
    PT_CHECK(!BoxCoversPixelCentre(left, 2, 8, 8, 0.0));
    PT_CHECK(BoxCoversPixelCentre(left, 2, 8, 8, 0.1));
    PT_CHECK(!BoxCoversPixelCentre(right, 2, 8, 8, 0.0));
    PT_CHECK(!BoxCoversPixelCentre(top, 2, 8, 8, 0.0));
    PT_CHECK(BoxCoversPixelCentre(top, 2, 8, 9, 0.0));
  }
  // Far outside the target, and around all of it.
  {
    const double huge[2][2] = { { -1e30, -1e30 }, { 1e30, 1e30 } };
    const double away[2][2] = { { 1e20, 1e20 }, { 2e20, 2e20 } };
    PT_CHECK(BoxCoversPixelCentre(huge, 2, 512, 512, 0.0));
    PT_CHECK(!BoxCoversPixelCentre(away, 2, 512, 512, 0.0));
  }
  // Not finite: never culled. An empty target: nothing to cover.
  {
    const double nan[2][2] = { { std::numeric_limits<double>::quiet_NaN(), 0.6 }, { 0.7, 0.7 } };
    const double inf[2][2] = { { 0.6, 0.6 }, { std::numeric_limits<double>::infinity(), 0.7 } };
    PT_CHECK(BoxCoversPixelCentre(nan, 2, 8, 8, 0.0));
    PT_CHECK(BoxCoversPixelCentre(inf, 2, 8, 8, 0.0));
    const double any[1][2] = { { 0.5, 0.5 } };
    PT_CHECK(!BoxCoversPixelCentre(any, 1, 0, 8, 0.0));
  }

  // Random boxes and cells on a 9 x 7 target reaching past its edges:
  // the answer is exactly whether some centre lies in the grown box, and a
  // cell whose hull contains a centre is always kept.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> where(-1.5, 10.5);
  std::uniform_real_distribution<double> size(0.0, 1.6);
  const int width = 9, height = 7;
  int mismatches = 0, culledCovering = 0, culled = 0, covering = 0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    double pts[4][2];
    const double cx = where(rng), cy = where(rng), r = size(rng);
    std::uniform_real_distribution<double> offset(-r, r);
    for (auto& p : pts)
    {
      p[0] = cx + offset(rng);
      p[1] = cy + offset(rng);
    }
    const double margin = (trial % 3) * pt::PixelCentreMargin;
    const bool covers = BoxCoversPixelCentre(pts, 4, width, height, margin);
    mismatches += covers != (CountCentresInBox(pts, 4, width, height, margin) > 0);
    const bool hullCovers = CountCentresInHull(pts, width, height) > 0;
    culledCovering += hullCovers && !covers;
    culled += !covers;
    covering += hullCovers;
  }
  PT_CHECK(mismatches == 0);
  PT_CHECK(culledCovering == 0);
  // The trials exercise both outcomes.
  PT_CHECK(culled > 1000);
  PT_CHECK(covering > 1000);
  std::printf("culled %d of 20000 random cells, %d covering a centre\n", culled, covering);
  return pttest::Finish("TestPixelCentres");
}
