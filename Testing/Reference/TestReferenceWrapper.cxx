// vtkPTReferenceRenderer: the VTK-facing wrapper. Bad input is refused with
// an error that says what to do (non-tetrahedral cells, cell scalars, no
// scalars); a good one renders the same image as pt::ReferenceRenderer, in
// float, row 0 at the top in GetImage() and at the bottom in GetImageData().
#include "../Algorithms/ptTestUtilities.h"
#include "ptReferenceRenderer.h"
#include "vtkPTReferenceRenderer.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkDataSetAttributes.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
// One tetrahedron in the upper half of the view (y > 0), scalars "f".
vtkNew<vtkUnstructuredGrid> MakeGrid(bool hexahedron = false)
{
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  const double p[8][3] = { { -0.5, 0.1, 0.0 }, { 0.5, 0.1, 0.0 }, { 0.0, 0.9, 0.0 },
    { 0.0, 0.4, 0.6 }, { -0.5, 0.1, 0.5 }, { 0.5, 0.1, 0.5 }, { 0.5, 0.9, 0.5 },
    { -0.5, 0.9, 0.5 } };
  for (const auto& q : p)
  {
    points->InsertNextPoint(q);
  }
  grid->SetPoints(points);
  if (hexahedron)
  {
    const vtkIdType ids[8] = { 0, 1, 2, 3, 4, 5, 6, 7 };
    grid->InsertNextCell(VTK_HEXAHEDRON, 8, ids);
  }
  else
  {
    const vtkIdType ids[4] = { 0, 1, 2, 3 };
    grid->InsertNextCell(VTK_TETRA, 4, ids);
  }
  vtkNew<vtkDoubleArray> f;
  f->SetName("f");
  for (int i = 0; i < 8; ++i)
  {
    f->InsertNextValue(0.1 * i);
  }
  grid->GetPointData()->AddArray(f);
  return grid;
}

void MakeProperty(vtkVolumeProperty* property)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 1.0, 0.2, 0.1);
  color->AddRGBPoint(0.3, 0.1, 0.4, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.3);
  opacity->AddPoint(0.3, 0.9);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(0.4);
}
} // namespace

