// ptrender's command line through CLI11 (see ptOptions.h).
//
// CLI11 finds the options and collects their values (a value is the next
// argument whatever it looks like, so `--input --scalar` reads a file named
// "--scalar"); it neither converts nor checks them. Parser then walks
// CLI11's parse order, checking and storing each use of an option with
// ptrender's own message, and stops at the first mistake or at --help, as
// ptrender's hand-written parser did: an argument CLI11 does not know is
// reported in its place, and a value missing at the end of the command line
// (it can only be at the end) last. CLI11 also reads --option=value.

#include "ptOptions.h"

#include "ptHelp.h"
#include "ptScene.h" // For ptrender::Error, OpacityModelFromName

#include <vtk_cli11.h>
#include <vtksys/SystemTools.hxx>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <sstream>
#include <vector>

namespace ptrender
{
namespace
{

/// A malformed command line: the message and the usage line, as one line.
[[noreturn]] void UsageError(const std::string& what)
{
  throw Error(2, what + "; " + Usage);
}

/// A bad option value: the message alone.
[[noreturn]] void ValueError(const std::string& what)
{
  throw Error(2, what);
}

bool ParseInt(const std::string& text, long lo, long hi, int& value)
{
  if (text.empty())
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (errno != 0 || *end != '\0' || v < lo || v > hi)
  {
    return false;
  }
  value = static_cast<int>(v);
  return true;
}

using Values = std::vector<std::string>;

/// ptrender's options declared to CLI11, each with how one use of it is checked and stored.
class Parser
{
public:
  explicit Parser(Options& options);
  /// False when --help was asked for.
  bool Parse(int argc, char* argv[]);

private:
  struct Rule
  {
    int Count;                               ///< values per use; 0: a flag
    std::function<void(const Values&)> Use;  ///< checks and stores one use's values (a flag's: 1)
    std::function<void(const Values&)> Lack; ///< the command line ended inside a use
  };
  void Flag(const char* names, std::function<void()> use);
  void Value(const char* name, const char* needs, std::function<void(const std::string&)> use);
  void Add(CLI::Option* option, Rule rule);
  bool UseInOrder();
  const CLI::Option* LackingValue(const CLI::ParseError& error) const;
  static int FirstUnknown(int argc, char* argv[]);

