// vtkPTReferenceRenderer progress and abort, on the built-in scene (71,680
// tetrahedra) at 320 x 320 with 2 threads (400 tiles, 12 chunks). Asserts:
// - with a ProgressEvent observer: the events start at 0, never go back,
//   end at 1.0, come more than twice, GetProgress() is 1; the image is the
//   same, value for value, as without an observer (one loop);
// - AbortExecute set from the observer once some of the image is done:
//   Render() returns 0 with no error, GetLastRenderAborted(), fewer events,
//   the last below 1, and no image (GetImage and GetImageData empty);
// - abort at the very first event (0) stops before any tile;
// - the next Render() resets AbortExecute and renders the same image again;
// - pt::ReferenceRenderer: a callback that returns false gives false,
//   "aborted", WasAborted() and an empty image.
// With an argument N it only prints the render time of an N x N image with
// and without an observer (3 runs each, all threads; not run by ctest).
#include "ptTestSupport.h"

#include "ptReferenceRenderer.h"
#include "vtkPTBuiltInScene.h"
#include "vtkPTReferenceRenderer.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"

#include <cstdio>
#include <cstdlib>
#include <vector>

using pttest::Check;

namespace
{
struct Scene
{
  vtkSmartPointer<vtkUnstructuredGrid> Mesh;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkCamera> Camera;

  Scene()
    : Mesh(vtkSmartPointer<vtkUnstructuredGrid>::Take(vtkPTBuiltInScene::NewMesh()))
  {
    vtkPTBuiltInScene::ConfigureProperty(this->Property);
    double bounds[6];
    this->Mesh->GetBounds(bounds);
    vtkPTBuiltInScene::ConfigureCamera(this->Camera, bounds);
  }

  void Configure(vtkPTReferenceRenderer* ref, int size, int threads)
  {
    ref->SetInputData(this->Mesh);
    ref->SetScalarArrayName("density");
    ref->SetVolumeProperty(this->Property);
    ref->SetCamera(this->Camera);
    ref->SetSize(size, size);
    ref->SetNumberOfThreads(threads);
  }
};

std::vector<float> Pixels(vtkPTReferenceRenderer* ref)
{
  vtkFloatArray* image = ref->GetImage();
  const float* p = image->GetPointer(0);
  return std::vector<float>(p, p + image->GetNumberOfValues());
}

bool Monotone(const std::vector<double>& v)
{
  for (std::size_t i = 1; i < v.size(); ++i)
  {
    if (v[i] < v[i - 1])
    {
      return false;
    }
  }
  return true;
}

void CheckAborted(vtkPTReferenceRenderer* ref, int rendered, const pttest::EventCounter& progress,
  const pttest::EventCounter& errors, std::size_t fullEvents, const char* label)
{
  const std::string l = label;
  Check(rendered == 0, l + ": Render() returns 0");
  Check(ref->GetLastRenderAborted(), l + ": GetLastRenderAborted()");
  Check(errors.Count == 0, l + ": no error");
  Check(progress.Progress.size() < fullEvents, l + ": fewer progress events than a full render");
  Check(!progress.Progress.empty() && progress.Progress.back() < 1.0, l + ": last progress below 1");
  Check(ref->GetProgress() < 1.0, l + ": GetProgress() below 1");
  Check(ref->GetImage()->GetNumberOfTuples() == 0, l + ": GetImage() empty");
  Check(ref->GetImageData()->GetNumberOfPoints() == 0, l + ": GetImageData() empty");
}

int Time(int size)
{
  Scene scene;
  for (bool observed : { false, true, false, true, false, true })
  {
    vtkNew<vtkPTReferenceRenderer> ref;
    scene.Configure(ref, size, 0);
    std::size_t events = 0;
    vtkNew<vtkCallbackCommand> count;
    count->SetClientData(&events);
    count->SetCallback(
      [](vtkObject*, unsigned long, void* data, void*) { ++*static_cast<std::size_t*>(data); });
    if (observed)
    {
      ref->AddObserver(vtkCommand::ProgressEvent, count);
    }
    ref->Render();
    std::printf("%d x %d, %s observer: %.3f s render (%d threads), %zu progress events\n", size,
      size, observed ? "with   " : "without", ref->GetLastRenderTime(),
      ref->GetNumberOfThreadsUsed(), events);
  }
  return EXIT_SUCCESS;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc > 1)
  {
    return Time(std::atoi(argv[1]));
  }
  Scene scene;
  const int size = 320;

