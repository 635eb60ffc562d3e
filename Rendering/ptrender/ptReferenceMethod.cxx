// ptrender's Method through vtkPTReferenceRenderer (see ptReferenceMethod.h).

#include "ptReferenceMethod.h"

#include "ptDiagnostics.h"
#include "ptImageOutput.h"
#include "ptMesh.h"
#include "ptOptions.h"
#include "ptProgressBar.h"
#include "ptScene.h" // For ptrender::Error
#include "ptTetrahedralMesh.h"
#include "ptTiming.h"
#include "ptView.h"

#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPTReferenceRenderer.h"
#include "vtkPTVolumeMapper.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkUnstructuredGrid.h"

// clang-format off
#include "vtk_nlohmannjson.h"
#include VTK_NLOHMANN_JSON(json.hpp)
// clang-format on

#include <algorithm>
#include <cmath>

namespace ptrender
{
namespace
{
/**
 * The mesh the reference renders: the tetrahedra with one point array,
 * "ptrender_scalars", holding exactly what the mapper interpolates (the
 * component or the magnitude; cell data averaged to the points of the input
 * first, as the mapper's CellScalarsToPoints does).
 */
vtkSmartPointer<vtkUnstructuredGrid> ReferenceMesh(const Mesh& input, int component)
{
  const ScalarChoice& scalars = input.Scalars;
  vtkDataArray* values = scalars.Array;
  vtkSmartPointer<vtkDataSet> averaged;
  if (scalars.CellData)
  {
    averaged = pt::AverageCellScalarsToPoints(input.Data, values);
    if (!averaged)
    {
      throw Error(1, input.Where + ": averaging the cell array to the points failed");
    }
    values = averaged->GetPointData()->GetArray(0);
  }
  vtkUnstructuredGrid* tets = input.Tetrahedra();
  std::vector<double> copied;
  const std::string problem = pt::CopyScalars(
    values, std::max(0, component), component < 0, tets->GetNumberOfPoints(), copied);
  if (!problem.empty())
  {
    throw Error(1, input.Where + ": " + problem);
  }
  vtkNew<vtkDoubleArray> out;
  out->SetName("ptrender_scalars");
  out->SetNumberOfTuples(static_cast<vtkIdType>(copied.size()));
  std::copy(copied.begin(), copied.end(), out->GetPointer(0));
  auto mesh = vtkSmartPointer<vtkUnstructuredGrid>::New();
  mesh->CopyStructure(tets);
  mesh->GetPointData()->AddArray(out);
  return mesh;
}

class ReferenceMethod : public Method
{
public:
  ReferenceMethod(const ptrender::Options& options, const ptrender::Mesh& mesh,
    ptrender::View& view, ptrender::Diagnostics& diagnostics);
  std::string Name() const override { return "reference renderer"; }
  bool RenderFirstFrame() override;
  void ReportFirstFrame(std::ostream& report, double wallSeconds) const override;
  vtkSmartPointer<vtkImageData> FirstFrameRGB() override;
  std::vector<float> FirstFrameRGBA() override;
  std::string RGBAConvention() const override { return "A = 1 - T"; }
  bool RenderFrame() override;
  std::string FramesLine(int frames) const override;

private:
  bool Render();

