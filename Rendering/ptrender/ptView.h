/**
 * @file ptView.h
 * @brief What ptrender renders the mesh with: the scene files read, the
 * transfer function and camera chosen (the files, the built-in scene's, or
 * the defaults), the mapper set to the chosen scalars, and the offscreen
 * window with its background.
 *
 * The reference (--method reference) uses the same View: its property,
 * background, grid and camera, and the renderer to reset the camera's
 * clipping range exactly as for the mapper.
 */
#ifndef ptView_h
#define ptView_h

#include "ptScene.h" // For TransferFunctionFile, Camera

#include "vtkNew.h"
#include "vtkSmartPointer.h"

class vtkCamera;
class vtkImageData;
class vtkPTVolumeMapper;
class vtkRenderWindow;
class vtkRenderer;
class vtkVolume;
class vtkVolumeProperty;

namespace ptrender
{
class Diagnostics;
struct Mesh;
struct Options;

/// tf.json and camera.json as given; read before any work, so that a bad file fails at once.
struct SceneFiles
{
  TransferFunctionFile TF;
  ptrender::Camera Camera;
};
/// Reads --tf and --camera (either may be absent). Throws Error(2, ...).
SceneFiles ReadSceneFiles(const Options& options);

class View
{
public:
  /// Sets everything up for `mesh` (tetrahedralized); VTK errors go to `diagnostics`.
  View(const Options& options, const SceneFiles& files, const Mesh& mesh,
    Diagnostics& diagnostics);
  ~View();
  View(const View&) = delete;
  View& operator=(const View&) = delete;

  /// --save-tf, --save-camera: the transfer function and camera used. Throws Error(2, ...).
  void Save(const Options& options) const;

  TransferFunctionFile TF; ///< as used: the background, the opacity model (--opacity-model applied)
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkPTVolumeMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkSmartPointer<vtkImageData> Grid; ///< --background-grid: the background pixel by pixel, else null
  vtkCamera* Camera = nullptr;        ///< the renderer's
  /// Reset the clipping range to the data for every frame: not for the
  /// built-in camera nor for a camera.json with clipping_range.
  bool ResetClipping = true;
};

} // namespace ptrender

#endif
