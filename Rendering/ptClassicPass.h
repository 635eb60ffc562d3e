/**
 * @file ptClassicPass.h
 * @brief The CLASSIC method's drawing (the 1990 paper, sections 2.2 to 2.6):
 * every tetrahedron classified, split into one to four triangles around its
 * thick point, integrated at the thick vertex, Gouraud shaded.
 *
 * ProjectPoints takes every point to view coordinates (section 2.3);
 * MakeBatch decomposes a batch of cells (ptTetraClassification,
 * ptThickPoint, ptRayIntegration) into a vertex and an index buffer whose
 * triangles are in visibility order; DrawBatch uploads and draws them with
 * glsl/ptTrianglesVS.glsl and ptTrianglesFS.glsl, depth tested against the
 * opaque scene. While an order check is begun (ptOrderCheck.h) each vertex
 * also carries the cell's front and back depth there (a second buffer, only
 * in checked drawings). Internal to the mapper.
 *
 * The vertex buffer: unshaded, a cell's four corners are the same for every
 * cell that shares the point (its NDC position, its colour, opacity 0), so
 * they are made once a frame, per point (ProjectPoints), at the start of
 * the buffer, and a cell adds only its thick vertex (28 bytes, and 48 bytes
 * of indices at most); shaded, each cell lights its own corners and owns
 * five vertices (140 bytes). The same floats reach the rasterizer either
 * way. The buffers keep their size from batch to batch (sub-data uploads):
 * the driver neither reallocates nor copies them twice.
 */
#ifndef ptClassicPass_h
#define ptClassicPass_h

#include "ptCellPass.h"
#include "ptRayIntegration.h"

#include "vtkNew.h"

#include <cstdint>
#include <vector>

class vtkOpenGLBufferObject;
class vtkOpenGLVertexArrayObject;

namespace pt
{
struct ShadingModel;

class ClassicPass : public CellPass
{
public:
  ClassicPass();
  ~ClassicPass() override;

  /// Section 2.5: the opacity at the thick vertex, exponential or linear.
  void SetIntegrationForm(IntegrationForm form) { this->Form = form; }

  void ProjectPoints(const MeshCache& mesh, const FrameState& frame) override;
  vtkShaderProgram* Begin(vtkOpenGLRenderWindow* renWin, const MeshCache& mesh,
    const FrameState& frame, vtkTextureObject* sceneDepth, const ABuffer* abuffer,
    vtkObject* owner) override;
  bool MakeBatch(const MeshCache& mesh, FrameState& frame, vtkIdType first, vtkIdType last) override;
  bool DrawBatch(vtkShaderProgram* program, const ABuffer* abuffer, vtkObject* owner) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

private:
  IntegrationForm Form = IntegrationForm::Exponential;
  double LinearDepth(const double world[3]) const;
  void CellRay(const double world[4][3], double ray[3]) const;
  void CellLighting(const double world[4][3], const double scalar[4], const ShadingModel& shading,
    double scale[3], double offset[3]) const;
  // The smoothed gradient (ShadingModel::SmoothedGradient, ptPointGradients.h):
  // per point, once per mesh, scalars and model matrix (the world points' stamp).
  std::vector<double> PointGradients;
  vtkMTimeType PointGradientsFor = 0;
  /// Section 4: the frame's isosurfaces as marching-tetrahedra polygons in
  /// the cells' slots (ptClassicPass.cxx).
  bool CountIsosurfaces(const MeshCache& mesh, FrameState& frame, vtkIdType first, vtkIdType last);
  std::uint32_t EmitIsosurfaces(const FrameState& frame, const double world[4][3],
    const double scalar[4], std::size_t local, std::size_t cellVertices,
    std::uint32_t firstCellVertex, std::uint32_t* idx);
  float ScreenLinear(double depth) const;

  // Per frame, per point (ProjectPoints): all that a cell reads of its
  // points, in one 64-byte record, one cache line (the cells come in
  // visibility order, their points at random in memory).
  struct alignas(64) ProjectedPoint
  {
    double NDC[3];         // view coordinates
    double World[3];       // the mesh's
    double Scalar;         // the mesh's
    float Depth;           // linear depth, for the order check
    unsigned char InFront; // in front of the eye plane
    unsigned char Outcode; // frustum planes it lies outside of
  };
  std::vector<ProjectedPoint> Points;
  // Unshaded: every point's vertex (NDC, colour, opacity 0), which the
  // cells' corners index, and its front and back depth when checking.
  std::vector<float> PointVertices;
  std::vector<float> PointFrontBack;
  bool SharedCorners = false; // the cells' corners are PointVertices
  vtkIdType NumberOfPoints = 0;
  bool PointsUploaded = false;          // PointVertices in VBO this frame
  bool PointFrontBackUploaded = false;  // PointFrontBack in DepthVBO this frame
  double CameraPosition[3] = { 0, 0, 0 };
  double ViewDirection[3] = { 0, 0, -1 };
  bool Parallel = false;
  bool Checking = false; // this drawing checks the order (ptOrderCheck.h)
  // One batch of triangles (CellsPerBatch cells), made a chunk of cells at
  // a time in parallel: chunk c's triangles are the first
  // ChunkIndices[c] entries of Indices from ChunkIndexStart[c] on
  // (c * CellsPerChunk * 12, plus room for the isosurfaces' triangles of
  // the slots before it).
  std::vector<float> Vertices;  // the cells' own vertices, then the isosurfaces'
  std::vector<std::uint32_t> Indices;
  std::vector<std::uint32_t> ChunkIndices;
  std::vector<std::size_t> ChunkIndexStart;
  // Isosurfaces: prefix sums over the batch's slots of their polygons'
  // vertices and triangles (CountIsosurfaces).
  std::vector<std::uint32_t> IsoVertexStart;
  std::vector<std::uint32_t> IsoTriangleStart;
  std::size_t IndexCount = 0;   // over the chunks
  std::vector<float> FrontBack; // checking: front and back depth per cell vertex
  std::size_t VBOCapacity = 0, IBOCapacity = 0, DepthCapacity = 0; // bytes

  vtkNew<vtkOpenGLBufferObject> VBO;
  vtkNew<vtkOpenGLBufferObject> IBO;
  vtkNew<vtkOpenGLBufferObject> DepthVBO;
  vtkNew<vtkOpenGLVertexArrayObject> VAO;
  vtkShaderProgram* AttributesBoundFor = nullptr;
};

} // namespace pt

#endif
