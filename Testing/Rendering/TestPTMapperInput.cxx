// Bad and unusual input reaches the user as a clear error through VTK's
// error mechanism (ErrorEvent), never a crash or a silently wrong image, and
// the input is never modified.
#include "ptTestSupport.h"

#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPTVolumeMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRTAnalyticSource.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdio>
#include <string>

namespace
{
int Failures = 0;
#define EXPECT(cond)                                                                               \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
    {                                                                                              \
      std::printf("FAIL (line %d): %s\n", __LINE__, #cond);                                        \
      ++Failures;                                                                                  \
    }                                                                                              \
  } while (0)

struct Scene
{
  vtkNew<vtkPTVolumeMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  pttest::EventCounter Log{ this->Mapper, vtkCommand::ErrorEvent };

  Scene()
  {
    vtkNew<vtkColorTransferFunction> color;
    color->AddRGBPoint(37, 0, 0, 1);
    color->AddRGBPoint(277, 1, 1, 0);
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(37, 0.0);
    opacity->AddPoint(277, 0.5);
    this->Property->SetColor(color);
    this->Property->SetScalarOpacity(opacity);
    this->Property->SetScalarOpacityUnitDistance(2.0);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    this->Window->SetOffScreenRendering(1);
    this->Window->SetSize(120, 100);
    this->Window->AddRenderer(this->Renderer);
  }

  void Render(vtkDataSet* input)
  {
    this->Log.Reset();
    this->Mapper->SetInputData(input);
    this->Renderer->ResetCamera();
    this->Window->Render();
  }
};
} // namespace

