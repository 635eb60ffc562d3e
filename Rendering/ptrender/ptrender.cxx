// ptrender: command-line renderer for vtkPTVolumeMapper (Shirley & Tuchman 1990).
// Run `ptrender --help` for the options; scene files follow
// /work/shared/scene-format.md (see ptScene.h), inputs are read as in ptInput.h.

#include "ptDiagnostics.h"
#include "ptHelp.h"
#include "ptImageOutput.h"
#include "ptInput.h"
#include "ptMesh.h"
#include "ptOptions.h"
#include "ptProgressBar.h"
#include "ptScene.h"
#include "ptTiming.h"
#include "ptView.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCellDataToPointData.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPTMPVOSort.h"
#include "vtkPTReferenceRenderer.h"
#include "vtkPTVolumeMapper.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

// clang-format off
#include "vtk_nlohmannjson.h"
#include VTK_NLOHMANN_JSON(json.hpp)
// clang-format on

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include "vtkSMPTools.h"
#include <vtksys/SystemTools.hxx>

#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using ptrender::Clock;
using ptrender::Diagnostics;
using ptrender::Error;
using ptrender::Fixed;
using ptrender::GridImage;
using ptrender::Median;
using ptrender::Options;
using ptrender::Seconds;

namespace
{
// ---------------------------------------------------------------------------
// --method reference

/**
 * The mesh the reference renders: the tetrahedra with one point array,
 * "ptrender_scalars", holding exactly what the mapper interpolates (the
 * component or the magnitude; cell data averaged to the points of the input
 * first, as the mapper's CellScalarsToPoints does).
 */
vtkSmartPointer<vtkUnstructuredGrid> ReferenceMesh(vtkDataSet* data, vtkUnstructuredGrid* tets,
  const ptrender::ScalarChoice& scalars, int component, const std::string& where)
{
  vtkDataArray* values = scalars.Array;
  vtkSmartPointer<vtkDataSet> averaged;
  if (scalars.CellData)
  {
    averaged = vtk::TakeSmartPointer(data->NewInstance());
    averaged->ShallowCopy(data);
    averaged->GetPointData()->Initialize();
    averaged->GetCellData()->Initialize();
    averaged->GetCellData()->AddArray(values);
    vtkNew<vtkCellDataToPointData> toPoints;
    toPoints->SetInputData(averaged);
    toPoints->Update();
    averaged = toPoints->GetOutput();
    values = averaged->GetPointData()->GetArray(values->GetName());
    if (!values)
    {
      throw Error(1, where + ": averaging the cell array to the points failed");
    }
  }
  const vtkIdType numPoints = tets->GetNumberOfPoints();
  if (values->GetNumberOfTuples() != numPoints)
  {
    throw Error(1, where + ": the tetrahedralized mesh has " + std::to_string(numPoints) +
        " points, the scalars " + std::to_string(values->GetNumberOfTuples()));
  }
  vtkNew<vtkDoubleArray> out;
  out->SetName("ptrender_scalars");
  out->SetNumberOfTuples(numPoints);
  const int components = values->GetNumberOfComponents();
  const bool magnitude = component < 0 && components > 1;
  const int k = std::max(0, std::min(component, components - 1));
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    if (magnitude)
    {
      double sum = 0;
      for (int c = 0; c < components; ++c)
      {
        const double v = values->GetComponent(i, c);
        sum += v * v;
      }
      out->SetValue(i, std::sqrt(sum));
    }
    else
    {
      out->SetValue(i, values->GetComponent(i, k));
    }
  }
  auto mesh = vtkSmartPointer<vtkUnstructuredGrid>::New();
  mesh->CopyStructure(tets);
  mesh->GetPointData()->AddArray(out);
  return mesh;
}

struct ReferenceScene
{
  vtkDataSet* Data;
  vtkUnstructuredGrid* Tetrahedra;
  const ptrender::ScalarChoice* Scalars;
  std::string Where;
  vtkVolumeProperty* Property;
  int OpacityModel;
  const double* Background;
  vtkRenderer* Renderer; // holds the volume: ResetCameraClippingRange as for the mapper
  vtkCamera* Camera;
  bool ResetClipping;
};

