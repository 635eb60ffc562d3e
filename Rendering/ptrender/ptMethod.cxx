// The stages both rendering methods share: first frame, writing it, --frames (see ptMethod.h).

#include "ptMethod.h"

#include "ptDiagnostics.h"
#include "ptImageOutput.h"
#include "ptOptions.h"
#include "ptScene.h" // For ptrender::Error
#include "ptTiming.h"
#include "ptView.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <iostream>

namespace ptrender
{

void RenderFirstFrame(Method& method, Diagnostics& diagnostics, std::ostream& report)
{
  const auto start = Clock::now();
  const bool rendered = method.RenderFirstFrame();
  const double wall = Seconds(start);
  diagnostics.Check(1, "rendering failed: ");
  if (!rendered)
  {
    throw Error(1, "rendering failed: the " + method.Name() + " did not render");
  }
  method.ReportFirstFrame(report, wall);
}

void WriteFirstFrame(
  const Options& opt, Method& method, Diagnostics& diagnostics, std::ostream& report)
{
  if (!opt.Output.empty())
  {
    const auto start = Clock::now();
    WritePNG(opt.Output, method.FirstFrameRGB(), diagnostics);
    report << "ptrender: wrote " << opt.Output << " [" << Fixed(Seconds(start)) << " s]"
           << std::endl;
  }
  if (!opt.Raw.empty())
  {
    const auto start = Clock::now();
    const int w = opt.Size[0], h = opt.Size[1];
    WriteNpy(opt.Raw, method.FirstFrameRGBA(), w, h);
    report << "ptrender: wrote " << opt.Raw << " (float32 " << h << " x " << w << " x 4, "
           << method.RGBAConvention() << ") [" << Fixed(Seconds(start)) << " s]" << std::endl;
  }
}

void RenderFrames(const Options& opt, Method& method, View& view, Diagnostics& diagnostics)
{
  auto orbit = [&](const std::string& frameName) {
    for (int f = 0; f < opt.Frames; ++f)
    {
      view.Camera->Azimuth(360.0 / opt.Frames);
      if (view.ResetClipping)
      {
        view.Renderer->ResetCameraClippingRange();
      }
      const bool rendered = method.RenderFrame();
      const std::string failed =
        "rendering failed (" + frameName + " " + std::to_string(f + 1) + ")";
      diagnostics.Check(1, failed + ": ");
      if (!rendered)
      {
        throw Error(1, failed);
      }
    }
  };
  if (opt.Interactive > 0.0)
  {
    // A drag: the window asks for the rate, as an interactor does while
    // the user moves the camera; then the camera stops (its still rate)
    // and the same orbit is rendered again as still frames.
    view.Window->SetDesiredUpdateRate(opt.Interactive);
    orbit("interactive frame");
    view.Window->SetDesiredUpdateRate(StillUpdateRate);
  }
  orbit("frame");
  std::cout << method.FramesLine(opt.Frames) << std::endl;
}

} // namespace ptrender
