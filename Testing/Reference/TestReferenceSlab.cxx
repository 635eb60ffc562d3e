// Test 3: a slab [-1, 1] x [-1, 1] x [0, 1] made of tetrahedra, with a field
// linear along the view direction (z) and a piecewise-linear transfer
// function with several control points inside the scalar range (and the
// clamped ends beyond it), against an independent integral: RK4 on
// dC = T tau c du, dT = -T tau du with 1e5 steps and its own transfer
// function code. Both opacity models; parallel projection (every ray
// through the slab has the same integral) and perspective (oblique rays:
// chord and scalar along it from the ray's crossings of z = 1 and z = 0).
// Also the segment integrator alone on hard cases (opacity at its clamp,
// optical depth in the thousands, optical depth 1e-12).
#include "ptReferenceTestHelpers.h"

#include <cstdio>

namespace
{
const double S0 = -0.1; // scalar at z = 0
const double S1 = 1.1;  // scalar at z = 1
const double Bg[3] = { 0.2, 0.15, 0.1 };

double Field(const reftest::Vec& p)
{
  return S0 + (S1 - S0) * p[2];
}

reftest::PiecewiseTF MakeTF(bool linearTau)
{
  reftest::PiecewiseTF tf;
  tf.CS = { 0.0, 0.2, 0.45, 0.7, 1.0 };
  tf.CV = { { 0.0, 0.1, 0.8 }, { 0.1, 0.8, 0.9 }, { 0.9, 0.9, 0.2 }, { 0.9, 0.3, 0.1 },
    { 1.0, 0.95, 0.9 } };
  tf.OS = { 0.05, 0.25, 0.5, 0.6, 0.85, 0.95 };
  tf.OV = { 0.0, 0.6, 0.1, 0.3, 0.9, 0.4 };
  tf.D = 0.4;
  tf.LinearTau = linearTau;
  return tf;
}

void Expected(const reftest::PiecewiseTF& tf, double zFront, double zBack, double length,
  double rgba[4])
{
  reftest::ChordAlongZ(tf, [](double z) { return Field({ 0, 0, z }); }, zFront, zBack, length,
    100000, Bg, rgba);
}

double RelErr(const double* got, const double want[4])
{
  double e = 0.0;
  for (int k = 0; k < 4; ++k)
  {
    e = std::max(e, std::fabs(got[k] - want[k]) / std::max(std::fabs(want[k]), 1e-3));
  }
  return e;
}

void Slab(bool linearTau)
{
  const reftest::PiecewiseTF tf = MakeTF(linearTau);
  const pt::ReferenceMesh slab =
    reftest::GridMesh(3, 2, 2, { -1, -1, 0 }, { 1, 1, 1 }, 6, Field);
  const int W = 40, H = 40;

  // Parallel, looking down -z from above.
  {
    vtkNew<vtkCamera> camera;
    camera->SetPosition(0.0, 0.0, 3.0);
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetViewUp(0, 1, 0);
    camera->SetParallelProjection(true);
    camera->SetParallelScale(1.2);
    camera->SetClippingRange(0.5, 5.0);
    pt::ReferenceRenderer r;
    reftest::Configure(r, slab, tf.ToPT(), camera, W, H, Bg[0], Bg[1], Bg[2]);
    if (!REF_RENDER(r))
    {
      return;
    }
    double want[4];
    Expected(tf, 1.0, 0.0, 1.0, want);
    double maxAbs = 0.0, maxRel = 0.0;
    int inside = 0;
    for (int row = 0; row < H; ++row)
    {
      for (int col = 0; col < W; ++col)
      {
        const double x = (2.0 * (col + 0.5) / W - 1.0) * 1.2;
        const double y = (1.0 - 2.0 * (row + 0.5) / H) * 1.2;
        const double* px = r.GetPixel(col, row);
        if (std::fabs(x) < 1.0 && std::fabs(y) < 1.0)
        {
          ++inside;
          for (int k = 0; k < 4; ++k)
          {
            maxAbs = std::max(maxAbs, std::fabs(px[k] - want[k]));
          }
          maxRel = std::max(maxRel, RelErr(px, want));
        }
        else
        {
          // Outside the slab: the background.
          for (int k = 0; k < 3; ++k)
          {
            maxAbs = std::max(maxAbs, std::fabs(px[k] - Bg[k]));
          }
          maxAbs = std::max(maxAbs, std::fabs(px[3]));
        }
      }
    }
    std::printf("slab, parallel, %-10s: %d rays through the slab, RGBA %.6f %.6f %.6f %.6f, max "
                "abs error %.3g, max rel error %.3g\n",
      linearTau ? "linear-tau" : "vtk", inside, want[0], want[1], want[2], want[3], maxAbs,
      maxRel);
    PT_CHECK(inside > 800);
    PT_CHECK(want[3] > 0.5 && want[3] < 0.999);
    PT_CHECK(maxAbs < 1e-6);
    PT_CHECK(maxRel < 1e-5);
  }

  // Perspective, oblique: a few pixels whose rays cross z = 1 and z = 0
  // inside the slab's footprint.
  {
    vtkNew<vtkCamera> camera;
    camera->SetPosition(0.4, -0.3, 3.0);
    camera->SetFocalPoint(-0.1, 0.1, 0.0);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(35.0);
    camera->SetClippingRange(0.5, 6.0);
    pt::ReferenceRenderer r;
    reftest::Configure(r, slab, tf.ToPT(), camera, W, H, Bg[0], Bg[1], Bg[2]);
    if (!REF_RENDER(r))
    {
      return;
    }
    reftest::CameraRays rays;
    rays.Set(camera, W, H);
    double maxRel = 0.0, maxAbs = 0.0;
    int checked = 0;
    for (int row = 2; row < H; row += 6)
    {
      for (int col = 3; col < W; col += 6)
      {
        reftest::Vec p0, p1;
        rays.Pixel(col, row, p0, p1);
        const double t1 = (1.0 - p0[2]) / (p1[2] - p0[2]); // z = 1, the front face
        const double t0 = (0.0 - p0[2]) / (p1[2] - p0[2]); // z = 0
        bool ok = true;
        for (double t : { t0, t1 })
        {
          for (int i = 0; i < 2; ++i)
          {
            ok = ok && std::fabs(p0[i] + t * (p1[i] - p0[i])) < 0.999;
          }
        }
        if (!ok)
        {
          continue;
        }
        const double length = (t0 - t1) * reftest::Norm(reftest::Sub(p1, p0));
        double want[4];
        Expected(tf, 1.0, 0.0, length, want);
        const double* px = r.GetPixel(col, row);
        maxRel = std::max(maxRel, RelErr(px, want));
        for (int k = 0; k < 4; ++k)
        {
          maxAbs = std::max(maxAbs, std::fabs(px[k] - want[k]));
        }
        ++checked;
      }
    }
    std::printf("slab, perspective, %-10s: %d oblique rays, max abs error %.3g, max rel error "
                "%.3g\n",
      linearTau ? "linear-tau" : "vtk", checked, maxAbs, maxRel);
    PT_CHECK(checked >= 12);
    PT_CHECK(maxAbs < 1e-6);
    PT_CHECK(maxRel < 1e-5);
  }
}

// The integrator alone: segment [0, L] with s from s0 to s1 against RK4.
void Segment(const char* what, const reftest::PiecewiseTF& tf, double L, double s0, double s1,
  int steps, double relTol)
{
  pt::SegmentIntegrator integrator;
  integrator.SetTransferFunction(tf.ToPT());
  double rgb[3], T;
  const int pieces = integrator.Integrate(L, s0, s1, rgb, T);
  double C[3] = { 0, 0, 0 }, Tr = 1.0;
  reftest::RK4(tf, [&](double u) { return s0 + (s1 - s0) * u / L; }, L, steps, C, Tr);
  double rel = std::fabs(T - Tr) / Tr;
  for (int k = 0; k < 3; ++k)
  {
    rel = std::max(rel, std::fabs(rgb[k] - C[k]) / std::max(C[k], 1e-300));
  }
  std::printf("segment %-44s %s: %d pieces, T %.6g, C %.6g %.6g %.6g, max rel error %.3g\n", what,
    tf.LinearTau ? "linear-tau" : "vtk", pieces, T, rgb[0], rgb[1], rgb[2], rel);
  PT_CHECK(rel < relTol);
}
} // namespace

int main()
{
  for (bool linearTau : { false, true })
  {
    Slab(linearTau);
  }
  for (bool linearTau : { false, true })
  {
    reftest::PiecewiseTF tf = MakeTF(linearTau);
    Segment("across the whole range, backwards", tf, 0.7, 1.2, -0.2, 100000, 1e-6);
    Segment("inside one piece", tf, 0.3, 0.27, 0.44, 100000, 1e-6);
    reftest::PiecewiseTF faint = tf;
    faint.OV = { 1e-12, 2e-12, 1e-12, 3e-12, 1e-12, 2e-12 };
    Segment("optical depth ~1e-12", faint, 0.5, 0.0, 1.0, 20000, 1e-6);
    reftest::PiecewiseTF dense = tf;
    dense.OS = { 0.0, 0.5, 1.0 };
    dense.OV = { 0.9, 1.0, 0.99 }; // reaches the clamp 1 - 1e-6 (model vtk)
    dense.D = 0.01;
    Segment("opacity up to 1, optical depth ~300-1000", dense, 0.4, 0.35, 0.65, 400000, 1e-5);
  }
  return pttest::Finish("TestReferenceSlab");
}
