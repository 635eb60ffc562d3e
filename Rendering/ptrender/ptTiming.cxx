// Timing and number formats of ptrender's reports (see ptTiming.h).

#include "ptTiming.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace ptrender
{

double Seconds(Clock::time_point since)
{
  return std::chrono::duration<double>(Clock::now() - since).count();
}

std::string Fixed(double seconds, int digits)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << seconds;
  return s.str();
}

double Median(std::vector<double> values)
{
  if (values.empty())
  {
    return 0;
  }
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

} // namespace ptrender
