#include "ptProgressBar.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkObject.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace ptrender
{
namespace
{
constexpr int BarCells = 30;
constexpr double RedrawSeconds = 0.1;


double DefaultDelay()
{
  const char* text = std::getenv("PTRENDER_PROGRESS_DELAY");
  char* end = nullptr;
  const double delay = text ? std::strtod(text, &end) : 1.0;
  return (text && end != text && delay >= 0.0) ? delay : 1.0;
}
} // namespace

ProgressBar::ProgressBar(std::string label)
  : ProgressBar(std::move(label), std::cerr, StderrIsTerminal(), DefaultDelay())
{
}

ProgressBar::ProgressBar(std::string label, std::ostream& out, bool enabled, double delay)
  : Label(std::move(label))
  , Out(out)
  , Enabled(enabled)
  , Delay(delay)
{
  this->Callback->SetClientData(this);
  this->Callback->SetCallback(&ProgressBar::OnProgress);
}

ProgressBar::~ProgressBar()
{
  for (auto& observed : this->Observed)
  {
    if (observed.first)
    {
      observed.first->RemoveObserver(observed.second);
    }
  }
  this->Finish();
}

bool ProgressBar::StderrIsTerminal()
{
  return isatty(STDERR_FILENO) != 0;
}

void ProgressBar::Observe(vtkObject* object)
{
  if (this->Enabled && object)
  {
    this->Observed.emplace_back(object, object->AddObserver(vtkCommand::ProgressEvent, this->Callback));
  }
}

void ProgressBar::OnProgress(vtkObject*, unsigned long, void* clientData, void* callData)
{
  if (callData)
  {
    static_cast<ProgressBar*>(clientData)->Update(*static_cast<double*>(callData));
  }
}

void ProgressBar::Update(double fraction)
{
  if (!this->Enabled)
  {
    return;
  }
  const Clock::time_point now = Clock::now();
  if (!this->Running)
  {
    this->Running = true;
    this->Start = now;
  }
  if (fraction >= 1.0)
  {
    this->Finish();
    return;
  }
  const double seconds = std::chrono::duration<double>(now - this->Start).count();
  if (seconds >= this->Delay &&
    (!this->Shown ||
      std::chrono::duration<double>(now - this->LastDraw).count() >= RedrawSeconds))
  {
    this->LastDraw = now;
    this->Draw(fraction, seconds);
  }
}

void ProgressBar::Draw(double fraction, double seconds)
{
  fraction = std::min(1.0, std::max(0.0, fraction));
  const int filled = static_cast<int>(fraction * BarCells);
  char tail[32];
  std::snprintf(tail, sizeof(tail), "] %3d%%  %.1f s", static_cast<int>(fraction * 100), seconds);
  const std::string line = "ptrender: " + this->Label + " [" + std::string(filled, '#') +
    std::string(BarCells - filled, '.') + tail;
  // Padded to cover a longer previous line.
  const std::size_t pad = this->Width > line.size() ? this->Width - line.size() : 0;
  this->Out << '\r' << line << std::string(pad, ' ') << std::flush;
  this->Width = std::max(this->Width, line.size());
  this->Shown = true;
}

void ProgressBar::Finish()
{
  if (this->Shown)
  {
    this->Out << '\r' << std::string(this->Width, ' ') << '\r' << std::flush;
  }
  this->Running = false;
  this->Shown = false;
  this->Width = 0;
}
} // namespace ptrender
