// Robustness of the ray-tetrahedron rules and of the binning.
//  - Watertightness: a box of constant scalar made of 4 x 4 x 4 cubes (5- or
//    6-split), optionally with its interior points moved at random, must
//    give alpha = 1 - exp(-tau L_box) on every ray through the box, although
//    many rays lie exactly (or within rounding) in shared face planes, along
//    shared edges and through shared vertices (axis-aligned views whose
//    pixel centres fall on the grid). A lost or doubled segment shows.
//  - Binning: the tiled render equals the brute-force TraceRay (every
//    tetrahedron against every ray) pixel for pixel, bit for bit, on the
//    moved mesh with a linear field, under both projections.
#include "ptReferenceTestHelpers.h"

#include <cstdio>
#include <random>

namespace
{
const reftest::Vec Lo = { -1, -1, -1 }, Hi = { 1, 1, 1 };

pt::ReferenceMesh Box(int split, bool moved, bool linearField)
{
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> jitter(-0.06, 0.06);
  auto field = [linearField](const reftest::Vec& p) {
    return linearField ? 0.5 + 0.2 * p[0] - 0.15 * p[1] + 0.1 * p[2] : 0.5;
  };
  return reftest::GridMesh(4, 4, 4, Lo, Hi, split, field,
    [&](const reftest::Vec& p, int i, int j, int k) {
      reftest::Vec q = p;
      const bool interior = i > 0 && i < 4 && j > 0 && j < 4 && k > 0 && k < 4;
      if (moved && interior)
      {
        for (double& x : q)
        {
          x += jitter(rng);
        }
      }
      return q;
    });
}

reftest::PiecewiseTF TF()
{
  reftest::PiecewiseTF tf;
  tf.CS = { 0.0, 0.5, 1.0 };
  tf.CV = { { 0.2, 0.4, 1.0 }, { 1.0, 0.5, 0.2 }, { 1.0, 1.0, 0.6 } };
  tf.OS = { 0.0, 0.45, 0.55, 1.0 };
  tf.OV = { 0.05, 0.3, 0.2, 0.6 };
  tf.D = 1.0;
  return tf;
}

pt::Camera AxisCamera(bool parallel, int axis)
{
  pt::Camera c;
  for (int i = 0; i < 3; ++i)
  {
    c.Position[i] = 0.0;
    c.FocalPoint[i] = 0.0;
    c.ViewUp[i] = 0.0;
  }
  c.Position[axis] = 4.0;
  c.ViewUp[(axis + 1) % 3] = 1.0;
  c.ViewAngle = 2.0 * std::atan(1.5625 / 3.0) * 180.0 / 3.14159265358979323846;
  c.ParallelProjection = parallel;
  c.ParallelScale = 1.5625; // 25 pixels: centres on multiples of 0.125 (0.5 is a grid plane)
  c.ClippingRange[0] = 0.5;
  c.ClippingRange[1] = 10.0;
  return c;
}

double SignedVolume(const pt::ReferenceMesh& m, const std::array<std::int64_t, 4>& t)
{
  const auto a = reftest::Sub(m.Points[t[1]], m.Points[t[0]]);
  const auto b = reftest::Sub(m.Points[t[2]], m.Points[t[0]]);
  const auto c = reftest::Sub(m.Points[t[3]], m.Points[t[0]]);
  return reftest::DotV(a, reftest::CrossV(b, c)) / 6.0;
}

void Watertight(int split, bool moved, bool parallel, int axis)
{
  const pt::ReferenceMesh mesh = Box(split, moved, false);
  // The moved mesh is still a mesh: no tetrahedron turned inside out, and
  // the volumes add up to the box's.
  const pt::ReferenceMesh still = Box(split, false, false);
  double volume = 0.0;
  bool kept = true;
  for (std::size_t t = 0; t < mesh.Tetrahedra.size(); ++t)
  {
    const double v = SignedVolume(mesh, mesh.Tetrahedra[t]);
    kept = kept && v * SignedVolume(still, still.Tetrahedra[t]) > 0.0;
    volume += std::fabs(v);
  }
  PT_CHECK(kept);
  PT_NEAR(volume, 8.0, 1e-12);
  const reftest::PiecewiseTF tf = TF();
  const double tau = tf.Tau(0.5);
  const int W = 25, H = 25;
  pt::ReferenceRenderer r;
  r.SetMesh(&mesh);
  r.SetTransferFunction(tf.ToPT());
  const pt::Camera cam = AxisCamera(parallel, axis);
  r.SetCamera(cam);
  r.SetSize(W, H);
  if (!REF_RENDER(r))
  {
    return;
  }
  pt::ReferenceView view;
  std::string error;
  view.Set(cam, W, H, error);
  double maxErr = 0.0;
  int rays = 0, boundary = 0;
  for (int row = 0; row < H; ++row)
  {
    for (int col = 0; col < W; ++col)
    {
      pt::ReferenceRay ray;
      view.PixelRay(col, row, ray);
      // The chord through the box, by slabs, from the ray itself.
      const reftest::Vec o = { ray.Origin[0], ray.Origin[1], ray.Origin[2] };
      const reftest::Vec e = { o[0] + ray.Direction[0], o[1] + ray.Direction[1],
        o[2] + ray.Direction[2] };
      double t0, t1;
      double L = 0.0;
      // Rays on the box's own boundary planes are excluded (their value is
      // the box's or nothing, by the tie rule).
      bool onBoundary = false;
      for (int i = 0; i < 3; ++i)
      {
        if (i != axis && std::fabs(std::fabs(o[i] + (parallel ? 0.0 : 3.0 * ray.Direction[i])) - 1.0) < 1e-9)
        {
          onBoundary = true;
        }
      }
      if (onBoundary)
      {
        ++boundary;
        continue;
      }
      reftest::Vec far = { o[0] + 20 * (e[0] - o[0]), o[1] + 20 * (e[1] - o[1]),
        o[2] + 20 * (e[2] - o[2]) };
      if (reftest::BoxInterval(o, far, Lo, Hi, t0, t1))
      {
        L = (t1 - t0) * reftest::Norm(reftest::Sub(far, o));
        ++rays;
      }
      const double alpha = 1.0 - std::exp(-tau * L);
      maxErr = std::max(maxErr, std::fabs(r.GetPixel(col, row)[3] - alpha));
    }
  }
  std::printf("watertight: %d-split%s, %s along %c: %d rays through the box (%d on its boundary "
              "skipped), %lld segments, max alpha error %.3g\n",
    split, moved ? ", moved" : "       ", parallel ? "parallel   " : "perspective", "xyz"[axis],
    rays, boundary, static_cast<long long>(r.GetStatistics().Segments), maxErr);
  PT_CHECK(rays > 200);
  PT_CHECK(maxErr < 1e-9);
}

void TiledEqualsBruteForce(bool parallel)
{
  const pt::ReferenceMesh mesh = Box(5, true, true);
  const reftest::PiecewiseTF tf = TF();
  pt::Camera cam;
  const double pos[3] = { 2.2, -2.9, 1.7 };
  for (int i = 0; i < 3; ++i)
  {
    cam.Position[i] = pos[i];
    cam.FocalPoint[i] = 0.0;
    cam.ViewUp[i] = i == 2 ? 1.0 : 0.0;
  }
  cam.ViewAngle = 50.0;
  cam.ParallelProjection = parallel;
  cam.ParallelScale = 1.3;
  cam.ClippingRange[0] = 2.0; // cuts the box's near corner
  cam.ClippingRange[1] = 10.0;
  const int W = 70, H = 45; // not multiples of the tile size
  pt::ReferenceRenderer r;
  r.SetMesh(&mesh);
  r.SetTransferFunction(tf.ToPT());
  r.SetCamera(cam);
  r.SetSize(W, H);
  r.SetBackground(0.3, 0.2, 0.1);
  if (!REF_RENDER(r))
  {
    return;
  }
  pt::ReferenceView view;
  std::string error;
  view.Set(cam, W, H, error);
  double maxDiff = 0.0;
  for (int row = 0; row < H; ++row)
  {
    for (int col = 0; col < W; ++col)
    {
      pt::ReferenceRay ray;
      view.PixelRay(col, row, ray);
      double rgba[4];
      r.TraceRay(ray, rgba);
      for (int k = 0; k < 4; ++k)
      {
        maxDiff = std::max(maxDiff, std::fabs(rgba[k] - r.GetPixel(col, row)[k]));
      }
    }
  }
  const auto& st = r.GetStatistics();
  std::printf("tiled vs brute force, %s: %lld tetrahedra, %lld culled, %lld tile entries, max "
              "diff %.3g\n",
    parallel ? "parallel" : "perspective", static_cast<long long>(st.Tetrahedra),
    static_cast<long long>(st.Culled), static_cast<long long>(st.Candidates), maxDiff);
  PT_CHECK(maxDiff == 0.0);
}
} // namespace

int main()
{
  for (int split : { 5, 6 })
  {
    for (bool moved : { false, true })
    {
      for (bool parallel : { true, false })
      {
        for (int axis = 0; axis < 3; ++axis)
        {
          Watertight(split, moved, parallel, axis);
        }
      }
    }
  }
  TiledEqualsBruteForce(false);
  TiledEqualsBruteForce(true);
  return pttest::Finish("TestReferenceRobustness");
}
