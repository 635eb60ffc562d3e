/**
 * @file ptTiming.h
 * @brief The clock and number formats of ptrender's reports.
 *
 * Every stage ptrender reports ("[0.1234 s]") is timed with Clock and
 * printed with Fixed; the --frames JSON line gives the Median of the frames.
 */
#ifndef ptTiming_h
#define ptTiming_h

#include <chrono>
#include <string>
#include <vector>

namespace ptrender
{
using Clock = std::chrono::steady_clock;

/// Seconds from `since` until now.
double Seconds(Clock::time_point since);

/// `seconds` with `digits` decimals, as the reports print times.
std::string Fixed(double seconds, int digits = 4);

/// The median of `values`, 0 when there are none.
double Median(std::vector<double> values);
} // namespace ptrender

#endif
