// vtkPTVolumeMapper progress and abort between batches, on the binary star
// at 49^3 nodes (552,960 tetrahedra: three batches of at most 262,144), both
// methods, in a 160 x 120 window. Asserts, per method:
// - a full frame: not aborted, one ProgressEvent after each batch (262,144
//   and 524,288 of the 552,960 cells: 0.474, 0.948, then 1), at most one
//   AbortCheckEvent between two batches (VTK sends at most 5 a second);
// - the render window's AbortRender set from an observer of the mapper's
//   progress: the frame stops after the first batch (one progress event,
//   fewer triangles than the full frame), GetLastRenderAborted(), no error,
//   no OpenGL error, and none of the volume is composited (the frame is the
//   background's);
// - AbortExecute set from the mapper's own ProgressEvent: the same stop;
// - the order-independent A-buffer aborted after its first batch does not
//   fall back to drawing in cell order;
// - the next frame draws everything again and gives the full frame's image,
//   value for value (no state left behind);
// - with ReuseUnchangedImages on, the frame after an aborted one is drawn,
//   not the aborted image reused, and the frame after that is reused.
#include "ptBuiltInSceneView.h"
#include "ptTestSupport.h"

#include "vtkPTBinaryStarSource.h"
#include "vtkPTBuiltInScene.h"
#include "vtkPTTetrahedralize.h"
#include "vtkPTVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

using pttest::Check;

namespace
{
constexpr int Width = 160;
constexpr int Height = 120;

struct Scene : pttest::BuiltInSceneView
{
  pttest::EventCounter MapperErrors{ this->Mapper, vtkCommand::ErrorEvent };
  pttest::EventCounter WindowErrors{ this->Window, vtkCommand::ErrorEvent };
  pttest::EventCounter Progress{ this->Mapper, vtkCommand::ProgressEvent };
  pttest::EventCounter AbortChecks{ this->Window, vtkCommand::AbortCheckEvent };

  explicit Scene(vtkUnstructuredGrid* mesh)
    : BuiltInSceneView(mesh, Width, Height)
  {
  }

  /// The mapper's own progress: what comes after the pipeline's 0 and 1.
  std::vector<double> BatchProgress() const
  {
    std::vector<double> p = this->Progress.Progress;
    if (p.size() >= 2 && p[0] == 0.0 && p[1] == 1.0)
    {
      p.erase(p.begin(), p.begin() + 2);
    }
    return p;
  }

  /// Renders with abort() called at the first progress event of a batch.
  std::vector<float> RenderAbortingAfterABatch(const std::function<void()>& abort)
  {
    this->Progress.OnEvent = [this, abort]() {
      const double p = this->Progress.Progress.back();
      if (p > 0.0 && p < 1.0)
      {
        abort();
      }
    };
    std::vector<float> image = this->Render();
    this->Progress.OnEvent = nullptr;
    return image;
  }

  std::vector<float> Render()
  {
    this->MapperErrors.Reset();
    this->WindowErrors.Reset();
    this->Progress.Reset();
    this->AbortChecks.Reset();
    this->Window->Render();
    this->Window->MakeCurrent();
    Check(glGetError() == GL_NO_ERROR, "no OpenGL error after the frame");
    vtkNew<vtkFloatArray> rgba;
    this->Window->GetRGBAPixelData(0, 0, Width - 1, Height - 1, /*front=*/0, rgba);
    const float* p = rgba->GetPointer(0);
    return std::vector<float>(p, p + rgba->GetNumberOfValues());
  }
};

void CheckStoppedAfterFirstBatch(Scene& scene, vtkIdType fullTriangles, const std::string& label)
{
  vtkPTVolumeMapper* mapper = scene.Mapper;
  std::printf("%s: %d abort check event(s), %zu batch progress event(s), %lld triangles\n",
    label.c_str(), scene.AbortChecks.Count, scene.BatchProgress().size(),
    static_cast<long long>(mapper->GetNumberOfTrianglesDrawn()));
  Check(mapper->GetLastRenderAborted(), label + ": GetLastRenderAborted()");
  Check(scene.MapperErrors.Count == 0 && scene.WindowErrors.Count == 0, label + ": no error");
  Check(scene.BatchProgress() == std::vector<double>{ static_cast<double>(1 << 18) /
                                                      mapper->GetNumberOfTetrahedra() },
    label + ": one progress event, after batch 1");
  Check(mapper->GetNumberOfTrianglesDrawn() < fullTriangles, label + ": fewer triangles drawn");
}
} // namespace

