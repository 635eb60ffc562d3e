// What ptrender renders with: transfer function, mapper, window, camera (see ptView.h).

#include "ptView.h"

#include "ptDiagnostics.h"
#include "ptImageOutput.h"
#include "ptMesh.h"
#include "ptOptions.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkPTBuiltInScene.h"
#include "vtkPTTetrahedralize.h"
#include "vtkPTVolumeMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTexture.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>

namespace ptrender
{
namespace
{
double Diagonal(const double bounds[6])
{
  return std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
}

/// The default orientation turned by azimuth and elevation, then ResetCamera on the props.
void OrbitCamera(vtkRenderer* renderer, double azimuth, double elevation)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0, 0, 1);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(30);
  camera->ParallelProjectionOff();
  camera->Azimuth(azimuth);
  camera->Elevation(elevation);
  camera->OrthogonalizeViewUp();
  renderer->ResetCamera();
}

/// An image (GridImage) as the renderer's background texture.
vtkSmartPointer<vtkTexture> BackgroundTexture(vtkImageData* image)
{
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetInputData(image);
  texture->InterpolateOff();
  texture->MipmapOff();
  texture->RepeatOff();
  texture->EdgeClampOn();
  return texture;
}

/// The mapper renders the chosen array, component or magnitude.
void SelectScalars(vtkPTVolumeMapper* mapper, const ScalarChoice& scalars, int component)
{
  if (!scalars.Name.empty())
  {
    scalars.CellData ? mapper->SetScalarModeToUseCellFieldData()
                     : mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectScalarArray(scalars.Name.c_str());
  }
  else if (scalars.ActiveScalars)
  {
    scalars.CellData ? mapper->SetScalarModeToUseCellData() : mapper->SetScalarModeToUsePointData();
  }
  else
  {
    scalars.CellData ? mapper->SetScalarModeToUseCellFieldData()
                     : mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectScalarArray(scalars.ArrayIndex);
  }
  mapper->SetCellScalarsToPoints(scalars.CellData);
  if (scalars.Array->GetNumberOfComponents() > 1)
  {
    if (component < 0)
    {
      mapper->SetVectorMode(vtkPTVolumeMapper::MAGNITUDE);
    }
    else
    {
      mapper->SetVectorMode(vtkPTVolumeMapper::COMPONENT);
      mapper->SetVectorComponent(component);
    }
  }
}
} // namespace

SceneFiles ReadSceneFiles(const Options& opt)
{
  SceneFiles files;
  if (!opt.TF.empty())
  {
    files.TF = ReadTransferFunction(opt.TF);
  }
  if (!opt.Camera.empty())
  {
    files.Camera = ReadCamera(opt.Camera);
  }
  return files;
}

