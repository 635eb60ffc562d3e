// Test 4: the camera inside the mesh. Every pixel's segment starts at the
// near plane (perpendicular to the view direction, VTK's convention) and
// ends where the ray leaves the box; against the analytic chord from the
// near-plane point (vtkCamera's own unprojection of NDC z = -1) to the box
// (slabs), for a constant scalar: alpha = 1 - exp(-tau L). The tetrahedra
// around the eye lie partly behind it and across the near plane. Also a far
// plane inside the box (segments end there) and parallel projection with
// the near plane inside the box.
#include "ptReferenceTestHelpers.h"

#include <cstdio>

namespace
{
void Run(const char* what, bool parallel, double nearPlane, double farPlane)
{
  const reftest::Vec lo = { -1.0, -1.2, -0.9 }, hi = { 1.1, 1.0, 1.3 };
  const pt::ReferenceMesh box =
    reftest::GridMesh(3, 3, 3, lo, hi, 5, [](const reftest::Vec&) { return 0.5; });
  reftest::PiecewiseTF tf;
  tf.CS = { 0.0, 1.0 };
  tf.CV = { { 0.3, 0.8, 0.5 }, { 0.3, 0.8, 0.5 } };
  tf.OS = { 0.0, 1.0 };
  tf.OV = { 0.35, 0.35 };
  tf.D = 0.7;
  const double tau = -std::log(1.0 - 0.35) / 0.7;
  const double c[3] = { 0.3, 0.8, 0.5 };
  const double bg[3] = { 0.9, 0.9, 0.9 };

  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.23, -0.17, 0.31);
  camera->SetFocalPoint(0.9, 0.6, -0.2);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(70.0);
  camera->SetParallelProjection(parallel);
  camera->SetParallelScale(0.6);
  camera->SetClippingRange(nearPlane, farPlane);
  const int W = 64, H = 48;

  pt::ReferenceRenderer r;
  reftest::Configure(r, box, tf.ToPT(), camera, W, H, bg[0], bg[1], bg[2]);
  if (!REF_RENDER(r))
  {
    return;
  }
  reftest::CameraRays rays;
  rays.Set(camera, W, H);
  double maxErr = 0.0, minL = INFINITY, maxL = 0.0;
  for (int row = 0; row < H; ++row)
  {
    for (int col = 0; col < W; ++col)
    {
      reftest::Vec p0, p1;
      rays.Pixel(col, row, p0, p1);
      double t0, t1;
      double L = 0.0;
      if (reftest::BoxInterval(p0, p1, lo, hi, t0, t1))
      {
        L = (t1 - t0) * reftest::Norm(reftest::Sub(p1, p0));
      }
      minL = std::min(minL, L);
      maxL = std::max(maxL, L);
      const double alpha = 1.0 - std::exp(-tau * L);
      const double* px = r.GetPixel(col, row);
      for (int k = 0; k < 3; ++k)
      {
        maxErr = std::max(maxErr, std::fabs(px[k] - (c[k] * alpha + (1 - alpha) * bg[k])));
      }
      maxErr = std::max(maxErr, std::fabs(px[3] - alpha));
    }
  }
  const auto& st = r.GetStatistics();
  std::printf("%-40s chords %.4f..%.4f, %lld segments, max abs error %.3g\n", what, minL, maxL,
    static_cast<long long>(st.Segments), maxErr);
  PT_CHECK(maxL > 0.3);
  if (!parallel)
  {
    PT_CHECK(minL > 0.0); // from inside, every ray sees the box
  }
  PT_CHECK(maxErr < 1e-9);
}
} // namespace

int main()
{
  Run("inside, perspective, near 0.05:", false, 0.05, 20.0);
  Run("inside, perspective, near 0.4, far 1.1:", false, 0.4, 1.1);
  Run("inside, perspective, near 1e-4:", false, 1e-4, 20.0);
  Run("inside, parallel, near at the eye:", true, 0.0, 20.0); // vtkCamera: 1e-20
  Run("inside, parallel, near 0.3, far 0.9:", true, 0.3, 0.9);
  return pttest::Finish("TestReferenceInside");
}
