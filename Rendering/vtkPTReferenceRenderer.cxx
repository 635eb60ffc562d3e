#include "vtkPTReferenceRenderer.h"

#include "ptCamera.h"
#include "ptIsosurfaces.h"
#include "ptReferenceRenderer.h"
#include "ptTetrahedralMesh.h"
#include "ptTransferFunction.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPTVolumeMapper.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <limits>
#include <string>
#include <utility>
#include <vector>

static_assert(static_cast<int>(vtkPTReferenceRenderer::OPACITY_MODEL_VTK) ==
    static_cast<int>(vtkPTVolumeMapper::OPACITY_MODEL_VTK),
  "opacity model constants must match vtkPTVolumeMapper");
static_assert(static_cast<int>(vtkPTReferenceRenderer::OPACITY_MODEL_LINEAR_TAU) ==
    static_cast<int>(vtkPTVolumeMapper::OPACITY_MODEL_LINEAR_TAU),
  "opacity model constants must match vtkPTVolumeMapper");

struct vtkPTReferenceRenderer::Internals
{
  pt::ReferenceMesh Mesh;
  pt::IsosurfaceStyle IsosurfaceStyle;
  vtkUnstructuredGrid* MeshInput = nullptr;
  vtkMTimeType MeshBuiltFrom = 0;
  std::string ScalarKey;
  bool MeshValid = false;

  vtkSmartPointer<vtkImageData> OpaqueColor;
  vtkSmartPointer<vtkDataArray> OpaqueDepth;

  pt::ReferenceRenderer Renderer;
  vtkSmartPointer<vtkFloatArray> Image;
  vtkSmartPointer<vtkImageData> ImageData;
  int ImageSize[2] = { 0, 0 };
  pt::ReferenceStatistics Statistics;
};

vtkStandardNewMacro(vtkPTReferenceRenderer);

vtkPTReferenceRenderer::vtkPTReferenceRenderer()
  : Impl(new Internals)
{
}

vtkPTReferenceRenderer::~vtkPTReferenceRenderer()
{
  this->SetInputData(nullptr);
  this->SetVolumeProperty(nullptr);
  this->SetCamera(nullptr);
  this->SetLights(nullptr);
  this->SetScalarArrayName(nullptr);
}

vtkCxxSetObjectMacro(vtkPTReferenceRenderer, VolumeProperty, vtkVolumeProperty);
vtkCxxSetObjectMacro(vtkPTReferenceRenderer, Camera, vtkCamera);
vtkCxxSetObjectMacro(vtkPTReferenceRenderer, Lights, vtkLightCollection);

void vtkPTReferenceRenderer::SetInputData(vtkUnstructuredGrid* input)
{
  if (this->Input == input)
  {
    return;
  }
  if (this->Input)
  {
    this->Input->UnRegister(this);
  }
  this->Input = input;
  if (this->Input)
  {
    this->Input->Register(this);
  }
  this->Impl->MeshValid = false;
  this->Modified();
}

vtkUnstructuredGrid* vtkPTReferenceRenderer::GetInput()
{
  return this->Input;
}

void vtkPTReferenceRenderer::SetOpaqueLayer(vtkImageData* color, vtkDataArray* depth)
{
  if (this->Impl->OpaqueColor == color && this->Impl->OpaqueDepth == depth)
  {
    return;
  }
  this->Impl->OpaqueColor = color;
  this->Impl->OpaqueDepth = depth;
  this->Modified();
}

void vtkPTReferenceRenderer::SetOpaqueLayerImages(vtkImageData* color, vtkImageData* depth)
{
  this->SetOpaqueLayer(color, depth ? depth->GetPointData()->GetScalars() : nullptr);
}

void vtkPTReferenceRenderer::ClearOpaqueLayer()
{
  this->SetOpaqueLayer(nullptr, nullptr);
}

vtkImageData* vtkPTReferenceRenderer::GetOpaqueColor()
{
  return this->Impl->OpaqueColor;
}

vtkDataArray* vtkPTReferenceRenderer::GetOpaqueDepth()
{
  return this->Impl->OpaqueDepth;
}

