#include "ptClassicPass.h"

#include "ptABuffer.h"
#include "ptFrameState.h"
#include "ptGLError.h"
#include "ptMarchingTetrahedron.h"
#include "ptMeshCache.h"
#include "ptOrderCheck.h"
#include "ptPixelCentres.h"
#include "ptShading.h"
#include "ptTetraClassification.h"
#include "ptThickPoint.h"

#include "vtkCamera.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkSMPTools.h"
#include "vtkShaderProgram.h"
#include "vtk_glew.h"

// Shaders, embedded at build time from glsl/.
#include "ptTrianglesFS.h"
#include "ptTrianglesVS.h"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace pt
{
namespace
{
// One vertex of the triangle buffer: NDC position, colour, opacity.
constexpr int FloatsPerVertex = 7;
// Each tetrahedron owns 5 vertices (its 4 corners and the thick vertex) and
// 4 triangle slots; unused slots are collapsed onto one vertex.
constexpr int VerticesPerTetrahedron = 5;
constexpr int IndicesPerTetrahedron = 12;
// Checked frames only (ptOrderCheck.h): per vertex the cell's front and back
// depth, 2 floats, 40 bytes a cell more.
constexpr int DepthFloatsPerVertex = 2;
}

ClassicPass::ClassicPass() = default;
ClassicPass::~ClassicPass() = default;

//------------------------------------------------------------------------------
// Section 2.3 for every point, once per frame: view coordinates, in front of
// the eye or not, frustum outcode. The cells are decomposed afterwards, a
// batch at a time, as they are drawn (MakeBatch).
void ClassicPass::ProjectPoints(const MeshCache& mesh, const FrameState& frame)
{
  const vtkIdType numPoints = mesh.GetNumberOfPoints();
  const ViewTransform& view = frame.View;
  const double* eye = view.GetEye();

  this->NDC.resize(3 * static_cast<std::size_t>(numPoints));
  this->InFront.resize(static_cast<std::size_t>(numPoints));
  this->Outcode.resize(static_cast<std::size_t>(numPoints));
  this->Depth.resize(static_cast<std::size_t>(numPoints));
  const bool parallel = eye[3] == 0.0;
  // Linear depth: the distance along the view direction from the camera.
  frame.Camera->GetPosition(this->CameraPosition);
  frame.Camera->GetDirectionOfProjection(this->ViewDirection);
  this->Parallel = parallel;
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      const double w = view.Project(&mesh.World[3 * i], &this->NDC[3 * i]);
      this->InFront[i] = parallel || w > 0.0;
      this->Outcode[i] = view.Outcode(&mesh.World[3 * i]);
      this->Depth[i] = static_cast<float>(this->LinearDepth(&mesh.World[3 * i]));
    }
  });
}

//------------------------------------------------------------------------------
// Section 2.6 for the classic method: the triangles carry colour and opacity
// per vertex, Gouraud shaded; the hardware depth test against the opaque
// scene's depth (section 4) keeps what lies behind opaque surfaces out.
vtkShaderProgram* ClassicPass::Begin(vtkOpenGLRenderWindow* renWin, const MeshCache&,
  const FrameState&, vtkTextureObject*, const ABuffer* abuffer, vtkObject* owner)
{
  vtkOpenGLState* ostate = renWin->GetState();
  // Depth tested against the opaque geometry, never written: the triangles
  // are transparent and overlap.
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_LEQUAL);
  vtkShaderProgram* program =
    ABuffer::ReadyProgram(renWin, ptTrianglesVS, ptTrianglesFS, abuffer != nullptr);
  if (!program)
  {
    vtkErrorWithObjectMacro(owner, "Could not compile the projected-tetrahedra shaders.");
    return nullptr;
  }
  // The order check reads the cells' front and back depths.
  this->Checking = !abuffer && OrderCheck::GetActive() && program->IsAttributeUsed("frontBack");
  if (this->Checking)
  {
    program->SetUniformi("parallelProjection", this->Parallel ? 1 : 0);
  }
  return program;
}

