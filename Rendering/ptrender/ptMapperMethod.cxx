// ptrender's Method through vtkPTVolumeMapper (see ptMapperMethod.h).

#include "ptMapperMethod.h"

#include "ptDiagnostics.h"
#include "ptImageOutput.h"
#include "ptOptions.h"
#include "ptProgressBar.h"
#include "ptScene.h" // For ptrender::Error
#include "ptTiming.h"
#include "ptView.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPTMPVOSort.h"
#include "vtkPTVolumeMapper.h"
#include "vtkRenderWindow.h"
#include "vtkVolume.h"
#include "vtkWindowToImageFilter.h"

// clang-format off
#include "vtk_nlohmannjson.h"
#include VTK_NLOHMANN_JSON(json.hpp)
// clang-format on

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace ptrender
{
namespace
{
class MapperMethod : public Method
{
public:
  MapperMethod(const ptrender::Options& options, ptrender::View& view,
    ptrender::Diagnostics& diagnostics);
  std::string Name() const override { return "mapper"; }
  bool RenderFirstFrame() override;
  void ReportFirstFrame(std::ostream& report, double wallSeconds) const override;
  vtkSmartPointer<vtkImageData> FirstFrameRGB() override;
  std::vector<float> FirstFrameRGBA() override;
  std::string RGBAConvention() const override
  {
    return "float over the background, A = the volume's opacity";
  }
  bool RenderFrame() override;
  std::string FramesLine(int frames) const override;

private:
  const ptrender::Options& Options;
  ptrender::View& View;
  ptrender::Diagnostics& Diagnostics;
  vtkPTVolumeMapper* Mapper;
  // per frame, for the --frames line: the still frames, and --interactive's
  struct Series
  {
    std::vector<double> Sort, Decompose, Draw, Total, Triangles, Distance, Allocated;
    int ImageSize[2] = { 0, 0 }; // the last frame's float buffer
  };
  Series Still, Interactive;
  static nlohmann::ordered_json MedianTimes(const Series& series);
};

MapperMethod::MapperMethod(
  const ptrender::Options& options, ptrender::View& view, ptrender::Diagnostics& diagnostics)
  : Options(options)
  , View(view)
  , Diagnostics(diagnostics)
  , Mapper(view.Mapper)
{
  // Without a display vtkXOpenGLRenderWindow aborts the process.
  vtkRenderWindow* window = view.Window;
  if (std::strstr(window->GetClassName(), "XOpenGL"))
  {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display)
    {
      throw Error(1, "no X display for " + std::string(window->GetClassName()) +
          ": set DISPLAY or run under xvfb-run");
    }
  }
  // --raw: the volume's float image, read back from the mapper's buffer in
  // the first frame only (the window has 8 bits per channel).
  this->Mapper->SetCaptureVolumeImage(!options.Raw.empty());
}

bool MapperMethod::RenderFirstFrame()
{
  // The first frame builds the MPVO sort's face adjacency (most of its
  // time on a large mesh).
  ProgressBar bar("ordering (MPVO face adjacency)");
  bar.Observe(this->Mapper->GetMPVOSort());
  this->View.Window->Render();
  this->View.Window->WaitForCompletion();
  return true;
}

void MapperMethod::ReportFirstFrame(std::ostream& report, double wallSeconds) const
{
  vtkPTVolumeMapper* mapper = this->Mapper;
  report << "ptrender: first frame " << this->Options.Size[0] << "x" << this->Options.Size[1] << ", "
         << vtkPTVolumeMapper::GetMethodName(mapper->GetMethod()) << ": " << Fixed(wallSeconds)
         << " s wall (mapper: sort " << Fixed(mapper->GetLastSortTime()) << " s, classify+decompose "
         << Fixed(mapper->GetLastDecomposeTime()) << " s, draw "
         << Fixed(mapper->GetLastDrawTime()) << " s, total " << Fixed(mapper->GetLastRenderTime())
         << " s; " << mapper->GetNumberOfTetrahedra() << " tetrahedra, "
         << mapper->GetNumberOfTrianglesDrawn() << " triangles";
  if (mapper->GetNumberOfCellsBehindEye() > 0)
  {
    report << ", " << mapper->GetNumberOfCellsBehindEye() << " cells skipped behind the eye";
  }
  if (mapper->GetGridBars() > 0)
  {
    report << ", grid bars: " << mapper->GetGridBars() << " planes per axis";
  }
  report << ")" << std::endl;
}

vtkSmartPointer<vtkImageData> MapperMethod::FirstFrameRGB()
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(this->View.Window);
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->SetInputBufferTypeToRGB();
  grab->Update();
  return grab->GetOutput();
}

std::vector<float> MapperMethod::FirstFrameRGBA()
{
  vtkImageData* volumeImage = this->Mapper->GetLastVolumeImage();
  const int* dims = volumeImage->GetDimensions();
  if (dims[0] != this->Options.Size[0] || dims[1] != this->Options.Size[1] ||
    !volumeImage->GetScalarPointer())
  {
    this->Diagnostics.Check(1, this->Options.Raw + ": ");
    throw Error(1, this->Options.Raw + ": the mapper captured no float image of the volume");
  }
  std::vector<float> pixels =
    CompositeOverBackground(volumeImage, this->View.TF.Background.data(), this->View.Grid);
  this->Mapper->CaptureVolumeImageOff(); // --frames times the mapper without the readback
  return pixels;
}

