/**
 * @class   vtkPTReferenceRenderer
 * @brief   The exact image of a tetrahedral mesh, by CPU ray casting (no OpenGL).
 *
 * A thin vtkObject around pt::ReferenceRenderer (ptReferenceRenderer.h),
 * usable from Python: the ground truth (README.md, "the exact image") that
 * every method of the project is compared against.
 *
 * Input: a vtkUnstructuredGrid of tetrahedra (other cells: run
 * vtkPTTetrahedralize first) with point scalars, the active ones or the
 * point array named by SetScalarArrayName (component ScalarComponent).
 * Colour, opacity and unit distance come from the vtkVolumeProperty
 * (component 0), the extinction from OpacityModel (the same constants as
 * vtkPTVolumeMapper: OPACITY_MODEL_VTK, tau = -ln(1 - a)/d, default;
 * OPACITY_MODEL_LINEAR_TAU, tau = a/d). The camera is used as is, clipping
 * range included (reset it with a renderer first if needed); explicit or
 * off-axis projections, horizontal view angles, window centres, view shear
 * and camera model/user transforms are refused with an error.
 *
 * Render() returns 1 on success, 0 with a vtkErrorMacro otherwise. The
 * image is premultiplied RGBA composited over the background:
 * RGB = C + T * background, A = 1 - T, with C the accumulated colour and T
 * the transmittance of the pixel's ray.
 *  - GetImage(): a vtkFloatArray "RGBA" of Height * Width tuples of 4
 *    components, row 0 at the top (numpy: reshape(H, W, 4));
 *  - GetImageData(): the same as vtkImageData of Width x Height x 1 with
 *    VTK's orientation (y = 0 is the bottom row), e.g. for vtkPNGWriter
 *    after a cast to unsigned char.
 *
 * Opaque geometry (SetOpaqueLayer): the colour and depth of what VTK drew
 * of the opaque props alone, e.g. a surface inside the volume. Each ray ends
 * at the surface's depth and the volume in front of it is composited over
 * the surface's colour instead of Background, which is what a volume mapper
 * does in a scene with opaque actors.
 *
 * Computation is in double precision; RelativeTolerance is the error target
 * of each piece's quadrature; NumberOfThreads bounds vtkSMPTools' threads
 * (0: all; the STDThread backend is used when VTK's default is Sequential).
 *
 * Progress and abort, as a vtkAlgorithm reports them: every Render() resets
 * AbortExecute, invokes vtkCommand::ProgressEvent with a double (call data)
 * of 0, then after each of about 100 chunks of the image (fewer on small
 * images) the fraction of the image traced, and 1 at the end unless
 * aborted; GetProgress() holds the last value. The events come from the
 * thread that called Render(), between vtkSMPTools loops, never from a
 * worker. Setting AbortExecute (from a ProgressEvent observer, or another
 * thread) stops the render at the next chunk: Render() returns 0 without an
 * error, GetLastRenderAborted() is true and GetImage() / GetImageData() are
 * empty (no partial image). Without a ProgressEvent observer the image is
 * traced in one loop (no chunks, so AbortExecute is not looked at);
 * AbortExecute set before Render() is reset by it, as vtkAlgorithm's
 * executive does.
 */
#ifndef vtkPTReferenceRenderer_h
#define vtkPTReferenceRenderer_h

#include "vtkObject.h"
#include "vtkPTRenderingModule.h" // For export macro

#include <atomic> // For std::atomic
#include <memory> // For std::unique_ptr

class vtkCamera;
class vtkLightCollection;
class vtkDataArray;
class vtkFloatArray;
class vtkImageData;
class vtkUnstructuredGrid;
class vtkVolumeProperty;

