#include "vtkPTVolumeMapper.h"

#include "ptABuffer.h"
#include "ptClassicPass.h"
#include "ptEarlyRayTermination.h"
#include "ptExactPass.h"
#include "ptFrameState.h"
#include "ptIntensityPass.h"
#include "ptIntensityResolve.h"
#include "ptMeshCache.h"
#include "ptOrderCheck.h"
#include "ptRenderTarget.h"
#include "ptTetrahedralMesh.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCellTypes.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPTCellCentroidSort.h"
#include "vtkPTGridBarsSource.h"
#include "vtkPTMPVOSort.h"
#include "vtkPTTetrahedralize.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <iterator>
#include <cstdint>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

// The mapper composes the stages of a frame (see Render); each GL pass is a
// class of its own: the float render target (ptRenderTarget), the classic
// and the exact method's cells in batches (ptClassicPass, ptExactPass, on
// ptCellPass), the A-buffer (ptABuffer) and the order check that tells
// automatic ordering when it needs no A-buffer (ptOrderCheck). The frame's view, viewport,
// order and counts are computed once (ptFrameState).
namespace
{
// ReuseUnchangedImages: what a frame's float image depends on, besides
// the scene's depth (a frame with opaque geometry is always drawn). A
// frame whose key equals the last one drawn in full would draw the image
// the render target still holds. Modification times where VTK keeps them
// (a volume property's include its transfer functions', an input's its
// arrays'), values where an object is set again every frame (ParaView and
// ResetCameraClippingRange set the camera's clipping range, a headlight
// follows the camera).
struct FrameKey
{
  const void* Renderer = nullptr;
  const void* Volume = nullptr;
  vtkMTimeType Times[8] = {}; // mapper, volume, property, lights, input, mesh, world, colours
  double WorldToClip[16] = {};
  double Eye[4] = {};
  int Size[2] = {};
  int Origin[2] = {};
  int Lights = 0;
  bool TwoSided = false;

  bool operator==(const FrameKey& o) const
  {
    return this->Renderer == o.Renderer && this->Volume == o.Volume &&
      std::equal(this->Times, this->Times + 8, o.Times) &&
      std::equal(this->WorldToClip, this->WorldToClip + 16, o.WorldToClip) &&
      std::equal(this->Eye, this->Eye + 4, o.Eye) && this->Size[0] == o.Size[0] &&
      this->Size[1] == o.Size[1] && this->Origin[0] == o.Origin[0] &&
      this->Origin[1] == o.Origin[1] && this->Lights == o.Lights && this->TwoSided == o.TwoSided;
  }
};

FrameKey MakeFrameKey(vtkPTVolumeMapper* mapper, const pt::MeshCache& mesh, vtkRenderer* ren,
  vtkVolume* vol, const pt::FrameState& frame)
{
  FrameKey key;
  key.Renderer = ren;
  key.Volume = vol;
  vtkMTimeType lights = 0;
  vtkLightCollection* lightList = ren->GetLights();
  vtkCollectionSimpleIterator it;
  lightList->InitTraversal(it);
  while (vtkLight* light = lightList->GetNextLight(it))
  {
    lights = std::max(lights, light->GetMTime());
    ++key.Lights;
  }
  auto* input = mapper->GetInput();
  const vtkMTimeType times[8] = { mapper->GetMTime(), vol->GetMTime(),
    vol->GetProperty() ? vol->GetProperty()->GetMTime() : 0, lights,
    input ? input->GetMTime() : 0, mesh.MeshBuiltFrom, mesh.WorldBuiltFrom, mesh.ColorsBuiltFrom };
  std::copy(times, times + 8, key.Times);
  std::copy(frame.View.GetWorldToClip(), frame.View.GetWorldToClip() + 16, key.WorldToClip);
  std::copy(frame.View.GetEye(), frame.View.GetEye() + 4, key.Eye);
  key.Size[0] = frame.Size[0];
  key.Size[1] = frame.Size[1];
  key.Origin[0] = frame.Origin[0];
  key.Origin[1] = frame.Origin[1];
  key.TwoSided = ren->GetTwoSidedLighting() != 0;
  return key;
}
} // namespace

struct vtkPTVolumeMapper::Internals
{
  pt::MeshCache Mesh; // the input, its colours and world points

  // --- The orderings (the user's VisibilitySort, when set, replaces them) ---
  vtkNew<vtkPTCellCentroidSort> CentroidSort;
  vtkNew<vtkPTMPVOSort> MPVOSort;
  std::vector<vtkIdType> Order; // back-to-front cell order (generic sorts)

  // --- The passes, and what they keep between frames ---
  pt::RenderTarget Target;
  pt::ClassicPass Classic;
  pt::ExactPass Exact;
  pt::ABuffer ABuffer;
  // The intensity blend modes draw the exact pass's primitives (RenderIntensity).
  pt::IntensityPass Intensity{ Exact };
  pt::IntensityResolve IntensityResolve;
  std::vector<vtkIdType> NoOrder; // 0, 1, 2, ...: the intensity modes' slots
  pt::OrderCheck OrderCheck;
  pt::EarlyRayTermination EarlyTermination;
  std::vector<vtkIdType> FrontToBackOrder; // the exact method's, reversed (DrawCells)
  // After a frame drawn front to back that skipped fewer fragments than it
  // drew triangles (below that, measured, reading the pixels costs more
  // than the skips save), the next frames of the same mesh, transfer
  // function and size are drawn back to front, front to back again every
  // TerminationRetryInterval-th.
  static constexpr int TerminationRetryInterval = 16;
  std::uint64_t UnpaidTermination[3] = { 0, 0, 0 };
  int FramesSinceUnpaidTermination = -1; // -1: none remembered
  // After a check that found violations, the next frames of the same mesh,
  // transfer function and size go straight to the A-buffer, checking again
  // every CheckRetryInterval-th: each failed check is a drawing wasted.
  static constexpr int CheckRetryInterval = 16;
  std::uint64_t FailedCheck[3] = { 0, 0, 0 };
  int FramesSinceFailedCheck = -1; // -1: no failed check remembered
  bool WarnedNoABuffer = false;
  std::string ShadingWarning; // said once per distinct text (pt::MakeShading)
  pt::IsosurfaceStyle IsosurfaceStyle; // SetIsosurfaceOpacity, SetIsosurfaceColor
  std::vector<double> IsosurfaceValues; // SetIsosurfaceValue (OwnIsosurfaceValues)
  bool OwnIsosurfaceValues = false;     // SetNumberOfIsosurfaces >= 0
  std::string IsosurfaceError;         // said once per distinct text (pt::MakeIsosurfaces)
  std::string LastInputError; // InputError: the message and the state it was said in
  vtkNew<vtkImageData> VolumeImage; // CaptureVolumeImage: the float buffer read back
  vtkWindow* Context = nullptr;
  // SetGridBars: the bars as an opaque actor of the mapper's own.
  vtkNew<vtkPTGridBarsSource> GridBarsSource;
  vtkNew<vtkPolyDataMapper> GridBarsMapper;
  vtkNew<vtkActor> GridBarsActor;

  // --- ReuseUnchangedImages: the key of the last frame drawn in full.
  FrameKey LastDrawn;
  bool LastDrawnValid = false; // false after a failed, aborted or released frame

  // --- AutoAdjustSampleDistances: the last frame's time per renderer and
  // volume (a mapper may draw several), as VTK's ray-cast mapper keeps them.
  struct FrameTime
  {
    vtkRenderer* Renderer;
    vtkVolume* Volume;
    double Seconds;
  };
  std::vector<FrameTime> FrameTimes;
  double AutoDistance = 1.0; // the auto-adjusted image sample distance
  double GetFrameTime(vtkRenderer* ren, vtkVolume* vol) const
  {
    for (const FrameTime& t : this->FrameTimes)
    {
      if (t.Renderer == ren && t.Volume == vol)
      {
        return t.Seconds;
      }
    }
    return 0.0;
  }
  void SetFrameTime(vtkRenderer* ren, vtkVolume* vol, double seconds)
  {
    for (FrameTime& t : this->FrameTimes)
    {
      if (t.Renderer == ren && t.Volume == vol)
      {
        t.Seconds = seconds;
        return;
      }
    }
    this->FrameTimes.push_back({ ren, vol, seconds });
  }
};

namespace
{
// A message built with <<, as vtkErrorMacro's are, for InputError.
class Message
{
public:
  template <typename T>
  Message& operator<<(const T& value)
  {
    this->Stream << value;
    return *this;
  }
  operator std::string() const { return this->Stream.str(); }

private:
  std::ostringstream Stream;
};

// What the internal tetrahedralizer (and its executive) say, kept to be
// said by the mapper, through its own ErrorEvent and WarningEvent and once
// per input, not on the terminal and again on every frame.
struct FilterMessages
{
  std::string Error;
  std::vector<std::string> Warnings;

