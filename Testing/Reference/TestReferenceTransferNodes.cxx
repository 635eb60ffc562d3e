// The reference's work with a transfer function of many control points
// (issue #12 item 8): a segment costs two binary searches and one step of
// the split table a piece, and stops where it has become opaque. Work is
// asserted by the pieces the integrator reports integrating, not by time.
// pt::SegmentIntegrator with 10,000 colour and opacity nodes over [0, 1]:
// - a translucent segment across the whole range, forwards and backwards,
//   with ends between nodes: exactly one piece per split scalar strictly
//   inside it plus one; its colour and transmittance equal, to 1e-12
//   relative, the same pieces integrated one at a time by IntegratePiece
//   (whose ends the transfer function evaluates by its own search);
// - a segment that turns opaque near its front (every piece's optical depth
//   is 13.8, so T underflows to 0 within about 54 pieces): fewer than 1% of
//   its 10,000 pieces are integrated (all of them before), with the same
//   colour and transmittance (0) as the pieces one at a time;
// - behind a front transmittance too small to show anything (1e-300, where
//   1e-300 times the segment's T underflows), the walk stops as soon too;
// - pt::ReferenceRenderer on a cube whose scalar is z, seen from above: the
//   pieces it reports are more than the nodes (the rays cross them) and at
//   most the segments plus one set of nodes a ray (the segments of a ray
//   together cover z in [0, 1] once).
#include "ptReferenceTestHelpers.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
constexpr int Nodes = 10000;

pt::TransferFunction ManyNodes(double opacity, double unitDistance)
{
  std::vector<double> s(Nodes);
  std::vector<std::array<double, 3>> rgb(Nodes);
  std::vector<double> a(Nodes);
  for (int i = 0; i < Nodes; ++i)
  {
    const double x = static_cast<double>(i) / (Nodes - 1);
    s[i] = x;
    rgb[i] = { 0.5 + 0.5 * std::sin(40.0 * x), 0.5 + 0.5 * std::cos(33.0 * x), x };
    a[i] = opacity < 0.0 ? 0.3 * (0.5 + 0.5 * std::sin(57.0 * x)) * x : opacity;
  }
  pt::TransferFunction tf;
  tf.SetColorPoints(s, rgb);
  tf.SetOpacityPoints(s, a);
  tf.SetUnitDistance(unitDistance);
  return tf;
}

// The pieces of [s0, s1] integrated one at a time, each by IntegratePiece.
void OneAtATime(const pt::SegmentIntegrator& integrator, double length, double s0, double s1,
  double rgb[3], double& T)
{
  const std::vector<double>& splits = integrator.GetSplitScalars();
  std::vector<double> ends{ s0 };
  const double lo = std::min(s0, s1), hi = std::max(s0, s1);
  for (double x : splits)
  {
    if (x > lo && x < hi)
    {
      ends.push_back(x);
    }
  }
  if (s0 > s1)
  {
    std::reverse(ends.begin() + 1, ends.end());
  }
  ends.push_back(s1);
  rgb[0] = rgb[1] = rgb[2] = 0.0;
  T = 1.0;
  for (std::size_t i = 0; i + 1 < ends.size(); ++i)
  {
    const double u0 = length * ((ends[i] - s0) / (s1 - s0));
    const double u1 = i + 2 == ends.size() ? length : length * ((ends[i + 1] - s0) / (s1 - s0));
    double c[3], t;
    integrator.IntegratePiece(u1 - u0, ends[i], ends[i + 1], c, t);
    for (int k = 0; k < 3; ++k)
    {
      rgb[k] += T * c[k];
    }
    T *= t;
  }
}

double RelativeDifference(const double a[3], double Ta, const double b[3], double Tb)
{
  double d = std::fabs(Ta - Tb) / std::max(std::fabs(Tb), 1e-300);
  if (Ta == Tb)
  {
    d = 0.0;
  }
  for (int k = 0; k < 3; ++k)
  {
    d = std::max(d, std::fabs(a[k] - b[k]) / std::max(std::fabs(b[k]), 1e-300));
  }
  return d;
}

int SplitsInside(const pt::SegmentIntegrator& integrator, double s0, double s1)
{
  const double lo = std::min(s0, s1), hi = std::max(s0, s1);
  int n = 0;
  for (double x : integrator.GetSplitScalars())
  {
    n += (x > lo && x < hi) ? 1 : 0;
  }
  return n;
}
} // namespace

