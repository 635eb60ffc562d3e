// A downstream program: the built-in scene through vtkPTBinaryStarSource,
// vtkPTTetrahedralize and vtkPTVolumeMapper, one 64x64 frame. Exits 0 when
// the volume shows in the image (at least a tenth of the pixels differ from
// the black background), 1 otherwise; it also calls one of the paper's pt::
// steps through its installed header.
#include "ptRayIntegration.h"
#include "vtkNew.h"
#include "vtkPTBinaryStarSource.h"
#include "vtkPTBuiltInScene.h"
#include "vtkPTTetrahedralize.h"
#include "vtkPTVolumeMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdio>

int main()
{
  // Section 2.5's exponential form: a unit segment of extinction 1 has opacity 1 - 1/e.
  const double alpha = pt::SegmentOpacity(pt::IntegrationForm::Exponential, 1.0, 1.0, 1.0);
  if (std::abs(alpha - (1.0 - std::exp(-1.0))) > 1e-12)
  {
    std::fprintf(stderr, "pt::SegmentOpacity gave %g\n", alpha);
    return 1;
  }

  vtkNew<vtkPTBinaryStarSource> source;
  vtkNew<vtkPTTetrahedralize> tetrahedralize;
  tetrahedralize->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkPTVolumeMapper> mapper;
  mapper->SetInputConnection(tetrahedralize->GetOutputPort());
  mapper->SetMethodToExact();
  vtkNew<vtkVolumeProperty> property;
  vtkPTBuiltInScene::ConfigureProperty(property);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  renderer->AddVolume(volume);
  tetrahedralize->Update();
  vtkPTBuiltInScene::ConfigureCamera(renderer->GetActiveCamera(), volume->GetBounds());
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(64, 64);
  window->AddRenderer(renderer);
  window->Render();

  vtkNew<vtkUnsignedCharArray> rgb;
  window->GetPixelData(0, 0, 63, 63, /*front=*/0, rgb);
  vtkIdType lit = 0;
  for (vtkIdType i = 0; i < rgb->GetNumberOfTuples(); ++i)
  {
    lit += rgb->GetValue(3 * i) + rgb->GetValue(3 * i + 1) + rgb->GetValue(3 * i + 2) > 0;
  }
  std::printf("ptdownstream: %lld tetrahedra, %lld of %lld pixels show the volume\n",
    static_cast<long long>(mapper->GetNumberOfTetrahedra()), static_cast<long long>(lit),
    static_cast<long long>(rgb->GetNumberOfTuples()));
  return mapper->GetNumberOfTetrahedra() == 71680 && 10 * lit >= rgb->GetNumberOfTuples() ? 0 : 1;
}
