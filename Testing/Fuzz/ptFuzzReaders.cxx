/**
 * @file ptFuzzReaders.cxx
 * @brief libFuzzer target for the project's own parsing of untrusted input
 *        (issue #12): ptrender's scene files, its command line, and the mesh path.
 *
 * The first byte of an input picks what it feeds (the seed corpus in
 * corpus/ starts each file so):
 *  - 't': tf.json, ptrender::ReadTransferFunction (ptScene.h), then the
 *    function written back (ToJSON) and read again;
 *  - 'c': camera.json, ptrender::ReadCamera, written back and read again;
 *  - 'o': a command line, one argument per line, ptrender::ParseOptions
 *    (ptOptions.h);
 *  - 'v' / 'x': a legacy .vtk / a VTK XML .vtu file, read as ptrender reads
 *    it (ptrender::ReadDataSet, ChooseScalars: ptInput.h), tetrahedralized
 *    (vtkPTTetrahedralize), extracted as every consumer extracts a mesh
 *    (pt::CopyTetrahedra, CopyScalars, WithoutNonFiniteCells:
 *    ptTetrahedralMesh.h) and traced by vtkPTReferenceRenderer on an 8 x 8
 *    image (the built-in scene's transfer function, a camera fitted to the
 *    bounds);
 *  - any other byte: the rest fed to every target in turn.
 * The rest of the input is the text. ptrender::Error, the one clear line
 * ptrender turns into exit status 2, and VTK errors (kept as ptrender keeps
 * them, ptDiagnostics.h, not printed; the first reader error ends the read)
 * are what bad input must get; a crash, a sanitizer report, another exception
 * or a hang (libFuzzer's -timeout) is a finding. Meshes above 4096 cells
 * or points after reading are not traced (the target is the parsing, not
 * the tracer's speed).
 *
 * Built with -DPT_FUZZ=ON by clang (Testing/Fuzz/CMakeLists.txt); run
 * `ptfuzz corpus/` (libFuzzer's options: -runs=N, -max_total_time=S).
 */
#include "ptDiagnostics.h"
#include "ptInput.h"
#include "ptOptions.h"
#include "ptScene.h"
#include "ptTetrahedralMesh.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkNew.h"
#include "vtkLogger.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkPTBuiltInScene.h"
#include "vtkPTReferenceRenderer.h"
#include "vtkPTTetrahedralize.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
constexpr vtkIdType MaxTracedSize = 4096;

/// A private directory for the files the readers read (they take paths).
const std::string& TempDir()
{
  static const std::string dir = [] {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base && *base ? base : "/tmp") + "/ptfuzz.XXXXXX";
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    const char* made = mkdtemp(buffer.data());
    if (!made)
    {
      std::abort();
    }
    return std::string(made);
  }();
  return dir;
}

std::string WriteFile(const std::string& name, const std::string& text)
{
  const std::string path = TempDir() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  return path;
}

void TransferFunction(const std::string& text)
{
  const std::string path = WriteFile("tf.json", text);
  try
  {
    const ptrender::TransferFunctionFile tf = ptrender::ReadTransferFunction(path);
    // What ptrender writes (--save-tf) must read back.
    ptrender::ReadTransferFunction(WriteFile("tf-again.json", ptrender::ToJSON(tf)));
  }
  catch (const ptrender::Error&)
  {
  }
}

void Camera(const std::string& text)
{
  const std::string path = WriteFile("camera.json", text);
  try
  {
    const ptrender::Camera camera = ptrender::ReadCamera(path);
    ptrender::ReadCamera(WriteFile("camera-again.json", ptrender::ToJSON(camera)));
  }
  catch (const ptrender::Error&)
  {
  }
}

