// Diagnostics: VTK errors and warnings as ptrender's one-line messages (see ptDiagnostics.h).

#include "ptDiagnostics.h"

#include "ptScene.h" // For ptrender::Error

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkLogger.h"
#include "vtkOutputWindow.h"

#include <iostream>
#include <regex>

namespace ptrender
{

namespace
{
/**
 * Control characters and bytes that are not UTF-8 as '?': VTK 9.2's legacy
 * reader can print a buffer it never filled ("Unsupported data type: " and
 * whatever the memory held), and a line of ptrender's must stay text.
 */
std::string Printable(const std::string& s)
{
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();)
  {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const std::size_t length = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3
      : (c >> 3) == 0x1e                                          ? 4
                                                                  : 0;
    bool valid = length > 0 && i + length <= s.size() && (length > 1 || c >= 0x20 || c == '\n' ||
                                                           c == '\t' || c == '\r');
    for (std::size_t k = 1; valid && k < length; ++k)
    {
      valid = (static_cast<unsigned char>(s[i + k]) >> 6) == 0x2;
    }
    if (valid && c != 0x7f)
    {
      out.append(s, i, length);
      i += length;
    }
    else
    {
      out.push_back('?');
      ++i;
    }
  }
  return out;
}
}

std::string OneLine(const char* text)
{
  std::string s = Printable(text ? text : "");
  for (const char* prefix : { "ERROR: In ", "Warning: In ", "Generic Warning: In " })
  {
    if (s.rfind(prefix, 0) == 0)
    {
      const auto nl = s.find('\n');
      s = nl == std::string::npos ? std::string() : s.substr(nl + 1);
      break;
    }
  }
  static const std::regex pointer(R"( \(0x[0-9a-fA-F]+\))");
  static const std::regex space(R"(\s+)");
  s = std::regex_replace(s, pointer, "");
  s = std::regex_replace(s, space, " ");
  const auto b = s.find_first_not_of(' ');
  const auto e = s.find_last_not_of(' ');
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

Diagnostics::Diagnostics()
{
  this->Callback->SetCallback(&Diagnostics::OnEvent);
  this->Callback->SetClientData(this);
  // loguru would print a second, multi-line copy of every message.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkOutputWindow* window = vtkOutputWindow::GetInstance();
  window->SetDisplayMode(vtkOutputWindow::NEVER);
  this->Observe(window);
}

Diagnostics::~Diagnostics()
{
  vtkOutputWindow::GetInstance()->RemoveObserver(this->Callback);
}

void Diagnostics::Observe(vtkObject* object)
{
  object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
  object->AddObserver(vtkCommand::WarningEvent, this->Callback);
}

void Diagnostics::ObserveAlgorithm(vtkAlgorithm* algorithm, void* self)
{
  static_cast<Diagnostics*>(self)->Observe(algorithm);
}

void Diagnostics::Check(int status, const std::string& prefix)
{
  if (!this->FirstError.empty())
  {
    std::string message = prefix + this->FirstError;
    this->FirstError.clear();
    this->Messages.clear();
    throw Error(status, message);
  }
}

void Diagnostics::Note(const std::string& text)
{
  this->Messages.push_back("ptrender: note: " + text);
}

void Diagnostics::FlushMessages()
{
  for (const auto& line : this->Messages)
  {
    std::cerr << line << std::endl;
  }
  this->Messages.clear();
}

void Diagnostics::OnEvent(vtkObject*, unsigned long event, void* clientData, void* callData)
{
  auto* self = static_cast<Diagnostics*>(clientData);
  std::string text = OneLine(static_cast<const char*>(callData));
  if (text.empty())
  {
    text = "unspecified VTK error";
  }
  // VTK 9.2's legacy reader only warns when an ASCII array has fewer values
  // than it declares, and keeps the array with the rest never written: a
  // truncated file would render memory's contents. While a reader runs it
  // is an error.
  const bool incomplete = self->Stop && text.find("Error reading ascii data") != std::string::npos;
  if (event == vtkCommand::ErrorEvent || incomplete)
  {
    if (self->FirstError.empty())
    {
      self->FirstError = text;
    }
    if (self->Stop)
    {
      throw Error(2, text); // Check() gives the caller's message
    }
  }
  else
  {
    self->Messages.push_back("ptrender: warning: " + text);
  }
}

} // namespace ptrender
