/**
 * Scene files (README.md, "Scene files and the exact image": tf.json,
 * camera.json) for
 * ptrender: parsing with strict validation, defaults, application to VTK
 * objects and writing back.
 *
 * Every failure throws ptrender::Error with exit status 2 and a one-line
 * message that starts with the file's name, e.g.
 * "tf.json: color must be a list of [s, r, g, b]".
 */
#ifndef ptScene_h
#define ptScene_h

#include "ptCamera.h"           // For pt::Camera
#include "ptTransferFunction.h" // For pt::TransferFunction

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

class vtkPTReferenceRenderer;
class vtkPTVolumeMapper;
class vtkVolumeProperty;

namespace ptrender
{

/// A failure with the process exit status it should produce (2: input or usage, 1: rendering).
class Error : public std::runtime_error
{
public:
  Error(int status, const std::string& message)
    : std::runtime_error(message)
    , Status(status)
  {
  }
  int Status;
};

/**
 * tf.json: the transfer function itself (pt::TransferFunction: control
 * points, unit distance, opacity model) and what the file adds to it, the
 * background and whether it named the opacity model.
 */
/// One entry of tf.json's optional "isosurfaces": [v, a] or [v, a, r, g, b].
struct IsosurfaceEntry
{
  double Value = 0.0;
  double Opacity = -1.0;                         ///< negative: the transfer function's at v
  std::array<double, 3> Color = { { -1, -1, -1 } }; ///< negative red: the transfer function's
};

struct TransferFunctionFile
{
  pt::TransferFunction Function;
  /// Embedded isosurfaces (README "Isosurfaces"); none: EmbeddedIsosurfaces off.
  std::vector<IsosurfaceEntry> Isosurfaces;
  std::array<double, 3> Background = { { 0, 0, 0 } };
  bool HasOpacityModel = false; ///< the file (or --opacity-model) named one
};

/// camera.json: pt::Camera (ptCamera.h), with HasClippingRange false when the file gives none.
using pt::Camera;

/// Reads and validates a tf.json. Throws Error(2, ...).
TransferFunctionFile ReadTransferFunction(const std::string& path);
/// Reads and validates a camera.json. Throws Error(2, ...).
Camera ReadCamera(const std::string& path);

/**
 * The transfer function used when none is given: colour dark blue -> orange
 * -> white and opacity 0 up to 5% of the range, rising linearly to 0.6 at
 * its top, over the scalar range [lo, hi]; background near-black.
 */
TransferFunctionFile DefaultTransferFunction(double lo, double hi, double unitDistance);

/// The piecewise linear nodes of a property's colour and scalar opacity (component 0).
TransferFunctionFile TransferFunctionFromProperty(vtkVolumeProperty* property, const double background[3]);

/// JSON text in the scene format (one key per line, trailing newline).
std::string ToJSON(const TransferFunctionFile& tf);
std::string ToJSON(const Camera& camera);
/// Writes text to a file. Throws Error(2, ...) when it cannot.
void WriteTextFile(const std::string& path, const std::string& text);

/**
 * The isosurfaces of tf onto the property's isovalues and the mapper's (or
 * the reference's) opacities and colours, EmbeddedIsosurfaces on when there
 * are some (off otherwise).
 */
void ApplyIsosurfaces(const TransferFunctionFile& tf, vtkVolumeProperty* property, vtkPTVolumeMapper* mapper);
void ApplyIsosurfaces(const TransferFunctionFile& tf, vtkVolumeProperty* property, vtkPTReferenceRenderer* reference);

/// "vtk" -> 0 (OPACITY_MODEL_VTK), "linear-tau" -> 1, anything else -1.
int OpacityModelFromName(const std::string& name);
/// Sets tf's opacity model to the one named ("vtk" or "linear-tau") and marks it as named.
void SetOpacityModel(TransferFunctionFile& tf, const std::string& name);

} // namespace ptrender

#endif
