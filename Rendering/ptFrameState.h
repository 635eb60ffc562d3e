/**
 * @file ptFrameState.h
 * @brief What one vtkPTVolumeMapper::Render knows about its frame, computed once.
 *
 * The camera's view transform (section 2.3), the renderer's tiled viewport
 * and the pixel grid the volume is drawn on (the viewport's own, or a
 * coarser one during interaction: ReduceImage), the visibility order and whether it is drawn through the A-buffer, and
 * the counts of the cells the passes skip or draw. The mapper makes one at
 * the start of a frame and hands it to each stage (see ptCellPass.h), which
 * reads the view and adds to the counts instead of asking the renderer
 * again. Internal to the mapper: not installed, not wrapped.
 */
#ifndef ptFrameState_h
#define ptFrameState_h

#include "ptIsosurfaces.h"
#include "ptShading.h"
#include "ptViewTransform.h"

#include "vtkType.h" // For vtkIdType

#include <functional>

class vtkCamera;
class vtkRenderer;

namespace pt
{

/// The counts of the frame's cells, as GetNumberOf... report them.
struct CellCounts
{
  vtkIdType TrianglesDrawn = 0;
  vtkIdType BehindEye = 0;
  vtkIdType Transparent = 0;
  vtkIdType OutsideView = 0;
  vtkIdType Degenerate = 0;
  /// In front of the near plane, but their projected bounding box holds no
  /// pixel centre (ptPixelCentres.h): they cannot change the image.
  vtkIdType NoPixelCentre = 0;
};

struct FrameState
{
  /// Section 2.3: the renderer's camera and viewport for this frame.
  explicit FrameState(vtkRenderer* ren);

  vtkCamera* Camera = nullptr;
  /// World -> clip with the eye as a point (perspective) or the direction
  /// towards the viewer (parallel): what classification tests faces against.
  ViewTransform View;
  /// The pixel grid the cells are drawn on, the float buffer's size: the
  /// viewport's (ViewportSize) unless ReduceImage made it coarser.
  int Size[2] = { 0, 0 };
  int ViewportSize[2] = { 0, 0 }; // the renderer's tiled size, in pixels
  int Origin[2] = { 0, 0 };       // its lower left corner in the window
  /// Viewport pixels per drawn pixel along each axis (1: the full image).
  double ImageSampleDistance = 1.0;

  /**
   * Draws the frame on a grid `distance` times coarser than the viewport:
   * Size = ceil(ViewportSize / distance), at least 1, and no larger than
   * the viewport. The projection is unchanged (View, made for the
   * viewport's aspect): the same picture, fewer pixels, which the
   * composite scales up to the viewport. A distance of 1 or less keeps
   * the viewport's own grid.
   */
  void ReduceImage(double distance);

  /// The visibility order: back to front, NumberOfCells slots.
  const vtkIdType* Order = nullptr;
  /// While the sort still places cells (vtkPTMPVOSort::BeginTraversal):
  /// returns once the first n slots of Order are final. Empty when Order is
  /// complete. Called through AwaitOrder.
  std::function<void(vtkIdType n)> WaitForOrder;
  /// Returns once the first n slots of Order are final (at once when Order
  /// is complete), the time waited added to SortWaitTime (the sort stage).
  /// CellPass::Draw calls it before each batch.
  void AwaitOrder(vtkIdType n);
  double SortWaitTime = 0;
  vtkIdType NumberOfCells = 0;
  /// Every fragment goes to the A-buffer, no cell order needed (the sort's
  /// order is then only the fallback's).
  bool OrderIndependent = false;

  /// Opaque geometry may end the volume's rays: the renderer draws opaque
  /// props besides the volume, keeps an earlier layer's depth, or the
  /// mapper draws grid bars. When false, the exact method's fragments do
  /// not read the scene's depth (every ray runs to the far plane).
  bool OpaqueScene = true;

  /// Shading (vtkVolumeProperty::GetShade) with the renderer's lights, in
  /// world coordinates (ptShading.h); off unless the mapper sets it.
  ShadingModel Shading;
  /// Embedded isosurfaces (ptIsosurfaces.h), sorted by value, only those
  /// the mesh's scalar range can cross; none unless the mapper sets them.
  std::vector<Isosurface> Isosurfaces;

  /// Counts of the last drawing of the cells (each drawing starts again).
  CellCounts Counts;
  /// Seconds spent making batches, over all drawings (the decompose stage).
  double BatchTime = 0.0;
};

} // namespace pt

#endif