void Options(const std::string& text)
{
  std::vector<std::string> args{ "ptrender" };
  std::string::size_type start = 0;
  while (start <= text.size() && args.size() < 64)
  {
    const auto end = text.find('\n', start);
    args.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos)
    {
      break;
    }
    start = end + 1;
  }
  std::vector<char*> argv;
  for (auto& a : args)
  {
    argv.push_back(&a[0]);
  }
  argv.push_back(nullptr);
  ptrender::Options options;
  try
  {
    ptrender::ParseOptions(static_cast<int>(args.size()), argv.data(), options);
  }
  catch (const ptrender::Error&)
  {
  }
}

void Mesh(const std::string& text, const char* extension)
{
  const std::string path = WriteFile(std::string("mesh") + extension, text);
  vtkSmartPointer<vtkDataSet> data;
  ptrender::ScalarChoice scalars;
  // As ptrender reads (ptMesh.cxx): VTK's messages kept, not printed, and
  // the first reader error ends the read.
  ptrender::Diagnostics diagnostics;
  try
  {
    {
      const ptrender::Diagnostics::StopAtFirstError stop(diagnostics);
      data = ptrender::ReadDataSet(path, &ptrender::Diagnostics::ObserveAlgorithm, &diagnostics);
    }
    diagnostics.Check(2, path + ": ");
    scalars = ptrender::ChooseScalars(data, "", path);
  }
  catch (const ptrender::Error&)
  {
    return;
  }
  if (scalars.CellData || data->GetNumberOfCells() > MaxTracedSize ||
    data->GetNumberOfPoints() > MaxTracedSize)
  {
    return;
  }
  vtkNew<vtkPTTetrahedralize> tetrahedralize;
  tetrahedralize->SetInputData(data);
  tetrahedralize->Update();
  vtkUnstructuredGrid* tets = tetrahedralize->GetOutput();
  if (!tets || tets->GetNumberOfCells() > 8 * MaxTracedSize)
  {
    return;
  }
  // The mapper's extraction (vtkPTVolumeMapper::UpdateMesh), checks and all.
  std::vector<vtkIdType> tetPoints;
  if (!pt::CopyTetrahedra(tets, tetPoints))
  {
    return;
  }
  vtkDataArray* array = tets->GetPointData()->GetArray(scalars.Name.c_str());
  if (!array)
  {
    array = tets->GetPointData()->GetScalars();
  }
  std::vector<double> values;
  if (!array || !pt::CopyScalars(array, 0, false, tets->GetNumberOfPoints(), values).empty())
  {
    return;
  }
  vtkIdType removed = 0;
  vtkSmartPointer<vtkUnstructuredGrid> finite =
    pt::WithoutNonFiniteCells(tets, values, tetPoints, removed);
  (void)finite;

  // The reference on the mesh as read (it extracts and checks it itself).
  vtkNew<vtkVolumeProperty> property;
  vtkPTBuiltInScene::ConfigureProperty(property);
  vtkNew<vtkCamera> camera;
  double bounds[6];
  tets->GetBounds(bounds);
  vtkPTBuiltInScene::ConfigureCamera(camera, bounds);
  vtkNew<vtkPTReferenceRenderer> reference;
  reference->SetInputData(tets);
  if (array->GetName())
  {
    reference->SetScalarArrayName(array->GetName());
  }
  reference->SetVolumeProperty(property);
  reference->SetCamera(camera);
  reference->SetSize(8, 8);
  reference->SetNumberOfThreads(1);
  reference->Render();
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const bool quiet = [] {
    // What ptrender::Diagnostics does, for the targets that run without one.
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    vtkOutputWindow::GetInstance()->SetDisplayMode(vtkOutputWindow::NEVER);
    return true;
  }();
  (void)quiet;
  if (size == 0)
  {
    return 0;
  }
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0])
  {
    case 't':
      TransferFunction(text);
      break;
    case 'c':
      Camera(text);
      break;
    case 'o':
      Options(text);
      break;
    case 'v':
      Mesh(text, ".vtk");
      break;
    case 'x':
      Mesh(text, ".vtu");
      break;
    default:
      TransferFunction(text);
      Camera(text);
      Options(text);
      Mesh(text, ".vtk");
      break;
  }
  return 0;
}