bool MapperMethod::RenderFrame()
{
  const auto start = Clock::now();
  this->View.Window->Render();
  this->View.Window->WaitForCompletion();
  const double total = Seconds(start);
  vtkPTVolumeMapper* mapper = this->Mapper;
  // The mapper's own verdict: interactive when the window asked for a rate.
  Series& series = mapper->GetLastRenderInteractive() ? this->Interactive : this->Still;
  series.Total.push_back(total);
  series.Sort.push_back(mapper->GetLastSortTime());
  series.Decompose.push_back(mapper->GetLastDecomposeTime());
  series.Draw.push_back(mapper->GetLastDrawTime());
  series.Triangles.push_back(static_cast<double>(mapper->GetNumberOfTrianglesDrawn()));
  series.Distance.push_back(mapper->GetLastImageSampleDistance());
  series.Allocated.push_back(this->View.Volume->GetAllocatedRenderTime());
  mapper->GetLastImageSize(series.ImageSize);
  return true;
}

nlohmann::ordered_json MapperMethod::MedianTimes(const Series& series)
{
  return { { "sort", Median(series.Sort) }, { "classify_decompose", Median(series.Decompose) },
    { "draw", Median(series.Draw) }, { "total", Median(series.Total) } };
}

std::string MapperMethod::FramesLine(int frames) const
{
  vtkPTVolumeMapper* mapper = this->Mapper;
  nlohmann::ordered_json line;
  line["frames"] = frames;
  line["tetrahedra"] = mapper->GetNumberOfTetrahedra();
  line["triangles"] = static_cast<long long>(std::llround(Median(this->Still.Triangles)));
  line["median_s"] = MedianTimes(this->Still);
  line["image_sample_distance"] = Median(this->Still.Distance);
  if (this->Options.Interactive > 0.0)
  {
    const Series& drag = this->Interactive;
    const auto range = std::minmax_element(drag.Distance.begin(), drag.Distance.end());
    const bool any = !drag.Distance.empty();
    line["interactive"] = { { "desired_update_rate", this->Options.Interactive },
      { "allocated_s", Median(drag.Allocated) },
      { "frames", static_cast<long long>(drag.Total.size()) }, { "median_s", MedianTimes(drag) },
      { "image_sample_distance",
        { { "median", Median(drag.Distance) }, { "min", any ? *range.first : 0.0 },
          { "max", any ? *range.second : 0.0 }, { "last", any ? drag.Distance.back() : 0.0 } } },
      { "image_size", { drag.ImageSize[0], drag.ImageSize[1] } } };
  }
  line["method"] = vtkPTVolumeMapper::GetMethodName(mapper->GetMethod());
  line["ordering"] = vtkPTVolumeMapper::GetOrderingName(mapper->GetOrdering());
  line["blend"] = vtkPTVolumeMapper::GetBlendModeName(mapper->GetBlendMode());
  line["grid_bars"] = mapper->GetGridBars();
  line["shade"] = this->Options.Shade;
  line["shade_gradient"] = this->Options.SmoothedGradient ? "smoothed" : "cell";
  line["ordering_used"] = vtkPTVolumeMapper::GetOrderingName(mapper->GetLastOrderingUsed());
  // Cells that could not change the image, from the last frame.
  line["cells_not_drawn"] = { { "transparent", mapper->GetNumberOfTransparentCells() },
    { "outside_view", mapper->GetNumberOfCellsOutsideView() },
    { "behind_eye", mapper->GetNumberOfCellsBehindEye() },
    { "degenerate", mapper->GetNumberOfDegenerateCells() },
    { "non_finite", mapper->GetNumberOfNonFiniteCells() },
    { "no_pixel_centre", mapper->GetNumberOfCellsCoveringNoPixel() } };
  // Early ray termination (exact method), from the last frame.
  line["front_to_back"] = mapper->GetLastFrontToBack();
  line["saturated_fragments"] = mapper->GetNumberOfSaturatedFragments();
  line["cells_in_cycles"] = mapper->GetLastNumberOfCellsInCycles();
  // Automatic ordering's check of the MPVO order, from the last frame.
  line["order_verified"] = mapper->GetLastOrderVerified();
  line["order_violations"] = mapper->GetLastNumberOfOrderViolations();
  const int* region = mapper->GetLastABufferRegion();
  line["abuffer_region"] = { region[0], region[1], region[2], region[3] };
  line["size"] = { this->Options.Size[0], this->Options.Size[1] };
  return line.dump();
}
} // namespace

std::unique_ptr<Method> NewMapperMethod(
  const Options& options, View& view, Diagnostics& diagnostics)
{
  return std::unique_ptr<Method>(new MapperMethod(options, view, diagnostics));
}

} // namespace ptrender
