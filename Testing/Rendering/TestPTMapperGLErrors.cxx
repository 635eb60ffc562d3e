// OpenGL errors are the mapper's errors (issue #12 item 7), provoked for
// real: OpenGL running out of memory for the A-buffer's fragment storage.
// The process's address space is limited (setrlimit RLIMIT_AS, the soft
// limit only) to what it uses after a first frame plus half of what the
// A-buffer's first allocation needs (8 fragments a pixel, 32 bytes each: 64
// MiB at 512 x 512), so Mesa's malloc for glBufferData fails and OpenGL sets
// GL_OUT_OF_MEMORY, as on a GPU whose memory is full. The built-in scene
// (71,680 tetrahedra), the classic method. Asserts:
// - the frame with the limit: exactly one ErrorEvent on the mapper, whose
//   message names GL_OUT_OF_MEMORY and the A-buffer; no crash;
//   GetLastRenderFailed(); no volume image; the window shows the background
//   only (nothing of the failed frame composited); OpenGL's flags left clear;
// - the limit lifted, the next frame (same mapper, same window) is drawn
//   through the A-buffer, not failed, with the same float image, value for
//   value, as a fresh mapper's A-buffer frame rendered before any limit;
// - ptGLError's CheckGLErrors on a real GL_INVALID_ENUM: one error naming
//   it and what was done, false; true with no flag set.
// Linux only (RLIMIT_AS); skipped (125) under AddressSanitizer, which
// reserves terabytes of address space.
#include "ptBuiltInSceneView.h"
#include "ptTestSupport.h"

#include "ptGLError.h"
#include "vtkPTBuiltInScene.h"
#include "vtkPTVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#if defined(__linux__)
#include <sys/resource.h>
#endif

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PT_TEST_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define PT_TEST_ASAN 1
#endif

using pttest::Check;

namespace
{
constexpr int Size = 512;

struct Scene : pttest::BuiltInSceneView
{
  pttest::EventCounter Errors{ this->Mapper, vtkCommand::ErrorEvent };
  pttest::EventCounter Warnings{ this->Mapper, vtkCommand::WarningEvent };

  explicit Scene(vtkUnstructuredGrid* mesh)
    : BuiltInSceneView(mesh, Size, Size)
  {
    this->Mapper->SetScalarModeToUsePointFieldData();
    this->Mapper->SelectScalarArray("density");
    this->Mapper->SetCaptureVolumeImage(true);
  }

  /// Renders; the window's pixels.
  std::vector<float> Render()
  {
    this->Errors.Reset();
    this->Warnings.Reset();
    this->Window->Render();
    vtkNew<vtkFloatArray> rgba;
    this->Window->GetRGBAPixelData(0, 0, Size - 1, Size - 1, /*front=*/0, rgba);
    const float* p = rgba->GetPointer(0);
    return std::vector<float>(p, p + rgba->GetNumberOfValues());
  }

  std::vector<float> VolumeImage()
  {
    vtkImageData* image = this->Mapper->GetLastVolumeImage();
    vtkFloatArray* rgba =
      vtkFloatArray::SafeDownCast(image->GetPointData() ? image->GetPointData()->GetScalars() : nullptr);
    if (!rgba)
    {
      return {};
    }
    const float* p = rgba->GetPointer(0);
    return std::vector<float>(p, p + rgba->GetNumberOfValues());
  }
};

#if defined(__linux__)
// This process's address space now, in bytes (/proc/self/status VmSize).
long long AddressSpace()
{
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key)
  {
    if (key == "VmSize:")
    {
      long long kB = 0;
      status >> kB;
      return kB * 1024;
    }
    std::getline(status, key);
  }
  return -1;
}
#endif

void CheckGLErrorsHelper(vtkRenderWindow* window)
{
  window->MakeCurrent();
  vtkNew<vtkRenderer> owner; // any vtkObject reports
  pttest::EventCounter errors(owner, vtkCommand::ErrorEvent);
  pt::ClearGLErrors();
  Check(pt::CheckGLErrors(owner, "doing nothing"), "CheckGLErrors: true with no flag set");
  Check(errors.Count == 0, "CheckGLErrors: no error with no flag set");
  glEnable(0xFFFF); // not a capability: GL_INVALID_ENUM
  Check(!pt::CheckGLErrors(owner, "enabling 0xFFFF"), "CheckGLErrors: false on GL_INVALID_ENUM");
  std::printf("helper's message: %s\n", errors.LastMessage.c_str());
  Check(errors.Count == 1, "CheckGLErrors: one error");
  Check(errors.LastMessage.find("GL_INVALID_ENUM") != std::string::npos &&
      errors.LastMessage.find("enabling 0xFFFF") != std::string::npos,
    "CheckGLErrors: the message names the error and what was done");
  Check(glGetError() == GL_NO_ERROR, "CheckGLErrors: the flags are read");
}
} // namespace

