// The mapper's C++ tests' common scene: a mesh drawn by vtkPTVolumeMapper
// with the built-in scene's transfer function and camera
// (vtkPTBuiltInScene), on a dark blue background, in an offscreen window of
// its own without multisampling. Each test derives its scene from it and
// adds the event counters and mapper settings it asserts on.
#ifndef ptBuiltInSceneView_h
#define ptBuiltInSceneView_h

#include "vtkPTBuiltInScene.h"
#include "vtkPTVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

namespace pttest
{
struct BuiltInSceneView
{
  vtkNew<vtkPTVolumeMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;

  BuiltInSceneView(vtkUnstructuredGrid* mesh, int width, int height)
  {
    vtkPTBuiltInScene::ConfigureProperty(this->Property);
    this->Mapper->SetInputData(mesh);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->SetBackground(0.1, 0.2, 0.3);
    this->Window->SetOffScreenRendering(1);
    this->Window->SetMultiSamples(0);
    this->Window->SetSize(width, height);
    this->Window->AddRenderer(this->Renderer);
    double bounds[6];
    mesh->GetBounds(bounds);
    vtkPTBuiltInScene::ConfigureCamera(this->Renderer->GetActiveCamera(), bounds);
  }
};
} // namespace pttest

#endif
