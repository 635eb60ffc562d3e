#include "ptPointGradients.h"

#include "ptShading.h"

#include <cmath>

namespace pt
{

void PointGradientAccumulator::Reset(std::int64_t numberOfPoints)
{
  const std::size_t n = numberOfPoints > 0 ? static_cast<std::size_t>(numberOfPoints) : 0;
  this->Sums.assign(3 * n, 0.0);
  this->Weights.assign(n, 0.0);
}

void PointGradientAccumulator::AddCell(
  const std::int64_t ids[4], const double p[4][3], const double s[4])
{
  double g[3];
  if (!TetraScalarGradient(p, s, g))
  {
    return; // flat: no weight
  }
  // Six times the volume: |(p1 - p0) . ((p2 - p0) x (p3 - p0))|.
  double e[3][3];
  for (int v = 0; v < 3; ++v)
  {
    for (int k = 0; k < 3; ++k)
    {
      e[v][k] = p[v + 1][k] - p[0][k];
    }
  }
  const double volume = std::fabs(e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
    e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
    e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]));
  if (!(volume > 0.0) || !std::isfinite(volume))
  {
    return;
  }
  for (int v = 0; v < 4; ++v)
  {
    const std::int64_t id = ids[v];
    if (id < 0 || static_cast<std::size_t>(id) >= this->Weights.size())
    {
      continue;
    }
    this->Weights[static_cast<std::size_t>(id)] += volume;
    for (int k = 0; k < 3; ++k)
    {
      this->Sums[3 * static_cast<std::size_t>(id) + k] += volume * g[k];
    }
  }
}

void PointGradientAccumulator::Finish(std::vector<double>& gradients) const
{
  gradients.assign(this->Sums.size(), 0.0);
  for (std::size_t i = 0; i < this->Weights.size(); ++i)
  {
    const double w = this->Weights[i];
    if (w > 0.0 && std::isfinite(w))
    {
      for (int k = 0; k < 3; ++k)
      {
        const double v = this->Sums[3 * i + k] / w;
        gradients[3 * i + k] = std::isfinite(v) ? v : 0.0;
      }
    }
  }
}

bool BarycentricCoordinates(const double p[4][3], const double x[3], double lambda[4])
{
  // x - p0 = sum_i lambda_i e_i (i = 1..3): by Cramer's rule,
  // lambda_1 = (x - p0) . (e2 x e3) / det, and so on.
  double e[3][3], d[3];
  for (int k = 0; k < 3; ++k)
  {
    for (int v = 0; v < 3; ++v)
    {
      e[v][k] = p[v + 1][k] - p[0][k];
    }
    d[k] = x[k] - p[0][k];
  }
  auto cross = [](const double a[3], const double b[3], double out[3]) {
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
  };
  auto dot = [](const double a[3], const double b[3]) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  };
  double c[3][3];
  cross(e[1], e[2], c[0]);
  cross(e[2], e[0], c[1]);
  cross(e[0], e[1], c[2]);
  const double det = dot(e[0], c[0]);
  double l[3];
  for (int i = 0; i < 3; ++i)
  {
    l[i] = dot(d, c[i]) / det;
  }
  if (!(det != 0.0) || !std::isfinite(l[0] + l[1] + l[2]))
  {
    lambda[0] = lambda[1] = lambda[2] = lambda[3] = 0.25;
    return false;
  }
  lambda[1] = l[0];
  lambda[2] = l[1];
  lambda[3] = l[2];
  lambda[0] = 1.0 - l[0] - l[1] - l[2];
  return true;
}

void InterpolateGradient(const double lambda[4], const double* const g[4], double gradient[3])
{
  for (int k = 0; k < 3; ++k)
  {
    gradient[k] = lambda[0] * g[0][k] + lambda[1] * g[1][k] + lambda[2] * g[2][k] +
      lambda[3] * g[3][k];
  }
}

} // namespace pt
