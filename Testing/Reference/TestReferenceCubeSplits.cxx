// Test 2: a cube split into 5 and into 6 tetrahedra, with a linear field
// f = ax + by + cz + d at the vertices, gives the same image (the field is
// then linear in the whole cube, whatever the split). Views include rays
// lying exactly in shared face planes and along the edge shared by all six
// tetrahedra of the 6-split (the robustness rules of the intersection), and
// the same for a conforming 2 x 2 x 2 grid of cubes (checkerboard 5-split
// against 6-split), whose centre row of rays also goes against an
// independent RK4 integral.
#include "ptReferenceTestHelpers.h"

#include <cstdio>

namespace
{
double Field(const reftest::Vec& p)
{
  return 0.3 * p[0] + 0.2 * p[1] - 0.25 * p[2] + 0.5; // in [-0.25, 1.25] on [-1, 1]^3
}

reftest::PiecewiseTF MakeTF(bool linearTau)
{
  reftest::PiecewiseTF tf;
  tf.CS = { 0.0, 0.3, 0.55, 0.8, 1.0 };
  tf.CV = { { 0.1, 0.2, 0.9 }, { 0.2, 0.9, 0.3 }, { 0.95, 0.9, 0.1 }, { 0.9, 0.2, 0.1 },
    { 1.0, 1.0, 1.0 } };
  tf.OS = { 0.1, 0.4, 0.6, 0.9 };
  tf.OV = { 0.0, 0.5, 0.2, 0.8 };
  tf.D = 0.6;
  tf.LinearTau = linearTau;
  return tf;
}

struct View
{
  const char* Name;
  double Position[3];
  double FocalPoint[3];
  double Up[3];
  bool Parallel;
};

const View Views[] = {
  { "oblique perspective", { 2.6, -3.1, 2.2 }, { 0.05, -0.02, 0.0 }, { 0, 0, 1 }, false },
  { "axis perspective", { 0, 0, 4.0 }, { 0, 0, 0 }, { 0, 1, 0 }, false },
  { "axis parallel", { 0, 0, 4.0 }, { 0, 0, 0 }, { 0, 1, 0 }, true },
  { "diagonal perspective", { 3.0, 3.0, 3.0 }, { 0, 0, 0 }, { 0, 0, 1 }, false },
  { "diagonal parallel", { -3.0, -3.0, -3.0 }, { 0, 0, 0 }, { 0, 0, 1 }, true },
};

pt::Camera Camera(const View& v)
{
  pt::Camera c;
  for (int i = 0; i < 3; ++i)
  {
    c.Position[i] = v.Position[i];
    c.FocalPoint[i] = v.FocalPoint[i];
    c.ViewUp[i] = v.Up[i];
  }
  c.ViewAngle = 45.0;
  c.ParallelProjection = v.Parallel;
  c.ParallelScale = 1.5625; // with 25 pixels: centres at multiples of 0.125
  c.ClippingRange[0] = 0.5;
  c.ClippingRange[1] = 12.0;
  return c;
}

std::vector<double> Render(const pt::ReferenceMesh& mesh, const reftest::PiecewiseTF& tf,
  const pt::Camera& camera, int W, int H)
{
  pt::ReferenceRenderer r;
  r.SetMesh(&mesh);
  r.SetTransferFunction(tf.ToPT());
  r.SetCamera(camera);
  r.SetSize(W, H);
  r.SetBackground(0.05, 0.1, 0.15);
  REF_RENDER(r);
  return r.GetImage();
}
} // namespace

