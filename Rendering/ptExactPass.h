/**
 * @file ptExactPass.h
 * @brief The EXACT method's drawing: every fragment of a cell's projection
 * integrates its own pixel ray through that cell (glsl/ptExactFS.glsl).
 *
 * Once per mesh and model matrix the cells' planes and scalar gradients
 * (ptTetraGeometry) go to a texture buffer, once per transfer function its
 * control points (pt::TransferFunction::LinearPieceBreaks); ProjectPoints
 * takes the points to clip coordinates and pixels once a frame; MakeBatch
 * selects, for a batch of cells, the primitives that give each covered
 * pixel exactly one fragment (a covering polygon, ptCoveringPolygon, or
 * the back faces) and packs them as clip position and cell index;
 * DrawBatch draws them. Internal to the mapper.
 */
#ifndef ptExactPass_h
#define ptExactPass_h

#include "ptCellPass.h"
#include "ptShading.h"

#include "vtkNew.h"

#include <cstddef>
#include <vector>

class vtkOpenGLBufferObject;
class vtkOpenGLVertexArrayObject;

namespace pt
{

class ExactPass : public CellPass
{
public:
  ExactPass();
  ~ExactPass() override;

  /// The opacity model the shader integrates with: tau = a / d (true) or VTK's.
  void SetLinearTau(bool linearTau) { this->LinearTau = linearTau; }

  /**
   * The fragment shader Begin readies for the primitives: nullptr (default)
   * for the exact method's (glsl/ptExactFS.glsl); the intensity blend modes
   * (ptIntensityPass) draw the same primitives with their own. Its
   * //PT::CellRay::Dec becomes glsl/ptCellRayFS.glsl, the pixel ray's
   * segment through the fragment's cell.
   */
  void SetFragmentShader(const char* source) { this->FragmentShader = source; }
  /// The GPU's scalars are (s - origin) * scale; set by Begin.
  double GetScalarOrigin() const { return this->ScalarOrigin; }
  double GetScalarScale() const { return this->ScalarScale; }

  void ProjectPoints(const MeshCache& mesh, const FrameState& frame) override;
  vtkShaderProgram* Begin(vtkOpenGLRenderWindow* renWin, const MeshCache& mesh,
    const FrameState& frame, vtkTextureObject* sceneDepth, const ABuffer* abuffer,
    vtkObject* owner) override;
  bool MakeBatch(const MeshCache& mesh, FrameState& frame, vtkIdType first, vtkIdType last) override;
  bool DrawBatch(vtkShaderProgram* program, const ABuffer* abuffer, vtkObject* owner) override;
  void End() override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

private:
  // False, with an error on owner, when OpenGL could not take the buffers (ptGLError.h).
  // smoothed: 3 texels more a cell, the smoothed gradient (ptPointGradients.h).
  bool UploadCells(vtkOpenGLRenderWindow* renWin, const MeshCache& mesh, vtkObject* owner,
    bool interiorFaces, bool smoothed);
  bool UploadTransferFunction(
    vtkOpenGLRenderWindow* renWin, const MeshCache& mesh, vtkObject* owner);
  void SetCameraUniforms(vtkShaderProgram* program, const FrameState& frame);
  void SetShadingUniforms(vtkShaderProgram* program, const ShadingModel& shading);
  void SetIsosurfaceUniforms(vtkShaderProgram* program, const FrameState& frame, int count);
  /// The isosurfaces one program takes (uniform arrays); more are not drawn, with a warning.
  static constexpr std::size_t MaxIsosurfaces = 64;
  bool WarnedIsosurfaces = false;
  // Per cell, bit k: face k is shared with another cell (isosurfaces only).
  std::vector<unsigned char> InteriorFaces;
  vtkMTimeType InteriorFacesFor = 0; // the mesh they were found for

  bool LinearTau = false;
  const char* FragmentShader = nullptr;
  bool DepthClampWasOn = false; // GL_DEPTH_CLAMP before Begin, restored by End

  // Once per mesh and model matrix, and per transfer function.
  double Center[3] = { 0, 0, 0 };          // origin of the GPU's coordinates
  double ScalarOrigin = 0.0;               // the GPU's scalars: (s - origin) * scale,
  double ScalarScale = 1.0;                //   the mesh's range mapped to [-1, 1]
  double ScalarRange[2] = { 0.0, 0.0 };
  vtkMTimeType GeometryBuiltFrom = 0;      // world points' stamp
  bool Uploaded = false;
  bool UploadedSmoothed = false; // the cells carry the smoothed gradient's 3 texels
  vtkMTimeType RefusedMesh = 0; // the mesh refused as too large (its error said once)
  // Every cell's 6 texels (ptTetraGeometry about the centroid, centroid;
  // 9 with the smoothed gradient's affine map about the centroid) in
  // up to MaxCellChunks texture buffers of CellsPerChunk cells each, so that
  // a mesh past one buffer's limit (2^27 texels on llvmpipe: 22.4 million
  // cells) still renders; the shader picks the chunk (CellTexel).
  static constexpr int MaxCellChunks = 4;
  vtkIdType CellsPerChunk = 0;
  int NumberOfChunks = 0;
  vtkMTimeType TransferBuiltFrom = 0;
  std::vector<float> TransferScalars;      // union of control points
  std::vector<float> TransferValues;       // r, g, b, opacity at each
  // Per frame, per point (ProjectPoints).
  std::vector<double> Clip;                // clip coordinates
  std::vector<double> Pixel;               // window position
  std::vector<unsigned char> Coverable;    // usable in a covering polygon
  std::vector<unsigned char> Outcode;      // frustum planes it lies outside of
  // Per batch: each chunk of the batch's slots made into its own buffer in
  // parallel (clip position and cell per vertex), the chunks concatenated
  // in order as DrawBatch uploads them.
  std::vector<std::vector<float>> ChunkVertices;
  std::size_t BatchChunks = 0;   // of the last batch
  std::size_t BatchVertices = 0; // of the last batch, over its chunks

  vtkTextureObject* SceneDepth = nullptr; // between Begin and End
  vtkNew<vtkOpenGLVertexArrayObject> VAO;
  vtkShaderProgram* AttributesBoundFor = nullptr;
  vtkNew<vtkOpenGLBufferObject> VertexBuffer;
  vtkNew<vtkOpenGLBufferObject> CellDataBuffer[MaxCellChunks];
  vtkNew<vtkTextureObject> CellDataTexture[MaxCellChunks];
  vtkNew<vtkOpenGLBufferObject> TransferScalarBuffer;
  vtkNew<vtkTextureObject> TransferScalarTexture;
  vtkNew<vtkOpenGLBufferObject> TransferValueBuffer;
  vtkNew<vtkTextureObject> TransferValueTexture;
};

} // namespace pt

#endif
