/**
 * @file ptOptions.h
 * @brief ptrender's command line: the options and their parsing (the text of --help: ptHelp.h).
 *
 * Parsed with CLI11 (VTK::cli11): CLI11 splits the command line and collects
 * each option's values; ptrender then checks the values in command-line
 * order, so that the first mistake is the one reported, and with its own
 * messages (the command-line tests check them): a malformed command line
 * (unknown option, missing value) is "<what>; usage: ptrender ...", a bad
 * value is the message alone; both throw Error with exit status 2.
 */
#ifndef ptOptions_h
#define ptOptions_h

#include "vtkPTVolumeMapper.h" // For the method, ordering and integration enums

#include <string>
#include <vector>

namespace ptrender
{

/// --interactive without a value: frames per second (VTK's interactor asks for 15, ParaView for 5).
constexpr double DefaultInteractiveRate = 10.0;

/// What the command line asked for; the defaults are those of `ptrender --help`.
struct Options
{
  std::string Input; ///< empty: the built-in scene
  std::string Scalar;
  int Component = 0; ///< -1: magnitude
  std::string TF;
  std::string Camera;
  int Size[2] = { 512, 512 };
  int Method = vtkPTVolumeMapper::CLASSIC;
  int Ordering = vtkPTVolumeMapper::ORDERING_AUTOMATIC;
  int Blend = vtkPTVolumeMapper::COMPOSITE_BLEND; ///< --blend (mapper and reference alike)
  bool Reference = false; ///< --method reference: vtkPTReferenceRenderer, not the mapper
  int Integration = vtkPTVolumeMapper::EXPONENTIAL;
  std::string OpacityModel; ///< "vtk" or "linear-tau"; empty: from tf.json
  std::string Output = "ptrender.png";
  std::string Raw;
  int Frames = 0;
  /// --interactive: the frame rate the --frames orbit asks for (frames per second); 0: still frames only
  double Interactive = 0.0;
  /// --shade: the volume property's Shade, with its coefficients (VTK's defaults)
  bool Shade = false;
  double Ambient = 0.0;
  double Diffuse = 0.7;
  double Specular = 0.2;
  double SpecularPower = 10.0;
  /// --shade-gradient cell|smoothed: vtkPTVolumeMapper::SetShadeGradient (default cell)
  bool SmoothedGradient = false;
  /// --light X Y Z (repeatable): directional scene lights shining from (X, Y, Z) towards
  /// the origin, 3 numbers each; none: the renderer's headlight
  std::vector<double> Lights;
  /// --isosurface V[:A] (repeatable): embedded isosurfaces after tf.json's, value and
  /// opacity pairs (opacity -1: the transfer function's at v)
  std::vector<double> Isosurfaces;
  bool BackgroundGrid = false;
  int GridBars = 0;              ///< --grid-bars N: planes per axis (vtkPTVolumeMapper::SetGridBars)
  double GridBarsWidth = 0.005;  ///< --grid-bars-width: a bar's side / the bounds' diagonal
  double GridBarsColor[3] = { 1.0, 1.0, 1.0 }; ///< --grid-bars-color R G B
  std::string SaveTF;
  std::string SaveCamera;
};

/// Parses the command line into `options`; false when --help was asked for. Throws Error(2, ...).
bool ParseOptions(int argc, char* argv[], Options& options);

/**
 * Fails early, Error(2, ...), when an output file (--output, --raw,
 * --save-tf, --save-camera) cannot be created where asked: its directory is
 * missing or the path is a directory.
 */
void CheckOutputPaths(const Options& options);

} // namespace ptrender

#endif
