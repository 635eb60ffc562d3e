// Embedded isosurfaces in the reference (ptIsosurfaces.h): a slab
// [-1, 1] x [-1, 1] x [0, 1] of tetrahedra with a scalar linear in z, so
// that every ray crosses isovalue v at the known depth z(v), against
// independent values:
//  - a constant transfer function: the closed form, volume pieces
//    c (1 - (1 - a)^(l/d)) and the surfaces composited between them, one
//    surface and three nested ones, seen from above and from below (the
//    order of the surfaces reverses), parallel and perspective (oblique
//    chords);
//  - a piecewise-linear transfer function: RK4 over the pieces between the
//    crossings (TestReferenceSlab's), the surfaces composited between them,
//    with the default colour and opacity (the transfer function's at v);
//  - a transparent volume behind an opaque surface: the surface's colour
//    exactly; isovalues outside the scalar range, or infinite: the image
//    without isosurfaces, bit for bit; a NaN isovalue: MakeIsosurfaces'
//    error names it and keeps the others;
//  - IsosurfaceCrossings: a crossing at a shared end is counted once, also
//    when the two cells' rounding puts it on either side (the single
//    isovalue 0.5 lies on the slab's middle layer of faces, z = 0.5).
#include "ptReferenceTestHelpers.h"

#include "ptIsosurfaces.h"

#include "vtkSmartPointer.h"

#include <cstdio>
#include <limits>
#include <string>

