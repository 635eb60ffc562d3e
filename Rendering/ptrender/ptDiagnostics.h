/**
 * @file ptDiagnostics.h
 * @brief How ptrender turns VTK's errors and warnings into its one-line messages.
 *
 * ptrender promises that every failure prints exactly one line on stderr,
 * "ptrender: error: ...", with exit status 2 (usage or input) or 1
 * (rendering), and that warnings and notes ("ptrender: warning: ...",
 * "ptrender: note: ...") are printed once a run has succeeded. VTK reports
 * through ErrorEvent / WarningEvent and its output window, with multi-line
 * texts; Diagnostics observes both, keeps the first error, and Check()
 * throws it as a ptrender::Error where the caller decides the status.
 */
#ifndef ptDiagnostics_h
#define ptDiagnostics_h

#include "vtkNew.h"

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkCallbackCommand;
class vtkObject;

namespace ptrender
{

/// "ERROR: In file.cxx, line 12\nvtkFoo (0x1234): message\n\n" -> "vtkFoo: message";
/// bytes that are not text become '?'.
std::string OneLine(const char* text);

/**
 * Observes ErrorEvent / WarningEvent on the objects ptrender drives and on
 * the output window (which every other VTK object reports to). The first
 * error is kept and Check() turns it into an Error; warnings (and notes) are
 * kept too and printed, one "ptrender: warning:" line each, when the run
 * succeeds. Constructing one silences VTK's own printing (loguru and the
 * output window), so there is one per run.
 */
class Diagnostics
{
public:
  Diagnostics();
  ~Diagnostics();
  Diagnostics(const Diagnostics&) = delete;
  Diagnostics& operator=(const Diagnostics&) = delete;

  /// Keeps `object`'s errors and warnings.
  void Observe(vtkObject* object);
  /// Observe() in the form ptrender::ReadDataSet calls for each reader.
  static void ObserveAlgorithm(vtkAlgorithm* algorithm, void* self);

  /**
   * Throws Error(status, prefix + first error) if any error was reported;
   * the warnings that came with it are dropped (one line per failure).
   */
  void Check(int status, const std::string& prefix);

  /// A "ptrender: note:" line, printed with the warnings.
  void Note(const std::string& text);

  /**
   * Prints the warnings and notes, one line each, on stderr. Called once
   * the run has succeeded, so that a failure is always exactly one line.
   */
  void FlushMessages();

  /**
   * While one lives, the first error ends what reports it: the observer
   * keeps it (Check() turns it into the Error as before) and throws an
   * Error at once, so the reader that reported it goes no further. Why:
   * VTK 9.2's legacy readers go on after some of their own errors and then
   * crash (a FIELD section that does not parse: ReadFieldData reports it
   * and returns null, which the reader then deletes; a segfault in
   * ptrender). ptrender fails on any reader error anyway, so only where it
   * stops changes; the abandoned reader is destroyed as the Error unwinds.
   * The legacy reader's warning "Error reading ascii data" (an array with
   * fewer values than declared, the rest never written) is an error here.
   */
  class StopAtFirstError
  {
  public:
    explicit StopAtFirstError(Diagnostics& diagnostics)
      : Owner(diagnostics)
    {
      this->Owner.Stop = true;
    }
    ~StopAtFirstError() { this->Owner.Stop = false; }
    StopAtFirstError(const StopAtFirstError&) = delete;
    StopAtFirstError& operator=(const StopAtFirstError&) = delete;

  private:
    Diagnostics& Owner;
  };

private:
  static void OnEvent(vtkObject*, unsigned long event, void* clientData, void* callData);

  vtkNew<vtkCallbackCommand> Callback;
  std::string FirstError;
  std::vector<std::string> Messages;
  bool Stop = false; // StopAtFirstError
};

} // namespace ptrender

#endif