  const ptrender::Options& Options;
  const ptrender::Mesh& Mesh;
  ptrender::View& View;
  ptrender::Diagnostics& Diagnostics;
  vtkNew<vtkPTReferenceRenderer> Reference;
  ProgressBar Bar{ "reference render" };
  // per frame, for the --frames line
  std::vector<double> Total, Segments;
};

ReferenceMethod::ReferenceMethod(const ptrender::Options& options, const ptrender::Mesh& mesh,
  ptrender::View& view, ptrender::Diagnostics& diagnostics)
  : Options(options)
  , Mesh(mesh)
  , View(view)
  , Diagnostics(diagnostics)
{
}

bool ReferenceMethod::RenderFirstFrame()
{
  vtkPTReferenceRenderer* reference = this->Reference;
  reference->SetInputData(ReferenceMesh(this->Mesh, this->Options.Component));
  this->Diagnostics.Observe(reference);
  reference->SetScalarArrayName("ptrender_scalars");
  reference->SetVolumeProperty(this->View.Property);
  reference->SetOpacityModel(this->View.Mapper->GetOpacityModel());
  reference->SetBlendMode(this->View.Mapper->GetBlendMode());
  ApplyIsosurfaces(this->View.TF, this->View.Property, reference);
  reference->SetCamera(this->View.Camera);
  reference->SetLights(this->View.Renderer->GetLights());
  reference->SetTwoSidedLighting(this->View.Renderer->GetTwoSidedLighting());
  reference->SetShadeGradient(this->View.Mapper->GetShadeGradient());
  reference->SetSize(this->Options.Size[0], this->Options.Size[1]);
  const double* background = this->View.TF.Background.data();
  reference->SetBackground(background[0], background[1], background[2]);
  if (this->View.Grid)
  {
    // The grid behind the volume, pixel by pixel, as the mapper sees it.
    reference->SetOpaqueLayer(this->View.Grid, nullptr);
  }
  this->Bar.Observe(reference);
  return this->Render();
}

bool ReferenceMethod::Render()
{
  const bool rendered = this->Reference->Render() != 0;
  this->Bar.Finish();
  return rendered;
}

void ReferenceMethod::ReportFirstFrame(std::ostream& report, double wallSeconds) const
{
  vtkPTReferenceRenderer* reference = this->Reference;
  report << "ptrender: first frame " << this->Options.Size[0] << "x" << this->Options.Size[1]
         << ", reference: " << Fixed(wallSeconds) << " s wall (reference: render "
         << Fixed(reference->GetLastRenderTime()) << " s with "
         << reference->GetNumberOfThreadsUsed() << " thread(s); "
         << this->Mesh.Tetrahedra()->GetNumberOfCells() << " tetrahedra, "
         << reference->GetNumberOfSegments() << " ray segments, "
         << reference->GetNumberOfPieces() << " integrated pieces)" << std::endl;
}

vtkSmartPointer<vtkImageData> ReferenceMethod::FirstFrameRGB()
{
  return RGBImage(this->Reference->GetImage(), this->Options.Size[0], this->Options.Size[1]);
}

std::vector<float> ReferenceMethod::FirstFrameRGBA()
{
  const float* src = this->Reference->GetImage()->GetPointer(0); // row 0 at the top
  return std::vector<float>(src, src + static_cast<size_t>(this->Options.Size[0]) * this->Options.Size[1] * 4);
}

bool ReferenceMethod::RenderFrame()
{
  const bool rendered = this->Render();
  this->Total.push_back(this->Reference->GetLastRenderTime());
  this->Segments.push_back(static_cast<double>(this->Reference->GetNumberOfSegments()));
  return rendered;
}

std::string ReferenceMethod::FramesLine(int frames) const
{
  nlohmann::ordered_json line;
  line["frames"] = frames;
  line["tetrahedra"] = this->Mesh.Tetrahedra()->GetNumberOfCells();
  line["triangles"] = 0;
  line["segments"] = static_cast<long long>(std::llround(Median(this->Segments)));
  line["median_s"] = { { "sort", 0.0 }, { "classify_decompose", 0.0 }, { "draw", 0.0 },
    { "total", Median(this->Total) } };
  line["method"] = "reference";
  line["blend"] = vtkPTVolumeMapper::GetBlendModeName(this->View.Mapper->GetBlendMode());
  line["shade"] = this->Options.Shade;
  line["shade_gradient"] = this->Options.SmoothedGradient ? "smoothed" : "cell";
  line["size"] = { this->Options.Size[0], this->Options.Size[1] };
  return line.dump();
}
} // namespace

std::unique_ptr<Method> NewReferenceMethod(
  const Options& options, const Mesh& mesh, View& view, Diagnostics& diagnostics)
{
  return std::unique_ptr<Method>(new ReferenceMethod(options, mesh, view, diagnostics));
}

} // namespace ptrender