int main()
{
  // 1. Translucent, across the range (ends between nodes), both directions.
  {
    pt::SegmentIntegrator integrator;
    integrator.SetTransferFunction(ManyNodes(-1.0, 10.0));
    PT_CHECK(integrator.GetSplitScalars().size() >= Nodes);
    for (const auto& ends : { std::array<double, 2>{ 0.00003, 0.99996 },
           std::array<double, 2>{ 0.99996, 0.00003 } })
    {
      double rgb[3], T, rgb1[3], T1;
      const int pieces = integrator.Integrate(0.8, ends[0], ends[1], rgb, T);
      OneAtATime(integrator, 0.8, ends[0], ends[1], rgb1, T1);
      const int inside = SplitsInside(integrator, ends[0], ends[1]);
      const double d = RelativeDifference(rgb, T, rgb1, T1);
      std::printf("translucent %g -> %g: %d pieces (%d splits inside), T %.6g, C %.6g %.6g "
                  "%.6g, relative difference %.3g\n",
        ends[0], ends[1], pieces, inside, T, rgb[0], rgb[1], rgb[2], d);
      PT_CHECK(pieces == inside + 1);
      PT_CHECK(T > 1e-3 && T < 0.999);
      PT_CHECK(d < 1e-12);
    }
  }

  // 2. Opaque: each piece (1e-4 long) has optical depth -ln(1e-6) = 13.8.
  {
    pt::SegmentIntegrator integrator;
    integrator.SetTransferFunction(ManyNodes(1.0, 1e-4));
    double rgb[3], T, rgb1[3], T1;
    const int pieces = integrator.Integrate(1.0, 0.0, 1.0, rgb, T);
    OneAtATime(integrator, 1.0, 0.0, 1.0, rgb1, T1);
    const int inside = SplitsInside(integrator, 0.0, 1.0);
    const double d = RelativeDifference(rgb, T, rgb1, T1);
    std::printf("opaque: %d of %d pieces integrated, T %g, C %.6g %.6g %.6g, relative "
                "difference %.3g\n",
      pieces, inside + 1, T, rgb[0], rgb[1], rgb[2], d);
    PT_CHECK(T == 0.0 && T1 == 0.0);
    PT_CHECK(pieces > 0 && pieces < (inside + 1) / 100);
    PT_CHECK(d < 1e-12);

    // 3. Behind a front transmittance of 1e-300 the walk stops sooner still.
    const double front = 1e-300;
    const int behind = integrator.Integrate(1.0, 0.0, 1.0, rgb, T, front);
    std::printf("behind T = %g: %d pieces integrated\n", front, behind);
    PT_CHECK(behind > 0 && behind < pieces);
  }

  // 4. The renderer: a cube with the translucent 10,000-node function; every
  // segment is split at the nodes it crosses, no more.
  {
    pt::ReferenceMesh mesh;
    reftest::AddCubePoints(mesh, { 0, 0, 0 }, { 1, 1, 1 }, [](const reftest::Vec& p) {
      return p[2];
    });
    const std::int64_t corners[8] = { 0, 1, 2, 3, 4, 5, 6, 7 };
    reftest::AddCube5(mesh, corners, false);
    pt::ReferenceRenderer renderer;
    renderer.SetMesh(&mesh);
    renderer.SetTransferFunction(ManyNodes(-1.0, 10.0));
    pt::Camera camera;
    camera.Position = { 0.5, 0.5, 4.0 };
    camera.FocalPoint = { 0.5, 0.5, 0.5 };
    camera.ViewUp = { 0.0, 1.0, 0.0 };
    camera.ViewAngle = 20.0;
    camera.ClippingRange = { 1.0, 10.0 };
    renderer.SetCamera(camera);
    renderer.SetSize(24, 24);
    renderer.SetNumberOfThreads(2);
    std::string error;
    PT_CHECK(renderer.Render(error));
    const pt::ReferenceStatistics& stats = renderer.GetStatistics();
    std::printf("slab 24 x 24: %lld segments, %lld pieces\n",
      static_cast<long long>(stats.Segments), static_cast<long long>(stats.Pieces));
    // The field is z, so the segments of one ray cover at most [0, 1] together:
    // the pieces are at most the segments plus the nodes, per ray.
    PT_CHECK(stats.Segments > 0);
    PT_CHECK(stats.Pieces <= stats.Segments + static_cast<std::int64_t>(24 * 24) * Nodes);
    PT_CHECK(stats.Pieces > static_cast<std::int64_t>(Nodes));
  }
  return pttest::Finish("TestReferenceTransferNodes");
}