//------------------------------------------------------------------------------
// Sections 2.2 to 2.5 for the cells in slots [first, last) of the visibility
// order: classify, decompose around the thick point, integrate at the thick
// vertex. Slot i of the batch's buffers belongs to the (first + i)-th cell
// of the order, so drawing the buffers in sequence composites back to
// front. Adds to the frame's counters.
bool ClassicPass::MakeBatch(const MeshCache& mesh, FrameState& frame, vtkIdType first, vtkIdType last)
{
  const ViewTransform& view = frame.View;
  const double* eye = view.GetEye();
  const std::size_t batch = static_cast<std::size_t>(last - first);
  this->Vertices.resize(batch * VerticesPerTetrahedron * FloatsPerVertex);
  this->Indices.resize(batch * IndicesPerTetrahedron);
  const bool checking = this->Checking;
  this->FrontBack.resize(checking ? batch * VerticesPerTetrahedron * DepthFloatsPerVertex : 0);

  std::atomic<vtkIdType> triangles(0), behindEye(0), degenerate(0), transparent(0), outside(0),
    noPixel(0);
  const int width = frame.Size[0], height = frame.Size[1];
  const IntegrationForm form = this->Form;
  const vtkIdType* order = frame.Order;
  const TransferFunction& tf = mesh.Transfer;
  const ShadingModel& shading = frame.Shading;
  const bool shaded = shading.Enabled;

  vtkSMPTools::For(first, last, [&](vtkIdType begin, vtkIdType end) {
    vtkIdType localTriangles = 0, localBehind = 0, localDegenerate = 0, localTransparent = 0,
              localOutside = 0, localNoPixel = 0;
    double world[4][3], ndc[4][3], scalar[4];
    for (vtkIdType slot = begin; slot < end; ++slot)
    {
#if defined(__GNUC__)
      // The cells come in visibility order, their points at random in
      // memory: fetch those of a cell a few slots ahead.
      if (slot + 16 < end)
      {
        __builtin_prefetch(&mesh.TetPoints[4 * order[slot + 16]]);
      }
#endif
      const vtkIdType cell = order[slot];
      const vtkIdType* pts = &mesh.TetPoints[4 * cell];
      const std::size_t local = static_cast<std::size_t>(slot - first);
      float* vert = &this->Vertices[local * VerticesPerTetrahedron * FloatsPerVertex];
      std::uint32_t* idx = &this->Indices[local * IndicesPerTetrahedron];
      const std::uint32_t base = static_cast<std::uint32_t>(local * VerticesPerTetrahedron);

      bool inFront = true, beforeNear = true;
      double pixels[4][2];
      for (int v = 0; v < 4; ++v)
      {
        const vtkIdType p = pts[v];
        inFront = inFront && this->InFront[p];
        beforeNear = beforeNear && this->NDC[3 * p + 2] >= -1.0;
        for (int k = 0; k < 3; ++k)
        {
          world[v][k] = mesh.World[3 * p + k];
          ndc[v][k] = this->NDC[3 * p + k];
        }
        scalar[v] = mesh.Scalars[p];
        pixels[v][0] = 0.5 * (ndc[v][0] + 1.0) * width;
        pixels[v][1] = 0.5 * (ndc[v][1] + 1.0) * height;
      }

      ProjectedTetrahedron projected;
      bool drawn = false;
      if (!mesh.CellVisible[cell])
      {
        ++localTransparent;
      }
      else if (this->Outcode[pts[0]] & this->Outcode[pts[1]] & this->Outcode[pts[2]] &
        this->Outcode[pts[3]])
      {
        ++localOutside;
      }
      else if (!inFront)
      {
        ++localBehind;
      }
      else if (beforeNear && !BoxCoversPixelCentre(pixels, 4, width, height))
      {
        // Its triangles lie within its projected hull, which lights no
        // pixel (a cell across the near plane is clipped, not culled).
        ++localNoPixel;
      }
      else
      {
        // Section 2.2. A near-degenerate case the tolerance cannot place in
        // one of the five classes is classified again with exact signs.
        TetraClassification cls = ClassifyTetrahedron(world, eye);
        if (cls.Class == TetraClass::Degenerate && cls.NumberOfPlus + cls.NumberOfMinus > 0)
        {
          cls = ClassifyTetrahedron(world, eye, 0.0);
        }
        if (!DecomposeTetrahedron(cls, world, ndc, scalar, view, projected))
        {
          ++localDegenerate;
        }
        else
        {
          drawn = true;
        }
      }

      // Shading: one lighting for the whole cell (its constant gradient,
      // the ray from the eye to its centroid), the colour's affine map
      // applied to every vertex's colour (ptShading.h).
      double shadeScale[3] = { 1.0, 1.0, 1.0 }, shadeOffset[3] = { 0.0, 0.0, 0.0 };
      if (shaded && drawn)
      {
        this->CellLighting(world, scalar, shading, shadeScale, shadeOffset);
      }
      auto lit = [&](int k, double c) {
        return static_cast<float>(shadeScale[k] * c + shadeOffset[k]);
      };

      // The four corners: on the outline, zero thickness, opacity 0, the
      // colour of their own scalar (section 2.6).
      for (int v = 0; v < 4; ++v)
      {
        const vtkIdType p = pts[v];
        float* out = vert + v * FloatsPerVertex;
        out[0] = static_cast<float>(ndc[v][0]);
        out[1] = static_cast<float>(ndc[v][1]);
        out[2] = static_cast<float>(ndc[v][2]);
        out[3] = lit(0, mesh.PointColor[3 * p + 0]);
        out[4] = lit(1, mesh.PointColor[3 * p + 1]);
        out[5] = lit(2, mesh.PointColor[3 * p + 2]);
        out[6] = 0.0f;
      }
      float* depths =
        checking ? &this->FrontBack[local * VerticesPerTetrahedron * DepthFloatsPerVertex] : nullptr;
      if (checking)
      {
        // Silhouette vertices: zero thickness, front and back alike.
        for (int v = 0; v < 4; ++v)
        {
          depths[2 * v] = depths[2 * v + 1] = this->ScreenLinear(this->Depth[pts[v]]);
        }
        depths[2 * ThickVertex] = depths[2 * ThickVertex + 1] = depths[0];
      }

      float* thick = vert + ThickVertex * FloatsPerVertex;
      double alpha = 0.0;
      if (drawn)
      {
        // Section 2.5 at the thick vertex.
        const double tauFront = tf.Extinction(projected.FrontScalar);
        const double tauBack = tf.Extinction(projected.BackScalar);
        alpha = SegmentOpacity(form, projected.Thickness, tauFront, tauBack);
        double cFront[3], cBack[3], c[3];
        tf.Color(projected.FrontScalar, cFront);
        tf.Color(projected.BackScalar, cBack);
        SegmentColor(cFront, cBack, c);
        thick[0] = static_cast<float>(projected.ThickNDC[0]);
        thick[1] = static_cast<float>(projected.ThickNDC[1]);
        thick[2] = static_cast<float>(projected.ThickNDC[2]);
        thick[3] = lit(0, c[0]);
        thick[4] = lit(1, c[1]);
        thick[5] = lit(2, c[2]);
        thick[6] = static_cast<float>(alpha);
        if (checking)
        {
          depths[2 * ThickVertex] = this->ScreenLinear(this->LinearDepth(projected.Front));
          depths[2 * ThickVertex + 1] = this->ScreenLinear(this->LinearDepth(projected.Back));
        }
        if (!(alpha > 0.0))
        {
          // Opacity is zero at every vertex: the cell cannot change the image.
          ++localTransparent;
          drawn = false;
        }
      }
      else
      {
        std::fill(thick, thick + FloatsPerVertex, 0.0f);
      }

      const int numTriangles = drawn ? projected.NumberOfTriangles : 0;
      for (int t = 0; t < 4; ++t)
      {
        for (int k = 0; k < 3; ++k)
        {
          idx[3 * t + k] = base + (t < numTriangles ? projected.Triangles[t][k] : 0);
        }
      }
      localTriangles += numTriangles;
    }
    triangles += localTriangles;
    behindEye += localBehind;
    degenerate += localDegenerate;
    transparent += localTransparent;
    outside += localOutside;
    noPixel += localNoPixel;
  });

  if (!frame.Isosurfaces.empty())
  {
    this->AddIsosurfaces(mesh, frame, first, last);
  }
  // Keep only the triangles that exist, in order: empty slots cost the
  // rasterizer triangle setup even though they cover no pixel.
  std::size_t kept = 0;
  std::uint32_t* indices = this->Indices.data();
  const std::size_t numSlots = this->Indices.size() / 3;
  for (std::size_t t = 0; t < numSlots; ++t)
  {
    const std::uint32_t* tri = indices + 3 * t;
    if (tri[0] != tri[1] || tri[1] != tri[2])
    {
      std::uint32_t* out = indices + 3 * kept++;
      out[0] = tri[0];
      out[1] = tri[1];
      out[2] = tri[2];
    }
  }
  this->Indices.resize(3 * kept);

  CellCounts& counts = frame.Counts;
  counts.TrianglesDrawn += triangles;
  counts.OutsideView += outside;
  counts.BehindEye += behindEye;
  counts.Degenerate += degenerate;
  counts.Transparent += transparent;
  counts.NoPixelCentre += noPixel;
  return !this->Indices.empty();
}

