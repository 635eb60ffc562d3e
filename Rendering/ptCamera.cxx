#include "ptCamera.h"

#include "vtkCamera.h"

namespace pt
{

Camera Camera::FromVTK(vtkCamera* camera)
{
  Camera c;
  camera->GetPosition(c.Position.data());
  camera->GetFocalPoint(c.FocalPoint.data());
  camera->GetViewUp(c.ViewUp.data());
  c.ViewAngle = camera->GetViewAngle();
  c.ParallelProjection = camera->GetParallelProjection() != 0;
  c.ParallelScale = camera->GetParallelScale();
  c.HasClippingRange = true;
  camera->GetClippingRange(c.ClippingRange.data());
  return c;
}

void Camera::ToVTK(vtkCamera* camera) const
{
  camera->SetPosition(this->Position.data());
  camera->SetFocalPoint(this->FocalPoint.data());
  camera->SetViewUp(this->ViewUp.data());
  camera->SetViewAngle(this->ViewAngle);
  camera->SetParallelProjection(this->ParallelProjection);
  camera->SetParallelScale(this->ParallelScale);
  if (this->HasClippingRange)
  {
    camera->SetClippingRange(this->ClippingRange.data());
  }
}

} // namespace pt