  static void Collect(vtkObject* caller, unsigned long event, void* self, void* callData)
  {
    auto* m = static_cast<FilterMessages*>(self);
    if (vtkExecutive::SafeDownCast(caller) || !callData)
    {
      return; // "Algorithm ... returned failure": the filter said why
    }
    // "ERROR: In file, line n\nvtkPTTetrahedralize (0x...): text\n\n": the text.
    std::string text = static_cast<const char*>(callData);
    const auto at = text.find("): ");
    text = at == std::string::npos ? text : text.substr(at + 3);
    text.erase(text.find_last_not_of(" .\n") + 1);
    if (event == vtkCommand::ErrorEvent && m->Error.empty())
    {
      m->Error = text;
    }
    else if (event == vtkCommand::WarningEvent)
    {
      m->Warnings.push_back(text);
    }
  }
};

// Whether anything drawn before the volume in `ren` may have left a depth
// in front of the far plane: a visible prop with opaque geometry that is
// not a volume (vtkVolume says it has opaque geometry, as vtkProp does,
// and 2-D props draw over the image), or a depth kept from another layer.
bool RendererHasOpaqueGeometry(vtkRenderer* ren, vtkVolume* vol)
{
  if (ren->GetPreserveDepthBuffer())
  {
    return true;
  }
  vtkPropCollection* props = ren->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it))
  {
    if (prop != vol && prop->GetVisibility() && vtkProp3D::SafeDownCast(prop) &&
      !vtkVolume::SafeDownCast(prop) && prop->HasOpaqueGeometry())
    {
      return true;
    }
  }
  return false;
}

// The value in [first, last] whose name is `name`, or -1.
int FromName(const char* name, int first, int last, const char* (*nameOf)(int))
{
  for (int value = first; name && value <= last; ++value)
  {
    if (std::string(name) == nameOf(value))
    {
      return value;
    }
  }
  return -1;
}
} // namespace

vtkStandardNewMacro(vtkPTVolumeMapper);

vtkPTVolumeMapper::vtkPTVolumeMapper()
  : Impl(new Internals)
{
  this->Impl->GridBarsMapper->SetInputConnection(this->Impl->GridBarsSource->GetOutputPort());
  this->Impl->GridBarsActor->SetMapper(this->Impl->GridBarsMapper);
}

vtkPTVolumeMapper::~vtkPTVolumeMapper()
{
  this->SetVisibilitySort(nullptr);
}

vtkCxxSetObjectMacro(vtkPTVolumeMapper, VisibilitySort, vtkVisibilitySort);

const char* vtkPTVolumeMapper::GetMethodName(int method)
{
  switch (method)
  {
    case CLASSIC:
      return "classic";
    case EXACT:
      return "exact";
    default:
      return nullptr;
  }
}

const char* vtkPTVolumeMapper::GetOrderingName(int ordering)
{
  switch (ordering)
  {
    case ORDERING_AUTOMATIC:
      return "automatic";
    case ORDERING_CENTROID:
      return "centroid";
    case ORDERING_MPVO:
      return "mpvo";
    case ORDERING_ORDER_INDEPENDENT:
      return "order-independent";
    case ORDERING_CUSTOM:
      return "custom";
    case ORDERING_NONE:
      return "none";
    default:
      return nullptr;
  }
}

int vtkPTVolumeMapper::GetOrderingFromName(const char* name)
{
  return FromName(
    name, ORDERING_AUTOMATIC, ORDERING_ORDER_INDEPENDENT, &vtkPTVolumeMapper::GetOrderingName);
}

const char* vtkPTVolumeMapper::GetBlendModeName(int blendMode)
{
  switch (blendMode)
  {
    case COMPOSITE_BLEND:
      return "composite";
    case MAXIMUM_INTENSITY_BLEND:
      return "maximum";
    case MINIMUM_INTENSITY_BLEND:
      return "minimum";
    case AVERAGE_INTENSITY_BLEND:
      return "average";
    default:
      return nullptr;
  }
}

int vtkPTVolumeMapper::GetBlendModeFromName(const char* name)
{
  return FromName(
    name, COMPOSITE_BLEND, AVERAGE_INTENSITY_BLEND, &vtkPTVolumeMapper::GetBlendModeName);
}

int vtkPTVolumeMapper::GetMethodFromName(const char* name)
{
  return FromName(name, CLASSIC, EXACT, &vtkPTVolumeMapper::GetMethodName);
}

