/**
 * @file ptHelp.h
 * @brief The words ptrender shows about its own command line.
 *
 * Usage is the one-line synopsis (printed first by --help and after every
 * malformed command line); HelpText() is what `ptrender --help` prints: the
 * synopsis, then every option, the report, the exit status and the progress
 * bar, with the mapper's method names filled in.
 */
#ifndef ptHelp_h
#define ptHelp_h

#include <string>

namespace ptrender
{
/// "usage: ptrender [--input FILE] ... [--help]"
extern const char* const Usage;

/// The mapper's method names, "classic, ..." (as vtkPTVolumeMapper::GetMethodName gives them).
std::string KnownMethods();

/// What `ptrender --help` prints on stdout.
std::string HelpText();
} // namespace ptrender

#endif