View::View(const Options& opt, const SceneFiles& files, const Mesh& mesh, Diagnostics& diagnostics)
  : TF(files.TF)
{
  double bounds[6];
  mesh.Tetrahedra()->GetBounds(bounds);
  if (!opt.TF.empty())
  {
    this->TF.Function.ToVolumeProperty(this->Property);
  }
  else if (mesh.BuiltIn)
  {
    vtkPTBuiltInScene::ConfigureProperty(this->Property);
    double background[3];
    vtkPTBuiltInScene::GetBackground(background);
    this->TF = TransferFunctionFromProperty(this->Property, background);
  }
  else
  {
    this->TF = DefaultTransferFunction(mesh.Range[0], mesh.Range[1], Diagonal(bounds) / 20);
    this->TF.Function.ToVolumeProperty(this->Property);
  }
  if (!opt.OpacityModel.empty())
  {
    SetOpacityModel(this->TF, opt.OpacityModel);
  }

  vtkPTVolumeMapper* mapper = this->Mapper;
  diagnostics.Observe(mapper);
  mapper->SetInputConnection(mesh.Tetrahedralizer->GetOutputPort());
  mapper->SetMethod(opt.Method);
  mapper->SetOrdering(opt.Ordering);
  mapper->SetBlendMode(opt.Blend);
  mapper->SetGridBars(opt.GridBars);
  mapper->SetGridBarsWidth(opt.GridBarsWidth);
  mapper->SetGridBarsColor(opt.GridBarsColor[0], opt.GridBarsColor[1], opt.GridBarsColor[2]);
  mapper->SetIntegrationForm(opt.Integration);
  mapper->SetOpacityModel(this->TF.Function.GetOpacityModel() == pt::OpacityModel::LinearTau
      ? vtkPTVolumeMapper::OPACITY_MODEL_LINEAR_TAU
      : vtkPTVolumeMapper::OPACITY_MODEL_VTK);
  mapper->SynchronizeTimingOn();
  SelectScalars(mapper, mesh.Scalars, opt.Component);
  // Embedded isosurfaces: tf.json's, then --isosurface's.
  for (std::size_t i = 0; i + 1 < opt.Isosurfaces.size(); i += 2)
  {
    IsosurfaceEntry entry;
    entry.Value = opt.Isosurfaces[i];
    entry.Opacity = opt.Isosurfaces[i + 1];
    this->TF.Isosurfaces.push_back(entry);
  }
  ApplyIsosurfaces(this->TF, this->Property, mapper);
  this->Volume->SetMapper(mapper);
  this->Volume->SetProperty(this->Property);

  this->Renderer->AddVolume(this->Volume);
  if (opt.Shade)
  {
    this->Property->ShadeOn();
    this->Property->SetAmbient(opt.Ambient);
    this->Property->SetDiffuse(opt.Diffuse);
    this->Property->SetSpecular(opt.Specular);
    this->Property->SetSpecularPower(opt.SpecularPower);
  }
  mapper->SetShadeGradient(opt.SmoothedGradient ? vtkPTVolumeMapper::SMOOTHED_GRADIENT
                                                : vtkPTVolumeMapper::CELL_GRADIENT);
  // The lights, in the renderer before any frame so that the reference sees
  // them too: the --light scene lights, or the headlight a vtkRenderer would
  // create for itself.
  for (std::size_t i = 0; i + 2 < opt.Lights.size(); i += 3)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPosition(opt.Lights[i], opt.Lights[i + 1], opt.Lights[i + 2]);
    light->SetFocalPoint(0.0, 0.0, 0.0);
    this->Renderer->AddLight(light);
  }
  if (opt.Lights.empty())
  {
    vtkNew<vtkLight> headlight;
    headlight->SetLightTypeToHeadlight();
    this->Renderer->AddLight(headlight);
  }
  diagnostics.Observe(this->Window);
  this->Window->SetOffScreenRendering(1);
  this->Window->SetMultiSamples(0);
  this->Window->SetSize(opt.Size[0], opt.Size[1]);
  this->Window->AddRenderer(this->Renderer);
  this->Window->SetWindowName("ptrender");
  if (opt.BackgroundGrid)
  {
    this->Grid = GridImage(opt.Size[0], opt.Size[1], 32);
    this->Renderer->SetBackground(0, 0, 0);
    this->Renderer->SetBackgroundTexture(BackgroundTexture(this->Grid));
    this->Renderer->TexturedBackgroundOn();
  }
  else
  {
    this->Renderer->SetBackground(this->TF.Background.data());
  }

  this->Camera = this->Renderer->GetActiveCamera();
  if (!opt.Camera.empty())
  {
    files.Camera.ToVTK(this->Camera);
    if (!files.Camera.HasClippingRange)
    {
      this->Renderer->ResetCameraClippingRange();
    }
  }
  else if (mesh.BuiltIn)
  {
    vtkPTBuiltInScene::ConfigureCamera(this->Camera, bounds);
  }
  else
  {
    OrbitCamera(this->Renderer, 30, 20);
  }
  this->ResetClipping = opt.Camera.empty() ? !mesh.BuiltIn : !files.Camera.HasClippingRange;
}

View::~View() = default;

void View::Save(const Options& opt) const
{
  if (!opt.SaveTF.empty())
  {
    WriteTextFile(opt.SaveTF, ToJSON(this->TF));
  }
  if (!opt.SaveCamera.empty())
  {
    WriteTextFile(opt.SaveCamera, ToJSON(Camera::FromVTK(this->Camera)));
  }
}

} // namespace ptrender
