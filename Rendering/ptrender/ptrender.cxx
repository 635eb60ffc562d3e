// ptrender: command-line renderer for vtkPTVolumeMapper (Shirley & Tuchman 1990).
// Run `ptrender --help` for the options (ptHelp.h); scene files follow
// README.md's "Scene files" (ptScene.h), inputs are read as in ptInput.h.
//
// A run is its stages, each in its own file: the command line (ptOptions.h),
// the mesh read and tetrahedralized (ptMesh.h), the view set up around it
// (ptView.h), then the first frame, writing it and --frames (ptMethod.h),
// shared by the mapper (ptMapperMethod.h) and the reference
// (ptReferenceMethod.h). VTK's errors become the one-line error and exit
// status through ptDiagnostics.h.

#include "ptDiagnostics.h"
#include "ptHelp.h"
#include "ptMapperMethod.h"
#include "ptMesh.h"
#include "ptMethod.h"
#include "ptOptions.h"
#include "ptReferenceMethod.h"
#include "ptScene.h" // For ptrender::Error
#include "ptView.h"

#include "vtkSMPTools.h"

#include <vtksys/SystemTools.hxx>

#include <iostream>

namespace
{
int Run(const ptrender::Options& options)
{
  ptrender::Diagnostics diagnostics;
  // With --frames, stdout holds only the JSON line.
  std::ostream& report = options.Frames > 0 ? std::cerr : std::cout;

  // Everything the user gave is checked before any work is done.
  ptrender::CheckOutputPaths(options);
  const ptrender::SceneFiles files = ptrender::ReadSceneFiles(options);

  ptrender::Mesh mesh = ptrender::ReadMesh(options, diagnostics, report);
  ptrender::Tetrahedralize(mesh, diagnostics, report);

  ptrender::View view(options, files, mesh, diagnostics);
  view.Save(options);

  const std::unique_ptr<ptrender::Method> method = options.Reference
    ? ptrender::NewReferenceMethod(options, mesh, view, diagnostics)
    : ptrender::NewMapperMethod(options, view, diagnostics);
  ptrender::RenderFirstFrame(*method, diagnostics, report);
  ptrender::WriteFirstFrame(options, *method, diagnostics, report);
  if (options.Frames > 0)
  {
    ptrender::RenderFrames(options, *method, view, diagnostics);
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
  ptrender::Options options;
  try
  {
    if (!ptrender::ParseOptions(argc, argv, options))
    {
      std::cout << ptrender::HelpText();
      return 0;
    }
    return Run(options);
  }
  catch (const ptrender::Error& e)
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