int main()
{
  vtkNew<vtkPTBinaryStarSource> star;
  star->SetDimensions(49, 49, 49);
  vtkNew<vtkPTTetrahedralize> tetrahedralize;
  tetrahedralize->SetInputConnection(star->GetOutputPort());
  tetrahedralize->Update();
  vtkUnstructuredGrid* mesh = tetrahedralize->GetOutput();
  const vtkIdType numCells = mesh->GetNumberOfCells();
  Check(numCells > 2 * (1 << 18), "the mesh needs three batches");

  Scene scene(mesh);
  // The same window without the volume: the background alone.
  const std::vector<float> background = [&]() {
    scene.Renderer->RemoveVolume(scene.Volume);
    std::vector<float> image = scene.Render();
    scene.Renderer->AddVolume(scene.Volume);
    return image;
  }();

  for (int method : { vtkPTVolumeMapper::CLASSIC, vtkPTVolumeMapper::EXACT })
  {
    const std::string name = vtkPTVolumeMapper::GetMethodName(method);
    vtkPTVolumeMapper* mapper = scene.Mapper;
    mapper->SetMethod(method);
    mapper->SetOrdering(vtkPTVolumeMapper::ORDERING_MPVO);
    // Every Render below draws (ReuseUnchangedImages would composite the
    // last image again where nothing changed), but the last block's.
    mapper->ReuseUnchangedImagesOff();

    // The full frame.
    const std::vector<float> full = scene.Render();
    const vtkIdType fullTriangles = mapper->GetNumberOfTrianglesDrawn();
    const std::vector<double> expectedProgress = { static_cast<double>(1 << 18) / numCells,
      static_cast<double>(2 << 18) / numCells, 1.0 };
    std::printf("%s: %lld tetrahedra, %lld triangles, %zu progress events (%zu of the "
                "batches), %d abort check event(s)\n",
      name.c_str(), static_cast<long long>(numCells), static_cast<long long>(fullTriangles),
      scene.Progress.Progress.size(), scene.BatchProgress().size(), scene.AbortChecks.Count);
    Check(!mapper->GetLastRenderAborted(), name + " full: not aborted");
    Check(scene.MapperErrors.Count == 0, name + " full: no error");
    Check(scene.BatchProgress() == expectedProgress, name + " full: progress after each batch");
    Check(scene.AbortChecks.Count <= 2, name + " full: at most one abort check between batches");
    Check(full != background, name + " full: the volume is drawn");

    // The render window's AbortRender, set from an observer (AbortCheckEvent
    // itself comes at most 5 times a second, so the mapper's progress).
    const std::vector<float> aborted =
      scene.RenderAbortingAfterABatch([&]() { scene.Window->SetAbortRender(1); });
    CheckStoppedAfterFirstBatch(scene, fullTriangles, name + " AbortRender");
    Check(aborted == background, name + " AbortRender: none of the volume composited");

    // Abort from the mapper's own progress.
    scene.RenderAbortingAfterABatch([&]() { mapper->AbortExecuteOn(); });
    CheckStoppedAfterFirstBatch(scene, fullTriangles, name + " AbortExecute");

    // The A-buffer stopped after its first batch: no fallback to cell order.
    mapper->SetOrdering(vtkPTVolumeMapper::ORDERING_ORDER_INDEPENDENT);
    scene.RenderAbortingAfterABatch([&]() { mapper->AbortExecuteOn(); });
    CheckStoppedAfterFirstBatch(scene, fullTriangles, name + " A-buffer AbortExecute");
    Check(!mapper->GetLastFrameFellBack(), name + " A-buffer AbortExecute: no fallback");
    mapper->SetOrdering(vtkPTVolumeMapper::ORDERING_MPVO);

    // Everything again, as before the aborts.
    const std::vector<float> again = scene.Render();
    Check(!mapper->GetLastRenderAborted() && !mapper->GetAbortExecute(),
      name + " after the aborts: not aborted, AbortExecute reset");
    Check(mapper->GetNumberOfTrianglesDrawn() == fullTriangles,
      name + " after the aborts: all triangles drawn");
    Check(scene.BatchProgress() == expectedProgress, name + " after the aborts: same progress");
    Check(again == full, name + " after the aborts: the full frame's image");

    // With ReuseUnchangedImages on, an aborted frame is never reused: the
    // next frame, nothing changed, draws everything, and the one after it
    // composites that image again.
    mapper->ReuseUnchangedImagesOn();
    scene.Renderer->GetActiveCamera()->Azimuth(1.0);
    scene.RenderAbortingAfterABatch([&]() { mapper->AbortExecuteOn(); });
    CheckStoppedAfterFirstBatch(scene, fullTriangles, name + " reuse on, AbortExecute");
    const std::vector<float> redrawn = scene.Render();
    Check(!mapper->GetLastImageReused() && scene.BatchProgress() == expectedProgress,
      name + " reuse on, after the aborted frame: drawn again, every batch");
    const std::vector<float> reused = scene.Render();
    Check(mapper->GetLastImageReused() && reused == redrawn && redrawn != background,
      name + " reuse on, nothing changed: the drawn image composited again");
    scene.Renderer->GetActiveCamera()->Azimuth(-1.0);
  }
  return pttest::ExitCode();
}
