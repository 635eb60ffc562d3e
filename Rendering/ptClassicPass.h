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
 * also carries the cell's front and back depth there (a second buffer, 40
 * bytes a cell, only in checked drawings). Internal to the mapper.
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
  /// Section 4: the frame's isosurfaces as marching-tetrahedra polygons in the cells' slots.
  void AddIsosurfaces(const MeshCache& mesh, FrameState& frame, vtkIdType first, vtkIdType last);
  float ScreenLinear(double depth) const;

  // Per frame, per point (ProjectPoints).
  std::vector<double> NDC;            // view coordinates
  std::vector<unsigned char> InFront; // in front of the eye plane
  std::vector<unsigned char> Outcode; // frustum planes it lies outside of
  std::vector<float> Depth;           // linear depth, for the order check
  double CameraPosition[3] = { 0, 0, 0 };
  double ViewDirection[3] = { 0, 0, -1 };
  bool Parallel = false;
  bool Checking = false; // this drawing checks the order (ptOrderCheck.h)
  // One batch of triangles (CellsPerBatch cells).
  std::vector<float> Vertices;
  std::vector<std::uint32_t> Indices;
  std::vector<float> FrontBack; // checking: front and back depth per vertex

  vtkNew<vtkOpenGLBufferObject> VBO;
  vtkNew<vtkOpenGLBufferObject> IBO;
  vtkNew<vtkOpenGLBufferObject> DepthVBO;
  vtkNew<vtkOpenGLVertexArrayObject> VAO;
  vtkShaderProgram* AttributesBoundFor = nullptr;
};

} // namespace pt

#endif