// The unit ray from the eye to a cell's centroid (the view direction under
// parallel projection).
void ClassicPass::CellRay(const double world[4][3], double ray[3]) const
{
  for (int k = 0; k < 3; ++k)
  {
    ray[k] = this->Parallel ? this->ViewDirection[k]
                            : 0.25 * (world[0][k] + world[1][k] + world[2][k] + world[3][k]) -
        this->CameraPosition[k];
  }
  const double length = std::sqrt(ray[0] * ray[0] + ray[1] * ray[1] + ray[2] * ray[2]);
  for (int k = 0; k < 3 && length > 0.0; ++k)
  {
    ray[k] /= length;
  }
}

// One lighting for a whole cell: its constant gradient, the ray to its
// centroid (ptShading.h).
void ClassicPass::CellLighting(const double world[4][3], const double scalar[4],
  const ShadingModel& shading, double scale[3], double offset[3]) const
{
  double gradient[3], ray[3];
  TetraScalarGradient(world, scalar, gradient);
  this->CellRay(world, ray);
  shading.Factors(gradient, ray, scale, offset);
}

//------------------------------------------------------------------------------
// Section 4's embedded isosurfaces for the classic method: each cell's
// marching-tetrahedra polygons (ptMarchingTetrahedron.h), one triangle or
// two a surface, drawn in the cell's slot of the visibility order after its
// own triangles (the surface over the whole cell's volume: the classic
// method does not split a cell), back to front among themselves (the
// surfaces of one cell are parallel planes: by value, along the gradient's
// component on the ray to the centroid). Colour and opacity are the
// surface's, lit as the cell is. Cells behind the eye or outside the view
// get none, as their volume. Their triangles count as drawn.
void ClassicPass::AddIsosurfaces(
  const MeshCache& mesh, FrameState& frame, vtkIdType first, vtkIdType last)
{
  const std::vector<Isosurface>& surfaces = frame.Isosurfaces;
  const vtkIdType* order = frame.Order;
  const ShadingModel& shading = frame.Shading;
  const std::size_t batch = static_cast<std::size_t>(last - first);
  const std::size_t cellVertices = batch * VerticesPerTetrahedron;
  // The surfaces a slot's cell draws: [begin, end) of `surfaces` when its
  // points are in front of the eye and not all outside one frustum plane.
  auto crossings = [&](vtkIdType cell, double world[4][3], double scalar[4], std::size_t& begin,
                     std::size_t& end) {
    const vtkIdType* pts = &mesh.TetPoints[4 * cell];
    begin = end = 0;
    unsigned char outside = 0xff;
    double lo = VTK_DOUBLE_MAX, hi = -VTK_DOUBLE_MAX;
    for (int v = 0; v < 4; ++v)
    {
      if (!this->InFront[pts[v]])
      {
        return;
      }
      outside &= this->Outcode[pts[v]];
      scalar[v] = mesh.Scalars[pts[v]];
      lo = std::min(lo, scalar[v]);
      hi = std::max(hi, scalar[v]);
      std::copy(&mesh.World[3 * pts[v]], &mesh.World[3 * pts[v]] + 3, world[v]);
    }
    if (!outside)
    {
      IsosurfaceCrossings(surfaces, lo, hi, begin, end);
    }
  };
  // 1. Vertices and triangles per slot.
  std::vector<std::uint32_t> vertexStart(batch + 1, 0), triangleStart(batch + 1, 0);
  vtkSMPTools::For(first, last, [&](vtkIdType begin, vtkIdType end) {
    double world[4][3], scalar[4], polygon[4][3];
    for (vtkIdType slot = begin; slot < end; ++slot)
    {
      std::size_t b, e;
      crossings(order[slot], world, scalar, b, e);
      std::uint32_t nv = 0, nt = 0;
      for (std::size_t i = b; i < e; ++i)
      {
        const int n = MarchingTetrahedron(world, scalar, surfaces[i].Value, polygon);
        nv += static_cast<std::uint32_t>(n);
        nt += n >= 3 ? static_cast<std::uint32_t>(n - 2) : 0u;
      }
      vertexStart[slot - first + 1] = nv;
      triangleStart[slot - first + 1] = nt;
    }
  });
  for (std::size_t i = 0; i < batch; ++i)
  {
    vertexStart[i + 1] += vertexStart[i];
    triangleStart[i + 1] += triangleStart[i];
  }
  if (triangleStart[batch] == 0)
  {
    return;
  }
  frame.Counts.TrianglesDrawn += static_cast<vtkIdType>(triangleStart[batch]);
  // 2. The polygons' vertices after the cells', and each slot's indices:
  // the cell's, then its surfaces'.
  this->Vertices.resize((cellVertices + vertexStart[batch]) * FloatsPerVertex);
  if (this->Checking)
  {
    this->FrontBack.resize((cellVertices + vertexStart[batch]) * DepthFloatsPerVertex);
  }
  std::vector<std::uint32_t> indices(batch * IndicesPerTetrahedron + 3 * triangleStart[batch]);
  vtkSMPTools::For(first, last, [&](vtkIdType begin, vtkIdType end) {
    double world[4][3], scalar[4], polygon[4][3];
    for (vtkIdType slot = begin; slot < end; ++slot)
    {
      const std::size_t local = static_cast<std::size_t>(slot - first);
      std::uint32_t* idx = &indices[local * IndicesPerTetrahedron + 3 * triangleStart[local]];
      std::copy(&this->Indices[local * IndicesPerTetrahedron],
        &this->Indices[local * IndicesPerTetrahedron] + IndicesPerTetrahedron, idx);
      idx += IndicesPerTetrahedron;
      if (vertexStart[local + 1] == vertexStart[local])
      {
        continue;
      }
      std::size_t b, e;
      crossings(order[slot], world, scalar, b, e);
      double scale[3] = { 1.0, 1.0, 1.0 }, offset[3] = { 0.0, 0.0, 0.0 };
      if (shading.Enabled)
      {
        this->CellLighting(world, scalar, shading, scale, offset);
      }
      // Back to front: decreasing values when the scalar grows away from the eye.
      double gradient[3], ray[3];
      TetraScalarGradient(world, scalar, gradient);
      this->CellRay(world, ray);
      const bool descending = gradient[0] * ray[0] + gradient[1] * ray[1] + gradient[2] * ray[2] > 0.0;
      std::uint32_t vertex = static_cast<std::uint32_t>(cellVertices + vertexStart[local]);
      for (std::size_t j = b; j < e; ++j)
      {
        const Isosurface& iso = surfaces[descending ? e - 1 - (j - b) : j];
        const int n = MarchingTetrahedron(world, scalar, iso.Value, polygon);
        for (int i = 0; i < n; ++i)
        {
          float* out = &this->Vertices[(vertex + i) * FloatsPerVertex];
          double ndc[3];
          frame.View.Project(polygon[i], ndc);
          for (int k = 0; k < 3; ++k)
          {
            out[k] = static_cast<float>(ndc[k]);
            out[3 + k] = static_cast<float>(scale[k] * iso.Color[k] + offset[k]);
          }
          out[6] = static_cast<float>(iso.Opacity);
          if (this->Checking)
          {
            float* depth = &this->FrontBack[(vertex + i) * DepthFloatsPerVertex];
            depth[0] = depth[1] = this->ScreenLinear(this->LinearDepth(polygon[i]));
          }
        }
        for (int t = 0; t + 2 < n; ++t)
        {
          *idx++ = vertex;
          *idx++ = vertex + static_cast<std::uint32_t>(t + 1);
          *idx++ = vertex + static_cast<std::uint32_t>(t + 2);
        }
        vertex += static_cast<std::uint32_t>(n);
      }
    }
  });
  this->Indices.swap(indices);
}

