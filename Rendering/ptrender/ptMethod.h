/**
 * @file ptMethod.h
 * @brief The two ways ptrender renders a View, and the stages they share.
 *
 * A Method is the mapper (vtkPTVolumeMapper with one of its --method names,
 * ptMapperMethod.h) or the exact CPU reference (--method reference,
 * vtkPTReferenceRenderer, ptReferenceMethod.h). Each renders a frame, gives
 * the first frame as 8-bit RGB and as float RGBA, and sums up its frames as
 * the --frames JSON line. The stages around them are the same for both:
 * RenderFirstFrame (timing, the error check, the report), WriteFirstFrame
 * (--output, --raw) and RenderFrames (--frames: orbit the camera, render,
 * print the JSON line on stdout).
 */
#ifndef ptMethod_h
#define ptMethod_h

#include "vtkSmartPointer.h"

#include <ostream>
#include <string>
#include <vector>

class vtkImageData;

namespace ptrender
{
class Diagnostics;
class View;
struct Options;

class Method
{
public:
  virtual ~Method() = default;

  /// What renders, in "rendering failed: the <name> did not render".
  virtual std::string Name() const = 0;
  /// Renders the first frame; false when nothing was rendered (errors go to the Diagnostics).
  virtual bool RenderFirstFrame() = 0;
  /// "ptrender: first frame WxH, <method>: <wall> s wall (...)" and a newline.
  virtual void ReportFirstFrame(std::ostream& report, double wallSeconds) const = 0;
  /// The first frame as 8-bit RGB, rows bottom first (for --output).
  virtual vtkSmartPointer<vtkImageData> FirstFrameRGB() = 0;
  /// The first frame as float32 RGBA, rows top first (for --raw). Throws Error(1, ...).
  virtual std::vector<float> FirstFrameRGBA() = 0;
  /// What the --raw pixels are, for the report: "A = 1 - T" and the like.
  virtual std::string RGBAConvention() const = 0;
  /// Renders one more frame where the camera now is and keeps its numbers; false as above.
  virtual bool RenderFrame() = 0;
  /// The --frames JSON line (one line, no newline) from the frames rendered.
  virtual std::string FramesLine(int frames) const = 0;
};

/// Renders the first frame and reports it. Throws Error(1, "rendering failed: ...").
void RenderFirstFrame(Method& method, Diagnostics& diagnostics, std::ostream& report);

/// Writes --output (PNG) and --raw (.npy) of the first frame, each reported. Throws Error(1, ...).
void WriteFirstFrame(
  const Options& options, Method& method, Diagnostics& diagnostics, std::ostream& report);

/// vtkRenderWindowInteractor's StillUpdateRate: the rate a still frame asks for.
constexpr double StillUpdateRate = 0.0001;

/**
 * --frames N: N more frames, the camera turned by 360/N degrees in azimuth
 * before each (its clipping range reset when the View says so), then the
 * JSON line on stdout. Throws Error(1, "rendering failed (frame k)...").
 * With --interactive the orbit is first rendered with the window asking
 * for that frame rate (interactive frames, "interactive frame k" in the
 * error), then at StillUpdateRate.
 */
void RenderFrames(const Options& options, Method& method, View& view, Diagnostics& diagnostics);

} // namespace ptrender

#endif