//------------------------------------------------------------------------------
// The opaque layer in the pt layer's terms: per-pixel background colours and
// depth limits, row 0 at the top.
bool vtkPTReferenceRenderer::UpdateOpaqueLayer(vtkCamera* cam)
{
  Internals& impl = *this->Impl;
  pt::ReferenceRenderer& renderer = impl.Renderer;
  const int W = this->Size[0];
  const int H = this->Size[1];
  const std::size_t numPixels = static_cast<std::size_t>(W) * H;
  std::vector<double> background;
  std::vector<double> limits;
  if (vtkImageData* color = impl.OpaqueColor)
  {
    int dims[3];
    color->GetDimensions(dims);
    vtkDataArray* rgb = color->GetPointData()->GetScalars();
    if (dims[0] != W || dims[1] != H || dims[2] != 1 || !rgb || rgb->GetNumberOfComponents() < 3)
    {
      vtkErrorMacro("The opaque layer's colour must be a " << W << " x " << H
                                                          << " image with 3 or 4 components, not "
                                                          << dims[0] << " x " << dims[1] << " x "
                                                          << dims[2] << " with "
                                                          << (rgb ? rgb->GetNumberOfComponents() : 0)
                                                          << " component(s).");
      return false;
    }
    const bool bytes = rgb->GetDataType() == VTK_UNSIGNED_CHAR;
    background.resize(3 * numPixels);
    for (int y = 0; y < H; ++y)
    {
      const int row = H - 1 - y; // VTK's image is bottom first
      for (int x = 0; x < W; ++x)
      {
        const vtkIdType id = static_cast<vtkIdType>(y) * W + x;
        double* out = background.data() + 3 * (static_cast<std::size_t>(row) * W + x);
        for (int k = 0; k < 3; ++k)
        {
          const double v = rgb->GetComponent(id, k);
          out[k] = bytes ? v / 255.0 : v;
        }
      }
    }
  }
  if (vtkDataArray* depth = impl.OpaqueDepth)
  {
    if (depth->GetNumberOfTuples() != static_cast<vtkIdType>(numPixels) ||
      depth->GetNumberOfComponents() != 1)
    {
      vtkErrorMacro("The opaque layer's depth must hold " << numPixels << " values (" << W << " x "
                                                          << H << "), not "
                                                          << depth->GetNumberOfTuples() << " x "
                                                          << depth->GetNumberOfComponents() << ".");
      return false;
    }
    // Window depth -> NDC -> world through the inverse of the projection VTK
    // used (aspect W / H, depth range [-1, 1]), then the depth along the
    // direction of projection, the measure of the clipping range.
    vtkNew<vtkMatrix4x4> inverse;
    inverse->DeepCopy(
      cam->GetCompositeProjectionTransformMatrix(static_cast<double>(W) / H, -1.0, 1.0));
    inverse->Invert();
    double m[16];
    vtkMatrix4x4::DeepCopy(m, inverse);
    double eye[3], dop[3];
    cam->GetPosition(eye);
    cam->GetDirectionOfProjection(dop);
    limits.assign(numPixels, std::numeric_limits<double>::infinity());
    for (int y = 0; y < H; ++y)
    {
      const int row = H - 1 - y;
      for (int x = 0; x < W; ++x)
      {
        const double z = depth->GetComponent(static_cast<vtkIdType>(y) * W + x, 0);
        if (!(z >= 0.0 && z <= 1.0))
        {
          vtkErrorMacro("The opaque layer's depth " << z << " at pixel (" << x << ", " << y
                                                   << ") is not in [0, 1].");
          return false;
        }
        if (z >= 1.0)
        {
          continue; // nothing drawn there
        }
        const double ndc[4] = { 2.0 * (x + 0.5) / W - 1.0, 2.0 * (y + 0.5) / H - 1.0,
          2.0 * z - 1.0, 1.0 };
        double p[4];
        for (int r = 0; r < 4; ++r)
        {
          p[r] = m[4 * r] * ndc[0] + m[4 * r + 1] * ndc[1] + m[4 * r + 2] * ndc[2] + m[4 * r + 3];
        }
        const double d = ((p[0] / p[3] - eye[0]) * dop[0] + (p[1] / p[3] - eye[1]) * dop[1] +
          (p[2] / p[3] - eye[2]) * dop[2]);
        limits[static_cast<std::size_t>(row) * W + x] = d;
      }
    }
  }
  renderer.SetPixelBackground(std::move(background));
  renderer.SetPixelDepthLimits(std::move(limits));
  return true;
}