int main()
{
  vtkNew<vtkRTAnalyticSource> wavelet;
  wavelet->SetWholeExtent(-6, 6, -6, 6, -6, 6);
  vtkNew<vtkDataSetTriangleFilter> toTets;
  toTets->SetInputConnection(wavelet->GetOutputPort());
  toTets->Update();
  vtkUnstructuredGrid* tets = toTets->GetOutput();

  Scene scene;

  // Point scalars: renders, no error, the input is untouched.
  {
    const vtkMTimeType before = tets->GetMTime();
    scene.Render(tets);
    EXPECT(scene.Log.Count == 0);
    EXPECT(scene.Mapper->GetNumberOfTetrahedra() == tets->GetNumberOfCells());
    EXPECT(scene.Mapper->GetNumberOfTrianglesDrawn() > 0);
    EXPECT(tets->GetMTime() == before);
    std::printf("point scalars: %lld tetrahedra, %lld triangles\n",
      static_cast<long long>(scene.Mapper->GetNumberOfTetrahedra()),
      static_cast<long long>(scene.Mapper->GetNumberOfTrianglesDrawn()));
  }

  // Cell scalars only: a clear error that says how to convert them ...
  vtkNew<vtkUnstructuredGrid> cellOnly;
  cellOnly->ShallowCopy(tets);
  {
    vtkNew<vtkFloatArray> cellScalars;
    cellScalars->SetName("cellRTData");
    cellScalars->SetNumberOfTuples(cellOnly->GetNumberOfCells());
    for (vtkIdType c = 0; c < cellOnly->GetNumberOfCells(); ++c)
    {
      cellScalars->SetValue(c, static_cast<float>(37 + (c % 240)));
    }
    cellOnly->GetPointData()->Initialize();
    cellOnly->GetCellData()->SetScalars(cellScalars);
  }
  scene.Mapper->SetScalarModeToUseCellData();
  scene.Render(cellOnly);
  std::printf("cell scalars: %d error(s): %s\n", scene.Log.Count, scene.Log.LastMessage.c_str());
  EXPECT(scene.Log.Count >= 1);
  EXPECT(scene.Log.LastMessage.find("cell data") != std::string::npos);
  EXPECT(scene.Log.LastMessage.find("vtkCellDataToPointData") != std::string::npos);
  EXPECT(scene.Mapper->GetNumberOfTrianglesDrawn() == 0);

  // ... or, with CellScalarsToPoints, averaged to the points; the input
  // keeps no point data.
  scene.Mapper->CellScalarsToPointsOn();
  scene.Render(cellOnly);
  EXPECT(scene.Log.Count == 0);
  EXPECT(scene.Mapper->GetNumberOfTrianglesDrawn() > 0);
  EXPECT(cellOnly->GetPointData()->GetNumberOfArrays() == 0);
  scene.Mapper->CellScalarsToPointsOff();
  scene.Mapper->SetScalarModeToDefault();

  // An unknown array name.
  scene.Mapper->SetScalarModeToUsePointFieldData();
  scene.Mapper->SelectScalarArray("noSuchArray");
  scene.Render(tets);
  std::printf("unknown array: %s\n", scene.Log.LastMessage.c_str());
  EXPECT(scene.Log.Count == 1 && scene.Log.LastMessage.find("noSuchArray") != std::string::npos);
  // Once per cause: more frames with nothing changed say nothing more (an
  // interactor renders many a second); a change of the input, the
  // property or the mapper, and the error is said again.
  {
    for (int frame = 0; frame < 5; ++frame)
    {
      scene.Window->Render();
    }
    std::printf("unknown array, 5 more frames: %d more error(s)\n", scene.Log.Count - 1);
    EXPECT(scene.Log.Count == 1);
    tets->Modified();
    scene.Window->Render();
    EXPECT(scene.Log.Count == 2);
    scene.Property->Modified();
    scene.Window->Render();
    EXPECT(scene.Log.Count == 3);
    scene.Mapper->Modified();
    scene.Window->Render();
    scene.Window->Render();
    EXPECT(scene.Log.Count == 4);
  }

  // A component out of range.
  scene.Mapper->SelectScalarArray("RTData");
  scene.Mapper->SetVectorComponent(3);
  scene.Render(tets);
  std::printf("bad component: %s\n", scene.Log.LastMessage.c_str());
  EXPECT(scene.Log.Count >= 1 && scene.Log.LastMessage.find("component") != std::string::npos);
  scene.Mapper->SetVectorComponent(0);

  // Maximum intensity blending is not what the method does.
  scene.Mapper->SetBlendModeToMaximumIntensity();
  scene.Render(tets);
  EXPECT(scene.Log.Count >= 1 && scene.Log.LastMessage.find("composite") != std::string::npos);
  scene.Mapper->SetBlendModeToComposite();

  // A property without opacity points, and a zero unit distance.
  scene.Property->GetScalarOpacity()->RemoveAllPoints();
  scene.Render(tets);
  EXPECT(scene.Log.Count >= 1 && scene.Log.LastMessage.find("opacity") != std::string::npos);
  scene.Property->GetScalarOpacity()->AddPoint(37, 0.0);
  scene.Property->GetScalarOpacity()->AddPoint(277, 0.5);
  scene.Property->SetScalarOpacityUnitDistance(0.0);
  scene.Render(tets);
  EXPECT(scene.Log.Count >= 1 && scene.Log.LastMessage.find("unit distance") != std::string::npos);
  scene.Property->SetScalarOpacityUnitDistance(2.0);

  // A point id out of range (the XML reader and ParaView load such files):
  // refused with an error naming the cell, never read out of bounds (it was
  // a heap-buffer-overflow in the colour pass). Both methods.
  {
    vtkNew<vtkUnstructuredGrid> corrupt;
    corrupt->DeepCopy(tets);
    const vtkIdType bad[4] = { 0, 1, 2, tets->GetNumberOfPoints() + 1000 };
    corrupt->ReplaceCell(7, 4, bad);
    for (int method : { vtkPTVolumeMapper::CLASSIC, vtkPTVolumeMapper::EXACT })
    {
      scene.Mapper->SetMethod(method);
      scene.Render(corrupt);
      std::printf("point id out of range: %s\n", scene.Log.LastMessage.c_str());
      EXPECT(scene.Log.Count >= 1 &&
        scene.Log.LastMessage.find("tetrahedron 7 does not have 4 point ids") != std::string::npos);
      EXPECT(scene.Mapper->GetNumberOfTrianglesDrawn() == 0);
    }
    scene.Mapper->SetMethodToClassic();
  }

  // A scalar array with fewer values than points: refused, not read past its end.
  {
    vtkNew<vtkUnstructuredGrid> shortScalars;
    shortScalars->ShallowCopy(tets);
    vtkNew<vtkFloatArray> values;
    values->SetName("RTData");
    values->SetNumberOfTuples(tets->GetNumberOfPoints() / 2);
    values->FillValue(100.0f);
    shortScalars->GetPointData()->Initialize();
    shortScalars->GetPointData()->SetScalars(values);
    scene.Render(shortScalars);
    std::printf("short scalars: %s\n", scene.Log.LastMessage.c_str());
    EXPECT(scene.Log.Count >= 1 && scene.Log.LastMessage.find("values for") != std::string::npos);
    EXPECT(scene.Mapper->GetNumberOfTrianglesDrawn() == 0);
  }

  // An empty mesh draws nothing and says nothing.
  vtkNew<vtkUnstructuredGrid> empty;
  scene.Render(empty);
  EXPECT(scene.Mapper->GetNumberOfTrianglesDrawn() == 0);

  // Back to normal: the mapper recovers.
  scene.Render(tets);
  EXPECT(scene.Log.Count == 0 && scene.Mapper->GetNumberOfTrianglesDrawn() > 0);

  std::printf("TestPTMapperInput: %d failure(s)\n", Failures);
  return Failures == 0 ? 0 : 1;
}
