#include "ptTransferFunction.h"

#include "vtkColorTransferFunction.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace pt
{
namespace
{

// Index i such that s[i] <= x < s[i+1] for x inside (s sorted, size >= 2).
inline std::size_t Segment(const std::vector<double>& s, double x)
{
  auto it = std::upper_bound(s.begin(), s.end(), x);
  std::size_t i = static_cast<std::size_t>(it - s.begin());
  return std::min(std::max<std::size_t>(i, 1), s.size() - 1) - 1;
}

bool IsPlainPiecewise(vtkPiecewiseFunction* f)
{
  double node[4];
  for (int i = 0; i < f->GetSize(); ++i)
  {
    f->GetNodeValue(i, node);
    if (node[2] != 0.5 || node[3] != 0.0)
    {
      return false;
    }
  }
  return true;
}

bool IsPlainColor(vtkColorTransferFunction* f)
{
  if (f->GetColorSpace() != VTK_CTF_RGB)
  {
    return false;
  }
  double node[6];
  for (int i = 0; i < f->GetSize(); ++i)
  {
    f->GetNodeValue(i, node);
    if (node[4] != 0.5 || node[5] != 0.0)
    {
      return false;
    }
  }
  return true;
}
} // namespace

void TransferFunction::SetColorPoints(
  const std::vector<double>& s, const std::vector<std::array<double, 3>>& rgb)
{
  this->ColorS = s;
  this->ColorValues = rgb;
}

void TransferFunction::SetOpacityPoints(const std::vector<double>& s, const std::vector<double>& a)
{
  this->OpacityS = s;
  this->OpacityValues = a;
}

void TransferFunction::ToVolumeProperty(vtkVolumeProperty* property, int component) const
{
  // VTK's AddRGBPoint and AddPoint sort all nodes after each one (10,000
  // nodes took 20 s); strictly increasing nodes, which need no duplicate
  // check, go in at once, the same nodes (midpoint 0.5, sharpness 0).
  vtkNew<vtkColorTransferFunction> color;
  color->SetColorSpaceToRGB();
  color->ClampingOn();
  if (std::adjacent_find(this->ColorS.begin(), this->ColorS.end(), std::greater_equal<double>()) ==
    this->ColorS.end())
  {
    vtkNew<vtkDoubleArray> x;
    vtkNew<vtkDoubleArray> rgb;
    rgb->SetNumberOfComponents(3);
    for (std::size_t i = 0; i < this->ColorS.size(); ++i)
    {
      x->InsertNextValue(this->ColorS[i]);
      rgb->InsertNextTuple(this->ColorValues[i].data());
    }
    color->AllowDuplicateScalarsOn(); // AddRGBPoints' condition: no duplicate check
    color->AddRGBPoints(x, rgb);
    color->AllowDuplicateScalarsOff();
  }
  else
  {
    for (std::size_t i = 0; i < this->ColorS.size(); ++i)
    {
      const auto& rgb = this->ColorValues[i];
      color->AddRGBPoint(this->ColorS[i], rgb[0], rgb[1], rgb[2]);
    }
  }
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->ClampingOn();
  if (std::adjacent_find(this->OpacityS.begin(), this->OpacityS.end(),
        std::greater_equal<double>()) == this->OpacityS.end())
  {
    std::vector<double> xy;
    for (std::size_t i = 0; i < this->OpacityS.size(); ++i)
    {
      xy.push_back(this->OpacityS[i]);
      xy.push_back(this->OpacityValues[i]);
    }
    opacity->FillFromDataPointer(static_cast<int>(this->OpacityS.size()), xy.data());
  }
  else
  {
    for (std::size_t i = 0; i < this->OpacityS.size(); ++i)
    {
      opacity->AddPoint(this->OpacityS[i], this->OpacityValues[i]);
    }
  }
  property->SetColor(component, color);
  property->SetScalarOpacity(component, opacity);
  property->SetScalarOpacityUnitDistance(component, this->UnitDistance);
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();
}

bool TransferFunction::FromVolumeProperty(
  vtkVolumeProperty* property, int component, std::string& error)
{
  vtkPiecewiseFunction* opacity = property ? property->GetScalarOpacity(component) : nullptr;
  if (!opacity || opacity->GetSize() == 0)
  {
    error = "the volume property has no scalar opacity function";
    return false;
  }
  this->UnitDistance = property->GetScalarOpacityUnitDistance(component);
  if (!(this->UnitDistance > 0.0))
  {
    error = "the scalar opacity unit distance must be positive";
    return false;
  }

  this->OpacityS.clear();
  this->OpacityValues.clear();
  if (IsPlainPiecewise(opacity))
  {
    double node[4];
    for (int i = 0; i < opacity->GetSize(); ++i)
    {
      opacity->GetNodeValue(i, node);
      this->OpacityS.push_back(node[0]);
      this->OpacityValues.push_back(node[1]);
    }
  }
  else
  {
    double range[2];
    opacity->GetRange(range);
    std::vector<double> table(SampleCount);
    opacity->GetTable(range[0], range[1], SampleCount, table.data());
    for (int i = 0; i < SampleCount; ++i)
    {
      this->OpacityS.push_back(range[0] + (range[1] - range[0]) * i / (SampleCount - 1));
      this->OpacityValues.push_back(table[i]);
    }
  }

  this->ColorS.clear();
  this->ColorValues.clear();
  this->ColorSampled = false;
  if (property->GetColorChannels(component) == 1)
  {
    vtkPiecewiseFunction* gray = property->GetGrayTransferFunction(component);
    double node[4];
    for (int i = 0; i < gray->GetSize(); ++i)
    {
      gray->GetNodeValue(i, node);
      this->ColorS.push_back(node[0]);
      this->ColorValues.push_back({ node[1], node[1], node[1] });
    }
  }
  else
  {
    vtkColorTransferFunction* color = property->GetRGBTransferFunction(component);
    if (IsPlainColor(color))
    {
      double node[6];
      for (int i = 0; i < color->GetSize(); ++i)
      {
        color->GetNodeValue(i, node);
        this->ColorS.push_back(node[0]);
        this->ColorValues.push_back({ node[1], node[2], node[3] });
      }
    }
    else if (color->GetSize() > 0)
    {
      double range[2];
      color->GetRange(range);
      std::vector<double> table(3 * SampleCount);
      color->GetTable(range[0], range[1], SampleCount, table.data());
      for (int i = 0; i < SampleCount; ++i)
      {
        this->ColorS.push_back(range[0] + (range[1] - range[0]) * i / (SampleCount - 1));
        this->ColorValues.push_back({ table[3 * i], table[3 * i + 1], table[3 * i + 2] });
      }
      this->ColorSampled = true;
    }
  }
  if (this->ColorS.empty())
  {
    this->ColorS.push_back(0.0);
    this->ColorValues.push_back({ 1.0, 1.0, 1.0 });
  }
  return true;
}

TransferFunction TransferFunction::WithColorWithin(double tolerance) const
{
  TransferFunction fitted = *this;
  const std::size_t n = this->ColorS.size();
  if (n < 3)
  {
    return fitted;
  }
  const auto& xs = this->ColorS;
  const auto& cs = this->ColorValues;
  // Does the chord from node i to node j stay within tolerance of every node between?
  auto chordFits = [&](std::size_t i, std::size_t j) {
    const double span = xs[j] - xs[i];
    for (std::size_t k = i + 1; k < j; ++k)
    {
      const double t = span > 0.0 ? (xs[k] - xs[i]) / span : 0.0;
      for (int c = 0; c < 3; ++c)
      {
        if (std::abs(cs[i][c] + t * (cs[j][c] - cs[i][c]) - cs[k][c]) > tolerance)
        {
          return false;
        }
      }
    }
    return true;
  };
  fitted.ColorS.assign(1, xs[0]);
  fitted.ColorValues.assign(1, cs[0]);
  std::size_t i = 0;
  while (i + 1 < n)
  {
    // The farthest node the chord from i reaches: doubling, then bisection.
    std::size_t good = i + 1, step = 1;
    while (good + step < n && chordFits(i, good + step))
    {
      good += step;
      step *= 2;
    }
    std::size_t bad = std::min(n, good + step);
    while (bad - good > 1)
    {
      const std::size_t mid = good + (bad - good) / 2;
      if (mid < n && chordFits(i, mid))
      {
        good = mid;
      }
      else
      {
        bad = mid;
      }
    }
    fitted.ColorS.push_back(xs[good]);
    fitted.ColorValues.push_back(cs[good]);
    i = good;
  }
  return fitted;
}

void TransferFunction::Color(double s, double rgb[3]) const
{
  const auto& xs = this->ColorS;
  if (xs.empty())
  {
    rgb[0] = rgb[1] = rgb[2] = 1.0;
    return;
  }
  if (xs.size() == 1 || s <= xs.front())
  {
    const auto& c = this->ColorValues.front();
    rgb[0] = c[0];
    rgb[1] = c[1];
    rgb[2] = c[2];
    return;
  }
  if (s >= xs.back())
  {
    const auto& c = this->ColorValues.back();
    rgb[0] = c[0];
    rgb[1] = c[1];
    rgb[2] = c[2];
    return;
  }
  const std::size_t i = Segment(xs, s);
  const double t = (s - xs[i]) / (xs[i + 1] - xs[i]);
  const auto& c0 = this->ColorValues[i];
  const auto& c1 = this->ColorValues[i + 1];
  for (int k = 0; k < 3; ++k)
  {
    rgb[k] = c0[k] + t * (c1[k] - c0[k]);
  }
}

double TransferFunction::Opacity(double s) const
{
  const auto& xs = this->OpacityS;
  if (xs.empty())
  {
    return 0.0;
  }
  if (xs.size() == 1 || s <= xs.front())
  {
    return this->OpacityValues.front();
  }
  if (s >= xs.back())
  {
    return this->OpacityValues.back();
  }
  const std::size_t i = Segment(xs, s);
  const double t = (s - xs[i]) / (xs[i + 1] - xs[i]);
  return this->OpacityValues[i] + t * (this->OpacityValues[i + 1] - this->OpacityValues[i]);
}

double TransferFunction::MaximumOpacityOver(double s0, double s1) const
{
  if (s1 < s0)
  {
    std::swap(s0, s1);
  }
  double result = std::max(this->Opacity(s0), this->Opacity(s1));
  // Piecewise linear: the maximum inside is at a control point.
  auto first = std::upper_bound(this->OpacityS.begin(), this->OpacityS.end(), s0);
  for (auto it = first; it != this->OpacityS.end() && *it < s1; ++it)
  {
    result = std::max(result, this->OpacityValues[it - this->OpacityS.begin()]);
  }
  return result;
}

double TransferFunction::GetUpperOpacity() const
{
  return this->Model == OpacityModel::Vtk ? MaximumOpacity : 1.0;
}

double TransferFunction::ClampedOpacity(double s) const
{
  return std::min(std::max(this->Opacity(s), 0.0), this->GetUpperOpacity());
}

std::vector<double> TransferFunction::LinearPieceBreaks() const
{
  std::vector<double> breaks = this->ColorS;
  breaks.insert(breaks.end(), this->OpacityS.begin(), this->OpacityS.end());
  const double upper = this->GetUpperOpacity();
  for (std::size_t i = 0; i + 1 < this->OpacityS.size(); ++i)
  {
    const double s0 = this->OpacityS[i];
    const double s1 = this->OpacityS[i + 1];
    const double a0 = this->Opacity(s0);
    const double a1 = this->Opacity(s1);
    for (double level : { 0.0, upper })
    {
      if ((a0 - level) * (a1 - level) < 0.0)
      {
        breaks.push_back(s0 + (s1 - s0) * (level - a0) / (a1 - a0));
      }
    }
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  return breaks;
}

double TransferFunction::Extinction(double s) const
{
  const double a = std::min(std::max(this->Opacity(s), 0.0), 1.0);
  if (this->Model == OpacityModel::LinearTau)
  {
    return a / this->UnitDistance;
  }
  return -std::log1p(-std::min(a, MaximumOpacity)) / this->UnitDistance;
}

} // namespace pt