//------------------------------------------------------------------------------
bool vtkPTReferenceRenderer::UpdateMesh()
{
  Internals& impl = *this->Impl;
  vtkUnstructuredGrid* input = this->Input;
  if (!input)
  {
    vtkErrorMacro("No input: call SetInputData with a vtkUnstructuredGrid of tetrahedra.");
    return false;
  }
  const std::string name = this->ScalarArrayName ? this->ScalarArrayName : "";
  const std::string key = name + "|" + std::to_string(this->ScalarComponent);
  if (impl.MeshValid && impl.MeshInput == input && impl.MeshBuiltFrom == input->GetMTime() &&
    impl.ScalarKey == key)
  {
    return true;
  }
  impl.MeshValid = false;

  vtkDataArray* scalars = name.empty() ? input->GetPointData()->GetScalars()
                                       : input->GetPointData()->GetArray(name.c_str());
  if (!scalars)
  {
    vtkDataArray* cellScalars = name.empty() ? input->GetCellData()->GetScalars()
                                             : input->GetCellData()->GetArray(name.c_str());
    if (cellScalars)
    {
      vtkErrorMacro("Scalars '" << (cellScalars->GetName() ? cellScalars->GetName() : "")
                                << "' are cell data; the reference interpolates point scalars "
                                   "linearly in each tetrahedron. Convert them with "
                                   "vtkCellDataToPointData (ParaView: Cell Data to Point Data).");
    }
    else
    {
      vtkErrorMacro("No scalars to render: the input has no "
        << (name.empty() ? std::string("active point scalars")
                         : std::string("point array named '") + name + "'")
        << ". Name a point array with SetScalarArrayName.");
    }
    return false;
  }
  // The tetrahedra and their scalars, checked (ptTetrahedralMesh.h).
  pt::ReferenceMesh& mesh = impl.Mesh;
  const std::string scalarProblem = pt::CopyScalars(
    scalars, this->ScalarComponent, /*magnitude=*/false, input->GetNumberOfPoints(), mesh.Scalars);
  if (!scalarProblem.empty())
  {
    vtkErrorMacro("Scalars: " << scalarProblem << ".");
    return false;
  }
  std::vector<vtkIdType> tetPoints;
  const pt::TetrahedraCheck check = pt::CopyTetrahedra(input, tetPoints);
  if (!check)
  {
    vtkErrorMacro(<< check.Describe()
                  << (check.Problem == pt::TetrahedraCheck::Problems::NotTetrahedra
                         ? ". Split them with vtkPTTetrahedralize first (ParaView: the "
                           "Tetrahedralize filter)."
                         : ": the input's cells are corrupt."));
    return false;
  }
  // Ghost copies of cells another piece owns, and blanked cells, are not
  // part of the volume: the mapper does not draw them either.
  vtkIdType ghostCells = 0;
  pt::WithoutGhostCells(input, tetPoints, ghostCells);
  std::vector<double> xyz;
  pt::CopyPoints(input, xyz);
  const vtkIdType numPoints = input->GetNumberOfPoints();
  mesh.Points.resize(static_cast<std::size_t>(numPoints));
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    std::copy(&xyz[3 * i], &xyz[3 * i] + 3, mesh.Points[i].begin());
  }
  mesh.Tetrahedra.resize(tetPoints.size() / 4);
  for (std::size_t c = 0; c < mesh.Tetrahedra.size(); ++c)
  {
    std::copy(&tetPoints[4 * c], &tetPoints[4 * c] + 4, mesh.Tetrahedra[c].begin());
  }
  std::string error;
  if (!mesh.Validate(error))
  {
    vtkErrorMacro("Bad mesh: " << error << ".");
    return false;
  }
  impl.MeshInput = input;
  impl.MeshBuiltFrom = input->GetMTime();
  impl.ScalarKey = key;
  impl.MeshValid = true;
  return true;
}

