/**
 * @class   vtkPTVolumeMapper
 * @brief   Projected Tetrahedra volume mapper (Shirley & Tuchman 1990).
 *
 * Direct volume rendering of tetrahedral meshes by cell projection. Each
 * frame of the CLASSIC method follows the paper's section 2:
 *  1. cells are put in back-to-front order (Ordering: MPVO, centroid
 *     distance, or none at all with the order-independent A-buffer);
 *  2. each tetrahedron is classified by its faces' plane equations against
 *     the eye (or the view direction under parallel projection) into the
 *     six classes 1a, 1b, 2, 3, 4 and degenerate (section 2.2, see
 *     ptTetraClassification.h);
 *  3. its vertices are taken to view coordinates with the camera's
 *     projection (section 2.3);
 *  4. its projection is split into one to four triangles around the thick
 *     point, whose front and back points, scalars and world-space thickness
 *     are found by line intersection or by interpolation on the opposite
 *     face (section 2.4, ptThickPoint.h);
 *  5. colour and opacity at the thick vertex come from ray integration with
 *     the exponential form, or the paper's linear form (section 2.5,
 *     ptRayIntegration.h); silhouette vertices get opacity 0;
 *  6. the triangles are Gouraud shaded back to front with
 *     C_new = alpha C + (1 - alpha) C_old (section 2.6) into a 32-bit float
 *     RGBA buffer, depth tested against the opaque geometry the renderer has
 *     already drawn, and then composited over the render window.
 * The EXACT method keeps steps 1, 3 and 6 but integrates every pixel's own
 * ray through every cell exactly (see SetMethod).
 * Cells that cannot change the image (zero opacity over their scalar range,
 * or outside the view frustum) are counted and not drawn.
 *
 * Blend modes (SetBlendMode, vtkVolumeMapper's values, ParaView's "Blend
 * Mode"): COMPOSITE_BLEND (default) is the above. MAXIMUM_INTENSITY_BLEND,
 * MINIMUM_INTENSITY_BLEND and AVERAGE_INTENSITY_BLEND reduce each pixel's
 * ray instead, exactly and with no visibility order, whatever the Method
 * (see SetBlendMode).
 *
 * Shading (the volume property's Shade, Ambient, Diffuse, Specular,
 * SpecularPower; composite only): the emission is lit with the renderer's
 * lights from each cell's constant scalar gradient (or a smoothed per-point
 * one, SetShadeGradient), in the lighting model of VTK's GPU ray cast mapper
 * for images (ptShading.h): exactly with EXACT, at the vertices with
 * CLASSIC. See SetShade for ParaView.
 *
 * Input: a vtkUnstructuredGrid (or any vtkDataSet) with point scalars.
 * Cells that are not tetrahedra are split by vtkPTTetrahedralize, once per
 * input change. Cell scalars are refused with an error that says how to
 * convert them, unless CellScalarsToPoints is on, in which case they are
 * averaged to the points with vtkCellDataToPointData semantics. The scalar
 * array is chosen as with every VTK volume mapper (ScalarMode,
 * SelectScalarArray) and its component with VectorMode / VectorComponent.
 *
 * Colour and opacity come from the vtkVolumeProperty of the volume
 * (component 0): colour transfer function (or grey), scalar opacity and
 * scalar opacity unit distance d. The extinction coefficient follows
 * OpacityModel: OPACITY_MODEL_VTK (default) gives tau(s) = -ln(1-a(s))/d,
 * VTK's documented meaning of the unit distance; OPACITY_MODEL_LINEAR_TAU
 * gives tau(s) = a(s)/d, the paper's linear particle density.
 */
#ifndef vtkPTVolumeMapper_h
#define vtkPTVolumeMapper_h

#include "vtkPTRenderingModule.h" // For export macro
#include "vtkUnstructuredGridVolumeMapper.h"

#include <memory>
#include <string> // For std::unique_ptr

class vtkDataSet;
class vtkImageData;
class vtkInformation;
class vtkOpenGLRenderWindow;
class vtkPTMPVOSort;
class vtkShaderProgram;
class vtkVisibilitySort;
namespace pt
{
class CellPass;
struct CellCounts;
struct FrameState;
}

