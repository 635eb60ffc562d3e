#include "ptFrameState.h"

#include "ptViewpoint.h"

#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkRenderer.h"
#include "vtkTimerLog.h"

#include <algorithm>
#include <cmath>

namespace pt
{

// Section 2.3: the renderer's camera as a world -> clip transform, with the
// eye as a point (perspective) or the direction towards the viewer (parallel).
FrameState::FrameState(vtkRenderer* ren)
  : Camera(ren->GetActiveCamera())
{
  ren->GetTiledSizeAndOrigin(
    &this->ViewportSize[0], &this->ViewportSize[1], &this->Origin[0], &this->Origin[1]);
  this->Size[0] = this->ViewportSize[0];
  this->Size[1] = this->ViewportSize[1];
  const double aspect =
    this->Size[1] > 0 ? static_cast<double>(this->Size[0]) / this->Size[1] : 1.0;
  double worldToClip[16];
  vtkMatrix4x4::DeepCopy(
    worldToClip, this->Camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1));
  this->View.SetWorldToClip(worldToClip);
  double eye[4];
  ViewpointInDataCoordinates(this->Camera, nullptr, eye); // world coordinates: no model transform
  this->View.SetEye(eye);
}

void FrameState::ReduceImage(double distance)
{
  this->ImageSampleDistance = 1.0;
  for (int i = 0; i < 2; ++i)
  {
    this->Size[i] = this->ViewportSize[i];
  }
  if (!(distance > 1.0))
  {
    return;
  }
  for (int i = 0; i < 2; ++i)
  {
    const int reduced = static_cast<int>(std::ceil(this->ViewportSize[i] / distance));
    this->Size[i] = std::max(1, std::min(this->ViewportSize[i], reduced));
  }
  this->ImageSampleDistance = distance;
}

void FrameState::AwaitOrder(vtkIdType n)
{
  if (!this->WaitForOrder)
  {
    return;
  }
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  this->WaitForOrder(n);
  timer->StopTimer();
  this->SortWaitTime += timer->GetElapsedTime();
}

} // namespace pt
