/**
 * @file ptIntensityResolve.h
 * @brief The intensity blend modes' resolve: the reduced scalar of every
 * pixel (pt::IntensityPass) through the transfer function into the float
 * render target, as VTK's GPU ray cast mapper finishes its MIP rays.
 *
 * One full-screen triangle (glsl/ptIntensityResolveFS.glsl) into the bound
 * float render target: maximum / minimum, colour c(s) a(s) and alpha a(s)
 * of the extreme scalar s, with the scalar opacity a as it is (VTK corrects
 * opacity for the sample distance only when compositing); average, grey
 * (v, v, v, 1). Pixels no cell covered stay empty. The transfer function's
 * nodes (colour and opacity, piecewise linear between them) live in two
 * texture buffers, rebuilt when the property or the scalar mapping change.
 * Internal to the mapper.
 */
#ifndef ptIntensityResolve_h
#define ptIntensityResolve_h

#include "vtkNew.h"
#include "vtkType.h"

class vtkObject;
class vtkOpenGLBufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkTextureObject;
class vtkWindow;

namespace pt
{
struct MeshCache;

class IntensityResolve
{
public:
  IntensityResolve();
  ~IntensityResolve();

  /**
   * Draws the resolve of `intensity` for blend (pt::IntensityBlend) into
   * the bound target (viewport and clear are the caller's), blending off.
   * The GPU's scalars are (s - origin) * scale. False, with an error on
   * owner, when the shader does not build.
   */
  bool Draw(vtkOpenGLRenderWindow* renWin, const MeshCache& mesh, vtkTextureObject* intensity,
    int blend, double origin, double scale, vtkObject* owner);

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  // False, with an error on owner, when OpenGL could not take the buffers (ptGLError.h).
  bool Upload(vtkOpenGLRenderWindow* renWin, const MeshCache& mesh, double origin, double scale,
    vtkObject* owner);

  vtkMTimeType BuiltFrom = 0;
  double Mapping[2] = { 0.0, 0.0 };
  int Count = 0;
  vtkNew<vtkOpenGLBufferObject> ScalarBuffer;
  vtkNew<vtkTextureObject> ScalarTexture;
  vtkNew<vtkOpenGLBufferObject> ValueBuffer;
  vtkNew<vtkTextureObject> ValueTexture;
  vtkNew<vtkOpenGLVertexArrayObject> FullScreenVAO;
};

} // namespace pt

#endif