//------------------------------------------------------------------------------
// A frame, stage by stage (the stage timers in brackets).
void vtkPTVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  vtkNew<vtkTimerLog> total;
  total->StartTimer();
  Internals& impl = *this->Impl;
  impl.VolumeImage->Initialize(); // empty unless this frame captures one
  this->NumberOfTrianglesDrawn = 0;
  // As vtkAlgorithm's executive does before each execution.
  this->AbortExecute = 0;
  this->LastRenderAborted = false;
  this->LastRenderFailed = true; // until the frame is drawn (or has nothing to draw)
  if (!GetBlendModeName(this->BlendMode))
  {
    this->InputError(Message() << "Blend mode " << this->BlendMode
                               << " is not supported: composite, maximum, minimum or average "
                                  "intensity.",
      vol);
    return;
  }

  // The input: tetrahedra with point scalars (section 2.1), their colours
  // and extinction, their world coordinates; rebuilt only when changed.
  if (!this->UpdateMesh(vol) || !this->UpdateColors(vol))
  {
    return;
  }
  impl.LastInputError.clear();
  this->NumberOfTetrahedra = impl.Mesh.GetNumberOfCells();
  if (this->NumberOfTetrahedra == 0)
  {
    this->LastRenderFailed = false;
    return;
  }
  // The frame's time, against the time allocated to it, picks the next
  // frame's image sample distance; the input's update is not part of it
  // (as in VTK's ray-cast mapper).
  vtkNew<vtkTimerLog> frameTimer;
  frameTimer->StartTimer();
  impl.Mesh.UpdateWorldPoints(vol->GetMatrix());
  // Opaque grid bars first: the volume below ends at their depth.
  this->DrawGridBars(ren, vol);

  // The frame: the camera's view and the viewport, once (section 2.3), and
  // the pixel grid it is drawn on (AutoAdjustSampleDistances).
  pt::FrameState frame(ren);
  frame.NumberOfCells = this->NumberOfTetrahedra;
  frame.OpaqueScene = this->GridBars > 0 || RendererHasOpaqueGeometry(ren, vol);
  const double previousDistance = impl.AutoDistance;
  frame.ReduceImage(this->ChooseImageSampleDistance(ren, vol));
  this->LastImageSampleDistance = static_cast<float>(frame.ImageSampleDistance);
  this->LastImageSize[0] = frame.Size[0];
  this->LastImageSize[1] = frame.Size[1];
  impl.Classic.SetIntegrationForm(
    this->IntegrationForm == LINEAR ? pt::IntegrationForm::Linear : pt::IntegrationForm::Exponential);
  impl.Exact.SetLinearTau(this->OpacityModel == OPACITY_MODEL_LINEAR_TAU);
  // Shading (the property's Shade; composite only, as VTK's GPU ray cast
  // mapper): the renderer's lights, placed for its camera (ptShading.h).
  {
    std::string warning;
    frame.Shading = pt::MakeShading(vol->GetProperty(), ren->GetLights(), frame.Camera,
      ren->GetTwoSidedLighting() != 0, warning);
    if (this->Shade >= 0)
    {
      // The mapper's override (SetShade): ParaView's panel.
      frame.Shading.Enabled = this->Shade == 1;
      frame.Shading.Ambient = this->ShadeAmbient;
      frame.Shading.Diffuse = this->ShadeDiffuse;
      frame.Shading.Specular = this->ShadeSpecular;
      frame.Shading.SpecularPower = this->ShadeSpecularPower;
    }
    frame.Shading.SmoothedGradient = this->ShadeGradient == SMOOTHED_GRADIENT;
    frame.Shading.Enabled = frame.Shading.Enabled && this->BlendMode == COMPOSITE_BLEND;
    if (frame.Shading.Enabled && !warning.empty() && warning != impl.ShadingWarning)
    {
      vtkWarningMacro("Shading: " << warning << ".");
    }
    impl.ShadingWarning = frame.Shading.Enabled ? warning : std::string();
  }
  if (this->BlendMode == COMPOSITE_BLEND && this->EmbeddedIsosurfaces)
  {
    this->MakeIsosurfaces(vol, frame);
  }
  pt::CellPass& pass =
    this->Method == EXACT ? static_cast<pt::CellPass&>(impl.Exact) : impl.Classic;
  if (this->BlendMode != COMPOSITE_BLEND)
  {
    impl.LastDrawnValid = false; // the intensity modes draw into the render target too
    // Maximum, minimum, average: no visibility order (RenderIntensity).
    const bool drawn = this->RenderIntensity(ren, vol, frame);
    this->LastRenderFailed = !drawn;
    total->StopTimer();
    frameTimer->StopTimer();
    this->LastRenderTime = total->GetElapsedTime();
    this->TimeToDraw = this->LastRenderTime;
    if (drawn && !this->LastRenderAborted)
    {
      impl.SetFrameTime(ren, vol, frameTimer->GetElapsedTime());
    }
    else
    {
      impl.AutoDistance = previousDistance;
    }
    return;
  }

  // 0. Nothing the image depends on has changed: the last one again.
  const FrameKey key = MakeFrameKey(this, impl.Mesh, ren, vol, frame);
  const bool reusable = this->ReuseUnchangedImages && !this->CaptureVolumeImage &&
    !frame.OpaqueScene && frame.Size[0] == frame.ViewportSize[0] &&
    frame.Size[1] == frame.ViewportSize[1];
  if (reusable && impl.LastDrawnValid && key == impl.LastDrawn)
  {
    vtkOpenGLRenderWindow* renWin = this->UseWindowOf(ren);
    if (renWin && impl.Target.Composite(renWin, frame.ViewportSize, frame.Origin, this))
    {
      this->LastImageReused = true;
      this->LastRenderFailed = false;
      this->LastSortTime = this->LastDecomposeTime = this->LastDrawTime = 0.0;
      total->StopTimer();
      this->LastRenderTime = total->GetElapsedTime();
      this->TimeToDraw = this->LastRenderTime;
      return; // the frame time says nothing about drawing (AutoAdjustSampleDistances)
    }
  }
  this->LastImageReused = false;
  impl.LastDrawnValid = false;

  // 1. Visibility order, or none with the A-buffer [sort].
  vtkNew<vtkTimerLog> stage;
  stage->StartTimer();
  if (!this->SortCells(ren, vol, frame))
  {
    this->FinishSort(frame);
    return;
  }
  frame.OrderIndependent = this->LastOrderingUsed == ORDERING_ORDER_INDEPENDENT;
  stage->StopTimer();
  this->LastSortTime = stage->GetElapsedTime();

  // 2. Every point to view coordinates (section 2.3) [decompose].
  stage->StartTimer();
  pass.ProjectPoints(impl.Mesh, frame);
  stage->StopTimer();
  this->LastDecomposeTime = stage->GetElapsedTime();

  // 3. The cells, a batch at a time: decomposed (sections 2.2 to 2.5; that
  // time counts to the decompose stage, frame.BatchTime) and drawn into the
  // float buffer, then composited over the window (section 2.6) [draw].
  stage->StartTimer();
  const bool drawn = this->DrawVolume(ren, pass, frame);
  this->LastRenderFailed = !drawn;
  this->FinishSort(frame);
  stage->StopTimer();
  this->LastSortTime += frame.SortWaitTime;
  this->LastDecomposeTime += frame.BatchTime;
  this->LastDrawTime = stage->GetElapsedTime() - frame.BatchTime - frame.SortWaitTime;

  this->SetCellCounts(frame.Counts);

  total->StopTimer();
  frameTimer->StopTimer();
  this->LastRenderTime = total->GetElapsedTime();
  this->TimeToDraw = this->LastRenderTime;
  if (drawn && !this->LastRenderAborted)
  {
    impl.SetFrameTime(ren, vol, frameTimer->GetElapsedTime());
    impl.LastDrawn = key;
    impl.LastDrawnValid = reusable;
  }
  else
  {
    impl.AutoDistance = previousDistance; // as VTK: an unfinished frame says nothing
  }
}


//------------------------------------------------------------------------------
// AutoAdjustSampleDistances (see the header): the still frames' distance,
// or VTK's k <- k sqrt(t / a) for interactive ones, kept in AutoDistance
// (ImageSampleDistance is the user's, for auto-adjustment off).
float vtkPTVolumeMapper::ChooseImageSampleDistance(vtkRenderer* ren, vtkVolume* vol)
{
  Internals& impl = *this->Impl;
  // Below 1 frame a second a window asks for a still frame: VTK's
  // interactor (StillUpdateRate 0.0001), ParaView (0.002), and the
  // window's own default (0.0001).
  const double stillBelowRate = 1.0;
  vtkRenderWindow* window = ren->GetRenderWindow();
  this->LastRenderInteractive = window && window->GetDesiredUpdateRate() >= stillBelowRate;
  if (!this->AutoAdjustSampleDistances)
  {
    return this->ImageSampleDistance;
  }
  const float lo = this->MinimumImageSampleDistance;
  const float hi = std::max(lo, this->MaximumImageSampleDistance);
  if (!this->LastRenderInteractive)
  {
    impl.AutoDistance = lo;
    return lo;
  }
  const double allocated = vol->GetAllocatedRenderTime();
  const double last = impl.GetFrameTime(ren, vol); // 0 before the first frame
  const double distance = allocated > 0.0 ? impl.AutoDistance * std::sqrt(last / allocated) : hi;
  impl.AutoDistance = std::min<double>(hi, std::max<double>(lo, distance));
  return static_cast<float>(impl.AutoDistance);
}

