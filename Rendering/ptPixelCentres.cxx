#include "ptPixelCentres.h"

#include <algorithm>
#include <cmath>

namespace pt
{
namespace
{
// Whether [lo - margin, hi + margin] holds some k + 0.5 with k in [0, size).
bool HoldsCentre(double lo, double hi, int size, double margin)
{
  // The first and the last centre index inside the interval, in double:
  // the coordinates may lie far outside the target.
  const double first = std::max(std::ceil(lo - margin - 0.5), 0.0);
  const double last = std::min(std::floor(hi + margin - 0.5), static_cast<double>(size) - 1.0);
  return first <= last;
}
}

bool BoxCoversPixelCentre(const double points[][2], int n, int width, int height, double margin)
{
  if (n <= 0 || width <= 0 || height <= 0)
  {
    return false;
  }
  double lo[2] = { points[0][0], points[0][1] };
  double hi[2] = { lo[0], lo[1] };
  for (int i = 0; i < n; ++i)
  {
    for (int k = 0; k < 2; ++k)
    {
      if (!std::isfinite(points[i][k]))
      {
        return true;
      }
      lo[k] = std::min(lo[k], points[i][k]);
      hi[k] = std::max(hi[k], points[i][k]);
    }
  }
  return HoldsCentre(lo[0], hi[0], width, margin) && HoldsCentre(lo[1], hi[1], height, margin);
}

} // namespace pt
