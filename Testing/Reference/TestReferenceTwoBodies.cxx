// Test 5: two separated bodies along the rays (a non-convex mesh): both
// count, in the right order. A red, fairly opaque box in front of a blue
// one, each of constant scalar, gives per pixel
//   C = red a1 + (1 - a1) blue a2 + (1 - a1)(1 - a2) background,
// with a_i = 1 - (1 - a(s_i))^(L_i / d) and the chords L_i from slabs;
// seen from the other side the blue one comes first. The back body's
// tetrahedra come first in the cell list, so cell order cannot fake it.
#include "ptReferenceTestHelpers.h"

#include <cstdio>

namespace
{
const reftest::Vec FrontLo = { -0.6, -0.5, 1.0 }, FrontHi = { 0.5, 0.6, 1.8 };
const reftest::Vec BackLo = { -0.8, -0.7, -1.9 }, BackHi = { 0.7, 0.8, -0.6 };

void Run(bool fromFront, bool parallel)
{
  pt::ReferenceMesh mesh;
  // Back body (blue, scalar 1) first, then the front body (red, scalar 0).
  for (int body = 0; body < 2; ++body)
  {
    const std::int64_t base = static_cast<std::int64_t>(mesh.Points.size());
    const double s = body == 0 ? 1.0 : 0.0;
    reftest::AddCubePoints(mesh, body == 0 ? BackLo : FrontLo, body == 0 ? BackHi : FrontHi,
      [s](const reftest::Vec&) { return s; });
    std::int64_t v[8];
    for (int c = 0; c < 8; ++c)
    {
      v[c] = base + c;
    }
    if (body == 0)
    {
      reftest::AddCube6(mesh, v);
    }
    else
    {
      reftest::AddCube5(mesh, v, false);
    }
  }
  reftest::PiecewiseTF tf;
  tf.CS = { 0.0, 1.0 };
  tf.CV = { { 1.0, 0.0, 0.0 }, { 0.0, 0.0, 1.0 } };
  tf.OS = { 0.0, 1.0 };
  tf.OV = { 0.8, 0.6 };
  tf.D = 0.5;
  const double bg[3] = { 0.0, 0.3, 0.0 };

  vtkNew<vtkCamera> camera;
  const double side = fromFront ? 1.0 : -1.0;
  camera->SetPosition(0.15 * side, -0.1, 6.0 * side);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(20.0);
  camera->SetParallelProjection(parallel);
  camera->SetParallelScale(0.7);
  camera->SetClippingRange(1.0, 12.0);
  const int W = 48, H = 40;
  pt::ReferenceRenderer r;
  reftest::Configure(r, mesh, tf.ToPT(), camera, W, H, bg[0], bg[1], bg[2]);
  if (!REF_RENDER(r))
  {
    return;
  }
  reftest::CameraRays rays;
  rays.Set(camera, W, H);
  double maxErr = 0.0;
  int both = 0;
  const double* centre = r.GetPixel(W / 2, H / 2);
  for (int row = 0; row < H; ++row)
  {
    for (int col = 0; col < W; ++col)
    {
      reftest::Vec p0, p1;
      rays.Pixel(col, row, p0, p1);
      const double len = reftest::Norm(reftest::Sub(p1, p0));
      double t0, t1, L[2] = { 0.0, 0.0 };
      if (reftest::BoxInterval(p0, p1, FrontLo, FrontHi, t0, t1))
        L[0] = (t1 - t0) * len;
      if (reftest::BoxInterval(p0, p1, BackLo, BackHi, t0, t1))
        L[1] = (t1 - t0) * len;
      const double aRed = 1.0 - std::pow(1.0 - 0.8, L[0] / 0.5);
      const double aBlue = 1.0 - std::pow(1.0 - 0.6, L[1] / 0.5);
      double first[3] = { 1, 0, 0 }, second[3] = { 0, 0, 1 };
      double a1 = aRed, a2 = aBlue;
      if (!fromFront)
      {
        std::swap(first, second);
        std::swap(a1, a2);
      }
      const double* px = r.GetPixel(col, row);
      for (int k = 0; k < 3; ++k)
      {
        const double want =
          first[k] * a1 + (1 - a1) * second[k] * a2 + (1 - a1) * (1 - a2) * bg[k];
        maxErr = std::max(maxErr, std::fabs(px[k] - want));
      }
      maxErr = std::max(maxErr, std::fabs(px[3] - (1 - (1 - a1) * (1 - a2))));
      both += L[0] > 0.0 && L[1] > 0.0;
    }
  }
  std::printf("two bodies, seen from the %s, %s: %d pixels see both, centre RGB %.4f %.4f %.4f, "
              "max abs error %.3g\n",
    fromFront ? "red side " : "blue side", parallel ? "parallel   " : "perspective", both,
    centre[0], centre[1], centre[2], maxErr);
  PT_CHECK(both > W * H / 8);
  PT_CHECK(maxErr < 1e-9);
  // The nearer body dominates.
  PT_CHECK(fromFront ? centre[0] > 2 * centre[2] : centre[2] > 2 * centre[0]);
}
} // namespace

int main()
{
  for (bool parallel : { false, true })
  {
    Run(true, parallel);
    Run(false, parallel);
  }
  return pttest::Finish("TestReferenceTwoBodies");
}