//------------------------------------------------------------------------------
// Section 2.1: the method works on tetrahedra with point scalars. Anything
// else is tetrahedralized once per input change; cell scalars are refused or
// averaged to the points.
bool vtkPTVolumeMapper::UpdateMesh(vtkVolume* vol)
{
  pt::MeshCache& mesh = this->Impl->Mesh;
  vtkDataSet* input = this->GetDataSetInput();
  if (!input)
  {
    this->InputError(Message() << "No input.", vol);
    return false;
  }
  // The scalar of a multi-component array: the mapper's choice, or the
  // colour function's (ParaView's colour menu).
  int vectorMode = this->VectorMode;
  int vectorComponent = this->VectorComponent;
  if (vectorMode == FROM_COLOR_FUNCTION)
  {
    vtkVolumeProperty* property = vol ? vol->GetProperty() : nullptr;
    vtkColorTransferFunction* color = property ? property->GetRGBTransferFunction(0) : nullptr;
    const bool magnitude = color && color->GetVectorMode() == vtkScalarsToColors::MAGNITUDE;
    vectorMode = magnitude ? MAGNITUDE : COMPONENT;
    vectorComponent = color && !magnitude ? std::max(0, color->GetVectorComponent()) : 0;
  }
  const std::string key = std::to_string(this->ScalarMode) + "|" +
    std::to_string(this->ArrayAccessMode) + "|" + std::to_string(this->ArrayId) + "|" +
    (this->ArrayName ? this->ArrayName : "") + "|" + std::to_string(vectorMode) + "|" +
    std::to_string(vectorComponent) + "|" + std::to_string(this->CellScalarsToPoints);
  if (mesh.Tetrahedra && mesh.MeshInput == input && mesh.MeshBuiltFrom == input->GetMTime() &&
    mesh.ScalarKey == key)
  {
    return true;
  }
  mesh.Tetrahedra = nullptr;
  mesh.ColorsBuiltFrom = 0;
  mesh.WorldBuiltFrom = 0;
  this->NumberOfNonFiniteCells = 0;
  this->NumberOfGhostCells = 0;

  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(
    input, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
  if (!scalars)
  {
    const std::string what = this->ArrayName && *this->ArrayName
      ? std::string("array named '") + this->ArrayName + "'"
      : std::string("active point scalars");
    this->InputError(Message() << "No scalars to render: the input has no " << what
                               << ". Select a point array with SelectScalarArray and "
                                  "SetScalarModeToUsePointFieldData.",
      vol);
    return false;
  }
  const int numComponents = scalars->GetNumberOfComponents();
  if (vectorMode == COMPONENT && vectorComponent >= numComponents)
  {
    this->InputError(Message() << "VectorComponent " << vectorComponent
                               << " is out of range: array '"
                               << (scalars->GetName() ? scalars->GetName() : "") << "' has "
                               << numComponents << " component(s).",
      vol);
    return false;
  }

  vtkSmartPointer<vtkDataSet> pointSource = input;
  if (cellFlag != 0)
  {
    if (!this->CellScalarsToPoints)
    {
      this->InputError(Message() << "Scalars '" << (scalars->GetName() ? scalars->GetName() : "")
                                 << "' are cell data; projected tetrahedra interpolate point "
                                    "scalars. Convert them with vtkCellDataToPointData (ParaView: "
                                    "Cell Data to Point Data) or turn CellScalarsToPoints on.",
        vol);
      return false;
    }
    // Averaged to the points on a shallow copy: the input is never modified.
    pointSource = pt::AverageCellScalarsToPoints(input, scalars);
    if (!pointSource)
    {
      this->InputError(Message() << "Averaging the cell scalars to the points failed.", vol);
      return false;
    }
    scalars = pointSource->GetPointData()->GetArray(0);
  }

  // Tetrahedra: pass through, or split.
  if (pt::IsAllTetrahedra(pointSource) && vtkUnstructuredGrid::SafeDownCast(pointSource))
  {
    mesh.Tetrahedra = vtkUnstructuredGrid::SafeDownCast(pointSource);
  }
  else
  {
    // Polygonal data, lines, vertices: nothing has a volume (said here once,
    // not by the tetrahedralizer on every frame).
    // (vtkUnstructuredGrid's GetCellTypes is deprecated in VTK 9.2 and says so.)
    vtkNew<vtkCellTypes> types;
    auto* grid = vtkUnstructuredGrid::SafeDownCast(pointSource);
    vtkUnsignedCharArray* distinct = grid ? grid->GetDistinctCellTypesArray() : nullptr;
    if (!grid)
    {
      pointSource->GetCellTypes(types);
    }
    bool anyVolume = false;
    const vtkIdType numTypes = grid ? (distinct ? distinct->GetNumberOfTuples() : 0)
                                    : types->GetNumberOfTypes();
    for (vtkIdType t = 0; t < numTypes && !anyVolume; ++t)
    {
      anyVolume =
        vtkCellTypes::GetDimension(grid ? distinct->GetValue(t) : types->GetCellType(t)) == 3;
    }
    if (!anyVolume && pointSource->GetNumberOfCells() > 0)
    {
      this->InputError(Message() << "The input has no 3-D cells: its "
                                 << pointSource->GetNumberOfCells()
                                 << " cells are points, lines or polygons, which have no volume "
                                    "to render (a "
                                 << pointSource->GetClassName() << ").",
        vol);
      return false;
    }
    vtkNew<vtkPTTetrahedralize> tetrahedralize;
    tetrahedralize->SetInputData(pointSource);
    FilterMessages said;
    vtkNew<vtkCallbackCommand> collect;
    collect->SetCallback(&FilterMessages::Collect);
    collect->SetClientData(&said);
    for (vtkObject* o : { static_cast<vtkObject*>(tetrahedralize),
           static_cast<vtkObject*>(tetrahedralize->GetExecutive()) })
    {
      o->AddObserver(vtkCommand::ErrorEvent, collect);
      o->AddObserver(vtkCommand::WarningEvent, collect);
    }
    tetrahedralize->Update();
    mesh.Tetrahedra = tetrahedralize->GetOutput();
    if (!said.Error.empty() || !mesh.Tetrahedra ||
      mesh.Tetrahedra->GetNumberOfPoints() != pointSource->GetNumberOfPoints())
    {
      this->InputError(Message() << "Tetrahedralizing the input failed"
                                 << (said.Error.empty() ? "" : ": ") << said.Error << ".",
        vol);
      mesh.Tetrahedra = nullptr;
      return false;
    }
    for (const std::string& warning : said.Warnings)
    {
      vtkWarningMacro(<< warning);
    }
  }

  // The point ids and the scalars, checked (ptTetrahedralMesh.h): a file
  // with a point id out of range or a scalar array shorter than the points
  // is refused here, never read out of bounds.
  const pt::TetrahedraCheck check = pt::CopyTetrahedra(mesh.Tetrahedra, mesh.TetPoints);
  if (!check)
  {
    this->InputError(
      Message() << "The input cannot be rendered: " << check.Describe() << ".", vol);
    mesh.Tetrahedra = nullptr;
    return false;
  }
  const bool magnitude = vectorMode == MAGNITUDE;
  const std::string problem = pt::CopyScalars(scalars, magnitude ? 0 : vectorComponent,
    magnitude, mesh.Tetrahedra->GetNumberOfPoints(), mesh.Scalars);
  if (!problem.empty())
  {
    this->InputError(Message() << "Scalars: " << problem << ".", vol);
    mesh.Tetrahedra = nullptr;
    return false;
  }
  // Ghost copies of another piece's cells and blanked cells are not drawn
  // (ptTetrahedralMesh.h): a duplicate would be composited twice.
  mesh.Tetrahedra = pt::WithoutGhostCells(mesh.Tetrahedra, mesh.TetPoints, this->NumberOfGhostCells);
  // Cells touching a NaN or an infinity are dropped (ptTetrahedralMesh.h),
  // said once for this input.
  mesh.Tetrahedra = pt::WithoutNonFiniteCells(
    mesh.Tetrahedra, mesh.Scalars, mesh.TetPoints, this->NumberOfNonFiniteCells);
  if (this->NumberOfNonFiniteCells > 0)
  {
    vtkWarningMacro(<< this->NumberOfNonFiniteCells << " of the "
                    << this->NumberOfNonFiniteCells + mesh.Tetrahedra->GetNumberOfCells()
                    << " tetrahedra have a vertex with a non-finite coordinate or scalar (NaN or "
                       "infinity); they are not drawn.");
  }

  mesh.MeshInput = input;
  mesh.MeshBuiltFrom = input->GetMTime();
  mesh.ScalarKey = key;
  return true;
}

//------------------------------------------------------------------------------
// The transfer function (section 2.5's particle colour and density tables):
// colour and extinction at every vertex, once per property change.
bool vtkPTVolumeMapper::UpdateColors(vtkVolume* vol)
{
  vtkVolumeProperty* property = vol->GetProperty();
  const pt::OpacityModel model = this->OpacityModel == OPACITY_MODEL_LINEAR_TAU
    ? pt::OpacityModel::LinearTau
    : pt::OpacityModel::Vtk;
  std::string error;
  // The intensity blend modes draw every cell with finite scalars.
  if (!this->Impl->Mesh.UpdateColors(property, std::max(property->GetMTime(), this->GetMTime()),
        model, error, this->BlendMode != COMPOSITE_BLEND))
  {
    this->InputError(Message() << "Bad volume property: " << error << ".", vol);
    return false;
  }
  return true;
}

void vtkPTVolumeMapper::InputError(const std::string& message, vtkVolume* vol)
{
  vtkDataSet* input = this->GetDataSetInput();
  vtkVolumeProperty* property = vol ? vol->GetProperty() : nullptr;
  const std::string said = message + "|" + std::to_string(this->GetMTime()) + "|" +
    std::to_string(input ? input->GetMTime() : 0) + "|" +
    std::to_string(property ? property->GetMTime() : 0);
  if (said == this->Impl->LastInputError)
  {
    return;
  }
  this->Impl->LastInputError = said;
  vtkErrorMacro(<< message);
}

void vtkPTVolumeMapper::SetInputData(vtkDataSet* input)
{
  this->SetInputDataInternal(0, input);
}

int vtkPTVolumeMapper::FillInputPortInformation(int vtkNotUsed(port), vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  // Without an input Render says so once (InputError); the executive would
  // say it on every update.
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

double* vtkPTVolumeMapper::GetBounds()
{
  double* bounds = this->Superclass::GetBounds();
  vtkDataSet* input = this->GetDataSetInput();
  if (!input || bounds != this->Bounds ||
    std::all_of(bounds, bounds + 6, [](double b) { return std::isfinite(b); }))
  {
    return bounds;
  }
  // Some coordinate is not finite: the box of the finite points.
  vtkMath::UninitializeBounds(this->Bounds);
  double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  double hi[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  bool any = false;
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
    {
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
      }
      any = true;
    }
  }
  if (any)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Bounds[2 * k] = lo[k];
      this->Bounds[2 * k + 1] = hi[k];
    }
  }
  return this->Bounds;
}

vtkPTMPVOSort* vtkPTVolumeMapper::GetMPVOSort()
{
  return this->Impl->MPVOSort;
}

//------------------------------------------------------------------------------
// The end of a sort that SortCells left running (frame.WaitForOrder): the
// Kahn pass finished, its cycles counted.
void vtkPTVolumeMapper::FinishSort(pt::FrameState& frame)
{
  if (frame.WaitForOrder)
  {
    this->Impl->MPVOSort->FinishTraversal();
    this->LastNumberOfCellsInCycles = this->Impl->MPVOSort->GetNumberOfCellsInCycles();
    frame.WaitForOrder = nullptr;
  }
}