/// --method reference: the same scene through vtkPTReferenceRenderer.
int RunReference(const Options& opt, const ReferenceScene& scene, Diagnostics& diagnostics,
  std::ostream& report)
{
  auto start = Clock::now();
  vtkSmartPointer<vtkUnstructuredGrid> mesh =
    ReferenceMesh(scene.Data, scene.Tetrahedra, *scene.Scalars, opt.Component, scene.Where);
  vtkNew<vtkPTReferenceRenderer> reference;
  diagnostics.Observe(reference);
  reference->SetInputData(mesh);
  reference->SetScalarArrayName("ptrender_scalars");
  reference->SetVolumeProperty(scene.Property);
  reference->SetOpacityModel(scene.OpacityModel);
  reference->SetCamera(scene.Camera);
  reference->SetSize(opt.Size[0], opt.Size[1]);
  reference->SetBackground(scene.Background[0], scene.Background[1], scene.Background[2]);
  if (opt.BackgroundGrid)
  {
    // The grid behind the volume, pixel by pixel, as the mapper sees it.
    reference->SetOpaqueLayer(GridImage(opt.Size[0], opt.Size[1], 32), nullptr);
  }
  ptrender::ProgressBar bar("reference render");
  bar.Observe(reference);
  const int ok = reference->Render();
  bar.Finish();
  const double firstFrame = Seconds(start);
  diagnostics.Check(1, "rendering failed: ");
  if (!ok)
  {
    throw Error(1, "rendering failed: the reference renderer did not render");
  }
  report << "ptrender: first frame " << opt.Size[0] << "x" << opt.Size[1]
         << ", reference: " << Fixed(firstFrame) << " s wall (reference: render "
         << Fixed(reference->GetLastRenderTime()) << " s with "
         << reference->GetNumberOfThreadsUsed() << " thread(s); "
         << scene.Tetrahedra->GetNumberOfCells() << " tetrahedra, "
         << reference->GetNumberOfSegments() << " ray segments, "
         << reference->GetNumberOfPieces() << " integrated pieces)" << std::endl;

  const int w = opt.Size[0], h = opt.Size[1];
  vtkFloatArray* rgba = reference->GetImage();
  if (!opt.Output.empty())
  {
    start = Clock::now();
    ptrender::WritePNG(opt.Output, ptrender::RGBImage(rgba, w, h), diagnostics);
    report << "ptrender: wrote " << opt.Output << " [" << Fixed(Seconds(start)) << " s]"
           << std::endl;
  }
  if (!opt.Raw.empty())
  {
    start = Clock::now();
    const float* src = rgba->GetPointer(0);
    std::vector<float> pixels(src, src + static_cast<size_t>(w) * h * 4); // row 0 at the top
    ptrender::WriteNpy(opt.Raw, pixels, w, h);
    report << "ptrender: wrote " << opt.Raw << " (float32 " << h << " x " << w
           << " x 4, A = 1 - T) [" << Fixed(Seconds(start)) << " s]" << std::endl;
  }

  if (opt.Frames > 0)
  {
    std::vector<double> total, segments;
    for (int f = 0; f < opt.Frames; ++f)
    {
      scene.Camera->Azimuth(360.0 / opt.Frames);
      if (scene.ResetClipping)
      {
        scene.Renderer->ResetCameraClippingRange();
      }
      const int rendered = reference->Render();
      bar.Finish();
      diagnostics.Check(1, "rendering failed (frame " + std::to_string(f + 1) + "): ");
      if (!rendered)
      {
        throw Error(1, "rendering failed (frame " + std::to_string(f + 1) + ")");
      }
      total.push_back(reference->GetLastRenderTime());
      segments.push_back(static_cast<double>(reference->GetNumberOfSegments()));
    }
    nlohmann::ordered_json line;
    line["frames"] = opt.Frames;
    line["tetrahedra"] = scene.Tetrahedra->GetNumberOfCells();
    line["triangles"] = 0;
    line["segments"] = static_cast<long long>(std::llround(Median(segments)));
    line["median_s"] = { { "sort", 0.0 }, { "classify_decompose", 0.0 }, { "draw", 0.0 },
      { "total", Median(total) } };
    line["method"] = "reference";
    line["size"] = { opt.Size[0], opt.Size[1] };
    std::cout << line.dump() << std::endl;
  }
  diagnostics.FlushMessages();
  return 0;
}

