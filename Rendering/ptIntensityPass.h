/**
 * @file ptIntensityPass.h
 * @brief The intensity blend modes' cell pass: maximum, minimum and average
 * intensity projection, exactly and without a visibility order.
 *
 * Along a pixel's segment through a linear tetrahedron the scalar is
 * linear, so the segment's maximum and minimum are at its ends and the
 * integral of any piecewise-linear function of it has a closed form. The
 * pass draws the exact method's primitives (pt::ExactPass: its covering
 * polygons, its cell texture buffers, its camera) with its own fragment
 * shader (glsl/ptIntensityFS.glsl) into a float target of its own, under
 * GL_MAX blending (maximum; minimum as the maximum of -s) or additive
 * blending (average: the integral of a(s) n(s) and the length, over the
 * part of the segment whose scalar lies in the average range). The cells
 * may come in any order. pt::IntensityResolve then turns the target into
 * the volume's colour. Internal to the mapper.
 */
#ifndef ptIntensityPass_h
#define ptIntensityPass_h

#include "ptCellPass.h"

#include "vtkNew.h"

#include <vector>

class vtkOpenGLBufferObject;
class vtkOpenGLFramebufferObject;

namespace pt
{
class ExactPass;

/// The blend modes, with vtkVolumeMapper's values (its caller's scope keeps
/// the blending state: Begin changes the blend function and enables it).
enum IntensityBlend
{
  MaximumIntensity = 1,
  MinimumIntensity = 2,
  AverageIntensity = 3
};

class IntensityPass : public CellPass
{
public:
  /// Draws exact's primitives; exact must outlive this pass.
  explicit IntensityPass(ExactPass& exact);
  ~IntensityPass() override;

  /// MaximumIntensity, MinimumIntensity or AverageIntensity.
  void SetBlend(int blend) { this->Blend = blend; }
  int GetBlend() const { return this->Blend; }
  /// Average: the scalars (data units) that count.
  void SetAverageRange(double lo, double hi)
  {
    this->AverageRange[0] = lo;
    this->AverageRange[1] = hi;
  }

  void ProjectPoints(const MeshCache& mesh, const FrameState& frame) override;
  /// Binds the pass's own float target (the framebuffer bindings pushed, End pops them), cleared.
  vtkShaderProgram* Begin(vtkOpenGLRenderWindow* renWin, const MeshCache& mesh,
    const FrameState& frame, vtkTextureObject* sceneDepth, const ABuffer* abuffer,
    vtkObject* owner) override;
  bool MakeBatch(const MeshCache& mesh, FrameState& frame, vtkIdType first, vtkIdType last) override;
  bool DrawBatch(vtkShaderProgram* program, const ABuffer* abuffer, vtkObject* owner) override;
  void End() override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

  /// The reduced target (r: the value, g: coverage or length), after a drawing.
  vtkTextureObject* GetIntensity();

  /**
   * The scalars' normalization for the average, n(s) = (s - lo) / (hi - lo)
   * over the mesh's finite scalars, as VTK normalizes a volume's scalars
   * over the array's range: lo and hi (equal for a constant field).
   */
  static void FiniteRange(const std::vector<double>& scalars, double range[2]);

private:
  void RestoreState();
  // False, with an error on owner, when OpenGL could not take the buffers (ptGLError.h).
  bool UploadOpacity(vtkOpenGLRenderWindow* renWin, const MeshCache& mesh, vtkObject* owner);

  ExactPass& Exact;
  int Blend = MaximumIntensity;
  double AverageRange[2] = { -1e300, 1e300 };
  vtkOpenGLRenderWindow* Context = nullptr; // between Begin and End
  bool Bound = false;

  vtkNew<vtkOpenGLFramebufferObject> Framebuffer;
  int Size[2] = { 0, 0 };
  // The opacity's nodes (mapped scalars) and their opacities, clamped to [0, 1].
  vtkMTimeType OpacityBuiltFrom = 0;
  double OpacityMapping[2] = { 0.0, 0.0 }; // the scalar mapping they were built for
  int OpacityCount = 0;
  vtkNew<vtkOpenGLBufferObject> OpacityScalarBuffer;
  vtkNew<vtkTextureObject> OpacityScalarTexture;
  vtkNew<vtkOpenGLBufferObject> OpacityValueBuffer;
  vtkNew<vtkTextureObject> OpacityValueTexture;
  vtkMTimeType RangeBuiltFrom = 0;
  double Range[2] = { 0.0, 0.0 }; // FiniteRange of the mesh
};

} // namespace pt

#endif