class VTKPTRENDERING_EXPORT vtkPTReferenceRenderer : public vtkObject
{
public:
  static vtkPTReferenceRenderer* New();
  vtkTypeMacro(vtkPTReferenceRenderer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The tetrahedral mesh with point scalars.
  void SetInputData(vtkUnstructuredGrid* input);
  vtkUnstructuredGrid* GetInput();
  ///@}

  ///@{
  /// Point array to render; empty or null: the active point scalars.
  vtkSetStringMacro(ScalarArrayName);
  vtkGetStringMacro(ScalarArrayName);
  ///@}

  ///@{
  /// Component of a multi-component scalar array (default 0).
  vtkSetClampMacro(ScalarComponent, int, 0, VTK_INT_MAX);
  vtkGetMacro(ScalarComponent, int);
  ///@}

  ///@{
  /// Colour, scalar opacity and unit distance (component 0).
  void SetVolumeProperty(vtkVolumeProperty* property);
  vtkGetObjectMacro(VolumeProperty, vtkVolumeProperty);
  ///@}

  enum OpacityModels
  {
    OPACITY_MODEL_VTK = 0,
    OPACITY_MODEL_LINEAR_TAU = 1
  };
  ///@{
  /// How the unit distance turns opacity into extinction (as vtkPTVolumeMapper).
  vtkSetClampMacro(OpacityModel, int, OPACITY_MODEL_VTK, OPACITY_MODEL_LINEAR_TAU);
  vtkGetMacro(OpacityModel, int);
  void SetOpacityModelToVTK() { this->SetOpacityModel(OPACITY_MODEL_VTK); }
  void SetOpacityModelToLinearTau() { this->SetOpacityModel(OPACITY_MODEL_LINEAR_TAU); }
  ///@}

  /**
   * Blend mode, with vtkVolumeMapper's values and VTK's GPU ray cast
   * semantics (pt::ReferenceRenderer, README "Blend modes"):
   * COMPOSITE_BLEND (default) integrates emission and absorption;
   * MAXIMUM_INTENSITY_BLEND (MINIMUM_INTENSITY_BLEND) gives the ray's largest
   * (smallest) scalar s as colour(s) opacity(s), alpha opacity(s);
   * AVERAGE_INTENSITY_BLEND the length-weighted mean of opacity(s) times s
   * normalized over the scalar range, over the parts of the ray whose scalar
   * lies in AverageIPScalarRange, grey and opaque. Other values are refused
   * by Render().
   */
  enum BlendModes
  {
    COMPOSITE_BLEND = 0,
    MAXIMUM_INTENSITY_BLEND = 1,
    MINIMUM_INTENSITY_BLEND = 2,
    AVERAGE_INTENSITY_BLEND = 3
  };
  vtkSetMacro(BlendMode, int);
  vtkGetMacro(BlendMode, int);
  void SetBlendModeToComposite() { this->SetBlendMode(COMPOSITE_BLEND); }
  void SetBlendModeToMaximumIntensity() { this->SetBlendMode(MAXIMUM_INTENSITY_BLEND); }
  void SetBlendModeToMinimumIntensity() { this->SetBlendMode(MINIMUM_INTENSITY_BLEND); }
  void SetBlendModeToAverageIntensity() { this->SetBlendMode(AVERAGE_INTENSITY_BLEND); }
  /// Scalars averaged by AVERAGE_INTENSITY_BLEND (default: all, as vtkVolumeMapper's).
  vtkSetVector2Macro(AverageIPScalarRange, double);
  vtkGetVector2Macro(AverageIPScalarRange, double);

  ///@{
  /// The camera (its clipping range is used as it is).
  void SetCamera(vtkCamera* camera);
  vtkGetObjectMacro(Camera, vtkCamera);
  ///@}

  ///@{
  /**
   * Shading: when the volume property's Shade is on (composite blend only),
   * its Ambient, Diffuse, Specular and SpecularPower and these lights light
   * the emission from each cell's gradient, in the model of VTK's GPU ray
   * cast mapper (ptShading.h), as vtkPTVolumeMapper does. nullptr (default)
   * stands for the headlight a vtkRenderer creates when it has none; a
   * renderer's GetLights() lights as that renderer does (headlights and
   * camera lights follow SetCamera's camera).
   */
  void SetLights(vtkLightCollection* lights);
  vtkGetObjectMacro(Lights, vtkLightCollection);
  ///@}

  ///@{
  /**
   * Which gradient lights a cell when shading is on, as
   * vtkPTVolumeMapper::SetShadeGradient (the same values; ptPointGradients.h):
   * CELL_GRADIENT (default) the cell's constant one, SMOOTHED_GRADIENT the
   * per-point one interpolated at each segment's midpoint.
   */
  enum ShadeGradientType
  {
    CELL_GRADIENT = 0,
    SMOOTHED_GRADIENT = 1
  };
  vtkSetClampMacro(ShadeGradient, int, CELL_GRADIENT, SMOOTHED_GRADIENT);
  vtkGetMacro(ShadeGradient, int);
  void SetShadeGradientToCell() { this->SetShadeGradient(CELL_GRADIENT); }
  void SetShadeGradientToSmoothed() { this->SetShadeGradient(SMOOTHED_GRADIENT); }
  ///@}

  ///@{
  /**
   * Embedded isosurfaces (composite blend only; ptIsosurfaces.h, README
   * "Isosurfaces"), as vtkPTVolumeMapper's, when EmbeddedIsosurfaces is on
   * (default off): the volume property's isovalues
   * (GetIsoSurfaceValues()), each an infinitely thin surface
   * composited where a pixel's ray crosses it, C += T a c, T *= 1 - a.
   * Opacity a: SetIsosurfaceOpacity(index, a) for the index-th isovalue, or
   * DefaultIsosurfaceOpacity for all (negative, the default: the scalar
   * opacity function at the value, as VTK's isosurface blend); colour c:
   * SetIsosurfaceColor (default the colour function's at the value; a
   * negative red resets it). A NaN isovalue is an error and draws nothing;
   * one outside the scalar range draws nothing.
   */
  vtkSetMacro(EmbeddedIsosurfaces, vtkTypeBool);
  vtkGetMacro(EmbeddedIsosurfaces, vtkTypeBool);
  vtkBooleanMacro(EmbeddedIsosurfaces, vtkTypeBool);
  void SetDefaultIsosurfaceOpacity(double opacity);
  double GetDefaultIsosurfaceOpacity();
  void SetIsosurfaceOpacity(int index, double opacity);
  double GetIsosurfaceOpacity(int index);
  void SetIsosurfaceColor(int index, double r, double g, double b);
  void GetIsosurfaceColor(int index, double rgb[3]);
  void RemoveAllIsosurfaceStyles();
  ///@}

  ///@{
  /// Two-sided lighting, as vtkRenderer's (default on).
  vtkSetMacro(TwoSidedLighting, vtkTypeBool);
  vtkGetMacro(TwoSidedLighting, vtkTypeBool);
  vtkBooleanMacro(TwoSidedLighting, vtkTypeBool);
  ///@}

  ///@{
  /// Image width and height in pixels.
  vtkSetVector2Macro(Size, int);
  vtkGetVector2Macro(Size, int);
  ///@}

  ///@{
  /// The colour the volume is composited over (default black).
  vtkSetVector3Macro(Background, double);
  vtkGetVector3Macro(Background, double);
  ///@}

  ///@{
  /**
   * An optional opaque layer, as VTK rendered the opaque props alone with
   * the same camera and size (no volume):
   *  - `color`: Size[0] x Size[1] image with 3 or 4 components (RGB used),
   *    unsigned char (0..255) or floating point in [0, 1], VTK's orientation
   *    (y = 0 at the bottom): vtkWindowToImageFilter's output. It replaces
   *    Background, pixel by pixel.
   *  - `depth`: Size[0] * Size[1] window-space depths in [0, 1] as in VTK's
   *    depth buffer, rows bottom first: vtkRenderWindow::GetZbufferData's
   *    vtkFloatArray (or, with SetOpaqueLayerImages, a vtkImageData whose
   *    point scalars hold them: vtkWindowToImageFilter with
   *    SetInputBufferTypeToZBuffer). At
   *    Render() every value below 1 is unprojected with the camera's
   *    projection (its clipping range included: it must be the camera the
   *    layer was drawn with) to a distance along the pixel's ray, where the
   *    ray ends; 1 (nothing drawn) leaves the ray unclipped.
   * Either may be null (colour only: a per-pixel background; depth only:
   * clipped over Background). The layer is used as it is at Render().
   * ClearOpaqueLayer() (or SetOpaqueLayer(nullptr, nullptr)) removes it.
   */
  void SetOpaqueLayer(vtkImageData* color, vtkDataArray* depth);
  void SetOpaqueLayerImages(vtkImageData* color, vtkImageData* depth);
  void ClearOpaqueLayer();
  vtkImageData* GetOpaqueColor();
  vtkDataArray* GetOpaqueDepth();
  ///@}

  ///@{
  /// Relative error target of each piece's quadrature (default 1e-8).
  vtkSetClampMacro(RelativeTolerance, double, 1e-14, 1e-5);
  vtkGetMacro(RelativeTolerance, double);
  ///@}

  ///@{
  /// At most this many threads (0: all).
  vtkSetClampMacro(NumberOfThreads, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  /**
   * Renders. Returns 1 on success, 0 with an error on bad input, 0 without
   * one when aborted (GetLastRenderAborted()).
   */
  int Render();

  ///@{
  /**
   * Set to stop the current Render() at its next chunk (see the class
   * description); Render() resets it to 0 when it starts.
   */
  vtkSetMacro(AbortExecute, vtkTypeBool);
  vtkGetMacro(AbortExecute, vtkTypeBool);
  vtkBooleanMacro(AbortExecute, vtkTypeBool);
  ///@}

  /// The last progress reported, in [0, 1].
  vtkGetMacro(Progress, double);

  /// Sets Progress and invokes vtkCommand::ProgressEvent with it (vtkAlgorithm's UpdateProgress).
  void UpdateProgress(double amount);

  /// True when the last Render() was stopped through AbortExecute.
  vtkGetMacro(LastRenderAborted, bool);

  /// Height * Width RGBA tuples, row 0 at the top; empty before a successful Render().
  vtkFloatArray* GetImage();

  /// The image with VTK's orientation (y = 0 at the bottom), point scalars "RGBA".
  vtkImageData* GetImageData();

  ///@{
  /// From the last Render(): wall time in seconds, ray segments, integrated pieces.
  double GetLastRenderTime();
  vtkIdType GetNumberOfSegments();
  vtkIdType GetNumberOfPieces();
  int GetNumberOfThreadsUsed();
  ///@}

protected:
  vtkPTReferenceRenderer();
  ~vtkPTReferenceRenderer() override;

  bool UpdateMesh();
  bool UpdateOpaqueLayer(vtkCamera* camera);
  int RenderImage();

  vtkUnstructuredGrid* Input = nullptr;
  char* ScalarArrayName = nullptr;
  int ScalarComponent = 0;
  vtkVolumeProperty* VolumeProperty = nullptr;
  int OpacityModel = OPACITY_MODEL_VTK;
  int BlendMode = COMPOSITE_BLEND;
  double AverageIPScalarRange[2] = { VTK_DOUBLE_MIN, VTK_DOUBLE_MAX };
  vtkCamera* Camera = nullptr;
  vtkLightCollection* Lights = nullptr;
  vtkTypeBool TwoSidedLighting = 1;
  int ShadeGradient = CELL_GRADIENT; // SetShadeGradient
  vtkTypeBool EmbeddedIsosurfaces = 0;
  int Size[2] = { 300, 300 };
  double Background[3] = { 0.0, 0.0, 0.0 };
  double RelativeTolerance = 1e-8;
  int NumberOfThreads = 0;
  std::atomic<vtkTypeBool> AbortExecute{ 0 }; // set from any thread, read between chunks
  double Progress = 0.0;
  bool LastRenderAborted = false;

private:
  vtkPTReferenceRenderer(const vtkPTReferenceRenderer&) = delete;
  void operator=(const vtkPTReferenceRenderer&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
