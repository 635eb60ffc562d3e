// Tests 1 and 6: one tetrahedron of constant scalar against the closed form
// alpha = 1 - exp(-tau L), pixel = c alpha + (1 - alpha) background, with L
// the chord of each pixel's ray computed independently (the ray from
// vtkCamera's own projection matrix, the chord by Moeller-Trumbore), under
// perspective (test 1) and parallel projection (test 6), both opacity models.
#include "ptReferenceTestHelpers.h"

#include <cstdio>

namespace
{
void Run(bool parallel, bool linearTau)
{
  const reftest::Vec v[4] = { { -0.8, -0.6, -0.3 }, { 0.9, -0.4, 0.1 }, { 0.1, 0.9, -0.2 },
    { -0.1, 0.05, 0.85 } };
  pt::ReferenceMesh mesh;
  for (const auto& p : v)
  {
    mesh.Points.push_back(p);
    mesh.Scalars.push_back(0.4);
  }
  // Point ids in a scrambled order: orientation and id order must not matter.
  mesh.Tetrahedra.push_back({ 2, 0, 3, 1 });

  reftest::PiecewiseTF ptf;
  ptf.CS = { 0.0, 1.0 };
  ptf.CV = { { 0.9, 0.6, 0.2 }, { 0.9, 0.6, 0.2 } };
  ptf.OS = { 0.0, 1.0 };
  ptf.OV = { 0.6, 0.6 };
  ptf.D = 0.5;
  ptf.LinearTau = linearTau;
  const double tau = linearTau ? 0.6 / 0.5 : -std::log(1.0 - 0.6) / 0.5;
  const double c[3] = { 0.9, 0.6, 0.2 };
  const double bg[3] = { 0.1, 0.2, 0.3 };

  vtkNew<vtkCamera> camera;
  camera->SetPosition(1.5, -2.0, 2.5);
  camera->SetFocalPoint(0.05, 0.0, 0.1);
  camera->SetViewUp(0.1, 0.2, 1.0);
  camera->SetViewAngle(40.0);
  camera->SetParallelProjection(parallel);
  camera->SetParallelScale(1.2);
  camera->SetClippingRange(1.0, 8.0);
  const int W = 96, H = 80;

  pt::ReferenceRenderer renderer;
  reftest::Configure(renderer, mesh, ptf.ToPT(), camera, W, H, bg[0], bg[1], bg[2]);
  if (!REF_RENDER(renderer))
  {
    return;
  }

  reftest::CameraRays rays;
  rays.Set(camera, W, H);
  double maxErr = 0.0, maxChord = 0.0;
  int covered = 0;
  for (int row = 0; row < H; ++row)
  {
    for (int col = 0; col < W; ++col)
    {
      reftest::Vec p0, p1;
      rays.Pixel(col, row, p0, p1);
      const double L = reftest::TetraChord(p0, p1, v);
      const double alpha = 1.0 - std::exp(-tau * L);
      const double* px = renderer.GetPixel(col, row);
      for (int k = 0; k < 3; ++k)
      {
        maxErr = std::max(maxErr, std::fabs(px[k] - (c[k] * alpha + (1.0 - alpha) * bg[k])));
      }
      maxErr = std::max(maxErr, std::fabs(px[3] - alpha));
      covered += L > 0.0;
      maxChord = std::max(maxChord, L);
    }
  }
  std::printf("single tetrahedron, %s, %s: %d pixels covered, longest chord %.4f, max abs error "
              "%.3g\n",
    parallel ? "parallel" : "perspective", linearTau ? "linear-tau" : "vtk", covered, maxChord,
    maxErr);
  PT_CHECK(covered > W * H / 10);
  PT_CHECK(maxErr < 1e-9);

  // The ray through a known interior point: the centroid, from the eye
  // (perspective) or along the view direction (parallel).
  const reftest::Vec centroid = { (v[0][0] + v[1][0] + v[2][0] + v[3][0]) / 4,
    (v[0][1] + v[1][1] + v[2][1] + v[3][1]) / 4, (v[0][2] + v[1][2] + v[2][2] + v[3][2]) / 4 };
  pt::ReferenceView view;
  std::string error;
  PT_CHECK(view.Set(pt::Camera::FromVTK(camera), W, H, error));
  double vc[3];
  view.ToView(centroid.data(), vc);
  double x = vc[0], y = vc[1];
  if (!parallel)
  {
    x /= vc[2];
    y /= vc[2];
  }
  pt::ReferenceRay ray;
  view.NDCRay(x / view.GetHalfWidth(), y / view.GetHalfHeight(), ray);
  const reftest::Vec o = { ray.Origin[0], ray.Origin[1], ray.Origin[2] };
  const reftest::Vec far = { o[0] + 20 * ray.Direction[0], o[1] + 20 * ray.Direction[1],
    o[2] + 20 * ray.Direction[2] };
  const double L = reftest::TetraChord(o, far, v);
  double rgba[4];
  renderer.TraceRay(ray, rgba);
  const double alpha = 1.0 - std::exp(-tau * L);
  std::printf("  ray through the centroid: chord %.6f, alpha %.9f (expected %.9f)\n", L, rgba[3],
    alpha);
  PT_CHECK(L > 0.1);
  PT_NEAR(rgba[3], alpha, 1e-12);
  PT_NEAR(rgba[0], c[0] * alpha + (1 - alpha) * bg[0], 1e-12);
}
} // namespace

int main()
{
  for (bool parallel : { false, true })
  {
    for (bool linearTau : { false, true })
    {
      Run(parallel, linearTau);
    }
  }
  return pttest::Finish("TestReferenceSingleTetra");
}