class VTKPTRENDERING_EXPORT vtkPTVolumeMapper : public vtkUnstructuredGridVolumeMapper
{
public:
  static vtkPTVolumeMapper* New();
  vtkTypeMacro(vtkPTVolumeMapper, vtkUnstructuredGridVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Rendering method.
   * CLASSIC: the 1990 paper, step by step (thick-vertex integration,
   * colour and opacity interpolated linearly across the triangles).
   * EXACT: every fragment of a cell's projection integrates its own pixel
   * ray through that cell exactly (entry and exit from the cell's planes,
   * the segment split at the transfer function's control points, clipped to
   * the near plane and to opaque geometry), in float all the way. A cell
   * draws its projection grown by 1/32 pixel (pt::CoveringPolygon), so
   * that the rasterizer's vertex snapping cannot take from it a pixel whose
   * centre it covers (thin cells seen face on); a cell reaching across the
   * near plane draws its back faces instead.
   */
  enum Methods
  {
    CLASSIC = 0,
    EXACT = 1
  };
  vtkSetClampMacro(Method, int, CLASSIC, EXACT);
  vtkGetMacro(Method, int);
  void SetMethodToClassic() { this->SetMethod(CLASSIC); }
  void SetMethodToExact() { this->SetMethod(EXACT); }
  /// "classic" or "exact"; nullptr for an unknown value.
  static const char* GetMethodName(int method);
  /// Returns the method for a name such as "classic", or -1.
  static int GetMethodFromName(const char* name);

  /**
   * Blend modes: vtkUnstructuredGridVolumeMapper's COMPOSITE_BLEND (0) and
   * MAXIMUM_INTENSITY_BLEND (1), and these two, with vtkVolumeMapper's
   * values. The intensity modes follow VTK's GPU ray cast mapper:
   *  - MAXIMUM (MINIMUM): s the largest (smallest) scalar along the pixel's
   *    ray; colour c(s) a(s), alpha a(s), a the scalar opacity as it is (no
   *    unit distance);
   *  - AVERAGE: the mean, over the ray's length whose scalar lies in
   *    AverageIPScalarRange, of a(s) times s normalized over the scalar
   *    range (its finite values), clamped to [0, 1]: grey and opaque,
   *    (v, v, v, 1).
   * A pixel no cell covers (average: none in the range) stays empty. The
   * scalar is linear along a ray's segment through a tetrahedron, so its
   * extremes are at the segment's ends and the average's integral has a
   * closed form: the modes are exact (pt::ReferenceRenderer implements the
   * same), need no visibility order (no sort: GetLastOrderingUsed() says
   * ORDERING_NONE and GetLastSortTime() is 0) and draw the exact method's
   * primitives whichever Method is set (the classic method's colours at
   * vertices mean nothing for a maximum). Every cell whose scalars are
   * finite is drawn, transparent or not; cells with a non-finite scalar are
   * skipped (counted as transparent). Opaque geometry ends the segments.
   * Other blend modes are refused with an error.
   */
  enum IntensityBlendModes
  {
    MINIMUM_INTENSITY_BLEND = 2,
    AVERAGE_INTENSITY_BLEND = 3
  };
  void SetBlendModeToMinimumIntensity() { this->SetBlendMode(MINIMUM_INTENSITY_BLEND); }
  void SetBlendModeToAverageIntensity() { this->SetBlendMode(AVERAGE_INTENSITY_BLEND); }
  /// "composite", "maximum", "minimum", "average"; nullptr for another value.
  static const char* GetBlendModeName(int blendMode);
  /// The blend mode for a name such as "maximum", or -1.
  static int GetBlendModeFromName(const char* name);
  /// Scalars AVERAGE_INTENSITY_BLEND averages (default: all, as vtkVolumeMapper's).
  vtkSetVector2Macro(AverageIPScalarRange, double);
  vtkGetVector2Macro(AverageIPScalarRange, double);

  ///@{
  /**
   * Shading override. -1 (default): the volume property's Shade and its
   * Ambient, Diffuse, Specular and SpecularPower (component 0), as VTK's
   * mappers read them. 0: no shading. 1: shading with ShadeAmbient,
   * ShadeDiffuse, ShadeSpecular and ShadeSpecularPower (defaults VTK's:
   * 0, 0.7, 0.2, 10). For ParaView: its unstructured Volume representation
   * (5.11) has no Shade of its own (its image one has) and gives its
   * Ambient, Diffuse, Specular to the surface's property only, so the
   * plugin's panel sets these ("Shade", "Volume Ambient", ...). The lights
   * are the renderer's either way (headlights, camera and scene lights;
   * positional ones lit as directional, with a warning).
   */
  vtkSetClampMacro(Shade, int, -1, 1);
  vtkGetMacro(Shade, int);
  vtkSetClampMacro(ShadeAmbient, double, 0.0, 1.0);
  vtkGetMacro(ShadeAmbient, double);
  vtkSetClampMacro(ShadeDiffuse, double, 0.0, 1.0);
  vtkGetMacro(ShadeDiffuse, double);
  vtkSetClampMacro(ShadeSpecular, double, 0.0, 1.0);
  vtkGetMacro(ShadeSpecular, double);
  vtkSetClampMacro(ShadeSpecularPower, double, 0.0, 128.0);
  vtkGetMacro(ShadeSpecularPower, double);
  ///@}

  ///@{
  /**
   * Which gradient lights a cell when shading is on (ptPointGradients.h,
   * README "Shading"). CELL_GRADIENT (default): the tetrahedron's constant
   * scalar gradient. SMOOTHED_GRADIENT: per point, the volume-weighted mean
   * of the constant gradients of the cells sharing it; inside a cell their
   * barycentric interpolation, taken at the midpoint of each pixel's
   * segment through the cell (constant along it, so the integration stays
   * exact); CLASSIC lights each corner vertex with its point's gradient
   * and the thick vertex with the gradient at the midpoint of its front
   * and back points.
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
   * Embedded isosurfaces (composite blend only; the paper's section 4,
   * ptIsosurfaces.h, README "Isosurfaces"), when EmbeddedIsosurfaces is on
   * (default off: a vtkVolumeProperty starts with one isovalue, 0, which
   * VTK's mappers use only in their isosurface blend). The isovalues are
   * the volume property's (vtkVolumeProperty::GetIsoSurfaceValues(), as
   * VTK's GPU ray cast mapper and ParaView read them), component 0. Each is an
   * infinitely thin surface inside the volume: where a pixel's ray crosses
   * it, colour c with opacity a is composited "over" there, between the
   * volume in front and the volume behind (C += T a c, T *= 1 - a); exactly
   * with EXACT, as marching-tetrahedra polygons in each cell's slot of the
   * visibility order with CLASSIC. Opacity a: SetIsosurfaceOpacity(index,
   * a) for the index-th isovalue, else DefaultIsosurfaceOpacity (negative,
   * the default: the scalar opacity function at the value, as VTK's
   * isosurface blend). Colour c: SetIsosurfaceColor(index, r, g, b), else
   * the colour function's at the value (a negative red resets it). Shading
   * lights the surfaces as the volume (the cell's gradient is their
   * normal). A NaN isovalue is an error (said once) and draws nothing; one
   * outside the scalar range draws nothing, and is no error.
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
  /**
   * The mapper's own isovalues, instead of the property's, as ParaView's
   * image Volume representation sets them on its property
   * (vtkImageVolumeRepresentation::SetNumberOfIsosurfaces,
   * SetIsosurfaceValue): ParaView 5.11's unstructured Volume
   * representation has none, so the plugin's panel ("Isosurface Values")
   * sets these. NumberOfIsosurfaces -1 (default): the property's values;
   * 0 or more: these.
   */
  void SetNumberOfIsosurfaces(int number);
  int GetNumberOfIsosurfaces();
  void SetIsosurfaceValue(int index, double value);
  double GetIsosurfaceValue(int index);
  ///@}

  /**
   * Section 2.5: opacity at the thick vertex from its thickness l and the
   * extinction at its front and back, tau0 and tau1.
   * EXPONENTIAL: alpha = 1 - exp(-l (tau0 + tau1) / 2) (default).
   * LINEAR:      alpha = min(1, l (tau0 + tau1) / 2), the paper's cheaper form.
   */
  enum IntegrationForms
  {
    EXPONENTIAL = 0,
    LINEAR = 1
  };
  vtkSetClampMacro(IntegrationForm, int, EXPONENTIAL, LINEAR);
  vtkGetMacro(IntegrationForm, int);

  /// Meaning of the scalar opacity unit distance (see the class comment).
  enum OpacityModels
  {
    OPACITY_MODEL_VTK = 0,
    OPACITY_MODEL_LINEAR_TAU = 1
  };
  vtkSetClampMacro(OpacityModel, int, OPACITY_MODEL_VTK, OPACITY_MODEL_LINEAR_TAU);
  vtkGetMacro(OpacityModel, int);

  /**
   * Which scalar of a multi-component array: COMPONENT (default) takes
   * VectorComponent, MAGNITUDE the Euclidean norm of the components, and
   * FROM_COLOR_FUNCTION whatever the volume property's colour transfer
   * function says (vtkScalarsToColors' VectorMode and VectorComponent: its
   * MAGNITUDE is the magnitude, anything else its component). ParaView's
   * colour menu sets the latter (Magnitude, X, Y, Z), so the plugin uses
   * FROM_COLOR_FUNCTION, as VTK's own projected-tetra mode follows the menu.
   */
  enum VectorModes
  {
    COMPONENT = 0,
    MAGNITUDE = 1,
    FROM_COLOR_FUNCTION = 2
  };
  vtkSetClampMacro(VectorMode, int, COMPONENT, FROM_COLOR_FUNCTION);
  vtkGetMacro(VectorMode, int);
  vtkSetClampMacro(VectorComponent, int, 0, VTK_INT_MAX);
  vtkGetMacro(VectorComponent, int);

  /**
   * Cell scalars are not what the method interpolates. Off (default): they
   * are refused with an error. On: they are averaged to the points first.
   */
  vtkSetMacro(CellScalarsToPoints, bool);
  vtkGetMacro(CellScalarsToPoints, bool);
  vtkBooleanMacro(CellScalarsToPoints, bool);

  /**
   * How cells are put in visibility order.
   * ORDERING_AUTOMATIC (default): MPVO (vtkPTMPVOSort), exact on a convex
   * acyclic mesh. When the mesh is not convex or the order has cycles (no
   * cell order is known right everywhere), the MPVONC order is drawn with a
   * per-pixel check in the same pass that every fragment lies in front of
   * all those its pixel composited before it (GetLastOrderVerified); where
   * the check counts violations, the box around them is drawn again
   * through the order-independent A-buffer (GetLastABufferRegion), the
   * rest of the image stays as checked. When that box covers more than
   * half the image the whole frame goes through the A-buffer instead, and
   * so do the next 15 frames of that mesh, transfer function and size,
   * without checking (a failed check costs a drawing). The check needs
   * OpenGL 4.3 and a context that runs a pixel's fragments in primitive
   * order (GL_EXT_shader_framebuffer_fetch, GL_ARB_fragment_shader_interlock,
   * or Mesa's llvmpipe); elsewhere such a mesh goes through the A-buffer
   * every frame.
   * GetLastOrderingUsed() says which one drew the last frame.
   * ORDERING_CENTROID: centroid distance (vtkPTCellCentroidSort), fast and
   * approximate. ORDERING_MPVO: Williams' MPVO, exact for convex acyclic
   * meshes, heuristic otherwise. ORDERING_ORDER_INDEPENDENT: every fragment
   * of every cell is appended to its pixel's list in one pass (the A-buffer
   * the paper mentions in section 2), each list sorted by depth and
   * composited front to back; right for any mesh. Needs OpenGL 4.3. The
   * lists live in at most ABufferMemoryBudget MiB; a frame that needs more
   * is drawn again in MPVO order, with a warning (GetLastFrameFellBack()),
   * and the next frames of the same mesh, transfer function, size and
   * budget go straight to MPVO order, trying the A-buffer again every 32nd
   * frame (the fragment count follows the view).
   */
  enum Orderings
  {
    ORDERING_AUTOMATIC = 0,
    ORDERING_CENTROID = 1,
    ORDERING_MPVO = 2,
    ORDERING_ORDER_INDEPENDENT = 3,
    /// Reported by GetLastOrderingUsed() when SetVisibilitySort's sort drew.
    ORDERING_CUSTOM = 4,
    /// Reported by GetLastOrderingUsed() for the intensity blend modes: no order at all.
    ORDERING_NONE = 5
  };
  vtkSetClampMacro(Ordering, int, ORDERING_AUTOMATIC, ORDERING_ORDER_INDEPENDENT);
  vtkGetMacro(Ordering, int);
  /// "automatic", "centroid", "mpvo", "order-independent", "custom", "none"; nullptr if unknown.
  static const char* GetOrderingName(int ordering);
  /// The ordering for a name, or -1.
  static int GetOrderingFromName(const char* name);
  /// The ordering that drew the last frame (never ORDERING_AUTOMATIC).
  vtkGetMacro(LastOrderingUsed, int);
  /// Cells in visibility cycles found by the last MPVO traversal.
  vtkGetMacro(LastNumberOfCellsInCycles, vtkIdType);
  /**
   * True when automatic ordering drew the last frame in MPVO order and the
   * order check found it right at every pixel (no A-buffer needed).
   */
  bool GetLastOrderVerified() const { return this->LastOrderVerified; }
  /// Fragments the last frame's order check found behind what their pixel had composited
  /// (0 when the last frame ran no check).
  vtkIdType GetLastNumberOfOrderViolations() const { return this->LastNumberOfOrderViolations; }
  /**
   * The part of the last frame's image (x, y, width, height, in its pixels)
   * that the A-buffer drew: the whole image for an order-independent frame,
   * the box around the violations for a checked frame it repaired, zero
   * size when it drew none (or fell back to cell order).
   */
  vtkGetVector4Macro(LastABufferRegion, int);

  /**
   * A visibility sort of your own (any vtkVisibilitySort: VTK's
   * vtkCellCenterDepthSort, ...). When set it replaces the sort that
   * Ordering would pick; ORDERING_ORDER_INDEPENDENT needs none.
   */
  void SetVisibilitySort(vtkVisibilitySort* sort);
  vtkGetObjectMacro(VisibilitySort, vtkVisibilitySort);
  /**
   * The mapper's own MPVO sort, used when no VisibilitySort is set and
   * Ordering is not ORDERING_CENTROID: observe its ProgressEvent to follow
   * the first frame's face adjacency build on a large mesh.
   */
  vtkPTMPVOSort* GetMPVOSort();

  vtkSetClampMacro(ABufferMemoryBudget, int, 1, 1 << 20);
  vtkGetMacro(ABufferMemoryBudget, int);
  /// Fragments stored by the last order-independent frame.
  vtkIdType GetLastABufferFragments() const { return this->LastABufferFragments; }
  /// True when the last frame meant for the A-buffer was drawn in cell order (see above).
  bool GetLastFrameFellBack() const { return this->LastFrameFellBack; }

  /**
   * Frame rates while the camera moves, as vtkUnstructuredGridVolumeRayCastMapper
   * does it (same names and defaults). VTK tells a prop how long it may take
   * (vtkProp::GetAllocatedRenderTime: the render window's DesiredUpdateRate
   * shared among its renderers and props; interactors raise the rate while
   * the user drags, vtkRenderWindowInteractor's DesiredUpdateRate 15 against
   * its StillUpdateRate 0.0001, ParaView's interactive renders 5 against its
   * still renders' 0.002). The volume is then drawn on a pixel grid k
   * times coarser than the viewport (k the image sample distance),
   * ceil(W/k) x ceil(H/k) pixels with the projection unchanged, and the composite scales it up
   * with bilinear weights (the opaque scene's depth is taken at the coarse
   * resolution too, see ptRenderTarget.h). Both methods, every ordering.
   *
   * AutoAdjustSampleDistances on (default): for an interactive frame the
   * distance follows the last frame's time t of this renderer and volume
   * (the mapper's wall time, the input's update left out; with
   * SynchronizeTiming off a GPU may still be rasterizing) against the time
   * allocated a, k <- k sqrt(t / a) (VTK's rule: frames
   * slower than allowed raise it, faster ones lower it), clamped to
   * [MinimumImageSampleDistance, MaximumImageSampleDistance]. A still frame,
   * one whose render window asks for less than 1 frame a second (VTK's and
   * ParaView's still renders, and every window that never set a rate: its
   * default is 0.0001), is drawn at MinimumImageSampleDistance, 1 by
   * default: the full image, the same float image as with auto-adjustment
   * off. On by default for that reason: a still render is unchanged, and
   * only renders that ask for a frame rate get reduced images. The first
   * interactive frame after a still one starts from the still frame's time
   * (k = sqrt(t_still / a) in one step, k = 1 at a still frame).
   * Off: every frame is drawn at ImageSampleDistance (1 by default).
   * Unlike VTK's ray caster, ImageSampleDistance is only ever the user's
   * (the distance with auto-adjustment off): the auto-adjusted distance is
   * the mapper's own state, GetLastImageSampleDistance, so that a frame
   * never changes a property (ParaView's panel keeps showing what reaches
   * the mapper) nor the mapper's MTime. Distances are clamped to [1, 100];
   * 1 is the viewport's own grid.
   */
  vtkSetMacro(AutoAdjustSampleDistances, vtkTypeBool);
  vtkGetMacro(AutoAdjustSampleDistances, vtkTypeBool);
  vtkBooleanMacro(AutoAdjustSampleDistances, vtkTypeBool);
  vtkSetClampMacro(ImageSampleDistance, float, 1.0f, 100.0f);
  vtkGetMacro(ImageSampleDistance, float);
  vtkSetClampMacro(MinimumImageSampleDistance, float, 1.0f, 100.0f);
  vtkGetMacro(MinimumImageSampleDistance, float);
  vtkSetClampMacro(MaximumImageSampleDistance, float, 1.0f, 100.0f);
  vtkGetMacro(MaximumImageSampleDistance, float);
  /// The distance the last frame was drawn at (1: the full image).
  vtkGetMacro(LastImageSampleDistance, float);
  /// The float buffer's size in the last frame: the viewport's, or the reduced grid.
  vtkGetVector2Macro(LastImageSize, int);
  /// True when the last frame was an interactive one (see AutoAdjustSampleDistances).
  vtkGetMacro(LastRenderInteractive, bool);

  /**
   * Grid bars (the paper's section 4): thin opaque boxes along the input's
   * bounding box and GridBars evenly spaced planes per axis between its
   * faces, on the grid lines of those planes (vtkPTGridBarsSource; 0, the
   * default, draws none; at most 100). The mapper draws them at the start
   * of its Render, in the volume's coordinates (its matrix), as a vtkActor
   * lit by the renderer's lights with a vtkProperty of colour
   * GridBarsColor (default white) and its other defaults, into the
   * window's colour and depth: the same path as every opaque actor, so the
   * volume ends at their surfaces exactly as it ends at any opaque
   * geometry (EXACT and the intensity modes: each segment stops at the
   * scene's depth; CLASSIC: its triangles depth tested against it). A bar's
   * side is GridBarsWidth x the bounds' diagonal (default 0.005). They are
   * drawn while the input renders at all (not for an input error), also in
   * interactive frames, at the window's full resolution. The bounds are
   * GetBounds(): the data this mapper renders (in parallel, each process's
   * own piece). The bars reach half a side past the bounds, which VTK's
   * ResetCameraClippingRange leaves room for.
   */
  vtkSetClampMacro(GridBars, int, 0, 100);
  vtkGetMacro(GridBars, int);
  vtkSetVector3Macro(GridBarsColor, double);
  vtkGetVector3Macro(GridBarsColor, double);
  vtkSetClampMacro(GridBarsWidth, double, 0.0, 1.0);
  vtkGetMacro(GridBarsWidth, double);

  /**
   * When on, the draw stage ends with glFinish so that GetLastDrawTime
   * measures the rasterization too (off by default: it stalls the pipeline).
   */
  vtkSetMacro(SynchronizeTiming, bool);
  vtkGetMacro(SynchronizeTiming, bool);
  vtkBooleanMacro(SynchronizeTiming, bool);

  /**
   * When on (the default), a Render whose image cannot differ from the last
   * one drawn composites that frame's float image over the window again
   * instead of sorting and drawing the cells: the same renderer, camera,
   * viewport, input, volume (matrix, visibility), volume property and its
   * transfer functions, lights and mapper settings, the frame at full
   * resolution (image sample distance 1), no opaque geometry in the
   * renderer (its depth may have changed) and CaptureVolumeImage off. A
   * window redrawn for another reason (an overlay, a widget, a GUI
   * repaint, another renderer) then costs one full-screen pass.
   * GetLastImageReused says whether the last Render did; its stage times
   * are then 0.
   */
  vtkSetMacro(ReuseUnchangedImages, bool);
  vtkGetMacro(ReuseUnchangedImages, bool);
  vtkBooleanMacro(ReuseUnchangedImages, bool);
  bool GetLastImageReused() const { return this->LastImageReused; }

  /**
   * When on, every Render reads the volume's own float image back from the
   * GPU after drawing it, for GetLastVolumeImage (off by default: the
   * readback stalls the pipeline and copies width x height x 16 bytes).
   */
  vtkSetMacro(CaptureVolumeImage, bool);
  vtkGetMacro(CaptureVolumeImage, bool);
  vtkBooleanMacro(CaptureVolumeImage, bool);

  /**
   * The volume alone as the last Render with CaptureVolumeImage on drew it:
   * the 32-bit float RGBA buffer the cells are composited into (the
   * ordering's draw, or the A-buffer's resolve), read before it is
   * composited over the render window. The window has 8 bits per channel;
   * this image has the method's full float accuracy, so that it can be
   * compared with an exact image (vtkPTReferenceRenderer) below 1/255.
   * Premultiplied RGBA: over a background B the pixel is
   * RGB + (1 - A) * B, and A is the volume's opacity along the pixel's ray
   * (1 - T, T its transmittance). Opaque geometry already drawn is not in
   * it: the volume ends at its depth, and its colour is the B to composite
   * over. Dimensions: the renderer's tiled size (the reduced grid,
   * GetLastImageSize, for a frame drawn at an image sample distance above
   * 1, before it is scaled up), rows bottom first as in
   * every vtkImageData; point scalars "VolumeRGBA", 4 float components.
   * Empty (no points) when capturing is off or the last Render drew
   * nothing (no cells, an error). The object is the mapper's, reused by the
   * next Render: copy it to keep it.
   */
  vtkImageData* GetLastVolumeImage();

  ///@{
  /**
   * Wall-clock seconds of the stages of the last Render. Where the MPVO
   * sort's serial pass goes on while the first batches are drawn
   * (ORDERING_MPVO, or automatic ordering on a non-convex mesh:
   * vtkPTMPVOSort::BeginTraversal), the sort stage is the time the frame
   * waited for it: its parallel part, and each wait of a batch for cells
   * not yet placed.
   */
  double GetLastSortTime() const { return this->LastSortTime; }
  double GetLastDecomposeTime() const { return this->LastDecomposeTime; }
  double GetLastDrawTime() const { return this->LastDrawTime; }
  double GetLastRenderTime() const { return this->LastRenderTime; }
  ///@}

  ///@{
  /// Counts from the last Render.
  vtkIdType GetNumberOfTetrahedra() const { return this->NumberOfTetrahedra; }
  vtkIdType GetNumberOfTrianglesDrawn() const { return this->NumberOfTrianglesDrawn; }
  /**
   * Tetrahedra skipped because a vertex lies at or behind the eye, where the
   * perspective projection is undefined (the classic method, like VTK's,
   * cannot draw them; parts in front of the eye but before the near plane
   * are clipped by OpenGL).
   */
  vtkIdType GetNumberOfCellsBehindEye() const { return this->NumberOfCellsBehindEye; }
  /**
   * Tetrahedra not drawn because they cannot change the image: their whole
   * scalar range maps to zero opacity (both methods), or, for the classic
   * method, their thick vertex has zero opacity.
   */
  vtkIdType GetNumberOfTransparentCells() const { return this->NumberOfTransparentCells; }
  /// Tetrahedra entirely outside the view frustum: not drawn.
  vtkIdType GetNumberOfCellsOutsideView() const { return this->NumberOfCellsOutsideView; }
  /// Tetrahedra with zero volume or no projected area (class "degenerate").
  vtkIdType GetNumberOfDegenerateCells() const { return this->NumberOfDegenerateCells; }
  /**
   * Tetrahedra of the input dropped because a vertex has a non-finite
   * coordinate or scalar (NaN, infinity): they have no colour, extinction
   * or place on screen. Counted once per input, with one warning; not among
   * GetNumberOfTetrahedra. The reference renderer drops the same cells.
   */
  vtkIdType GetNumberOfNonFiniteCells() const { return this->NumberOfNonFiniteCells; }
  /**
   * Cells of the input not drawn because vtkGhostType marks them as ghost
   * copies of another piece's cells (DUPLICATECELL: ghost levels from a
   * reader or a ghost-cell generator) or as blanked (HIDDENCELL). Counted
   * once per input; not among GetNumberOfTetrahedra.
   */
  vtkIdType GetNumberOfGhostCells() const { return this->NumberOfGhostCells; }
  /**
   * Tetrahedra in front of the near plane whose projected bounding box holds
   * no pixel centre: no pixel can light, so they are not drawn (both methods).
   */
  vtkIdType GetNumberOfCellsCoveringNoPixel() const { return this->NumberOfCellsCoveringNoPixel; }
  /**
   * Fragments of the exact method not integrated because their pixel was
   * already saturated (see EarlyRayTermination), over every drawing of the
   * last Render. 0 where early ray termination was not used.
   */
  vtkIdType GetNumberOfSaturatedFragments() const { return this->NumberOfSaturatedFragments; }
  ///@}

  /**
   * When on (the default), the exact method draws cells in cell order front
   * to back and skips, before its integral, every fragment of a pixel whose
   * opacity is already at least 1 - 2^-14 (what lies behind can change it
   * by a 64th of an 8-bit level at most), counted by
   * GetNumberOfSaturatedFragments. It needs framebuffer fetch
   * (GL_EXT_shader_framebuffer_fetch; Mesa's llvmpipe has it) and OpenGL
   * 4.3, and changes nothing else: the A-buffer's drawings, the classic
   * method and the intensity blend modes draw as before, and so does every
   * drawing on a context without it. It pays only where many pixels
   * saturate (reading each pixel costs a little): after a frame that
   * skipped fewer fragments than it drew triangles, the next 15 frames of
   * the same mesh, transfer function and size are drawn back to front, and
   * then one front to back again. The two orders composite the same
   * fragments in a different order, so their float images differ by
   * rounding (at most 2^-14 besides; now and then 1/255 on a pixel of the
   * window). GetLastFrontToBack says whether the last Render drew so. High opacity gains most; on the benchmark's
   * non-convex meshes few pixels saturate (README, "Early ray
   * termination").
   */
  vtkSetMacro(EarlyRayTermination, bool);
  vtkGetMacro(EarlyRayTermination, bool);
  vtkBooleanMacro(EarlyRayTermination, bool);
  bool GetLastFrontToBack() const { return this->LastFrontToBack; }

  /**
   * The input's bounds over its finite points: a NaN or infinite coordinate
   * (whose cells are not drawn) would make the renderer's ResetCamera fit
   * an infinite box and show nothing.
   */
  double* GetBounds() override;
  using Superclass::GetBounds;

  /**
   * Any vtkDataSet with point scalars (or cell scalars, CellScalarsToPoints):
   * cells that are not tetrahedra are split by vtkPTTetrahedralize, image
   * and structured data included; nullptr disconnects. (The base class
   * takes only unstructured grids and kept its old input otherwise; this
   * one signature also makes Python's SetInputData(None) unambiguous.) The
   * pipeline's input port takes any vtkDataSet too (SetInputConnection).
   */
  void SetInputData(vtkDataSet* input) override;

  /**
   * True when the last Render stopped early. After each batch of cells
   * (262,144 tetrahedra) the mapper reports progress (ProgressEvent, the
   * fraction of the cells drawn, 1 after the last batch; the pipeline's own
   * 0 and 1 for the input's update come first), and between two batches it
   * asks the render window's CheckAbortStatus (AbortRender, and its
   * AbortCheckEvent observers, which VTK calls at most 5 times a second)
   * and its own CheckAbort (AbortExecute, reset by every Render). An
   * aborted frame composites none of the volume and leaves the OpenGL state
   * as it found it.
   */
  bool GetLastRenderAborted() const { return this->LastRenderAborted; }

  /**
   * True when the last Render reported an error and composited none of the
   * volume: an input or property it cannot render, or OpenGL failing to
   * allocate or draw (GL_OUT_OF_MEMORY for an A-buffer, cell data or vertex
   * buffer larger than the driver can give, or any other OpenGL error set
   * during the frame; each is checked right after the call that can set it,
   * and reported once per frame as an ErrorEvent naming the OpenGL error,
   * what was being done and the size asked for). A failed frame leaves the
   * window as the rest of the scene drew it, GetLastVolumeImage() empty;
   * the next Render tries again (a smaller budget, image or mesh can make
   * it succeed). False for an aborted frame and for a frame with nothing to
   * draw.
   */
  bool GetLastRenderFailed() const { return this->LastRenderFailed; }

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkPTVolumeMapper();
  ~vtkPTVolumeMapper() override;

  int Method = CLASSIC;
  int IntegrationForm = EXPONENTIAL;
  int OpacityModel = OPACITY_MODEL_VTK;
  int VectorMode = COMPONENT;
  int VectorComponent = 0;
  bool CellScalarsToPoints = false;
  bool SynchronizeTiming = false;
  bool CaptureVolumeImage = false;
  bool ReuseUnchangedImages = true;
  bool EarlyRayTermination = true;
  bool LastFrontToBack = false;
  bool LastImageReused = false;
  int Ordering = ORDERING_AUTOMATIC;
  int LastOrderingUsed = ORDERING_MPVO;
  vtkIdType LastNumberOfCellsInCycles = 0;
  double AverageIPScalarRange[2] = { VTK_FLOAT_MIN, VTK_FLOAT_MAX };
  vtkTypeBool EmbeddedIsosurfaces = 0;
  int Shade = -1; // -1: the volume property's (SetShade)
  double ShadeAmbient = 0.0;
  double ShadeDiffuse = 0.7;
  double ShadeSpecular = 0.2;
  double ShadeSpecularPower = 10.0;
  int ShadeGradient = CELL_GRADIENT; // SetShadeGradient
  int ABufferMemoryBudget = 512;
  vtkIdType LastABufferFragments = 0;
  bool LastFrameFellBack = false;
  bool LastOrderVerified = false;
  vtkIdType LastNumberOfOrderViolations = 0;
  int LastABufferRegion[4] = { 0, 0, 0, 0 };
  vtkVisibilitySort* VisibilitySort = nullptr;
  vtkTypeBool AutoAdjustSampleDistances = 1;
  float ImageSampleDistance = 1.0f;
  float MinimumImageSampleDistance = 1.0f;
  float MaximumImageSampleDistance = 10.0f;
  float LastImageSampleDistance = 1.0f;
  int LastImageSize[2] = { 0, 0 };
  bool LastRenderInteractive = false;
  int GridBars = 0;
  double GridBarsColor[3] = { 1.0, 1.0, 1.0 };
  double GridBarsWidth = 0.005;

  double LastSortTime = 0;
  double LastDecomposeTime = 0;
  double LastDrawTime = 0;
  double LastRenderTime = 0;
  vtkIdType NumberOfTetrahedra = 0;
  vtkIdType NumberOfTrianglesDrawn = 0;
  vtkIdType NumberOfCellsBehindEye = 0;
  vtkIdType NumberOfTransparentCells = 0;
  vtkIdType NumberOfCellsOutsideView = 0;
  vtkIdType NumberOfDegenerateCells = 0;
  vtkIdType NumberOfNonFiniteCells = 0;
  vtkIdType NumberOfGhostCells = 0;
  vtkIdType NumberOfCellsCoveringNoPixel = 0;
  vtkIdType NumberOfSaturatedFragments = 0;
  bool LastRenderAborted = false;
  bool LastRenderFailed = false;

  // The stages of Render, in order; the passes they use are internal
  // (ptRenderTarget, ptClassicPass, ptExactPass, ptABuffer).
  /// The image sample distance of this frame (AutoAdjustSampleDistances).
  float ChooseImageSampleDistance(vtkRenderer* ren, vtkVolume* vol);
  bool UpdateMesh(vtkVolume* vol);
  bool UpdateColors(vtkVolume* vol);
  bool SortCells(vtkRenderer* ren, vtkVolume* vol, pt::FrameState& frame);
  void FinishSort(pt::FrameState& frame);
  bool DrawVolume(vtkRenderer* ren, pt::CellPass& pass, pt::FrameState& frame);
  bool DrawCells(vtkOpenGLRenderWindow* renWin, pt::CellPass& pass, pt::FrameState& frame);
  bool ContinueFrame(vtkOpenGLRenderWindow* renWin, vtkShaderProgram* program, double fraction);
  void SetCellCounts(const pt::CellCounts& counts);
  int FillInputPortInformation(int port, vtkInformation* info) override;
  vtkOpenGLRenderWindow* UseWindowOf(vtkRenderer* ren);
  /// The grid bars (SetGridBars) into the window's colour and depth, before the volume.
  void DrawGridBars(vtkRenderer* ren, vtkVolume* vol);
  /// The frame's isosurfaces (SetIsosurfaceOpacity): the property's, styled.
  void MakeIsosurfaces(vtkVolume* vol, pt::FrameState& frame);
  /**
   * The intensity blend modes' frame, after the mesh and the colours are up
   * to date: no sort, the exact method's primitives reduced by
   * pt::IntensityPass and resolved by pt::IntensityResolve into the float
   * buffer, which is then composited as usual (at the frame's image sample
   * distance, as a composite frame). False when nothing could be drawn.
   */
  bool RenderIntensity(vtkRenderer* ren, vtkVolume* vol, pt::FrameState& frame);
  bool DrawIntensity(vtkRenderer* ren, pt::FrameState& frame);
  /**
   * An error in the input or the volume property, through vtkErrorMacro
   * once per cause: the same message again only once the input, the
   * property or the mapper changed (ParaView and interactors render many
   * times a second). A frame that renders forgets the last one.
   */
  void InputError(const std::string& message, vtkVolume* vol);

private:
  vtkPTVolumeMapper(const vtkPTVolumeMapper&) = delete;
  void operator=(const vtkPTVolumeMapper&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
