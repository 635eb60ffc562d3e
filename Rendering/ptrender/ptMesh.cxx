// The read and tetrahedralize stages of ptrender (see ptMesh.h).

#include "ptMesh.h"

#include "ptDiagnostics.h"
#include "ptOptions.h"
#include "ptProgressBar.h"
#include "ptTiming.h"

#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkPTBuiltInScene.h"
#include "vtkPTTetrahedralize.h"
#include "vtkUnstructuredGrid.h"

namespace ptrender
{

vtkUnstructuredGrid* Mesh::Tetrahedra() const
{
  return this->Tetrahedralizer ? this->Tetrahedralizer->GetOutput() : nullptr;
}

Mesh ReadMesh(const Options& opt, Diagnostics& diagnostics, std::ostream& report)
{
  const auto start = Clock::now();
  Mesh mesh;
  std::string description;
  mesh.BuiltIn = opt.Input.empty();
  if (mesh.BuiltIn)
  {
    // vtkPTBinaryStarSource through vtkPTTetrahedralize, errors reported
    // through the output window.
    mesh.Data.TakeReference(vtkPTBuiltInScene::NewMesh());
    diagnostics.Check(1, "built-in scene: ");
    mesh.Where = "built-in scene";
    description = "built-in scene (vtkPTBuiltInScene: vtkPTBinaryStarSource + vtkPTTetrahedralize): ";
  }
  else
  {
    try
    {
      const Diagnostics::StopAtFirstError stop(diagnostics);
      mesh.Data = ReadDataSet(opt.Input, &Diagnostics::ObserveAlgorithm, &diagnostics);
    }
    catch (const Error&)
    {
      diagnostics.Check(2, opt.Input + ": "); // the reader's own error says more
      throw;
    }
    diagnostics.Check(2, opt.Input + ": ");
    mesh.Where = opt.Input;
    description = opt.Input + ": ";
  }
  description += DescribeDataSet(mesh.Data);
  report << "ptrender: read " << description << " [" << Fixed(Seconds(start)) << " s]"
         << std::endl;

  mesh.Scalars = ChooseScalars(mesh.Data, opt.Scalar, mesh.Where);
  const ScalarChoice& scalars = mesh.Scalars;
  mesh.ScalarLabel = scalars.Name.empty() ? "(unnamed)" : "'" + scalars.Name + "'";
  const int components = scalars.Array->GetNumberOfComponents();
  if (opt.Component >= components)
  {
    throw Error(2, mesh.Where + ": array " + mesh.ScalarLabel + " has " +
        std::to_string(components) + " component(s); --component " +
        std::to_string(opt.Component) + " does not exist");
  }
  if (scalars.CellData)
  {
    diagnostics.Note(mesh.ScalarLabel +
      " is cell data; the mapper averages it to the points (CellScalarsToPoints)");
  }
  // Over the finite values: one NaN or infinity must not make the default
  // transfer function's range (the mapper drops the cells touching it).
  scalars.Array->GetFiniteRange(mesh.Range, components == 1 ? 0 : opt.Component);
  return mesh;
}

void Tetrahedralize(Mesh& mesh, Diagnostics& diagnostics, std::ostream& report)
{
  const auto start = Clock::now();
  mesh.Tetrahedralizer = vtkSmartPointer<vtkPTTetrahedralize>::New();
  vtkPTTetrahedralize* tetrahedralize = mesh.Tetrahedralizer;
  diagnostics.Observe(tetrahedralize);
  tetrahedralize->SetInputData(mesh.Data);
  {
    ProgressBar bar("tetrahedralize");
    bar.Observe(tetrahedralize);
    tetrahedralize->Update();
  }
  diagnostics.Check(1, "tetrahedralize: ");
  vtkUnstructuredGrid* tets = tetrahedralize->GetOutput();
  const double seconds = Seconds(start);
  const vtkIdType dropped = tetrahedralize->GetNumberOfDroppedCells();
  if (!tets || tets->GetNumberOfCells() == 0)
  {
    throw Error(2, mesh.Where + ": no 3-D cells to render (" + std::to_string(dropped) +
        " lower-dimensional cells dropped)");
  }
  report << "ptrender: tetrahedralize: " << tets->GetNumberOfCells() << " tetrahedra";
  if (dropped > 0)
  {
    report << " (" << dropped << " lower-dimensional cells dropped)";
  }
  report << " [" << Fixed(seconds) << " s]" << std::endl;
}

} // namespace ptrender