int main()
{
  const reftest::Vec lo = { -1, -1, -1 }, hi = { 1, 1, 1 };
  // One cube, 5 and 6 tetrahedra, built by hand.
  pt::ReferenceMesh cube5, cube6;
  reftest::AddCubePoints(cube5, lo, hi, Field);
  reftest::AddCubePoints(cube6, lo, hi, Field);
  const std::int64_t ids[8] = { 0, 1, 2, 3, 4, 5, 6, 7 };
  reftest::AddCube5(cube5, ids, false);
  reftest::AddCube6(cube6, ids);
  // Both splits fill the cube: volumes add up to 8.
  for (const pt::ReferenceMesh* m : { &cube5, &cube6 })
  {
    double volume = 0.0;
    for (const auto& t : m->Tetrahedra)
    {
      const auto a = reftest::Sub(m->Points[t[1]], m->Points[t[0]]);
      const auto b = reftest::Sub(m->Points[t[2]], m->Points[t[0]]);
      const auto c = reftest::Sub(m->Points[t[3]], m->Points[t[0]]);
      volume += std::fabs(reftest::DotV(a, reftest::CrossV(b, c))) / 6.0;
    }
    PT_NEAR(volume, 8.0, 1e-12);
  }
  const pt::ReferenceMesh grid5 = reftest::GridMesh(2, 2, 2, lo, hi, 5, Field);
  const pt::ReferenceMesh grid6 = reftest::GridMesh(2, 2, 2, lo, hi, 6, Field);

  const int W = 25, H = 25;
  for (bool linearTau : { false, true })
  {
    const reftest::PiecewiseTF tf = MakeTF(linearTau);
    for (const View& v : Views)
    {
      const pt::Camera cam = Camera(v);
      const auto a = Render(cube5, tf, cam, W, H);
      const auto b = Render(cube6, tf, cam, W, H);
      const auto c = Render(grid5, tf, cam, W, H);
      const auto d = Render(grid6, tf, cam, W, H);
      double maxAlpha = 0.0;
      for (std::size_t i = 3; i < a.size(); i += 4)
      {
        maxAlpha = std::max(maxAlpha, a[i]);
      }
      const double d56 = reftest::MaxDiff(a, b);
      const double dGrid = reftest::MaxDiff(c, d);
      const double dCubeGrid = reftest::MaxDiff(a, d);
      std::printf("%-11s %-21s max alpha %.3f | 5 vs 6 tets: %.3g | grid 5 vs 6: %.3g | cube vs "
                  "grid: %.3g\n",
        linearTau ? "linear-tau" : "vtk", v.Name, maxAlpha, d56, dGrid, dCubeGrid);
      PT_CHECK(maxAlpha > 0.3);
      PT_CHECK(d56 < 1e-6);
      PT_CHECK(dGrid < 1e-6);
      PT_CHECK(dCubeGrid < 1e-6);
    }

    // The centre row under the axis-aligned parallel view (its rays lie in
    // the grid's plane y = 0; the centre one on the edge x = y = 0) against
    // an independent RK4 integral of s(z) along z from 1 to -1.
    const pt::Camera cam = Camera(Views[2]);
    pt::ReferenceRenderer r;
    r.SetMesh(&grid6);
    r.SetTransferFunction(tf.ToPT());
    r.SetCamera(cam);
    r.SetSize(W, H);
    r.SetBackground(0.05, 0.1, 0.15);
    REF_RENDER(r);
    double maxErr = 0.0;
    const int row = H / 2;
    for (int col = 0; col < W; ++col)
    {
      const double x = (2.0 * (col + 0.5) / W - 1.0) * cam.ParallelScale;
      if (std::fabs(x) > 1.0 - 1e-9)
      {
        continue; // outside, or on the cube's own boundary plane
      }
      double C[3] = { 0, 0, 0 }, T = 1.0;
      reftest::RK4(tf, [&](double u) { return Field({ x, 0.0, 1.0 - u }); }, 2.0, 20000, C, T);
      const double expected[4] = { C[0] + T * 0.05, C[1] + T * 0.1, C[2] + T * 0.15, 1.0 - T };
      const double* px = r.GetPixel(col, row);
      for (int k = 0; k < 4; ++k)
      {
        maxErr = std::max(maxErr, std::fabs(px[k] - expected[k]));
      }
    }
    std::printf("%-11s centre row in the plane y = 0 against RK4: max abs error %.3g\n",
      linearTau ? "linear-tau" : "vtk", maxErr);
    PT_CHECK(maxErr < 1e-6);
  }
  return pttest::Finish("TestReferenceCubeSplits");
}
