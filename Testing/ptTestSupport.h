// What every C++ test here shares: recording failed checks (the test
// returns EXIT_FAILURE when any failed) and counting VTK events (warnings,
// errors, progress) on an object. Header only, test code; the area headers
// (Algorithms/ptTestUtilities.h, Filters/ptFilterTestUtilities.h,
// Ordering/ptOrderingTestUtilities.h) build on it.
#ifndef ptTestSupport_h
#define ptTestSupport_h

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkObject.h"

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace pttest
{

inline int& Failures()
{
  static int failures = 0;
  return failures;
}

/// Records a failed check (and prints it).
inline bool Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::printf("FAILED: %s\n", what.c_str());
    ++Failures();
  }
  return ok;
}

inline int ExitCode()
{
  if (Failures())
  {
    std::printf("%d check(s) failed\n", Failures());
    return EXIT_FAILURE;
  }
  std::printf("all checks passed\n");
  return EXIT_SUCCESS;
}

/// Counts events of one kind on an object (warnings, errors, progress).
/// Observing also keeps VTK from printing those messages.
class EventCounter
{
public:
  EventCounter(vtkObject* object, unsigned long event)
    : Object(object)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback(&EventCounter::Handle);
    this->Tag = object->AddObserver(event, this->Callback);
  }
  ~EventCounter() { this->Object->RemoveObserver(this->Tag); }
  /// Forget what was counted so far.
  void Reset()
  {
    this->Count = 0;
    this->Progress.clear();
    this->LastMessage.clear();
  }
  int Count = 0;
  std::vector<double> Progress; // the values of ProgressEvent calls
  std::string LastMessage;
  std::function<void()> OnEvent;

private:
  static void Handle(vtkObject*, unsigned long event, void* clientData, void* callData)
  {
    auto self = static_cast<EventCounter*>(clientData);
    ++self->Count;
    if (event == vtkCommand::ProgressEvent && callData)
    {
      self->Progress.push_back(*static_cast<double*>(callData));
    }
    else if (callData)
    {
      self->LastMessage = static_cast<const char*>(callData);
    }
    if (self->OnEvent)
    {
      self->OnEvent();
    }
  }
  vtkObject* Object;
  unsigned long Tag = 0;
  vtkNew<vtkCallbackCommand> Callback;
};

} // namespace pttest

#endif
