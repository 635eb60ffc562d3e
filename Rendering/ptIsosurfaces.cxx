#include "ptIsosurfaces.h"

#include "ptTransferFunction.h"

#include "vtkContourValues.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pt
{

void IsosurfaceStyle::SetOpacity(int index, double opacity)
{
  if (index < 0)
  {
    return;
  }
  if (static_cast<std::size_t>(index) >= this->Opacity.size())
  {
    this->Opacity.resize(static_cast<std::size_t>(index) + 1, -1.0);
  }
  this->Opacity[index] = std::isnan(opacity) ? -1.0 : std::min(opacity, 1.0);
}

double IsosurfaceStyle::GetOpacity(int index) const
{
  return index >= 0 && static_cast<std::size_t>(index) < this->Opacity.size() ? this->Opacity[index]
                                                                              : -1.0;
}

void IsosurfaceStyle::SetColor(int index, double r, double g, double b)
{
  if (index < 0)
  {
    return;
  }
  if (static_cast<std::size_t>(index) >= this->Color.size())
  {
    this->Color.resize(static_cast<std::size_t>(index) + 1, { { -1.0, -1.0, -1.0 } });
  }
  this->Color[index] = { { r, g, b } };
}

std::array<double, 3> IsosurfaceStyle::GetColor(int index) const
{
  return index >= 0 && static_cast<std::size_t>(index) < this->Color.size()
    ? this->Color[index]
    : std::array<double, 3>{ { -1.0, -1.0, -1.0 } };
}

void IsosurfaceStyle::Clear()
{
  this->DefaultOpacity = -1.0;
  this->Opacity.clear();
  this->Color.clear();
}

bool MakeIsosurfaces(const std::vector<double>& values, const TransferFunction& tf,
  const IsosurfaceStyle& style, std::vector<Isosurface>& surfaces, std::string& error)
{
  surfaces.clear();
  error.clear();
  std::ostringstream nan;
  int nanCount = 0;
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    const int index = static_cast<int>(i);
    const double v = values[i];
    if (std::isnan(v))
    {
      nan << (nanCount++ ? ", " : "") << index;
      continue;
    }
    Isosurface s;
    s.Value = v;
    double a = style.GetOpacity(index);
    if (a < 0.0)
    {
      a = style.DefaultOpacity;
    }
    if (a < 0.0)
    {
      // VTK's isosurface blend: the scalar opacity at the value (the
      // function's end value beyond its ends, as for the volume).
      a = std::isfinite(v) ? tf.Opacity(v) : 0.0;
    }
    s.Opacity = std::min(std::max(a, 0.0), 1.0);
    const std::array<double, 3> c = style.GetColor(index);
    if (c[0] >= 0.0)
    {
      for (int k = 0; k < 3; ++k)
      {
        s.Color[k] = std::min(std::max(c[k], 0.0), 1.0);
      }
    }
    else if (std::isfinite(v))
    {
      tf.Color(v, s.Color.data());
    }
    if (s.Opacity > 0.0)
    {
      surfaces.push_back(s);
    }
  }
  std::stable_sort(surfaces.begin(), surfaces.end(),
    [](const Isosurface& a, const Isosurface& b) { return a.Value < b.Value; });
  if (nanCount > 0)
  {
    error = std::string(nanCount > 1 ? "isovalues " : "isovalue ") + nan.str() +
      (nanCount > 1 ? " are" : " is") + " NaN (not a number): not drawn";
    return false;
  }
  return true;
}

bool MakeIsosurfaces(vtkContourValues* values, const TransferFunction& tf,
  const IsosurfaceStyle& style, std::vector<Isosurface>& surfaces, std::string& error)
{
  std::vector<double> v;
  if (values)
  {
    const int n = values->GetNumberOfContours();
    for (int i = 0; i < n; ++i)
    {
      v.push_back(values->GetValue(i));
    }
  }
  return MakeIsosurfaces(v, tf, style, surfaces, error);
}

namespace
{
bool Below(double s, const Isosurface& iso)
{
  return s < iso.Value;
}

// s, or the isovalue within `snap` of it.
double Snap(const std::vector<Isosurface>& surfaces, double s, double snap)
{
  if (!(snap > 0.0))
  {
    return s;
  }
  const auto it = std::upper_bound(surfaces.begin(), surfaces.end(), s, Below);
  if (it != surfaces.end() && it->Value - s <= snap)
  {
    return it->Value;
  }
  if (it != surfaces.begin() && s - (it - 1)->Value <= snap)
  {
    return (it - 1)->Value;
  }
  return s;
}
} // namespace

void IsosurfaceCrossings(const std::vector<Isosurface>& surfaces, double s0, double s1,
  std::size_t& first, std::size_t& last, double snap)
{
  s0 = Snap(surfaces, s0, snap);
  s1 = Snap(surfaces, s1, snap);
  // (s0 >= v) != (s1 >= v)  <=>  min(s0, s1) < v <= max(s0, s1).
  const double lo = std::min(s0, s1);
  const double hi = std::max(s0, s1);
  const auto below = Below;
  first = static_cast<std::size_t>(
    std::upper_bound(surfaces.begin(), surfaces.end(), lo, below) - surfaces.begin());
  last = static_cast<std::size_t>(
    std::upper_bound(surfaces.begin(), surfaces.end(), hi, below) - surfaces.begin());
  if (!(lo < hi) || last < first)
  {
    last = first;
  }
}

} // namespace pt