// Linear depth of a world point: along the view direction from the camera.
double ClassicPass::LinearDepth(const double world[3]) const
{
  return (world[0] - this->CameraPosition[0]) * this->ViewDirection[0] +
    (world[1] - this->CameraPosition[1]) * this->ViewDirection[1] +
    (world[2] - this->CameraPosition[2]) * this->ViewDirection[2];
}

// What is linear in screen space on a plane: 1/depth under perspective
// (positive: cells reaching behind the eye are not drawn), depth under
// parallel projection.
float ClassicPass::ScreenLinear(double depth) const
{
  return static_cast<float>(this->Parallel ? depth : 1.0 / depth);
}

// One batch of triangles, uploaded to VBO and IBO (and DepthVBO when
// checking) and drawn.
bool ClassicPass::DrawBatch(vtkShaderProgram* program, const ABuffer* abuffer, vtkObject* owner)
{
  this->VAO->Bind();
  const bool uploaded = this->VBO->Upload(this->Vertices, vtkOpenGLBufferObject::ArrayBuffer) &&
    this->IBO->Upload(this->Indices, vtkOpenGLBufferObject::ElementArrayBuffer) &&
    (!this->Checking || this->DepthVBO->Upload(this->FrontBack, vtkOpenGLBufferObject::ArrayBuffer));
  // Upload is false only for a buffer of another type; a failed allocation
  // shows in OpenGL's error flags (ptGLError.h).
  if (!uploaded)
  {
    vtkErrorWithObjectMacro(owner, "Could not upload the classic method's triangles.");
  }
  if (!uploaded ||
    !CheckGLErrors(owner, "uploading the classic method's triangles",
      this->Vertices.size() * sizeof(float) + this->Indices.size() * sizeof(std::uint32_t) +
        (this->Checking ? this->FrontBack.size() * sizeof(float) : 0)))
  {
    this->VAO->Release();
    return false;
  }
  if (this->AttributesBoundFor != program)
  {
    this->VAO->ReleaseGraphicsResources();
    this->VAO->Bind();
    const size_t stride = FloatsPerVertex * sizeof(float);
    this->VAO->AddAttributeArray(program, this->VBO, "ndcPosition", 0, stride, VTK_FLOAT, 3, false);
    this->VAO->AddAttributeArray(
      program, this->VBO, "colorAlpha", 3 * sizeof(float), stride, VTK_FLOAT, 4, false);
    if (this->Checking)
    {
      this->VAO->AddAttributeArray(program, this->DepthVBO, "frontBack", 0,
        DepthFloatsPerVertex * sizeof(float), VTK_FLOAT, DepthFloatsPerVertex, false);
    }
    this->AttributesBoundFor = program;
  }
  if (abuffer)
  {
    abuffer->SetUniforms(program);
  }
  this->IBO->Bind();
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(this->Indices.size()), GL_UNSIGNED_INT, nullptr);
  this->IBO->Release();
  this->VAO->Release();
  return true;
}

void ClassicPass::ReleaseGraphicsResources(vtkWindow*)
{
  this->VBO->ReleaseGraphicsResources();
  this->IBO->ReleaseGraphicsResources();
  this->DepthVBO->ReleaseGraphicsResources();
  this->VAO->ReleaseGraphicsResources();
  this->AttributesBoundFor = nullptr;
}

} // namespace pt