  Options& Opt;
  CLI::App App{ "ptrender" };
  std::map<const CLI::Option*, Rule> Rules;
  bool Help = false;
};

Parser::Parser(Options& opt)
  : Opt(opt)
{
  this->App.set_help_flag(); // ptrender prints its own help (ptHelp.h)
  this->App.allow_extras();  // and reports what it does not know itself
  this->Flag("-h,--help", [this] { this->Help = true; });
  this->Value("--input", "a file name", [&](const std::string& v) { opt.Input = v; });
  this->Value("--scalar", "an array name", [&](const std::string& v) {
    if (v.empty())
    {
      ValueError("--scalar needs a non-empty array name");
    }
    opt.Scalar = v;
  });
  this->Value("--component", "a component index or 'magnitude'", [&](const std::string& v) {
    if (v == "magnitude")
    {
      opt.Component = -1;
    }
    else if (!ParseInt(v, 0, 1 << 20, opt.Component))
    {
      ValueError("--component must be a component index >= 0 or 'magnitude', got '" + v + "'");
    }
  });
  this->Value("--tf", "a tf.json file name", [&](const std::string& v) { opt.TF = v; });
  this->Value("--camera", "a camera.json file name", [&](const std::string& v) { opt.Camera = v; });

  // --size W H: two values, one message for every way of getting them wrong.
  auto badSize = [](const Values& got) {
    std::string text;
    for (const std::string& v : got)
    {
      text += (text.empty() ? "" : " ") + v;
    }
    ValueError("--size needs two integers W H in [1, 16384], got '" + text + "'");
  };
  Rule size;
  size.Count = 2;
  size.Use = [&opt, badSize](const Values& v) {
    if (!ParseInt(v[0], 1, 16384, opt.Size[0]) || !ParseInt(v[1], 1, 16384, opt.Size[1]))
    {
      badSize(v);
    }
  };
  size.Lack = badSize;
  this->Add(this->App.add_option("--size")->type_size(2), size);

  this->Value("--method", "a method name", [&](const std::string& v) {
    opt.Reference = v == "reference";
    opt.Method =
      opt.Reference ? vtkPTVolumeMapper::CLASSIC : vtkPTVolumeMapper::GetMethodFromName(v.c_str());
    if (opt.Method < 0)
    {
      ValueError("unknown method '" + v +
        "' (reference: the exact CPU reference renderer; the mapper's methods, known: " +
        KnownMethods() + ")");
    }
  });
  this->Value("--sort", "an ordering name", [&](const std::string& v) {
    opt.Ordering = vtkPTVolumeMapper::GetOrderingFromName(v.c_str());
    if (opt.Ordering < 0 || opt.Ordering == vtkPTVolumeMapper::ORDERING_CUSTOM)
    {
      ValueError("unknown ordering '" + v + "' (known: automatic centroid mpvo order-independent)");
    }
  });
  this->Value("--blend", "a blend mode name", [&](const std::string& v) {
    opt.Blend = vtkPTVolumeMapper::GetBlendModeFromName(v.c_str());
    if (opt.Blend < 0)
    {
      ValueError("--blend must be composite, maximum, minimum or average, got '" + v + "'");
    }
  });
  this->Value("--integration", "exponential or linear", [&](const std::string& v) {
    if (v == "exponential")
    {
      opt.Integration = vtkPTVolumeMapper::EXPONENTIAL;
    }
    else if (v == "linear")
    {
      opt.Integration = vtkPTVolumeMapper::LINEAR;
    }
    else
    {
      ValueError("--integration must be exponential or linear, got '" + v + "'");
    }
  });
  this->Value("--opacity-model", "vtk or linear-tau", [&](const std::string& v) {
    opt.OpacityModel = v;
    if (OpacityModelFromName(v) < 0)
    {
      ValueError("--opacity-model must be vtk or linear-tau, got '" + v + "'");
    }
  });
  this->Value("--output", "a .png file name", [&](const std::string& v) { opt.Output = v; });
  this->Value("--raw", "a .npy file name", [&](const std::string& v) { opt.Raw = v; });
  this->Value("--frames", "a number of frames", [&](const std::string& v) {
    if (!ParseInt(v, 1, 1000000, opt.Frames))
    {
      ValueError("--frames needs a positive integer, got '" + v + "'");
    }
  });
  // --interactive [RATE]: the value is optional (CLI11 gives "" without one).
  Rule interactive;
  interactive.Count = 1;
  interactive.Use = [&opt](const Values& v) {
    if (v[0].empty())
    {
      opt.Interactive = DefaultInteractiveRate;
      return;
    }
    char* end = nullptr;
    errno = 0;
    const double rate = std::strtod(v[0].c_str(), &end);
    if (errno != 0 || *end != '\0' || !(rate >= 1.0 && rate <= 1.0e6))
    {
      ValueError("--interactive needs a frame rate in [1, 1e6] frames per second (below 1 a "
                 "VTK render is a still one), got '" + v[0] + "'");
    }
    opt.Interactive = rate;
  };
  interactive.Lack = [](const Values&) {}; // never: the value is optional
  this->Add(this->App.add_option("--interactive")->expected(0, 1), interactive);
  // Shading: --shade, its coefficients, --light X Y Z.
  this->Flag("--shade", [&] { opt.Shade = true; });
  auto coefficient = [this](const char* name, double lo, double hi, double& out) {
    this->Value(name, "a number", [name, lo, hi, &out](const std::string& v) {
      char* end = nullptr;
      errno = 0;
      const double x = std::strtod(v.c_str(), &end);
      if (v.empty() || errno != 0 || *end != '\0' || !(x >= lo && x <= hi))
      {
        std::ostringstream text;
        text << name << " needs a number in [" << lo << ", " << hi << "], got '" << v << "'";
        ValueError(text.str());
      }
      out = x;
    });
  };
  // vtkVolumeProperty's ranges.
  coefficient("--ambient", 0.0, 1.0, opt.Ambient);
  coefficient("--diffuse", 0.0, 1.0, opt.Diffuse);
  coefficient("--specular", 0.0, 1.0, opt.Specular);
  coefficient("--specular-power", 0.0, 128.0, opt.SpecularPower);
  this->Value("--shade-gradient", "cell or smoothed", [&](const std::string& v) {
    if (v != "cell" && v != "smoothed")
    {
      ValueError("--shade-gradient must be cell or smoothed, got '" + v + "'");
    }
    opt.SmoothedGradient = v == "smoothed";
  });
  auto badLight = [](const Values& got) {
    std::string text;
    for (const std::string& v : got)
    {
      text += (text.empty() ? "" : " ") + v;
    }
    ValueError("--light needs three finite numbers X Y Z, not all 0, got '" + text + "'");
  };
  Rule light;
  light.Count = 3;
  light.Use = [&opt, badLight](const Values& v) {
    double xyz[3];
    for (int k = 0; k < 3; ++k)
    {
      char* end = nullptr;
      errno = 0;
      xyz[k] = std::strtod(v[k].c_str(), &end);
      if (v[k].empty() || errno != 0 || *end != '\0' || !std::isfinite(xyz[k]))
      {
        badLight(v);
      }
    }
    if (xyz[0] == 0.0 && xyz[1] == 0.0 && xyz[2] == 0.0)
    {
      badLight(v);
    }
    opt.Lights.insert(opt.Lights.end(), xyz, xyz + 3);
  };
  light.Lack = badLight;
  this->Add(this->App.add_option("--light")->type_size(3), light);
  // --isosurface V[:A]: a value (any number, NaN included: the mapper says
  // it is not drawn) and an opacity in [0, 1].
  this->Value("--isosurface", "a value V or V:A", [&](const std::string& v) {
    const std::size_t colon = v.find(':');
    const std::string value = v.substr(0, colon);
    const std::string opacity = colon == std::string::npos ? "" : v.substr(colon + 1);
    char* end = nullptr;
    errno = 0;
    const double s = std::strtod(value.c_str(), &end);
    bool ok = !value.empty() && *end == '\0';
    double a = -1.0;
    if (ok && colon != std::string::npos)
    {
      errno = 0;
      a = std::strtod(opacity.c_str(), &end);
      ok = !opacity.empty() && errno == 0 && *end == '\0' && a >= 0.0 && a <= 1.0;
    }
    if (!ok)
    {
      ValueError("--isosurface needs a value V or V:A with an opacity A in [0, 1], got '" + v + "'");
    }
    opt.Isosurfaces.push_back(s);
    opt.Isosurfaces.push_back(a);
  });
  this->Flag("--background-grid", [&] { opt.BackgroundGrid = true; });
  this->Value("--grid-bars", "a number of planes", [&](const std::string& v) {
    if (!ParseInt(v, 0, 100, opt.GridBars))
    {
      ValueError("--grid-bars needs a number of planes per axis in [0, 100] (0: no bars), got '" +
        v + "'");
    }
  });
  this->Value("--grid-bars-width", "a fraction of the diagonal", [&](const std::string& v) {
    char* end = nullptr;
    errno = 0;
    const double width = std::strtod(v.c_str(), &end);
    if (v.empty() || errno != 0 || *end != '\0' || !(width > 0.0 && width <= 1.0))
    {
      ValueError("--grid-bars-width needs a fraction of the bounds' diagonal in (0, 1], got '" +
        v + "'");
    }
    opt.GridBarsWidth = width;
  });
  // --grid-bars-color R G B: three values in [0, 1].
  auto badColor = [](const Values& got) {
    std::string text;
    for (const std::string& v : got)
    {
      text += (text.empty() ? "" : " ") + v;
    }
    ValueError("--grid-bars-color needs three numbers R G B in [0, 1], got '" + text + "'");
  };
  Rule color;
  color.Count = 3;
  color.Use = [&opt, badColor](const Values& v) {
    for (int k = 0; k < 3; ++k)
    {
      char* end = nullptr;
      errno = 0;
      const double c = std::strtod(v[k].c_str(), &end);
      if (v[k].empty() || errno != 0 || *end != '\0' || !(c >= 0.0 && c <= 1.0))
      {
        badColor(v);
      }
      opt.GridBarsColor[k] = c;
    }
  };
  color.Lack = badColor;
  this->Add(this->App.add_option("--grid-bars-color")->type_size(3), color);
  this->Value("--save-tf", "a file name", [&](const std::string& v) { opt.SaveTF = v; });
  this->Value("--save-camera", "a file name", [&](const std::string& v) { opt.SaveCamera = v; });
}

void Parser::Flag(const char* names, std::function<void()> use)
{
  CLI::Option* option = this->App.add_flag(names);
  // CLI11 gives "true" for the flag alone, the value for --flag=value.
  const std::string refused = option->get_name() + " takes no value";
  this->Add(option, { 0,
                      [use, refused](const Values& v) {
                        if (v[0] != "true")
                        {
                          UsageError(refused);
                        }
                        use();
                      },
                      nullptr });
}

void Parser::Value(
  const char* name, const char* needs, std::function<void(const std::string&)> use)
{
  const std::string lack = std::string(name) + " needs " + needs;
  this->Add(this->App.add_option(name), { 1, [use](const Values& v) { use(v[0]); },
                                          [lack](const Values&) { UsageError(lack); } });
}

void Parser::Add(CLI::Option* option, Rule rule)
{
  // Every use is kept: ptrender checks each and the last one counts.
  option->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  this->Rules[option] = std::move(rule);
}

bool Parser::Parse(int argc, char* argv[])
{
  // CLI11 stops at a value missing at the end: what came before it is
  // checked first.
  std::string stopped;
  const CLI::Option* lacking = nullptr;
  try
  {
    this->App.parse(argc, argv);
  }
  catch (const CLI::ParseError& e)
  {
    stopped = e.what();
    lacking = this->LackingValue(e);
  }
  if (!this->App.remaining().empty())
  {
    // What comes before the first argument CLI11 did not know is checked
    // first; then the argument is reported as it was written.
    const int first = FirstUnknown(argc, argv);
    if (!Parser(this->Opt).Parse(first, argv))
    {
      return false;
    }
    const std::string a = argv[first];
    UsageError(a.rfind("-", 0) == 0 ? "unknown option '" + a + "'"
                                    : "unexpected argument '" + a + "'");
  }
  if (!this->UseInOrder())
  {
    return false;
  }
  if (lacking)
  {
    // The values of the unfinished use (--size 100).
    const Values& all = lacking->results();
    const Rule& rule = this->Rules.at(lacking);
    rule.Lack(Values(all.end() - all.size() % rule.Count, all.end()));
  }
  if (!stopped.empty())
  {
    UsageError(stopped);
  }
  return true;
}

/// Applies each complete use of an option in command-line order; false at --help.
bool Parser::UseInOrder()
{
  std::map<const CLI::Option*, size_t> seen; // values (or flag uses) so far
  for (const CLI::Option* option : this->App.parse_order())
  {
    const Rule& rule = this->Rules.at(option);
    const size_t n = ++seen[option];
    if (rule.Count == 0)
    {
      rule.Use({ option->results()[n - 1] });
    }
    else if (n % rule.Count == 0)
    {
      const Values& all = option->results();
      rule.Use(Values(all.begin() + (n - rule.Count), all.begin() + n));
    }
    if (this->Help)
    {
      return false;
    }
  }
  return true;
}

/**
 * The index in argv of the first argument CLI11 did not know (it keeps them
 * apart from the options, without their place): where a growing part of the
 * command line first leaves one over. Only called when there is one.
 */
int Parser::FirstUnknown(int argc, char* argv[])
{
  for (int n = 2; n < argc; ++n)
  {
    Options scratch;
    Parser probe(scratch);
    try
    {
      probe.App.parse(n, argv);
    }
    catch (const CLI::ParseError&)
    {
      // a prefix may end inside an option's values
    }
    if (!probe.App.remaining().empty())
    {
      return n - 1;
    }
  }
  return argc - 1;
}

/// The option whose values the command line ended without ("--tf: 1 required TEXT missing").
const CLI::Option* Parser::LackingValue(const CLI::ParseError& error) const
{
  if (!dynamic_cast<const CLI::ArgumentMismatch*>(&error))
  {
    return nullptr;
  }
  const std::string what = error.what();
  const auto colon = what.find(':');
  const CLI::Option* option =
    colon == std::string::npos ? nullptr : this->App.get_option_no_throw(what.substr(0, colon));
  return option && this->Rules.at(option).Count > 0 ? option : nullptr;
}

} // namespace

bool ParseOptions(int argc, char* argv[], Options& options)
{
  if (!Parser(options).Parse(argc, argv))
  {
    return false;
  }
  // What only makes sense with something else.
  if (options.Interactive > 0.0 && options.Frames == 0)
  {
    ValueError("--interactive needs --frames N: it reports the frame times of an orbit");
  }
  if (options.Interactive > 0.0 && options.Reference)
  {
    ValueError("--interactive applies to the mapper's methods, not to --method reference");
  }
  if (options.GridBars > 0 && options.Reference)
  {
    ValueError("--grid-bars applies to the mapper's methods, not to --method reference (the "
               "reference draws no opaque geometry of its own)");
  }
  return true;
}

namespace
{
void CheckWritable(const std::string& path, const char* option)
{
  if (path.empty())
  {
    return;
  }
  std::string dir = vtksys::SystemTools::GetFilenamePath(path);
  if (dir.empty())
  {
    dir = ".";
  }
  if (!vtksys::SystemTools::FileIsDirectory(dir))
  {
    throw Error(2, std::string(option) + " " + path + ": directory '" + dir + "' does not exist");
  }
  if (vtksys::SystemTools::FileIsDirectory(path))
  {
    throw Error(2, std::string(option) + " " + path + ": is a directory");
  }
}
} // namespace

void CheckOutputPaths(const Options& options)
{
  CheckWritable(options.Output, "--output");
  CheckWritable(options.Raw, "--raw");
  CheckWritable(options.SaveTF, "--save-tf");
  CheckWritable(options.SaveCamera, "--save-camera");
}

} // namespace ptrender