int main()
{
  vtkNew<vtkPTReferenceRenderer> ref;
  pttest::EventCounter log(ref, vtkCommand::ErrorEvent);

  vtkNew<vtkVolumeProperty> property;
  MakeProperty(property);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.3, -0.2, 3.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(40.0);
  camera->SetClippingRange(1.0, 6.0);
  ref->SetVolumeProperty(property);
  ref->SetCamera(camera);
  ref->SetSize(40, 30);
  ref->SetBackground(0.1, 0.2, 0.3);

  // No input.
  PT_CHECK(ref->Render() == 0);
  PT_CHECK(log.Count == 1);

  // No scalars: the array name does not exist, then no active scalars.
  auto grid = MakeGrid();
  ref->SetInputData(grid);
  ref->SetScalarArrayName("nope");
  log.Reset();
  PT_CHECK(ref->Render() == 0);
  PT_CHECK(log.Count == 1 && log.LastMessage.find("No scalars") != std::string::npos &&
    log.LastMessage.find("nope") != std::string::npos);
  ref->SetScalarArrayName(nullptr);
  log.Reset();
  PT_CHECK(ref->Render() == 0);
  PT_CHECK(log.Count == 1 && log.LastMessage.find("active point scalars") != std::string::npos);

  // Cell scalars.
  auto cellGrid = MakeGrid();
  vtkNew<vtkDoubleArray> cf;
  cf->SetName("cf");
  cf->InsertNextValue(0.2);
  cellGrid->GetCellData()->AddArray(cf);
  ref->SetInputData(cellGrid);
  ref->SetScalarArrayName("cf");
  log.Reset();
  PT_CHECK(ref->Render() == 0);
  PT_CHECK(log.Count == 1 && log.LastMessage.find("cell data") != std::string::npos &&
    log.LastMessage.find("vtkCellDataToPointData") != std::string::npos);

  // Non-tetrahedral cells.
  auto hexGrid = MakeGrid(true);
  ref->SetInputData(hexGrid);
  ref->SetScalarArrayName("f");
  log.Reset();
  PT_CHECK(ref->Render() == 0);
  PT_CHECK(log.Count == 1 && log.LastMessage.find("vtkPTTetrahedralize") != std::string::npos);
  std::printf("error messages look like: %s\n", log.LastMessage.substr(log.LastMessage.find(':') + 1).c_str());

  // A component out of range.
  ref->SetInputData(grid);
  ref->SetScalarComponent(1);
  log.Reset();
  PT_CHECK(ref->Render() == 0);
  PT_CHECK(log.Count == 1);
  ref->SetScalarComponent(0);

  // Unsupported camera features are refused, not ignored.
  camera->SetWindowCenter(0.1, 0.0);
  log.Reset();
  PT_CHECK(ref->Render() == 0);
  PT_CHECK(log.Count == 1);
  camera->SetWindowCenter(0.0, 0.0);

  // A good input, both models, against pt::ReferenceRenderer.
  for (int model : { vtkPTReferenceRenderer::OPACITY_MODEL_VTK,
         vtkPTReferenceRenderer::OPACITY_MODEL_LINEAR_TAU })
  {
    ref->SetOpacityModel(model);
    log.Reset();
    PT_CHECK(ref->Render() == 1);
    PT_CHECK(log.Count == 0);
    vtkFloatArray* image = ref->GetImage();
    PT_CHECK(image->GetNumberOfComponents() == 4 && image->GetNumberOfTuples() == 40 * 30);

    pt::ReferenceMesh mesh;
    for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
    {
      double p[3];
      grid->GetPoint(i, p);
      mesh.Points.push_back({ p[0], p[1], p[2] });
      mesh.Scalars.push_back(0.1 * i);
    }
    mesh.Tetrahedra.push_back({ 0, 1, 2, 3 });
    pt::TransferFunction tf;
    std::string error;
    PT_CHECK(tf.FromVolumeProperty(property, 0, error));
    tf.SetOpacityModel(
      model == vtkPTReferenceRenderer::OPACITY_MODEL_VTK ? pt::OpacityModel::Vtk
                                                         : pt::OpacityModel::LinearTau);
    pt::ReferenceRenderer direct;
    direct.SetMesh(&mesh);
    direct.SetTransferFunction(tf);
    pt::Camera rc;
    camera->GetPosition(rc.Position.data());
    camera->GetFocalPoint(rc.FocalPoint.data());
    camera->GetViewUp(rc.ViewUp.data());
    rc.ViewAngle = camera->GetViewAngle();
    camera->GetClippingRange(rc.ClippingRange.data());
    direct.SetCamera(rc);
    direct.SetSize(40, 30);
    direct.SetBackground(0.1, 0.2, 0.3);
    PT_CHECK(direct.Render(error));
    double maxDiff = 0.0;
    const float* px = image->GetPointer(0);
    for (std::size_t i = 0; i < direct.GetImage().size(); ++i)
    {
      maxDiff = std::max(maxDiff, std::fabs(px[i] - direct.GetImage()[i]));
    }
    PT_CHECK(maxDiff < 1e-6);

    // Orientation: the tetrahedron is in the upper half, so it shows in the
    // first rows of GetImage() and in the last rows of GetImageData().
    double top = 0.0, bottom = 0.0;
    for (int row = 0; row < 30; ++row)
    {
      for (int col = 0; col < 40; ++col)
      {
        (row < 15 ? top : bottom) += px[4 * (row * 40 + col) + 3];
      }
    }
    vtkImageData* data = ref->GetImageData();
    int dims[3];
    data->GetDimensions(dims);
    PT_CHECK(dims[0] == 40 && dims[1] == 30 && dims[2] == 1);
    const double a = data->GetScalarComponentAsDouble(17, 29 - 4, 0, 3);
    PT_NEAR(a, px[4 * (4 * 40 + 17) + 3], 0.0);
    std::printf("model %d: wrapper vs direct max diff %.3g, alpha in top half %.3f, bottom half "
                "%.3f, %lld segments, %.4f s\n",
      model, maxDiff, top, bottom, static_cast<long long>(ref->GetNumberOfSegments()),
      ref->GetLastRenderTime());
    PT_CHECK(top > 10.0 && bottom < 0.1 * top);
  }

  // A ghost copy of the cell (vtkGhostType DUPLICATECELL, as a piece with
  // ghost levels has) and a blanked cell (HIDDENCELL) are not part of the
  // volume: the image equals the one of the cell alone, bit for bit.
  {
    std::vector<float> alone(ref->GetImage()->GetPointer(0),
      ref->GetImage()->GetPointer(0) + 4 * 40 * 30);
    auto ghosted = MakeGrid();
    const vtkIdType ids[4] = { 0, 1, 2, 3 };
    ghosted->InsertNextCell(VTK_TETRA, 4, ids);
    ghosted->InsertNextCell(VTK_TETRA, 4, ids);
    vtkNew<vtkUnsignedCharArray> ghosts;
    ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
    ghosts->InsertNextValue(0);
    ghosts->InsertNextValue(vtkDataSetAttributes::DUPLICATECELL);
    ghosts->InsertNextValue(vtkDataSetAttributes::HIDDENCELL);
    ghosted->GetCellData()->AddArray(ghosts);
    ref->SetInputData(ghosted);
    log.Reset();
    PT_CHECK(ref->Render() == 1 && log.Count == 0);
    const float* px = ref->GetImage()->GetPointer(0);
    PT_CHECK(std::equal(alone.begin(), alone.end(), px));
    std::printf("ghost and hidden copies of the cell: image %s the cell's alone\n",
      std::equal(alone.begin(), alone.end(), px) ? "equals" : "differs from");
  }
  return pttest::Finish("TestReferenceWrapper");
}