  // No observer: the reference image, traced in one loop.
  vtkNew<vtkPTReferenceRenderer> plain;
  scene.Configure(plain, size, 2);
  Check(plain->Render() == 1, "plain render");
  const std::vector<float> expected = Pixels(plain);

  // Progress.
  vtkNew<vtkPTReferenceRenderer> ref;
  scene.Configure(ref, size, 2);
  pttest::EventCounter errors(ref, vtkCommand::ErrorEvent);
  pttest::EventCounter progress(ref, vtkCommand::ProgressEvent);
  Check(ref->Render() == 1, "observed render");
  const std::vector<double> full = progress.Progress;
  std::printf("progress: %zu events:", full.size());
  for (double p : full)
  {
    std::printf(" %.3g", p);
  }
  std::printf("\n");
  Check(errors.Count == 0, "observed render: no error");
  Check(full.size() > 2, "observed render: more than two progress events");
  Check(!full.empty() && full.front() == 0.0, "observed render: starts at 0");
  Check(!full.empty() && full.back() == 1.0, "observed render: ends at 1.0");
  Check(Monotone(full), "observed render: progress does not go back");
  Check(ref->GetProgress() == 1.0, "observed render: GetProgress() is 1");
  Check(!ref->GetLastRenderAborted(), "observed render: not aborted");
  Check(Pixels(ref) == expected, "observed render: the same image as without an observer");

  // Abort once part of the image is done.
  progress.Reset();
  progress.OnEvent = [&]() {
    if (progress.Progress.back() > 0.0)
    {
      ref->AbortExecuteOn();
    }
  };
  int rendered = ref->Render();
  std::printf("abort after the first chunk: %zu events, last %g\n", progress.Progress.size(),
    progress.Progress.empty() ? -1.0 : progress.Progress.back());
  CheckAborted(ref, rendered, progress, errors, full.size(), "abort after the first chunk");
  Check(progress.Progress.size() == 2, "abort after the first chunk: events 0 and the first chunk");

  // Abort at the first event: no tile is traced.
  progress.Reset();
  progress.OnEvent = [&]() { ref->AbortExecuteOn(); };
  rendered = ref->Render();
  CheckAborted(ref, rendered, progress, errors, full.size(), "abort at 0");
  Check(progress.Progress.size() == 1, "abort at 0: one event");

  // The next Render() starts afresh.
  progress.Reset();
  progress.OnEvent = nullptr;
  Check(ref->Render() == 1, "render after an abort");
  Check(!ref->GetLastRenderAborted() && !ref->GetAbortExecute(), "render after an abort: reset");
  Check(progress.Progress == full, "render after an abort: the same progress events");
  Check(Pixels(ref) == expected, "render after an abort: the same image");

  // The pt layer's callback.
  {
    pt::ReferenceMesh mesh;
    mesh.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
    mesh.Scalars = { 0, 0.5, 1, 0.5 };
    mesh.Tetrahedra = { { 0, 1, 2, 3 } };
    pt::TransferFunction tf;
    tf.SetColorPoints({ 0.0, 1.0 }, { { 1.0, 1.0, 1.0 }, { 1.0, 1.0, 1.0 } });
    tf.SetOpacityPoints({ 0.0, 1.0 }, { 0.5, 0.5 });
    tf.SetUnitDistance(1.0);
    pt::Camera camera;
    camera.Position[0] = camera.Position[1] = 0.25;
    camera.FocalPoint[0] = camera.FocalPoint[1] = 0.25;
    camera.Position[2] = 3.0;
    pt::ReferenceRenderer r;
    r.SetMesh(&mesh);
    r.SetTransferFunction(tf);
    r.SetCamera(camera);
    r.SetSize(64, 64);
    int calls = 0;
    r.SetProgressCallback([&](double) { return ++calls < 1; });
    std::string error;
    Check(!r.Render(error), "pt: an aborted Render() returns false");
    Check(error == "aborted", "pt: error says aborted, got '" + error + "'");
    Check(r.WasAborted() && r.GetImage().empty() && calls == 1, "pt: aborted, no image, one call");
    r.SetProgressCallback(nullptr);
    Check(r.Render(error) && !r.WasAborted() && r.GetImage().size() == 64 * 64 * 4,
      "pt: renders again without the callback");
  }
  return pttest::ExitCode();
}