namespace
{
const double S0 = -0.1; // scalar at z = 0
const double S1 = 1.1;  // scalar at z = 1
const double Bg[3] = { 0.2, 0.15, 0.1 };
const int W = 32, H = 32;

double Field(const reftest::Vec& p)
{
  return S0 + (S1 - S0) * p[2];
}

double ZOf(double s)
{
  return (s - S0) / (S1 - S0);
}

const pt::ReferenceMesh& Slab()
{
  static const pt::ReferenceMesh slab =
    reftest::GridMesh(3, 2, 2, { -1, -1, 0 }, { 1, 1, 1 }, 6, Field);
  return slab;
}

// Constant colour c and opacity a over every scalar.
reftest::PiecewiseTF ConstantTF(const reftest::Vec& c, double a, double d)
{
  reftest::PiecewiseTF tf;
  tf.CS = { S0, S1 };
  tf.CV = { c, c };
  tf.OS = { S0, S1 };
  tf.OV = { a, a };
  tf.D = d;
  return tf;
}

pt::Isosurface Surface(double v, double a, const reftest::Vec& c)
{
  pt::Isosurface s;
  s.Value = v;
  s.Opacity = a;
  s.Color = c;
  return s;
}

// The closed form along a chord through the slab from z = zFront to
// zBack, `lengthPerZ` world length per unit of z, for a constant transfer
// function, the surfaces composited where z crosses z(v).
void ClosedForm(const reftest::Vec& c, double a, double d, std::vector<pt::Isosurface> surfaces,
  double zFront, double zBack, double lengthPerZ, double rgba[4])
{
  std::sort(surfaces.begin(), surfaces.end(), [&](const pt::Isosurface& p, const pt::Isosurface& q) {
    return std::fabs(ZOf(p.Value) - zFront) < std::fabs(ZOf(q.Value) - zFront);
  });
  double C[3] = { 0, 0, 0 };
  double T = 1.0;
  double z = zFront;
  auto volume = [&](double zTo) {
    const double t = std::pow(1.0 - a, std::fabs(zTo - z) * lengthPerZ / d);
    for (int k = 0; k < 3; ++k)
    {
      C[k] += T * c[k] * (1.0 - t);
    }
    T *= t;
    z = zTo;
  };
  for (const pt::Isosurface& s : surfaces)
  {
    volume(ZOf(s.Value));
    for (int k = 0; k < 3; ++k)
    {
      C[k] += T * s.Opacity * s.Color[k];
    }
    T *= 1.0 - s.Opacity;
  }
  volume(zBack);
  for (int k = 0; k < 3; ++k)
  {
    rgba[k] = C[k] + T * Bg[k];
  }
  rgba[3] = 1.0 - T;
}

vtkSmartPointer<vtkCamera> MakeCamera(bool fromAbove, bool parallel)
{
  vtkSmartPointer<vtkCamera> camera = vtkSmartPointer<vtkCamera>::New();
  const double z = fromAbove ? 3.0 : -2.0;
  camera->SetPosition(parallel ? 0.0 : 0.3, parallel ? 0.0 : -0.2, z);
  camera->SetFocalPoint(0.0, 0.0, 0.5);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelProjection(parallel);
  camera->SetParallelScale(1.2);
  camera->SetViewAngle(40.0);
  camera->SetClippingRange(0.5, 6.0);
  return camera;
}

double MaxAbs(const double* got, const double want[4])
{
  double e = 0.0;
  for (int k = 0; k < 4; ++k)
  {
    e = std::max(e, std::fabs(got[k] - want[k]));
  }
  return e;
}

// Every pixel whose ray goes through both faces z = 0 and z = 1 inside the
// slab's footprint against `expected(zFront, zBack, lengthPerZ, rgba)`.
double CompareSlab(const pt::ReferenceRenderer& r, vtkCamera* camera, bool fromAbove,
  const std::function<void(double, double, double, double[4])>& expected, int& checked)
{
  reftest::CameraRays rays;
  rays.Set(camera, W, H);
  double worst = 0.0;
  checked = 0;
  for (int row = 0; row < H; ++row)
  {
    for (int col = 0; col < W; ++col)
    {
      reftest::Vec p0, p1;
      rays.Pixel(col, row, p0, p1);
      const reftest::Vec d = reftest::Sub(p1, p0);
      bool inside = true;
      for (double zc : { 0.0, 1.0 })
      {
        const double t = (zc - p0[2]) / d[2];
        inside = inside && std::fabs(p0[0] + t * d[0]) < 0.98 && std::fabs(p0[1] + t * d[1]) < 0.98;
      }
      if (!inside)
      {
        continue;
      }
      const double lengthPerZ = reftest::Norm(d) / std::fabs(d[2]);
      double want[4];
      expected(fromAbove ? 1.0 : 0.0, fromAbove ? 0.0 : 1.0, lengthPerZ, want);
      worst = std::max(worst, MaxAbs(r.GetPixel(col, row), want));
      ++checked;
    }
  }
  return worst;
}

void ConstantCases()
{
  const reftest::Vec c = { 0.3, 0.6, 0.9 };
  const double a = 0.35, d = 0.5;
  const reftest::PiecewiseTF tf = ConstantTF(c, a, d);
  const std::vector<std::vector<pt::Isosurface>> sets = {
    { Surface(0.5, 0.6, { 1.0, 0.2, 0.1 }) },
    { Surface(0.1, 0.5, { 1.0, 0.0, 0.0 }), Surface(0.45, 0.3, { 0.0, 1.0, 0.0 }),
      Surface(0.9, 0.8, { 1.0, 1.0, 0.0 }) },
  };
  for (std::size_t set = 0; set < sets.size(); ++set)
  {
    for (bool fromAbove : { true, false })
    {
      for (bool parallel : { true, false })
      {
        vtkSmartPointer<vtkCamera> camera = MakeCamera(fromAbove, parallel);
        pt::ReferenceRenderer r;
        reftest::Configure(r, Slab(), tf.ToPT(), camera, W, H, Bg[0], Bg[1], Bg[2]);
        std::vector<pt::Isosurface> sorted = sets[set];
        std::sort(sorted.begin(), sorted.end(),
          [](const pt::Isosurface& p, const pt::Isosurface& q) { return p.Value < q.Value; });
        r.SetIsosurfaces(sorted);
        if (!REF_RENDER(r))
        {
          return;
        }
        int checked = 0;
        const double worst = CompareSlab(r, camera, fromAbove,
          [&](double zf, double zb, double lpz, double rgba[4]) {
            ClosedForm(c, a, d, sets[set], zf, zb, lpz, rgba);
          },
          checked);
        std::printf("constant tf, %zu isosurface(s), from %s, %s: %d rays, max abs error %.3g\n",
          sets[set].size(), fromAbove ? "above" : "below", parallel ? "parallel" : "perspective",
          checked, worst);
        PT_CHECK(checked > 100);
        PT_CHECK(worst < 1e-10);
      }
    }
  }
  // The order matters: the nested surfaces from above and from below differ.
  double above[4], below[4];
  ClosedForm(c, a, d, sets[1], 1.0, 0.0, 1.0, above);
  ClosedForm(c, a, d, sets[1], 0.0, 1.0, 1.0, below);
  PT_CHECK(MaxAbs(above, below) > 0.05);
}

// A piecewise-linear transfer function, default styles: RK4 between the
// crossings (independent of the reference's integrator).
void PiecewiseCase()
{
  reftest::PiecewiseTF tf;
  tf.CS = { 0.0, 0.2, 0.45, 0.7, 1.0 };
  tf.CV = { { 0.0, 0.1, 0.8 }, { 0.1, 0.8, 0.9 }, { 0.9, 0.9, 0.2 }, { 0.9, 0.3, 0.1 },
    { 1.0, 0.95, 0.9 } };
  tf.OS = { 0.05, 0.25, 0.5, 0.6, 0.85, 0.95 };
  tf.OV = { 0.0, 0.6, 0.1, 0.3, 0.9, 0.4 };
  tf.D = 0.4;
  const pt::TransferFunction ptf = tf.ToPT();
  std::vector<pt::Isosurface> surfaces;
  std::string error;
  PT_CHECK(pt::MakeIsosurfaces({ 0.8, 0.3 }, ptf, pt::IsosurfaceStyle(), surfaces, error));
  PT_CHECK(surfaces.size() == 2 && surfaces[0].Value == 0.3 && surfaces[1].Value == 0.8);
  // Defaults: the transfer function's colour and opacity at the value.
  for (const pt::Isosurface& s : surfaces)
  {
    const reftest::Vec want = tf.Color(s.Value);
    PT_NEAR(s.Opacity, reftest::PiecewiseTF::Lerp(tf.OS, tf.OV, s.Value), 1e-12);
    for (int k = 0; k < 3; ++k)
    {
      PT_NEAR(s.Color[k], want[k], 1e-12);
    }
  }
  vtkSmartPointer<vtkCamera> camera = MakeCamera(true, true);
  pt::ReferenceRenderer r;
  reftest::Configure(r, Slab(), ptf, camera, W, H, Bg[0], Bg[1], Bg[2]);
  r.SetIsosurfaces(surfaces);
  if (!REF_RENDER(r))
  {
    return;
  }
  double want[4];
  {
    double C[3] = { 0, 0, 0 };
    double T = 1.0;
    double s = S1; // from above: the front face is z = 1
    for (int i = 1; i >= -1; --i)
    {
      const double sTo = i >= 0 ? surfaces[static_cast<std::size_t>(i)].Value : S0;
      const double L = ZOf(s) - ZOf(sTo);
      const double from = s;
      reftest::RK4(tf, [&](double u) { return from + (sTo - from) * u / L; }, L, 40000, C, T);
      if (i >= 0)
      {
        const pt::Isosurface& iso = surfaces[static_cast<std::size_t>(i)];
        for (int k = 0; k < 3; ++k)
        {
          C[k] += T * iso.Opacity * iso.Color[k];
        }
        T *= 1.0 - iso.Opacity;
      }
      s = sTo;
    }
    for (int k = 0; k < 3; ++k)
    {
      want[k] = C[k] + T * Bg[k];
    }
    want[3] = 1.0 - T;
  }
  int checked = 0;
  const double worst = CompareSlab(r, camera, true,
    [&](double, double, double, double rgba[4]) { std::copy(want, want + 4, rgba); }, checked);
  std::printf("piecewise-linear tf, 2 isosurfaces (default styles): %d rays, RGBA %.6f %.6f %.6f "
              "%.6f, max abs error %.3g\n",
    checked, want[0], want[1], want[2], want[3], worst);
  PT_CHECK(checked > 100);
  PT_CHECK(worst < 1e-6);
}

void EdgeCases()
{
  const reftest::Vec c = { 0.3, 0.6, 0.9 };
  vtkSmartPointer<vtkCamera> camera = MakeCamera(true, false);
  // A transparent volume, an opaque surface: exactly its colour.
  {
    pt::ReferenceRenderer r;
    reftest::Configure(r, Slab(), ConstantTF(c, 0.0, 1.0).ToPT(), camera, W, H, Bg[0], Bg[1], Bg[2]);
    r.SetIsosurfaces({ Surface(0.5, 1.0, { 0.25, 0.5, 0.75 }) });
    int checked = 0;
    double worst = 1.0;
    if (REF_RENDER(r))
    {
      worst = CompareSlab(r, camera, true,
        [](double, double, double, double rgba[4]) {
          rgba[0] = 0.25;
          rgba[1] = 0.5;
          rgba[2] = 0.75;
          rgba[3] = 1.0;
        },
        checked);
    }
    std::printf("transparent volume, opaque surface: %d rays, max abs error %.3g\n", checked, worst);
    PT_CHECK(checked > 100 && worst == 0.0);
  }
  // Out of the scalar range, infinite, at the range's lower end (never
  // crossed: a crossing needs min < v): the image without isosurfaces.
  {
    const pt::TransferFunction tf = ConstantTF(c, 0.3, 1.0).ToPT();
    pt::ReferenceRenderer plain, iso;
    reftest::Configure(plain, Slab(), tf, camera, W, H, Bg[0], Bg[1], Bg[2]);
    reftest::Configure(iso, Slab(), tf, camera, W, H, Bg[0], Bg[1], Bg[2]);
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<pt::Isosurface> surfaces;
    std::string error;
    PT_CHECK(pt::MakeIsosurfaces(
      { -inf, -5.0, S0, 1.2, 7.0, inf }, tf, pt::IsosurfaceStyle(), surfaces, error));
    PT_CHECK(error.empty());
    iso.SetIsosurfaces(surfaces);
    if (REF_RENDER(plain) && REF_RENDER(iso))
    {
      PT_CHECK(plain.GetImage() == iso.GetImage());
    }
  }
  // NaN: an error naming the index; the others kept, styled by index.
  {
    const pt::TransferFunction tf = ConstantTF(c, 0.3, 1.0).ToPT();
    pt::IsosurfaceStyle style;
    style.DefaultOpacity = 0.5;
    style.SetOpacity(2, 0.9);
    style.SetColor(2, 1.0, 0.0, 0.5);
    style.SetOpacity(3, 0.0); // dropped
    std::vector<pt::Isosurface> surfaces;
    std::string error;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    PT_CHECK(!pt::MakeIsosurfaces({ 0.7, nan, 0.2, 0.4 }, tf, style, surfaces, error));
    std::printf("NaN isovalue: \"%s\"\n", error.c_str());
    PT_CHECK(error.find("isovalue 1 is NaN") != std::string::npos);
    PT_CHECK(surfaces.size() == 2);
    if (surfaces.size() == 2)
    {
      PT_CHECK(surfaces[0].Value == 0.2 && surfaces[0].Opacity == 0.9 && surfaces[0].Color[2] == 0.5);
      PT_CHECK(surfaces[1].Value == 0.7 && surfaces[1].Opacity == 0.5 && surfaces[1].Color[1] == 0.6);
    }
  }
  // Crossings: (s0 >= v) != (s1 >= v).
  {
    const std::vector<pt::Isosurface> s = { Surface(0.2, 1, c), Surface(0.5, 1, c),
      Surface(0.5, 1, c), Surface(0.8, 1, c) };
    auto count = [&](double s0, double s1) {
      std::size_t first, last;
      pt::IsosurfaceCrossings(s, s0, s1, first, last);
      return static_cast<int>(last - first);
    };
    PT_CHECK(count(0.0, 1.0) == 4 && count(1.0, 0.0) == 4);
    // A crossing at a shared end: once, rising or falling.
    PT_CHECK(count(0.3, 0.5) + count(0.5, 0.7) == 2);
    PT_CHECK(count(0.7, 0.5) + count(0.5, 0.3) == 2);
    PT_CHECK(count(0.5, 0.5) == 0 && count(0.21, 0.49) == 0);
    // Rounding on either side of a shared end: snapped, still once.
    auto snapped = [&](double s0, double s1) {
      std::size_t first, last;
      pt::IsosurfaceCrossings(s, s0, s1, first, last, 1e-12);
      return static_cast<int>(last - first);
    };
    PT_CHECK(count(0.3, 0.5 - 1e-15) + count(0.5 + 1e-15, 0.7) == 0);
    PT_CHECK(snapped(0.3, 0.5 - 1e-15) + snapped(0.5 + 1e-15, 0.7) == 2);
    PT_CHECK(snapped(0.3, 0.5 + 1e-15) + snapped(0.5 - 1e-15, 0.7) == 2);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    PT_CHECK(count(nan, 0.6) == 0 && count(0.1, nan) == 0);
  }
}
} // namespace

int main()
{
  ConstantCases();
  PiecewiseCase();
  EdgeCases();
  return pttest::Finish("TestReferenceIsosurfaces");
}