//------------------------------------------------------------------------------
void vtkPTReferenceRenderer::UpdateProgress(double amount)
{
  this->Progress = amount;
  this->InvokeEvent(vtkCommand::ProgressEvent, &amount);
}

//------------------------------------------------------------------------------
int vtkPTReferenceRenderer::Render()
{
  this->AbortExecute = 0;
  this->LastRenderAborted = false;
  this->UpdateProgress(0.0);
  const int ok = this->RenderImage();
  if (!this->LastRenderAborted)
  {
    this->UpdateProgress(1.0);
  }
  return ok;
}

int vtkPTReferenceRenderer::RenderImage()
{
  Internals& impl = *this->Impl;
  if (!this->UpdateMesh())
  {
    return 0;
  }
  if (!this->VolumeProperty)
  {
    vtkErrorMacro("No volume property: call SetVolumeProperty.");
    return 0;
  }
  pt::TransferFunction tf;
  std::string error;
  if (!tf.FromVolumeProperty(this->VolumeProperty, 0, error))
  {
    vtkErrorMacro("Bad volume property: " << error << ".");
    return 0;
  }
  tf.SetOpacityModel(this->OpacityModel == OPACITY_MODEL_LINEAR_TAU ? pt::OpacityModel::LinearTau
                                                                    : pt::OpacityModel::Vtk);

  if (this->BlendMode < COMPOSITE_BLEND || this->BlendMode > AVERAGE_INTENSITY_BLEND)
  {
    vtkErrorMacro("Blend mode " << this->BlendMode
                                << " is not one the reference implements (composite, maximum, "
                                   "minimum or average intensity).");
    return 0;
  }
  vtkCamera* cam = this->Camera;
  if (!cam)
  {
    vtkErrorMacro("No camera: call SetCamera.");
    return 0;
  }
  const double* center = cam->GetWindowCenter();
  const double* shear = cam->GetViewShear();
  vtkMatrix4x4* model = cam->GetModelTransformMatrix();
  if (cam->GetUseExplicitProjectionTransformMatrix() || cam->GetUseOffAxisProjection() ||
    cam->GetUseHorizontalViewAngle() || center[0] != 0.0 || center[1] != 0.0 || shear[0] != 0.0 ||
    shear[1] != 0.0 || cam->GetUserTransform() || cam->GetUserViewTransform() ||
    (model && !model->IsIdentity()))
  {
    vtkErrorMacro("The camera uses a feature the reference does not implement (explicit or "
                  "off-axis projection, horizontal view angle, window centre, view shear, model "
                  "or user transform).");
    return 0;
  }
  const pt::Camera camera = pt::Camera::FromVTK(cam);

  pt::ReferenceRenderer& renderer = impl.Renderer;
  renderer.SetMesh(&impl.Mesh);
  renderer.SetTransferFunction(tf);
  renderer.SetCamera(camera);
  renderer.SetSize(this->Size[0], this->Size[1]);
  renderer.SetBackground(this->Background[0], this->Background[1], this->Background[2]);
  renderer.SetRelativeTolerance(this->RelativeTolerance);
  static const pt::BlendMode modes[] = { pt::BlendMode::Composite, pt::BlendMode::Maximum,
    pt::BlendMode::Minimum, pt::BlendMode::Average };
  renderer.SetBlendMode(modes[this->BlendMode]);
  // Shading (composite only, as VTK's GPU ray cast mapper): the property's
  // coefficients and the lights, placed for this camera.
  std::string shadingWarning;
  pt::ShadingModel shading = pt::MakeShading(this->VolumeProperty, this->Lights, cam,
    this->TwoSidedLighting != 0, shadingWarning);
  shading.Enabled = shading.Enabled && this->BlendMode == COMPOSITE_BLEND;
  shading.SmoothedGradient = this->ShadeGradient == SMOOTHED_GRADIENT;
  if (shading.Enabled && !shadingWarning.empty())
  {
    vtkWarningMacro("Shading: " << shadingWarning << ".");
  }
  renderer.SetShading(shading);
  // Isosurfaces (composite only): the property's isovalues, styled.
  std::vector<pt::Isosurface> surfaces;
  if (this->BlendMode == COMPOSITE_BLEND && this->EmbeddedIsosurfaces &&
    !pt::MakeIsosurfaces(
      this->VolumeProperty->GetIsoSurfaceValues(), tf, impl.IsosurfaceStyle, surfaces, error))
  {
    vtkErrorMacro("Isosurfaces: " << error << ".");
  }
  renderer.SetIsosurfaces(std::move(surfaces));
  renderer.SetAverageRange(this->AverageIPScalarRange[0], this->AverageIPScalarRange[1]);
  renderer.SetNumberOfThreads(this->NumberOfThreads);
  if (!this->UpdateOpaqueLayer(cam))
  {
    return 0;
  }
  if (this->HasObserver(vtkCommand::ProgressEvent))
  {
    // The first and last events are Render()'s; abort is checked between chunks.
    renderer.SetProgressCallback([this](double fraction) {
      if (fraction > 0.0 && fraction < 1.0)
      {
        this->UpdateProgress(fraction);
      }
      return !this->AbortExecute;
    });
  }
  else
  {
    renderer.SetProgressCallback(nullptr);
  }
  const bool rendered = renderer.Render(error);
  impl.Statistics = renderer.GetStatistics();
  if (renderer.WasAborted())
  {
    // No image rather than a partial one (nor the previous frame's).
    this->LastRenderAborted = true;
    impl.Image = nullptr;
    impl.ImageData = nullptr;
    impl.ImageSize[0] = impl.ImageSize[1] = 0;
    return 0;
  }
  if (!rendered)
  {
    vtkErrorMacro("Cannot render: " << error << ".");
    return 0;
  }

  const int W = this->Size[0];
  const int H = this->Size[1];
  const std::vector<double>& image = renderer.GetImage();
  impl.Image = vtkSmartPointer<vtkFloatArray>::New();
  impl.Image->SetName("RGBA");
  impl.Image->SetNumberOfComponents(4);
  impl.Image->SetNumberOfTuples(static_cast<vtkIdType>(W) * H);
  float* out = impl.Image->GetPointer(0);
  for (std::size_t i = 0; i < image.size(); ++i)
  {
    out[i] = static_cast<float>(image[i]);
  }
  impl.ImageData = nullptr;
  impl.ImageSize[0] = W;
  impl.ImageSize[1] = H;
  return 1;
}

