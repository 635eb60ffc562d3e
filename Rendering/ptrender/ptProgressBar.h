/**
 * @file ptProgressBar.h
 * @brief ptrender's one-line progress bar for long stages, on a terminal only.
 *
 * A ProgressBar observes the vtkCommand::ProgressEvent of the objects given
 * to Observe() (a double in [0, 1] as call data) and draws
 *   ptrender: <label> [########............]  42%  3.1 s
 * on stderr, redrawn in place with '\r', once the stage has run for
 * `delay` seconds (1 by default: short stages print nothing; the
 * environment variable PTRENDER_PROGRESS_DELAY overrides it, e.g. 0 in
 * tests) and at most 10 times a second. A stage begins at the first event after construction or
 * after the previous stage ended, and ends at progress 1 or at Finish()
 * (also called by the destructor, so an exception leaves no half line):
 * the bar's line is then cleared. Enabled only when stderr is a terminal
 * (isatty), so redirected output and the tests' captured stderr never hold
 * a bar.
 */
#ifndef ptProgressBar_h
#define ptProgressBar_h

#include "vtkNew.h"
#include "vtkWeakPointer.h"

#include <chrono>
#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

class vtkCallbackCommand;
class vtkObject;

namespace ptrender
{
class ProgressBar
{
public:
  /// Draws on std::cerr when it is a terminal.
  explicit ProgressBar(std::string label);
  /// Draws on `out` when `enabled`, after `delay` seconds (for tests).
  ProgressBar(std::string label, std::ostream& out, bool enabled, double delay);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Follows `object`'s ProgressEvent (until this bar is destroyed).
  void Observe(vtkObject* object);
  /// One progress report, fraction in [0, 1].
  void Update(double fraction);
  /// Ends the stage: clears the bar's line if it was drawn.
  void Finish();

  /// Whether stderr is a terminal.
  static bool StderrIsTerminal();

private:
  using Clock = std::chrono::steady_clock;
  static void OnProgress(vtkObject*, unsigned long, void* clientData, void* callData);
  void Draw(double fraction, double seconds);

  std::string Label;
  std::ostream& Out;
  bool Enabled;
  double Delay;
  bool Running = false;
  bool Shown = false;
  std::size_t Width = 0; // of the last line drawn
  Clock::time_point Start;
  Clock::time_point LastDraw;
  vtkNew<vtkCallbackCommand> Callback;
  std::vector<std::pair<vtkWeakPointer<vtkObject>, unsigned long>> Observed;
};
} // namespace ptrender

#endif