//------------------------------------------------------------------------------
// The visibility order, into frame.Order, and the ordering that draws the
// frame (LastOrderingUsed; frame.OrderIndependent for the A-buffer).
bool vtkPTVolumeMapper::SortCells(vtkRenderer* ren, vtkVolume* vol, pt::FrameState& frame)
{
  Internals& impl = *this->Impl;
  // The sort: the user's, else the one Ordering names. The A-buffer needs
  // an order only for its fallback, and MPVO is also what tells automatic
  // ordering whether the mesh is convex and acyclic.
  vtkVisibilitySort* sort = this->VisibilitySort;
  if (!sort)
  {
    sort = (this->Ordering == ORDERING_CENTROID)
      ? static_cast<vtkVisibilitySort*>(impl.CentroidSort)
      : static_cast<vtkVisibilitySort*>(impl.MPVOSort);
  }
  sort->SetInput(impl.Mesh.Tetrahedra);
  sort->SetCamera(ren->GetActiveCamera());
  sort->SetModelTransform(vol->GetMatrix());
  sort->SetDirectionToBackToFront();
  this->LastNumberOfCellsInCycles = 0;
  if (auto* centroid = vtkPTCellCentroidSort::SafeDownCast(sort))
  {
    // Fast path: the whole order at once, no batching.
    centroid->InitTraversal();
    frame.Order = centroid->GetOrder();
    this->LastOrderingUsed = ORDERING_CENTROID;
    return centroid->GetOrderSize() == impl.Mesh.Tetrahedra->GetNumberOfCells();
  }
  if (auto* mpvo = vtkPTMPVOSort::SafeDownCast(sort))
  {
    // The serial Kahn pass goes on while the first batches are drawn
    // (frame.WaitForOrder; FinishSort ends it) wherever the ordering that
    // draws does not hang on the cycles it finds: MPVO asked for, or
    // automatic ordering on a non-convex mesh (verified MPVO(NC), or the
    // A-buffer). On a convex mesh automatic needs them now.
    mpvo->BeginTraversal();
    const bool pipelined = sort == impl.MPVOSort.GetPointer() &&
      (this->Ordering == ORDERING_MPVO ||
        (this->Ordering == ORDERING_AUTOMATIC && !mpvo->GetMeshIsConvex()));
    if (pipelined)
    {
      frame.WaitForOrder = [mpvo](vtkIdType n) { mpvo->WaitForCells(n); };
    }
    else
    {
      mpvo->FinishTraversal();
      this->LastNumberOfCellsInCycles = mpvo->GetNumberOfCellsInCycles();
    }
    frame.Order = mpvo->GetOrder();
    this->LastOrderingUsed = ORDERING_MPVO;
    if (this->Ordering == ORDERING_ORDER_INDEPENDENT ||
      (this->Ordering == ORDERING_AUTOMATIC && !this->VisibilitySort &&
        (!mpvo->GetMeshIsConvex() || this->LastNumberOfCellsInCycles > 0)))
    {
      this->LastOrderingUsed = ORDERING_ORDER_INDEPENDENT;
    }
    return frame.Order && mpvo->GetOrderSize() == impl.Mesh.Tetrahedra->GetNumberOfCells();
  }
  sort->SetMaxCellsReturned(VTK_INT_MAX);
  sort->InitTraversal();
  impl.Order.clear();
  while (vtkIdTypeArray* batch = sort->GetNextCells())
  {
    const vtkIdType* ids = batch->GetPointer(0);
    impl.Order.insert(impl.Order.end(), ids, ids + batch->GetNumberOfTuples());
  }
  frame.Order = impl.Order.data();
  this->LastOrderingUsed =
    this->Ordering == ORDERING_ORDER_INDEPENDENT ? ORDERING_ORDER_INDEPENDENT : ORDERING_CUSTOM;
  if (static_cast<vtkIdType>(impl.Order.size()) != impl.Mesh.Tetrahedra->GetNumberOfCells())
  {
    vtkErrorMacro("The visibility sort returned " << impl.Order.size() << " cells for a mesh of "
                                                  << impl.Mesh.Tetrahedra->GetNumberOfCells() << ".");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
// The renderer's OpenGL window, the mapper's resources made for it. A mapper
// shared by two windows: the other context's objects are released in that
// context (deleting them in this one raised GL errors every other frame),
// then this one is current again.
vtkOpenGLRenderWindow* vtkPTVolumeMapper::UseWindowOf(vtkRenderer* ren)
{
  Internals& impl = *this->Impl;
  vtkOpenGLRenderWindow* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!renWin)
  {
    vtkErrorMacro("vtkPTVolumeMapper needs an OpenGL render window.");
    return nullptr;
  }
  if (impl.Context && impl.Context != renWin)
  {
    impl.Context->MakeCurrent();
    this->ReleaseGraphicsResources(impl.Context);
    renWin->MakeCurrent();
  }
  impl.Context = renWin;
  return renWin;
}

//------------------------------------------------------------------------------
// The paper's grid bars (section 4) as an opaque actor drawn into the
// window before the volume, so that the scene's depth the passes read has
// them: one path for bars and for every other opaque prop.
void vtkPTVolumeMapper::DrawGridBars(vtkRenderer* ren, vtkVolume* vol)
{
  if (this->GridBars <= 0 || !(this->GridBarsWidth > 0.0))
  {
    return;
  }
  vtkOpenGLRenderWindow* renWin = this->UseWindowOf(ren);
  if (!renWin)
  {
    return;
  }
  Internals& impl = *this->Impl;
  const double* bounds = this->GetBounds();
  if (!vtkMath::AreBoundsInitialized(bounds))
  {
    return;
  }
  impl.GridBarsSource->SetBounds(const_cast<double*>(bounds));
  impl.GridBarsSource->SetNumberOfPlanes(this->GridBars);
  impl.GridBarsSource->SetWidth(this->GridBarsWidth);
  impl.GridBarsActor->GetProperty()->SetColor(this->GridBarsColor);
  impl.GridBarsActor->SetUserMatrix(vol->GetMatrix());
  vtkOpenGLState* ostate = renWin->GetState();
  vtkOpenGLState::ScopedglDepthMask depthMask(ostate);
  vtkOpenGLState::ScopedglEnableDisable depthTest(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable blend(ostate, GL_BLEND);
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDisable(GL_BLEND);
  impl.GridBarsActor->RenderOpaqueGeometry(ren);
}

//------------------------------------------------------------------------------
// Section 2.6: the cells drawn into a float RGBA buffer, testing against the
// depth of the opaque geometry already drawn, then that buffer composited
// over the render window.
bool vtkPTVolumeMapper::DrawVolume(vtkRenderer* ren, pt::CellPass& pass, pt::FrameState& frame)
{
  Internals& impl = *this->Impl;
  vtkOpenGLRenderWindow* renWin = this->UseWindowOf(ren);
  if (!renWin)
  {
    return false;
  }
  if (frame.Size[0] <= 0 || frame.Size[1] <= 0)
  {
    return true;
  }
  // The exact method reads the scene's depth as a texture.
  if (!impl.Target.Begin(
        renWin, frame.Size, frame.ViewportSize, frame.Origin, this->Method == EXACT, this))
  {
    return false;
  }
  bool ok = true;
  {
    pt::RenderTarget::DrawScope scope(renWin->GetState(), frame.Size);
    ok = this->DrawCells(renWin, pass, frame);
  }
  if (ok && this->CaptureVolumeImage)
  {
    // Whichever path drew it (cell order, the A-buffer's resolve, or the
    // fallback), the float buffer holds the volume now, and only until the
    // next frame clears it.
    impl.Target.ReadVolumeImage(impl.VolumeImage, this);
  }
  impl.Target.End(renWin);
  if (!ok || this->LastRenderAborted)
  {
    return ok; // an aborted frame shows none of the volume, not part of it
  }
  if (!impl.Target.Composite(renWin, frame.ViewportSize, frame.Origin, this))
  {
    return false;
  }
  if (this->SynchronizeTiming)
  {
    glFinish();
  }
  return true;
}

//------------------------------------------------------------------------------
// The frame's cells into the bound float buffer, in stages:
//  1. automatic ordering on a mesh where no cell order is known right
//     (frame.OrderIndependent): the MPVO(NC) order drawn with the order
//     check (ptOrderCheck.h), where the context makes it sound; a frame
//     without a violation is done, exact; a frame with violations within
//     a box of at most half the image goes on to 2. for that box only;
//     after a larger one the check is tried again only every 16th frame of
//     the same mesh, transfer function and size (the others go to the
//     A-buffer whole);
//  2. the order-independent frame, or a checked one with violations: the
//     A-buffer (the whole image, or the box it repairs, scissored),
//     unless it overflowed for this mesh and size lately
//     (ABuffer::ShouldTry);
//  3. cell order, when the A-buffer did not draw the frame (and no checked
//     image is already there).
// Any other frame is drawn in the order SortCells chose. The exact
// method's cell order is drawn front to back, saturated pixels skipped,
// where early ray termination is on, supported and paid lately
// (ptEarlyRayTermination.h). LastOrderingUsed ends as the ordering that
// drew the frame.
bool vtkPTVolumeMapper::DrawCells(
  vtkOpenGLRenderWindow* renWin, pt::CellPass& pass, pt::FrameState& frame)
{
  Internals& impl = *this->Impl;
  vtkOpenGLState* ostate = renWin->GetState();
  auto draw = [&](const pt::ABuffer* abuffer) {
    return pass.Draw(renWin, impl.Mesh, frame, impl.Target.GetSceneDepth(), abuffer, this,
      [&](vtkShaderProgram* program, double fraction) {
        this->SetCellCounts(frame.Counts); // as far as the drawing got, for observers
        return this->ContinueFrame(renWin, program, fraction);
      });
  };
  // The exact method's cell order front to back where it can skip
  // saturated pixels (ptEarlyRayTermination.h), unless it did not pay
  // lately: the order reversed once, the first time the cells are drawn in
  // it. frameKey: the mesh, transfer function and size.
  const std::uint64_t frameKey[3] = { impl.Mesh.MeshBuiltFrom, impl.Mesh.ColorsBuiltFrom,
    (static_cast<std::uint64_t>(frame.Size[0]) << 32) | static_cast<std::uint32_t>(frame.Size[1]) };
  bool frontToBack = this->Method == EXACT && this->EarlyRayTermination &&
    pt::EarlyRayTermination::IsSupported();
  if (frontToBack && std::equal(frameKey, frameKey + 3, impl.UnpaidTermination) &&
    impl.FramesSinceUnpaidTermination >= 0 &&
    ++impl.FramesSinceUnpaidTermination < Internals::TerminationRetryInterval)
  {
    frontToBack = false; // it did not pay lately
  }
  this->LastFrontToBack = false;
  this->NumberOfSaturatedFragments = 0;
  auto drawInOrder = [&]() {
    if (!frontToBack)
    {
      return draw(nullptr);
    }
    if (!this->LastFrontToBack)
    {
      frame.AwaitOrder(frame.NumberOfCells); // reversed whole: the sort finished
      impl.FrontToBackOrder.assign(std::make_reverse_iterator(frame.Order + frame.NumberOfCells),
        std::make_reverse_iterator(frame.Order));
      frame.Order = impl.FrontToBackOrder.data();
      this->LastFrontToBack = true;
    }
    impl.EarlyTermination.Begin(ostate);
    const bool drawn = draw(nullptr);
    const auto skipped = static_cast<vtkIdType>(impl.EarlyTermination.Finish(ostate));
    this->NumberOfSaturatedFragments += skipped;
    if (skipped < frame.Counts.TrianglesDrawn)
    {
      std::copy(frameKey, frameKey + 3, impl.UnpaidTermination);
      impl.FramesSinceUnpaidTermination = 0;
    }
    else
    {
      impl.FramesSinceUnpaidTermination = -1;
    }
    return drawn;
  };
  // What draws when the A-buffer does not: the sort's order.
  const int cellOrdering = this->VisibilitySort ? ORDERING_CUSTOM : ORDERING_MPVO;
  bool ok = true;
  this->LastFrameFellBack = false;
  this->LastOrderVerified = false;
  this->LastNumberOfOrderViolations = 0;
  std::fill(this->LastABufferRegion, this->LastABufferRegion + 4, 0);
  // The A-buffer needs OpenGL 4.3 (shader storage buffers, compute
  // shaders); without it the frame is drawn in MPVO order.
  if (frame.OrderIndependent && !GLEW_VERSION_4_3)
  {
    if (!impl.WarnedNoABuffer)
    {
      vtkWarningMacro("The order-independent A-buffer needs OpenGL 4.3; this context has "
        "less, so cells are drawn in MPVO order.");
      impl.WarnedNoABuffer = true;
    }
    this->LastOrderingUsed = cellOrdering;
    frame.OrderIndependent = false;
  }
  if (!frame.OrderIndependent)
  {
    // The order SortCells chose (LastOrderingUsed says which).
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
    return drawInOrder();
  }

  // 1. Automatic: the cell order, verified in the same pass (unless it
  // failed lately for this mesh, transfer function and size).
  const bool sameKey = std::equal(frameKey, frameKey + 3, impl.FailedCheck);
  const bool checkFailedLately = sameKey && impl.FramesSinceFailedCheck >= 0 &&
    ++impl.FramesSinceFailedCheck < Internals::CheckRetryInterval;
  bool checkedImage = false;
  int repair[4] = { 0, 0, frame.Size[0], frame.Size[1] }; // what the A-buffer draws
  if (this->Ordering == ORDERING_AUTOMATIC && !checkFailedLately &&
    impl.OrderCheck.Begin(frame.Size[0], frame.Size[1], pt::OrderCheck::GetGuarantee(), this))
  {
    ok = drawInOrder();
    this->LastNumberOfOrderViolations = static_cast<vtkIdType>(impl.OrderCheck.Finish());
    this->LastOrderingUsed = cellOrdering;
    if (!ok || this->LastRenderAborted || this->LastNumberOfOrderViolations == 0)
    {
      this->LastOrderVerified = ok && !this->LastRenderAborted;
      if (this->LastOrderVerified)
      {
        impl.FramesSinceFailedCheck = -1;
      }
      return ok;
    }
    checkedImage = true;
    // Where the violations are: a box of at most half the image is
    // repaired through the A-buffer (the rest is right as checked); a
    // larger one costs about a whole A-buffer frame on top of the check, so
    // the frame and the next ones of this key go through it whole.
    impl.OrderCheck.GetViolationRegion(repair);
    if (2 * static_cast<double>(repair[2]) * repair[3] >
      static_cast<double>(frame.Size[0]) * frame.Size[1])
    {
      std::copy(frameKey, frameKey + 3, impl.FailedCheck);
      impl.FramesSinceFailedCheck = 0;
      repair[0] = repair[1] = 0;
      repair[2] = frame.Size[0];
      repair[3] = frame.Size[1];
    }
  }
  else if (impl.OrderCheck.TakeFailure())
  {
    return false; // OpenGL could not allocate the check's images (reported)
  }
  const bool repairing = checkedImage && (repair[2] < frame.Size[0] || repair[3] < frame.Size[1]);

  // 2. The A-buffer; a second try when the lists outgrew their storage but
  // the budget allows more.
  const std::uint64_t meshStamp = impl.Mesh.MeshBuiltFrom;
  const std::uint64_t colorStamp = impl.Mesh.ColorsBuiltFrom;
  const bool tryLists = impl.ABuffer.ShouldTry(
    meshStamp, colorStamp, frame.Size[0], frame.Size[1], this->ABufferMemoryBudget);
  bool resolved = false;
  bool overflowed = false;
  if (tryLists && checkedImage && !repairing)
  {
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
  }
  for (int attempt = 0;
       tryLists && !resolved && !overflowed && !this->LastRenderAborted && attempt < 2; ++attempt)
  {
    if (!impl.ABuffer.Begin(frame.Size[0], frame.Size[1], this->ABufferMemoryBudget,
          static_cast<std::size_t>(this->LastABufferFragments), this, repair))
    {
      return false; // OpenGL could not allocate the lists (reported)
    }
    ostate->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    {
      // Only the repaired box's fragments go to the lists.
      vtkOpenGLState::ScopedglScissor scissor(ostate);
      ostate->vtkglScissor(repair[0], repair[1], repair[2], repair[3]);
      ostate->vtkglEnable(GL_SCISSOR_TEST);
      ok = draw(&impl.ABuffer);
      ostate->vtkglDisable(GL_SCISSOR_TEST);
    }
    ostate->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    if (ok && !this->LastRenderAborted)
    {
      const pt::ABuffer::Outcome outcome =
        impl.ABuffer.Resolve(renWin, impl.Target.GetColor(), this->ABufferMemoryBudget, this);
      this->LastABufferFragments = static_cast<vtkIdType>(impl.ABuffer.GetFragments());
      if (outcome == pt::ABuffer::Outcome::Failed)
      {
        return false; // reported
      }
      resolved = outcome == pt::ABuffer::Outcome::Resolved;
      overflowed = outcome == pt::ABuffer::Outcome::FallBack;
    }
  }
  if (resolved)
  {
    impl.ABuffer.ForgetOverflow();
    this->LastOrderingUsed = ORDERING_ORDER_INDEPENDENT;
    std::copy(repair, repair + 4, this->LastABufferRegion);
    return ok;
  }
  if (overflowed)
  {
    impl.ABuffer.NoteOverflow(
      meshStamp, colorStamp, frame.Size[0], frame.Size[1], this->ABufferMemoryBudget);
  }
  if (this->LastRenderAborted)
  {
    return ok;
  }

  // 3. Cell order instead of the A-buffer (which overflowed, now or lately,
  // or failed): the checked image when it is still there.
  this->LastFrameFellBack = true;
  this->LastOrderingUsed = cellOrdering;
  if (!checkedImage || tryLists)
  {
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
    ok = drawInOrder();
  }
  return ok;
}

//------------------------------------------------------------------------------
// The intensity blend modes (see SetBlendMode): maximum, minimum and average
// need no visibility order, so the sort stage is skipped; the points are
// projected as for the exact method [decompose] and its primitives drawn,
// reduced and resolved [draw].
bool vtkPTVolumeMapper::RenderIntensity(vtkRenderer* ren, vtkVolume*, pt::FrameState& frame)
{
  Internals& impl = *this->Impl;
  // [sort]: none. The passes still walk slots, in cell order.
  this->LastSortTime = 0.0;
  this->LastOrderingUsed = ORDERING_NONE;
  this->LastNumberOfCellsInCycles = 0;
  this->LastFrameFellBack = false;
  if (static_cast<vtkIdType>(impl.NoOrder.size()) != frame.NumberOfCells)
  {
    impl.NoOrder.resize(static_cast<std::size_t>(frame.NumberOfCells));
    std::iota(impl.NoOrder.begin(), impl.NoOrder.end(), vtkIdType(0));
  }
  frame.Order = impl.NoOrder.data();
  frame.OrderIndependent = false;
  impl.Intensity.SetBlend(this->BlendMode);
  impl.Intensity.SetAverageRange(this->AverageIPScalarRange[0], this->AverageIPScalarRange[1]);

  vtkNew<vtkTimerLog> stage;
  stage->StartTimer();
  impl.Intensity.ProjectPoints(impl.Mesh, frame);
  stage->StopTimer();
  this->LastDecomposeTime = stage->GetElapsedTime();

  stage->StartTimer();
  const bool drawn = this->DrawIntensity(ren, frame);
  stage->StopTimer();
  this->LastDecomposeTime += frame.BatchTime;
  this->LastDrawTime = stage->GetElapsedTime() - frame.BatchTime;
  this->SetCellCounts(frame.Counts);
  return drawn;
}

// DrawVolume for the intensity modes: the cells into the intensity pass's
// own target, then its resolve into the float buffer (the scene's depth read
// as a texture, as the exact method does), composited over the window.
bool vtkPTVolumeMapper::DrawIntensity(vtkRenderer* ren, pt::FrameState& frame)
{
  Internals& impl = *this->Impl;
  vtkOpenGLRenderWindow* renWin = this->UseWindowOf(ren);
  if (!renWin)
  {
    return false;
  }
  if (frame.Size[0] <= 0 || frame.Size[1] <= 0)
  {
    return true;
  }
  if (!impl.Target.Begin(renWin, frame.Size, frame.ViewportSize, frame.Origin, true, this))
  {
    return false;
  }
  bool ok = true;
  {
    pt::RenderTarget::DrawScope scope(renWin->GetState(), frame.Size);
    ok = impl.Intensity.Draw(renWin, impl.Mesh, frame, impl.Target.GetSceneDepth(), nullptr, this,
      [&](vtkShaderProgram* program, double fraction) {
        this->SetCellCounts(frame.Counts);
        return this->ContinueFrame(renWin, program, fraction);
      });
    if (ok && !this->LastRenderAborted)
    {
      ok = impl.IntensityResolve.Draw(renWin, impl.Mesh, impl.Intensity.GetIntensity(),
        this->BlendMode, impl.Exact.GetScalarOrigin(), impl.Exact.GetScalarScale(), this);
    }
  }
  if (ok && !this->LastRenderAborted && this->CaptureVolumeImage)
  {
    impl.Target.ReadVolumeImage(impl.VolumeImage, this);
  }
  impl.Target.End(renWin);
  if (!ok || this->LastRenderAborted)
  {
    return ok;
  }
  if (!impl.Target.Composite(renWin, frame.ViewportSize, frame.Origin, this))
  {
    return false;
  }
  if (this->SynchronizeTiming)
  {
    glFinish();
  }
  return true;
}

//------------------------------------------------------------------------------
// After a batch: progress, then, unless it was the last (fraction 1), the
// render window's abort check (its AbortCheckEvent, at most 5 a second) and
// the mapper's AbortExecute. Observers may render or change the context, so
// the framebuffer bindings are saved around them and the batches' program is
// bound again.
bool vtkPTVolumeMapper::ContinueFrame(
  vtkOpenGLRenderWindow* renWin, vtkShaderProgram* program, double fraction)
{
  vtkOpenGLState* ostate = renWin->GetState();
  ostate->PushFramebufferBindings();
  this->UpdateProgress(fraction);
  const bool abort = fraction < 1.0 && (renWin->CheckAbortStatus() || this->CheckAbort());
  renWin->MakeCurrent();
  ostate->PopFramebufferBindings();
  renWin->GetShaderCache()->ReadyShaderProgram(program);
  if (abort)
  {
    this->LastRenderAborted = true;
  }
  return !abort;
}

// The counts GetNumberOf... report.
void vtkPTVolumeMapper::SetCellCounts(const pt::CellCounts& counts)
{
  this->NumberOfTrianglesDrawn = counts.TrianglesDrawn;
  this->NumberOfCellsBehindEye = counts.BehindEye;
  this->NumberOfTransparentCells = counts.Transparent;
  this->NumberOfCellsOutsideView = counts.OutsideView;
  this->NumberOfDegenerateCells = counts.Degenerate;
  this->NumberOfCellsCoveringNoPixel = counts.NoPixelCentre;
}

vtkImageData* vtkPTVolumeMapper::GetLastVolumeImage()
{
  return this->Impl->VolumeImage;
}

void vtkPTVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  Internals& impl = *this->Impl;
  impl.LastDrawnValid = false; // the render target's image goes
  impl.Classic.ReleaseGraphicsResources(window);
  impl.Exact.ReleaseGraphicsResources(window);
  impl.ABuffer.ReleaseGraphicsResources();
  impl.Intensity.ReleaseGraphicsResources(window);
  impl.IntensityResolve.ReleaseGraphicsResources(window);
  impl.OrderCheck.ReleaseGraphicsResources();
  impl.EarlyTermination.ReleaseGraphicsResources();
  impl.Target.ReleaseGraphicsResources(window);
  impl.GridBarsActor->ReleaseGraphicsResources(window);
  impl.Context = nullptr;
}

//------------------------------------------------------------------------------
// The property's isovalues styled (ptIsosurfaces.h), those the mesh's
// scalars can cross: v in (min, max] (a segment crosses v when
// (s0 >= v) != (s1 >= v)). A NaN isovalue is said once.
void vtkPTVolumeMapper::MakeIsosurfaces(vtkVolume* vol, pt::FrameState& frame)
{
  Internals& impl = *this->Impl;
  frame.Isosurfaces.clear();
  std::vector<pt::Isosurface> surfaces;
  std::string error;
  const bool made = impl.OwnIsosurfaceValues
    ? pt::MakeIsosurfaces(
        impl.IsosurfaceValues, impl.Mesh.Transfer, impl.IsosurfaceStyle, surfaces, error)
    : pt::MakeIsosurfaces(vol->GetProperty()->GetIsoSurfaceValues(), impl.Mesh.Transfer,
        impl.IsosurfaceStyle, surfaces, error);
  if (!made && error != impl.IsosurfaceError)
  {
    vtkErrorMacro("Isosurfaces: " << error << ".");
  }
  impl.IsosurfaceError = error;
  if (surfaces.empty())
  {
    return;
  }
  double lo = VTK_DOUBLE_MAX, hi = -VTK_DOUBLE_MAX;
  for (double v : impl.Mesh.Scalars)
  {
    lo = v < lo ? v : lo; // NaN scalars are left out
    hi = v > hi ? v : hi;
  }
  for (const pt::Isosurface& s : surfaces)
  {
    if (s.Value > lo && s.Value <= hi)
    {
      frame.Isosurfaces.push_back(s);
    }
  }
  impl.Mesh.ShowIsosurfaceCells(frame.Isosurfaces);
}

void vtkPTVolumeMapper::SetDefaultIsosurfaceOpacity(double opacity)
{
  this->Impl->IsosurfaceStyle.DefaultOpacity = std::min(opacity, 1.0);
  this->Modified();
}

double vtkPTVolumeMapper::GetDefaultIsosurfaceOpacity()
{
  return this->Impl->IsosurfaceStyle.DefaultOpacity;
}

void vtkPTVolumeMapper::SetIsosurfaceOpacity(int index, double opacity)
{
  this->Impl->IsosurfaceStyle.SetOpacity(index, opacity);
  this->Modified();
}

double vtkPTVolumeMapper::GetIsosurfaceOpacity(int index)
{
  return this->Impl->IsosurfaceStyle.GetOpacity(index);
}

void vtkPTVolumeMapper::SetIsosurfaceColor(int index, double r, double g, double b)
{
  this->Impl->IsosurfaceStyle.SetColor(index, r, g, b);
  this->Modified();
}

void vtkPTVolumeMapper::GetIsosurfaceColor(int index, double rgb[3])
{
  const auto c = this->Impl->IsosurfaceStyle.GetColor(index);
  std::copy(c.begin(), c.end(), rgb);
}

void vtkPTVolumeMapper::RemoveAllIsosurfaceStyles()
{
  this->Impl->IsosurfaceStyle.Clear();
  this->Modified();
}

void vtkPTVolumeMapper::SetNumberOfIsosurfaces(int number)
{
  Internals& impl = *this->Impl;
  impl.OwnIsosurfaceValues = number >= 0;
  impl.IsosurfaceValues.resize(static_cast<std::size_t>(std::max(number, 0)), 0.0);
  this->Modified();
}

int vtkPTVolumeMapper::GetNumberOfIsosurfaces()
{
  return this->Impl->OwnIsosurfaceValues ? static_cast<int>(this->Impl->IsosurfaceValues.size())
                                         : -1;
}

void vtkPTVolumeMapper::SetIsosurfaceValue(int index, double value)
{
  Internals& impl = *this->Impl;
  if (index < 0)
  {
    return;
  }
  if (!impl.OwnIsosurfaceValues || static_cast<std::size_t>(index) >= impl.IsosurfaceValues.size())
  {
    // As vtkContourValues::SetValue: the list grows to hold the index.
    impl.OwnIsosurfaceValues = true;
    impl.IsosurfaceValues.resize(std::max(impl.IsosurfaceValues.size(), static_cast<std::size_t>(index) + 1), 0.0);
  }
  impl.IsosurfaceValues[index] = value;
  this->Modified();
}

double vtkPTVolumeMapper::GetIsosurfaceValue(int index)
{
  const Internals& impl = *this->Impl;
  return impl.OwnIsosurfaceValues && index >= 0 &&
      static_cast<std::size_t>(index) < impl.IsosurfaceValues.size()
    ? impl.IsosurfaceValues[index]
    : 0.0;
}

//------------------------------------------------------------------------------
void vtkPTVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << GetMethodName(this->Method) << "\n";
  os << indent << "IntegrationForm: " << (this->IntegrationForm == LINEAR ? "linear" : "exponential")
     << "\n";
  os << indent << "OpacityModel: "
     << (this->OpacityModel == OPACITY_MODEL_LINEAR_TAU ? "linear-tau" : "vtk") << "\n";
  os << indent << "VectorMode: "
     << (this->VectorMode == MAGNITUDE
            ? "magnitude"
            : (this->VectorMode == FROM_COLOR_FUNCTION ? "from the colour function" : "component"))
     << "\n";
  os << indent << "VectorComponent: " << this->VectorComponent << "\n";
  os << indent << "CellScalarsToPoints: " << this->CellScalarsToPoints << "\n";
  os << indent << "SynchronizeTiming: " << this->SynchronizeTiming << "\n";
  const int* imageSize = this->Impl->VolumeImage->GetDimensions();
  os << indent << "CaptureVolumeImage: " << this->CaptureVolumeImage << " (last image "
     << imageSize[0] << " x " << imageSize[1] << ")\n";
  os << indent << "BlendMode: " << (GetBlendModeName(this->BlendMode) ? GetBlendModeName(this->BlendMode) : "unsupported")
     << " (" << this->BlendMode << "), AverageIPScalarRange: " << this->AverageIPScalarRange[0]
     << " " << this->AverageIPScalarRange[1] << "\n";
  os << indent << "EmbeddedIsosurfaces: " << this->EmbeddedIsosurfaces
     << ", NumberOfIsosurfaces: "
     << (this->Impl->OwnIsosurfaceValues ? static_cast<int>(this->Impl->IsosurfaceValues.size()) : -1)
     << " (-1: the property's)\n";
  os << indent << "DefaultIsosurfaceOpacity: " << this->Impl->IsosurfaceStyle.DefaultOpacity
     << " (negative: the scalar opacity at each isovalue)\n";
  os << indent << "Shade: " << this->Shade << " (-1: the volume property's), ShadeAmbient: "
     << this->ShadeAmbient << ", ShadeDiffuse: " << this->ShadeDiffuse
     << ", ShadeSpecular: " << this->ShadeSpecular
     << ", ShadeSpecularPower: " << this->ShadeSpecularPower << "\n";
  os << indent << "ShadeGradient: "
     << (this->ShadeGradient == SMOOTHED_GRADIENT ? "SMOOTHED_GRADIENT" : "CELL_GRADIENT") << "\n";
  os << indent << "Ordering: " << GetOrderingName(this->Ordering) << " (last frame "
     << GetOrderingName(this->LastOrderingUsed) << ", " << this->LastNumberOfCellsInCycles
     << " cells in cycles)\n";
  os << indent << "Order check: last frame "
     << (this->LastOrderVerified ? "verified" : "not verified") << ", "
     << this->LastNumberOfOrderViolations << " violations\n";
  os << indent << "A-buffer: budget "
     << this->ABufferMemoryBudget << " MiB, last frame " << this->LastABufferFragments
     << " fragments" << (this->LastFrameFellBack ? ", fell back to cell order" : "") << "\n";
  os << indent << "VisibilitySort: " << this->VisibilitySort << "\n";
  os << indent << "AutoAdjustSampleDistances: " << this->AutoAdjustSampleDistances << "\n";
  os << indent << "ImageSampleDistance: " << this->ImageSampleDistance << "\n";
  os << indent << "MinimumImageSampleDistance: " << this->MinimumImageSampleDistance << "\n";
  os << indent << "MaximumImageSampleDistance: " << this->MaximumImageSampleDistance << "\n";
  os << indent << "Last frame: " << (this->LastRenderInteractive ? "interactive" : "still")
     << ", image sample distance " << this->LastImageSampleDistance << ", image "
     << this->LastImageSize[0] << " x " << this->LastImageSize[1] << "\n";
  os << indent << "GridBars: " << this->GridBars << " planes, colour " << this->GridBarsColor[0]
     << " " << this->GridBarsColor[1] << " " << this->GridBarsColor[2] << ", width "
     << this->GridBarsWidth << " of the diagonal\n";
  os << indent << "Last frame failed: " << (this->LastRenderFailed ? "yes" : "no")
     << ", aborted: " << (this->LastRenderAborted ? "yes" : "no") << "\n";
  os << indent << "Last stage times (s): sort " << this->LastSortTime << ", decompose "
     << this->LastDecomposeTime << ", draw " << this->LastDrawTime << ", total "
     << this->LastRenderTime << "\n";
  os << indent << "Tetrahedra: " << this->NumberOfTetrahedra << ", triangles drawn "
     << this->NumberOfTrianglesDrawn << ", behind the eye " << this->NumberOfCellsBehindEye
     << ", degenerate " << this->NumberOfDegenerateCells << ", non-finite "
     << this->NumberOfNonFiniteCells << ", ghost " << this->NumberOfGhostCells << ", transparent "
     << this->NumberOfTransparentCells << ", outside the view " << this->NumberOfCellsOutsideView
     << ", covering no pixel centre " << this->NumberOfCellsCoveringNoPixel << "\n";
  os << indent << "EarlyRayTermination: " << this->EarlyRayTermination << " (last frame "
     << (this->LastFrontToBack ? "front to back" : "back to front") << ", "
     << this->NumberOfSaturatedFragments << " saturated fragments skipped)\n";
}