vtkFloatArray* vtkPTReferenceRenderer::GetImage()
{
  if (!this->Impl->Image)
  {
    this->Impl->Image = vtkSmartPointer<vtkFloatArray>::New();
    this->Impl->Image->SetName("RGBA");
    this->Impl->Image->SetNumberOfComponents(4);
  }
  return this->Impl->Image;
}

vtkImageData* vtkPTReferenceRenderer::GetImageData()
{
  Internals& impl = *this->Impl;
  if (!impl.ImageData)
  {
    impl.ImageData = vtkSmartPointer<vtkImageData>::New();
    const int W = impl.ImageSize[0];
    const int H = impl.ImageSize[1];
    if (impl.Image && W > 0 && H > 0)
    {
      impl.ImageData->SetDimensions(W, H, 1);
      vtkNew<vtkFloatArray> flipped;
      flipped->SetName("RGBA");
      flipped->SetNumberOfComponents(4);
      flipped->SetNumberOfTuples(static_cast<vtkIdType>(W) * H);
      const float* in = impl.Image->GetPointer(0);
      float* out = flipped->GetPointer(0);
      for (int y = 0; y < H; ++y)
      {
        const float* src = in + 4 * static_cast<std::size_t>(H - 1 - y) * W;
        std::copy(src, src + 4 * static_cast<std::size_t>(W), out + 4 * static_cast<std::size_t>(y) * W);
      }
      impl.ImageData->GetPointData()->SetScalars(flipped);
    }
  }
  return impl.ImageData;
}

double vtkPTReferenceRenderer::GetLastRenderTime()
{
  return this->Impl->Statistics.Seconds;
}

