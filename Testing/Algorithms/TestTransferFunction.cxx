// The transfer function semantics of README.md, "Scene files": piecewise linear,
// clamped, and the two opacity models of the unit distance.
#include "ptTestUtilities.h"
#include "ptTransferFunction.h"

#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

int main()
{
  pt::TransferFunction tf;
  tf.SetColorPoints({ 0.0, 1.0 }, { { 0.0, 0.0, 1.0 }, { 1.0, 0.5, 0.0 } });
  tf.SetOpacityPoints({ 0.0, 0.5, 1.0 }, { 0.0, 0.5, 0.25 });
  tf.SetUnitDistance(2.0);

  double rgb[3];
  tf.Color(0.25, rgb);
  PT_NEAR(rgb[0], 0.25, 1e-15);
  PT_NEAR(rgb[1], 0.125, 1e-15);
  PT_NEAR(rgb[2], 0.75, 1e-15);
  tf.Color(-3.0, rgb); // clamped below
  PT_NEAR(rgb[2], 1.0, 0.0);
  tf.Color(7.0, rgb); // clamped above
  PT_NEAR(rgb[0], 1.0, 0.0);

  PT_NEAR(tf.Opacity(0.25), 0.25, 1e-15);
  PT_NEAR(tf.Opacity(0.75), 0.375, 1e-15);
  PT_NEAR(tf.Opacity(2.0), 0.25, 0.0);

  // The largest opacity over an interval: at its ends or a control point inside.
  PT_NEAR(tf.MaximumOpacityOver(0.1, 0.9), 0.5, 0.0);
  PT_NEAR(tf.MaximumOpacityOver(0.9, 0.1), 0.5, 0.0);
  PT_NEAR(tf.MaximumOpacityOver(0.6, 0.9), 0.45, 1e-15);
  PT_NEAR(tf.MaximumOpacityOver(-2.0, -1.0), 0.0, 0.0);

  // Where exact integration splits a segment: the control points of both
  // functions, plus where the opacity crosses the clamp (opacity 1 is
  // infinite extinction under VTK's model: clamped at MaximumOpacity).
  pt::TransferFunction opaque;
  opaque.SetColorPoints({ 0.0, 0.3, 1.0 }, { { 0, 0, 0 }, { 1, 1, 1 }, { 1, 0, 0 } });
  opaque.SetOpacityPoints({ 0.0, 0.5, 1.0 }, { 0.0, 1.0, 1.0 });
  const double upper = pt::TransferFunction::MaximumOpacity;
  PT_NEAR(opaque.GetUpperOpacity(), upper, 0.0);
  PT_NEAR(opaque.ClampedOpacity(0.75), upper, 0.0);
  PT_NEAR(opaque.ClampedOpacity(0.25), 0.5, 1e-15);
  std::vector<double> breaks = opaque.LinearPieceBreaks();
  PT_CHECK(breaks.size() == 5);
  if (breaks.size() == 5)
  {
    PT_NEAR(breaks[0], 0.0, 0.0);
    PT_NEAR(breaks[1], 0.3, 0.0);
    PT_NEAR(breaks[2], 0.5 * upper, 1e-15); // the opacity reaches the clamp
    PT_NEAR(breaks[3], 0.5, 0.0);
    PT_NEAR(breaks[4], 1.0, 0.0);
  }
  // Under the linear-tau model opacity 1 is finite extinction: no clamp, no extra point.
  opaque.SetOpacityModel(pt::OpacityModel::LinearTau);
  PT_NEAR(opaque.ClampedOpacity(0.75), 1.0, 0.0);
  PT_CHECK(opaque.LinearPieceBreaks().size() == 4);

  // Model "vtk": a slab of thickness d of opacity a: tau = -ln(1 - a) / d.
  tf.SetOpacityModel(pt::OpacityModel::Vtk);
  PT_NEAR(tf.Extinction(0.5), std::log(2.0) / 2.0, 1e-15);
  PT_NEAR(1.0 - std::exp(-tf.Extinction(0.5) * 2.0), 0.5, 1e-15);
  // Model "linear-tau": tau = a / d.
  tf.SetOpacityModel(pt::OpacityModel::LinearTau);
  PT_NEAR(tf.Extinction(0.5), 0.25, 1e-15);
  PT_NEAR(tf.Extinction(0.25), 0.125, 1e-15);
  // Opacity 1 stays finite under model "vtk".
  tf.SetOpacityPoints({ 0.0 }, { 1.0 });
  tf.SetOpacityModel(pt::OpacityModel::Vtk);
  PT_CHECK(std::isfinite(tf.Extinction(0.0)) && tf.Extinction(0.0) > 6.0);

  // From a vtkVolumeProperty: plain RGB nodes are taken exactly.
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(10.0, 1.0, 0.0, 0.0);
  color->AddRGBPoint(20.0, 0.0, 0.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(10.0, 0.0);
  opacity->AddPoint(20.0, 0.8);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(0.5);
  pt::TransferFunction fromProperty;
  std::string error;
  PT_CHECK(fromProperty.FromVolumeProperty(property, 0, error));
  PT_CHECK(fromProperty.GetColorScalars().size() == 2);
  PT_NEAR(fromProperty.GetUnitDistance(), 0.5, 0.0);
  fromProperty.Color(12.5, rgb);
  PT_NEAR(rgb[0], 0.75, 1e-12);
  PT_NEAR(rgb[2], 0.25, 1e-12);
  PT_NEAR(fromProperty.Opacity(15.0), 0.4, 1e-12);
  double vtkRGB[3];
  color->GetColor(17.0, vtkRGB);
  fromProperty.Color(17.0, rgb);
  PT_NEAR(rgb[0], vtkRGB[0], 1e-12);
  PT_NEAR(rgb[2], vtkRGB[2], 1e-12);

  // Non-linear nodes (midpoint) are sampled and still follow VTK's function.
  opacity->RemoveAllPoints();
  opacity->AddPoint(10.0, 0.0, 0.25, 0.0);
  opacity->AddPoint(20.0, 0.8);
  PT_CHECK(fromProperty.FromVolumeProperty(property, 0, error));
  for (double s = 10.0; s <= 20.0; s += 0.37)
  {
    PT_NEAR(fromProperty.Opacity(s), opacity->GetValue(s), 2e-3);
  }

  // A Diverging colour map (ParaView's default, Cool to Warm) is sampled;
  // fitted within 1/1024 it keeps far fewer nodes, its ends, and stays
  // within the tolerance of the sampled colour everywhere (checked between
  // the sampled nodes too), while opacity is untouched.
  {
    vtkNew<vtkColorTransferFunction> diverging;
    diverging->SetColorSpaceToDiverging();
    diverging->AddRGBPoint(0.0, 0.23, 0.299, 0.754);
    diverging->AddRGBPoint(100.0, 0.706, 0.016, 0.15);
    property->SetColor(diverging);
    property->SetScalarOpacityUnitDistance(1.0);
    PT_CHECK(fromProperty.FromVolumeProperty(property, 0, error));
    PT_CHECK(fromProperty.IsColorSampled());
    PT_CHECK(fromProperty.GetColorScalars().size() ==
      static_cast<std::size_t>(pt::TransferFunction::SampleCount));
    const double tolerance = 1.0 / 1024.0;
    const pt::TransferFunction fitted = fromProperty.WithColorWithin(tolerance);
    const std::size_t kept = fitted.GetColorScalars().size();
    std::printf("Cool to Warm: %zu sampled colour nodes fitted to %zu within 1/1024\n",
      fromProperty.GetColorScalars().size(), kept);
    PT_CHECK(kept >= 3 && kept <= 128);
    PT_CHECK(fitted.GetColorScalars().front() == 0.0 && fitted.GetColorScalars().back() == 100.0);
    double worst = 0.0;
    for (double x = -5.0; x <= 105.0; x += 0.0123)
    {
      double a[3], b[3];
      fromProperty.Color(x, a);
      fitted.Color(x, b);
      for (int c = 0; c < 3; ++c)
      {
        worst = std::max(worst, std::abs(a[c] - b[c]));
      }
    }
    std::printf("largest colour difference %.3g (tolerance %.3g)\n", worst, tolerance);
    PT_CHECK(worst <= tolerance * (1 + 1e-9));
    PT_CHECK(fitted.GetOpacityScalars() == fromProperty.GetOpacityScalars());
    // Also against VTK's own colour function between the samples.
    double vtkWorst = 0.0;
    for (double x = 0.0; x <= 100.0; x += 0.0123)
    {
      double a[3], b[3];
      diverging->GetColor(x, a);
      fitted.Color(x, b);
      for (int c = 0; c < 3; ++c)
      {
        vtkWorst = std::max(vtkWorst, std::abs(a[c] - b[c]));
      }
    }
    std::printf("largest difference from vtkColorTransferFunction %.3g\n", vtkWorst);
    PT_CHECK(vtkWorst <= 2 * tolerance);

    // A linear ramp sampled needs only its two ends; an RGB map is not sampled.
    pt::TransferFunction ramp;
    std::vector<double> xs;
    std::vector<std::array<double, 3>> cs;
    for (int i = 0; i <= 1000; ++i)
    {
      xs.push_back(i);
      cs.push_back({ { i / 1000.0, 0.5, 1.0 - i / 1000.0 } });
    }
    ramp.SetColorPoints(xs, cs);
    PT_CHECK(ramp.WithColorWithin(tolerance).GetColorScalars().size() == 2);
    vtkNew<vtkColorTransferFunction> rgbMap;
    rgbMap->AddRGBPoint(0.0, 0.0, 0.0, 1.0);
    rgbMap->AddRGBPoint(100.0, 1.0, 0.0, 0.0);
    property->SetColor(rgbMap);
    PT_CHECK(fromProperty.FromVolumeProperty(property, 0, error) && !fromProperty.IsColorSampled());
  }

  // A bad unit distance is an error, not a silent default.
  property->SetScalarOpacityUnitDistance(0.0);
  PT_CHECK(!fromProperty.FromVolumeProperty(property, 0, error) && !error.empty());

  return pttest::Finish("TestTransferFunction");
}