int main()
{
#if !defined(__linux__) || defined(PT_TEST_ASAN)
  std::printf("skipped: needs Linux's RLIMIT_AS and no AddressSanitizer\n");
  return 125;
#else
  vtkSmartPointer<vtkUnstructuredGrid> mesh =
    vtkSmartPointer<vtkUnstructuredGrid>::Take(vtkPTBuiltInScene::NewMesh());

  // The reference frame: a fresh mapper, order-independent, no limit.
  std::vector<float> expected;
  {
    Scene fresh(mesh);
    fresh.Mapper->SetOrdering(vtkPTVolumeMapper::ORDERING_ORDER_INDEPENDENT);
    fresh.Render();
    Check(fresh.Errors.Count == 0 && !fresh.Mapper->GetLastRenderFailed() &&
        fresh.Mapper->GetLastOrderingUsed() == vtkPTVolumeMapper::ORDERING_ORDER_INDEPENDENT &&
        !fresh.Mapper->GetLastFrameFellBack(),
      "the fresh mapper's frame is drawn through the A-buffer");
    expected = fresh.VolumeImage();
    Check(!expected.empty(), "the fresh mapper's volume image");
  }

  Scene scene(mesh);
  vtkPTVolumeMapper* mapper = scene.Mapper;
  // The background alone, then a first frame in MPVO order (no A-buffer):
  // the window, its float target, the shaders and threads exist.
  scene.Renderer->RemoveVolume(scene.Volume);
  const std::vector<float> background = scene.Render();
  scene.Renderer->AddVolume(scene.Volume);
  mapper->SetOrdering(vtkPTVolumeMapper::ORDERING_MPVO);
  const std::vector<float> mpvo = scene.Render();
  Check(scene.Errors.Count == 0 && !mapper->GetLastRenderFailed(), "the MPVO frame is drawn");
  Check(mpvo != background, "the MPVO frame shows the volume");

  // 2. The A-buffer's first allocation cannot be had.
  const std::size_t nodesBytes = 8 * 32 * static_cast<std::size_t>(Size) * Size;
  rlimit saved{};
  getrlimit(RLIMIT_AS, &saved);
  const long long used = AddressSpace();
  rlimit limited = saved;
  limited.rlim_cur = static_cast<rlim_t>(used + static_cast<long long>(nodesBytes / 2));
  Check(used > 0 && setrlimit(RLIMIT_AS, &limited) == 0, "the address space is limited");
  mapper->SetOrdering(vtkPTVolumeMapper::ORDERING_ORDER_INDEPENDENT);
  const std::vector<float> failed = scene.Render();
  setrlimit(RLIMIT_AS, &saved);
  std::printf("limited to %lld MiB (%lld MiB in use, %zu MiB wanted): %d error(s): %s\n",
    static_cast<long long>(limited.rlim_cur >> 20), used >> 20, nodesBytes >> 20,
    scene.Errors.Count, scene.Errors.LastMessage.c_str());
  Check(scene.Errors.Count == 1, "out of memory: one error");
  Check(scene.Errors.LastMessage.find("GL_OUT_OF_MEMORY") != std::string::npos &&
      scene.Errors.LastMessage.find("A-buffer") != std::string::npos,
    "out of memory: the message names GL_OUT_OF_MEMORY and the A-buffer");
  Check(mapper->GetLastRenderFailed(), "out of memory: GetLastRenderFailed()");
  Check(!mapper->GetLastRenderAborted(), "out of memory: not an abort");
  Check(scene.VolumeImage().empty(), "out of memory: no volume image");
  Check(failed == background, "out of memory: nothing of the frame composited");
  scene.Window->MakeCurrent();
  Check(glGetError() == GL_NO_ERROR, "out of memory: no OpenGL error left set");

  // 3. The memory back: the next frame is the A-buffer's, right.
  scene.Render();
  Check(scene.Errors.Count == 0, "after: no error");
  Check(!mapper->GetLastRenderFailed(), "after: not failed");
  Check(mapper->GetLastOrderingUsed() == vtkPTVolumeMapper::ORDERING_ORDER_INDEPENDENT &&
      !mapper->GetLastFrameFellBack(),
    "after: drawn through the A-buffer");
  Check(scene.VolumeImage() == expected, "after: the fresh mapper's image, value for value");

  // 4. The helper itself.
  CheckGLErrorsHelper(scene.Window);
  return pttest::ExitCode();
#endif
}