vtkIdType vtkPTReferenceRenderer::GetNumberOfSegments()
{
  return static_cast<vtkIdType>(this->Impl->Statistics.Segments);
}

vtkIdType vtkPTReferenceRenderer::GetNumberOfPieces()
{
  return static_cast<vtkIdType>(this->Impl->Statistics.Pieces);
}

int vtkPTReferenceRenderer::GetNumberOfThreadsUsed()
{
  return this->Impl->Statistics.Threads;
}

//------------------------------------------------------------------------------
void vtkPTReferenceRenderer::SetDefaultIsosurfaceOpacity(double opacity)
{
  this->Impl->IsosurfaceStyle.DefaultOpacity = std::min(opacity, 1.0);
  this->Modified();
}

double vtkPTReferenceRenderer::GetDefaultIsosurfaceOpacity()
{
  return this->Impl->IsosurfaceStyle.DefaultOpacity;
}

void vtkPTReferenceRenderer::SetIsosurfaceOpacity(int index, double opacity)
{
  this->Impl->IsosurfaceStyle.SetOpacity(index, opacity);
  this->Modified();
}

double vtkPTReferenceRenderer::GetIsosurfaceOpacity(int index)
{
  return this->Impl->IsosurfaceStyle.GetOpacity(index);
}

void vtkPTReferenceRenderer::SetIsosurfaceColor(int index, double r, double g, double b)
{
  this->Impl->IsosurfaceStyle.SetColor(index, r, g, b);
  this->Modified();
}

void vtkPTReferenceRenderer::GetIsosurfaceColor(int index, double rgb[3])
{
  const auto c = this->Impl->IsosurfaceStyle.GetColor(index);
  std::copy(c.begin(), c.end(), rgb);
}

void vtkPTReferenceRenderer::RemoveAllIsosurfaceStyles()
{
  this->Impl->IsosurfaceStyle.Clear();
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkPTReferenceRenderer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Input: " << this->Input << "\n";
  os << indent << "ScalarArrayName: " << (this->ScalarArrayName ? this->ScalarArrayName : "(active)")
     << "\n";
  os << indent << "ScalarComponent: " << this->ScalarComponent << "\n";
  os << indent << "VolumeProperty: " << this->VolumeProperty << "\n";
  os << indent << "OpacityModel: " << this->OpacityModel << "\n";
  os << indent << "BlendMode: " << this->BlendMode << "\n";
  os << indent << "Lights: " << this->Lights << " (nullptr: a headlight)\n";
  os << indent << "TwoSidedLighting: " << this->TwoSidedLighting << "\n";
  os << indent << "ShadeGradient: "
     << (this->ShadeGradient == SMOOTHED_GRADIENT ? "SMOOTHED_GRADIENT" : "CELL_GRADIENT") << "\n";
  os << indent << "EmbeddedIsosurfaces: " << this->EmbeddedIsosurfaces << "\n";
  os << indent << "DefaultIsosurfaceOpacity: " << this->Impl->IsosurfaceStyle.DefaultOpacity
     << " (negative: the scalar opacity at each isovalue), styled isovalues: "
     << std::max(this->Impl->IsosurfaceStyle.Opacity.size(), this->Impl->IsosurfaceStyle.Color.size())
     << "\n";
  os << indent << "AverageIPScalarRange: " << this->AverageIPScalarRange[0] << " "
     << this->AverageIPScalarRange[1] << "\n";
  os << indent << "Camera: " << this->Camera << "\n";
  os << indent << "Size: " << this->Size[0] << " x " << this->Size[1] << "\n";
  os << indent << "Background: " << this->Background[0] << " " << this->Background[1] << " "
     << this->Background[2] << "\n";
  os << indent << "OpaqueLayer: colour " << this->Impl->OpaqueColor.Get() << ", depth "
     << this->Impl->OpaqueDepth.Get() << "\n";
  os << indent << "RelativeTolerance: " << this->RelativeTolerance << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "AbortExecute: " << (this->AbortExecute ? "On" : "Off") << "\n";
  os << indent << "Progress: " << this->Progress << "\n";
  os << indent << "LastRenderAborted: " << (this->LastRenderAborted ? "true" : "false") << "\n";
}
