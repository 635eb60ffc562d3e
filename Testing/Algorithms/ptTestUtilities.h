// Small assertion helpers shared by the algorithm unit tests.
#ifndef ptTestUtilities_h
#define ptTestUtilities_h

#include "ptTestSupport.h" // Failures

#include <cmath>
#include <cstdio>

namespace pttest
{
inline void Check(bool ok, const char* what, int line)
{
  if (!ok)
  {
    std::printf("FAIL (line %d): %s\n", line, what);
    ++Failures();
  }
}

inline void Near(double got, double want, double tol, const char* what, int line)
{
  if (!(std::fabs(got - want) <= tol))
  {
    std::printf("FAIL (line %d): %s: got %.12g, want %.12g (tolerance %g)\n", line, what, got,
      want, tol);
    ++Failures();
  }
}

inline int Finish(const char* name)
{
  std::printf("%s: %d failure(s)\n", name, Failures());
  return Failures() == 0 ? 0 : 1;
}
} // namespace pttest

#define PT_CHECK(cond) pttest::Check((cond), #cond, __LINE__)
#define PT_NEAR(got, want, tol) pttest::Near((got), (want), (tol), #got, __LINE__)

#endif