// ---------------------------------------------------------------------------

int Run(const Options& opt)
{
  Diagnostics diagnostics;
  std::ostream& report = opt.Frames > 0 ? std::cerr : std::cout;

  // Everything the user gave is checked before any work is done.
  ptrender::CheckOutputPaths(opt);
  const ptrender::SceneFiles files = ptrender::ReadSceneFiles(opt);

  ptrender::Mesh mesh = ptrender::ReadMesh(opt, diagnostics, report);
  ptrender::Tetrahedralize(mesh, diagnostics, report);

  ptrender::View view(opt, files, mesh, diagnostics);
  view.Save(opt);

  if (opt.Reference)
  {
    const ReferenceScene scene = { mesh.Data, mesh.Tetrahedra(), &mesh.Scalars, mesh.Where,
      view.Property, view.Mapper->GetOpacityModel(), view.TF.Background.data(), view.Renderer,
      view.Camera, view.ResetClipping };
    return RunReference(opt, scene, diagnostics, report);
  }
  vtkPTVolumeMapper* mapper = view.Mapper;
  vtkRenderWindow* window = view.Window;
  vtkRenderer* renderer = view.Renderer;
  vtkCamera* camera = view.Camera;
  const ptrender::TransferFunction& tf = view.TF;
  vtkImageData* grid = view.Grid;
  const bool resetClipping = view.ResetClipping;
  auto start = Clock::now();

  // --- first frame
  // Without a display vtkXOpenGLRenderWindow aborts the process.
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
  mapper->SetCaptureVolumeImage(!opt.Raw.empty());
  start = Clock::now();
  {
    // The first frame builds the MPVO sort's face adjacency (most of its
    // time on a large mesh).
    ptrender::ProgressBar bar("ordering (MPVO face adjacency)");
    bar.Observe(mapper->GetMPVOSort());
    window->Render();
    window->WaitForCompletion();
  }
  const double firstFrame = Seconds(start);
  diagnostics.Check(1, "rendering failed: ");
  report << "ptrender: first frame " << opt.Size[0] << "x" << opt.Size[1] << ", "
         << vtkPTVolumeMapper::GetMethodName(mapper->GetMethod()) << ": " << Fixed(firstFrame)
         << " s wall (mapper: sort " << Fixed(mapper->GetLastSortTime()) << " s, classify+decompose "
         << Fixed(mapper->GetLastDecomposeTime()) << " s, draw "
         << Fixed(mapper->GetLastDrawTime()) << " s, total " << Fixed(mapper->GetLastRenderTime())
         << " s; " << mapper->GetNumberOfTetrahedra() << " tetrahedra, "
         << mapper->GetNumberOfTrianglesDrawn() << " triangles";
  if (mapper->GetNumberOfCellsBehindEye() > 0)
  {
    report << ", " << mapper->GetNumberOfCellsBehindEye() << " cells skipped behind the eye";
  }
  report << ")" << std::endl;

  // --- write
  if (!opt.Output.empty())
  {
    start = Clock::now();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->ReadFrontBufferOff();
    grab->ShouldRerenderOff();
    grab->SetInputBufferTypeToRGB();
    grab->Update();
    ptrender::WritePNG(opt.Output, grab->GetOutput(), diagnostics);
    report << "ptrender: wrote " << opt.Output << " [" << Fixed(Seconds(start)) << " s]"
           << std::endl;
  }
  if (!opt.Raw.empty())
  {
    start = Clock::now();
    const int w = opt.Size[0], h = opt.Size[1];
    vtkImageData* volumeImage = mapper->GetLastVolumeImage();
    const int* dims = volumeImage->GetDimensions();
    if (dims[0] != w || dims[1] != h || !volumeImage->GetScalarPointer())
    {
      diagnostics.Check(1, opt.Raw + ": ");
      throw Error(1, opt.Raw + ": the mapper captured no float image of the volume");
    }
    const std::vector<float> pixels =
      ptrender::CompositeOverBackground(volumeImage, tf.Background.data(), grid);
    mapper->CaptureVolumeImageOff(); // --frames times the mapper without the readback
    ptrender::WriteNpy(opt.Raw, pixels, w, h);
    report << "ptrender: wrote " << opt.Raw << " (float32 " << h << " x " << w
           << " x 4, float over the background, A = the volume's opacity) ["
           << Fixed(Seconds(start)) << " s]" << std::endl;
  }

  // --- frames
  if (opt.Frames > 0)
  {
    std::vector<double> sort, decompose, draw, total, triangles;
    for (int f = 0; f < opt.Frames; ++f)
    {
      camera->Azimuth(360.0 / opt.Frames);
      if (resetClipping)
      {
        renderer->ResetCameraClippingRange();
      }
      start = Clock::now();
      window->Render();
      window->WaitForCompletion();
      total.push_back(Seconds(start));
      diagnostics.Check(1, "rendering failed (frame " + std::to_string(f + 1) + "): ");
      sort.push_back(mapper->GetLastSortTime());
      decompose.push_back(mapper->GetLastDecomposeTime());
      draw.push_back(mapper->GetLastDrawTime());
      triangles.push_back(static_cast<double>(mapper->GetNumberOfTrianglesDrawn()));
    }
    nlohmann::ordered_json line;
    line["frames"] = opt.Frames;
    line["tetrahedra"] = mapper->GetNumberOfTetrahedra();
    line["triangles"] = static_cast<long long>(std::llround(Median(triangles)));
    line["median_s"] = { { "sort", Median(sort) }, { "classify_decompose", Median(decompose) },
      { "draw", Median(draw) }, { "total", Median(total) } };
    line["method"] = vtkPTVolumeMapper::GetMethodName(mapper->GetMethod());
    line["ordering"] = vtkPTVolumeMapper::GetOrderingName(mapper->GetOrdering());
    line["ordering_used"] = vtkPTVolumeMapper::GetOrderingName(mapper->GetLastOrderingUsed());
    // Cells that could not change the image, from the last frame.
    line["cells_not_drawn"] = { { "transparent", mapper->GetNumberOfTransparentCells() },
      { "outside_view", mapper->GetNumberOfCellsOutsideView() },
      { "behind_eye", mapper->GetNumberOfCellsBehindEye() },
      { "degenerate", mapper->GetNumberOfDegenerateCells() } };
    line["cells_in_cycles"] = mapper->GetLastNumberOfCellsInCycles();
    line["size"] = { opt.Size[0], opt.Size[1] };
    std::cout << line.dump() << std::endl;
  }
  diagnostics.FlushMessages();
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  // Debian's VTK defaults to the Sequential SMP backend: the sort, the
  // classification and the tetrahedralization run on every core only with
  // threads. VTK_SMP_BACKEND_IN_USE, when set, still decides.
  if (!vtksys::SystemTools::GetEnv("VTK_SMP_BACKEND_IN_USE"))
  {
    vtkSMPTools::SetBackend("STDThread");
  }
  Options options;
  try
  {
    if (!ptrender::ParseOptions(argc, argv, options))
    {
      std::cout << ptrender::HelpText();
      return 0;
    }
    return Run(options);
  }
  catch (const Error& e)
  {
    std::cout.flush();
    std::cerr << "ptrender: error: " << e.what() << std::endl;
    return e.Status;
  }
  catch (const std::exception& e)
  {
    std::cout.flush();
    std::cerr << "ptrender: error: " << e.what() << std::endl;
    return 1;
  }
}
