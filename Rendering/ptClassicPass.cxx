#include "ptClassicPass.h"

#include "ptABuffer.h"
#include "ptFrameState.h"
#include "ptGLError.h"
#include "ptMarchingTetrahedron.h"
#include "ptMeshCache.h"
#include "ptOrderCheck.h"
#include "ptPixelCentres.h"
#include "ptPointGradients.h"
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
// Shaded, each tetrahedron owns 5 vertices (its 4 corners and the thick
// vertex); unshaded only its thick vertex, the corners being the points'
// vertices. Up to 4 triangles.
constexpr int VerticesPerTetrahedron = 5;
constexpr int IndicesPerTetrahedron = 12;
// Checked frames only (ptOrderCheck.h): per vertex the cell's front and back
// depth, 2 floats.
constexpr int DepthFloatsPerVertex = 2;
// The cells a thread takes at a time; each chunk's triangles go to its own
// stretch of the index buffer, uploaded in order.
constexpr vtkIdType CellsPerChunk = 4096;

// Keeps buffer's OpenGL allocation at least `bytes`, growing it (contents
// lost: true) when it is smaller; binds it. The batches then upload with
// glBufferSubData into the same allocation, which the driver neither
// reallocates nor clears.
bool Reserve(
  vtkOpenGLBufferObject* buffer, GLenum target, std::size_t bytes, std::size_t& capacity)
{
  buffer->GenerateBuffer(target == GL_ELEMENT_ARRAY_BUFFER
      ? vtkOpenGLBufferObject::ElementArrayBuffer
      : vtkOpenGLBufferObject::ArrayBuffer);
  buffer->Bind();
  if (bytes <= capacity)
  {
    return false;
  }
  glBufferData(target, static_cast<GLsizeiptr>(bytes), nullptr, GL_STREAM_DRAW);
  capacity = bytes;
  return true;
}

// A vertex attribute buffer of `bytes`: the points' floats first, sent
// when not yet `pointsUploaded` this frame, then the batch's cells' floats.
void UploadVertexBuffer(vtkOpenGLBufferObject* buffer, std::size_t bytes, std::size_t& capacity,
  const std::vector<float>& points, std::size_t pointFloats, bool& pointsUploaded,
  const std::vector<float>& cells)
{
  if (Reserve(buffer, GL_ARRAY_BUFFER, bytes, capacity))
  {
    pointsUploaded = false;
  }
  if (pointFloats > 0 && !pointsUploaded)
  {
    glBufferSubData(
      GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(pointFloats * sizeof(float)), points.data());
    pointsUploaded = true;
  }
  glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(pointFloats * sizeof(float)),
    static_cast<GLsizeiptr>(cells.size() * sizeof(float)), cells.data());
}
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

  this->Points.resize(static_cast<std::size_t>(numPoints));
  const bool parallel = eye[3] == 0.0;
  // Linear depth: the distance along the view direction from the camera.
  frame.Camera->GetPosition(this->CameraPosition);
  frame.Camera->GetDirectionOfProjection(this->ViewDirection);
  this->Parallel = parallel;
  // Unshaded, the corners' vertices are the points' (see the header); the
  // indices are 32-bit.
  this->NumberOfPoints = numPoints;
  this->SharedCorners = !frame.Shading.Enabled &&
    numPoints + CellPass::CellsPerBatch <= static_cast<vtkIdType>(UINT32_MAX);
  const bool shared = this->SharedCorners;
  this->PointVertices.resize(shared ? FloatsPerVertex * static_cast<std::size_t>(numPoints) : 0);
  this->PointsUploaded = false;
  this->PointFrontBackUploaded = false;
  if (frame.Shading.Enabled && frame.Shading.SmoothedGradient &&
    (this->PointGradientsFor != mesh.WorldBuiltFrom ||
      this->PointGradients.size() != 3 * static_cast<std::size_t>(numPoints)))
  {
    ComputePointGradients(mesh.World.data(), numPoints, mesh.TetPoints.data(),
      mesh.GetNumberOfCells(), mesh.Scalars.data(), 0.0, 1.0, this->PointGradients);
    this->PointGradientsFor = mesh.WorldBuiltFrom;
  }
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      ProjectedPoint& point = this->Points[static_cast<std::size_t>(i)];
      const double* world = &mesh.World[3 * i];
      double* ndc = point.NDC;
      const double w = view.Project(world, ndc);
      std::copy(world, world + 3, point.World);
      point.Scalar = mesh.Scalars[i];
      point.InFront = parallel || w > 0.0;
      point.Outcode = view.Outcode(world);
      point.Depth = static_cast<float>(this->LinearDepth(world));
      if (shared)
      {
        // A corner: on the outline, zero thickness, opacity 0, the colour
        // of its own scalar (section 2.6).
        float* out = &this->PointVertices[FloatsPerVertex * static_cast<std::size_t>(i)];
        out[0] = static_cast<float>(ndc[0]);
        out[1] = static_cast<float>(ndc[1]);
        out[2] = static_cast<float>(ndc[2]);
        out[3] = mesh.PointColor[3 * i + 0];
        out[4] = mesh.PointColor[3 * i + 1];
        out[5] = mesh.PointColor[3 * i + 2];
        out[6] = 0.0f;
      }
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
    if (this->SharedCorners && !this->PointFrontBackUploaded)
    {
      // The corners' depths, per point: silhouette vertices have zero
      // thickness, front and back alike. Uploaded once a frame (DrawBatch).
      this->PointFrontBack.resize(
        DepthFloatsPerVertex * static_cast<std::size_t>(this->NumberOfPoints));
      vtkSMPTools::For(0, this->NumberOfPoints, [&](vtkIdType begin, vtkIdType end) {
        for (vtkIdType i = begin; i < end; ++i)
        {
          this->PointFrontBack[2 * i] = this->PointFrontBack[2 * i + 1] =
            this->ScreenLinear(this->Points[static_cast<std::size_t>(i)].Depth);
        }
      });
    }
  }
  return program;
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
// CountIsosurfaces: each slot's polygon vertices and triangles, as prefix
// sums over the batch (IsoVertexStart, IsoTriangleStart); false when the
// batch has none.
bool ClassicPass::CountIsosurfaces(
  const MeshCache& mesh, FrameState& frame, vtkIdType first, vtkIdType last)
{
  const std::vector<Isosurface>& surfaces = frame.Isosurfaces;
  const vtkIdType* order = frame.Order;
  const std::size_t batch = static_cast<std::size_t>(last - first);
  this->IsoVertexStart.assign(batch + 1, 0);
  this->IsoTriangleStart.assign(batch + 1, 0);
  vtkSMPTools::For(first, last, [&](vtkIdType begin, vtkIdType end) {
    double world[4][3], scalar[4], polygon[4][3];
    for (vtkIdType slot = begin; slot < end; ++slot)
    {
      const vtkIdType* pts = &mesh.TetPoints[4 * order[slot]];
      bool inFront = true;
      unsigned char outcode = 0xff;
      for (int v = 0; v < 4; ++v)
      {
        const ProjectedPoint& q = this->Points[static_cast<std::size_t>(pts[v])];
        inFront = inFront && q.InFront;
        outcode &= q.Outcode;
        std::copy(q.World, q.World + 3, world[v]);
        scalar[v] = q.Scalar;
      }
      std::size_t b = 0, e = 0;
      if (inFront && !outcode)
      {
        IsosurfaceCrossings(surfaces, *std::min_element(scalar, scalar + 4),
          *std::max_element(scalar, scalar + 4), b, e);
      }
      std::uint32_t nv = 0, nt = 0;
      for (std::size_t i = b; i < e; ++i)
      {
        const int n = MarchingTetrahedron(world, scalar, surfaces[i].Value, polygon);
        nv += static_cast<std::uint32_t>(n);
        nt += n >= 3 ? static_cast<std::uint32_t>(n - 2) : 0u;
      }
      const std::size_t local = static_cast<std::size_t>(slot - first);
      this->IsoVertexStart[local + 1] = nv;
      this->IsoTriangleStart[local + 1] = nt;
    }
  });
  for (std::size_t i = 0; i < batch; ++i)
  {
    this->IsoVertexStart[i + 1] += this->IsoVertexStart[i];
    this->IsoTriangleStart[i + 1] += this->IsoTriangleStart[i];
  }
  frame.Counts.TrianglesDrawn += static_cast<vtkIdType>(this->IsoTriangleStart[batch]);
  return this->IsoTriangleStart[batch] > 0;
}

// The polygons of the cell in slot `local` (world, scalar: its points),
// which CountIsosurfaces found crossed: their vertices from
// IsoVertexStart[local] on after the batch's `cellVertices` own ones (the
// first drawn as vertex firstCellVertex + cellVertices), their triangles
// into idx. Returns the number of indices written.
std::uint32_t ClassicPass::EmitIsosurfaces(const FrameState& frame, const double world[4][3],
  const double scalar[4], std::size_t local, std::size_t cellVertices,
  std::uint32_t firstCellVertex, std::uint32_t* idx)
{
  const std::vector<Isosurface>& surfaces = frame.Isosurfaces;
  std::size_t b = 0, e = 0;
  IsosurfaceCrossings(surfaces, *std::min_element(scalar, scalar + 4),
    *std::max_element(scalar, scalar + 4), b, e);
  double scale[3] = { 1.0, 1.0, 1.0 }, offset[3] = { 0.0, 0.0, 0.0 };
  if (frame.Shading.Enabled)
  {
    this->CellLighting(world, scalar, frame.Shading, scale, offset);
  }
  // Back to front: decreasing values when the scalar grows away from the eye.
  double gradient[3], ray[3], polygon[4][3];
  TetraScalarGradient(world, scalar, gradient);
  this->CellRay(world, ray);
  const bool descending = gradient[0] * ray[0] + gradient[1] * ray[1] + gradient[2] * ray[2] > 0.0;
  std::size_t vertex = cellVertices + this->IsoVertexStart[local];
  std::uint32_t written = 0;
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
    const std::uint32_t v0 = firstCellVertex + static_cast<std::uint32_t>(vertex);
    for (int t = 0; t + 2 < n; ++t)
    {
      idx[written++] = v0;
      idx[written++] = v0 + static_cast<std::uint32_t>(t + 1);
      idx[written++] = v0 + static_cast<std::uint32_t>(t + 2);
    }
    vertex += static_cast<std::size_t>(n);
  }
  return written;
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
  const vtkIdType batch = last - first;
  const std::size_t cells = static_cast<std::size_t>(batch);
  // Vertex numbering (see the header): unshaded, corner v of a cell is its
  // point's vertex and the cell's thick vertex follows the points';
  // shaded, the cell's five vertices are its own, from 0.
  const bool shared = this->SharedCorners;
  const int cellVertices = shared ? 1 : VerticesPerTetrahedron;
  const std::uint32_t firstCellVertex =
    shared ? static_cast<std::uint32_t>(this->NumberOfPoints) : 0u;
  const int thickSlot = shared ? 0 : ThickVertex; // within the cell's own vertices
  this->Vertices.resize(cells * cellVertices * FloatsPerVertex);
  this->Indices.resize(cells * IndicesPerTetrahedron);
  const vtkIdType numChunks = (batch + CellsPerChunk - 1) / CellsPerChunk;
  this->ChunkIndices.assign(static_cast<std::size_t>(numChunks), 0);
  const bool checking = this->Checking;
  this->FrontBack.resize(checking ? cells * cellVertices * DepthFloatsPerVertex : 0);
  // Section 4's isosurfaces: each slot's polygons counted first, so that
  // every chunk knows where they go: their vertices after the cells' own,
  // their triangles in the chunk's stretch of Indices right after their
  // cell's.
  const bool isosurfaces =
    !frame.Isosurfaces.empty() && this->CountIsosurfaces(mesh, frame, first, last);
  if (isosurfaces)
  {
    const std::size_t vertices = cells * cellVertices + this->IsoVertexStart[cells];
    this->Vertices.resize(vertices * FloatsPerVertex);
    this->FrontBack.resize(checking ? vertices * DepthFloatsPerVertex : 0);
    this->Indices.resize(cells * IndicesPerTetrahedron + 3 * this->IsoTriangleStart[cells]);
  }
  this->ChunkIndexStart.resize(static_cast<std::size_t>(numChunks));
  for (vtkIdType c = 0; c < numChunks; ++c)
  {
    const std::size_t slot = static_cast<std::size_t>(c * CellsPerChunk);
    this->ChunkIndexStart[static_cast<std::size_t>(c)] =
      slot * IndicesPerTetrahedron + (isosurfaces ? 3 * this->IsoTriangleStart[slot] : 0);
  }

  std::atomic<vtkIdType> triangles(0), behindEye(0), degenerate(0), transparent(0), outside(0),
    noPixel(0);
  const int width = frame.Size[0], height = frame.Size[1];
  const IntegrationForm form = this->Form;
  const vtkIdType* order = frame.Order;
  const TransferFunction& tf = mesh.Transfer;
  const ShadingModel& shading = frame.Shading;
  const bool shaded = shading.Enabled;
  const bool smoothed = shaded && shading.SmoothedGradient &&
    this->PointGradients.size() == 3 * static_cast<std::size_t>(mesh.GetNumberOfPoints());

  vtkSMPTools::For(0, numChunks, 1, [&](vtkIdType chunkBegin, vtkIdType chunkEnd) {
    vtkIdType localTriangles = 0, localBehind = 0, localDegenerate = 0, localTransparent = 0,
              localOutside = 0, localNoPixel = 0;
    double world[4][3], ndc[4][3], scalar[4];
    for (vtkIdType chunk = chunkBegin; chunk < chunkEnd; ++chunk)
    {
      const vtkIdType begin = first + chunk * CellsPerChunk;
      const vtkIdType end = std::min(last, begin + CellsPerChunk);
      // This chunk's triangles, in order, from the start of its stretch.
      std::uint32_t* idx = &this->Indices[this->ChunkIndexStart[static_cast<std::size_t>(chunk)]];
      std::uint32_t numIndices = 0;
      for (vtkIdType slot = begin; slot < end; ++slot)
      {
#if defined(__GNUC__)
        // The cells come in visibility order, their points at random in
        // memory: fetch the point ids of a cell 32 slots ahead, and the
        // points of the one 16 slots ahead.
        if (slot + 32 < end)
        {
          __builtin_prefetch(&mesh.TetPoints[4 * order[slot + 32]]);
        }
        if (slot + 16 < end)
        {
          const vtkIdType* ahead = &mesh.TetPoints[4 * order[slot + 16]];
          for (int v = 0; v < 4; ++v)
          {
            __builtin_prefetch(&this->Points[static_cast<std::size_t>(ahead[v])]);
          }
        }
#endif
        const vtkIdType cell = order[slot];
        const vtkIdType* pts = &mesh.TetPoints[4 * cell];
        const std::size_t local = static_cast<std::size_t>(slot - first);
        float* vert = &this->Vertices[local * cellVertices * FloatsPerVertex];
        const std::uint32_t ownBase =
          firstCellVertex + static_cast<std::uint32_t>(local * cellVertices);

        const ProjectedPoint* point[4];
        bool inFront = true, beforeNear = true;
        unsigned char outcode = 0xff;
        double pixels[4][2];
        for (int v = 0; v < 4; ++v)
        {
          point[v] = &this->Points[static_cast<std::size_t>(pts[v])];
          const ProjectedPoint& q = *point[v];
          inFront = inFront && q.InFront;
          beforeNear = beforeNear && q.NDC[2] >= -1.0;
          outcode &= q.Outcode;
          for (int k = 0; k < 3; ++k)
          {
            world[v][k] = q.World[k];
            ndc[v][k] = q.NDC[k];
          }
          scalar[v] = q.Scalar;
          pixels[v][0] = 0.5 * (ndc[v][0] + 1.0) * width;
          pixels[v][1] = 0.5 * (ndc[v][1] + 1.0) * height;
        }

        ProjectedTetrahedron projected;
        bool drawn = false;
        if (!mesh.CellVisible[cell])
        {
          ++localTransparent;
        }
        else if (outcode)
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
          // Section 2.2. A near-degenerate case the tolerance cannot place
          // in one of the five classes is classified again with exact signs.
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
        // applied to every vertex's colour (ptShading.h). With the smoothed
        // gradient (ptPointGradients.h) each corner is lit with its point's,
        // the thick vertex with the one at the midpoint of its front and
        // back points; Gouraud interpolation does the rest. Index 4: the
        // thick vertex.
        double shadeScale[5][3], shadeOffset[5][3];
        for (int v = 0; v < 5; ++v)
        {
          for (int k = 0; k < 3; ++k)
          {
            shadeScale[v][k] = 1.0;
            shadeOffset[v][k] = 0.0;
          }
        }
        if (shaded && drawn && smoothed)
        {
          double ray[3], lambda[4], mid[3], g[3];
          this->CellRay(world, ray);
          const double* pg[4];
          for (int v = 0; v < 4; ++v)
          {
            pg[v] = &this->PointGradients[3 * static_cast<std::size_t>(pts[v])];
            shading.Factors(pg[v], ray, shadeScale[v], shadeOffset[v]);
          }
          for (int k = 0; k < 3; ++k)
          {
            mid[k] = 0.5 * (projected.Front[k] + projected.Back[k]);
          }
          BarycentricCoordinates(world, mid, lambda);
          InterpolateGradient(lambda, pg, g);
          shading.Factors(g, ray, shadeScale[4], shadeOffset[4]);
        }
        else if (shaded && drawn)
        {
          this->CellLighting(world, scalar, shading, shadeScale[0], shadeOffset[0]);
          for (int v = 1; v < 5; ++v)
          {
            std::copy(shadeScale[0], shadeScale[0] + 3, shadeScale[v]);
            std::copy(shadeOffset[0], shadeOffset[0] + 3, shadeOffset[v]);
          }
        }
        auto lit = [&](int v, int k, double c) {
          return static_cast<float>(shadeScale[v][k] * c + shadeOffset[v][k]);
        };

        float* depths = checking
          ? &this->FrontBack[local * cellVertices * DepthFloatsPerVertex]
          : nullptr;
        if (!shared)
        {
          // The four corners, lit with the cell: on the outline, zero
          // thickness, opacity 0, the colour of their own scalar (section
          // 2.6).
          for (int v = 0; v < 4; ++v)
          {
            const vtkIdType p = pts[v];
            float* out = vert + v * FloatsPerVertex;
            out[0] = static_cast<float>(ndc[v][0]);
            out[1] = static_cast<float>(ndc[v][1]);
            out[2] = static_cast<float>(ndc[v][2]);
            out[3] = lit(v, 0, mesh.PointColor[3 * p + 0]);
            out[4] = lit(v, 1, mesh.PointColor[3 * p + 1]);
            out[5] = lit(v, 2, mesh.PointColor[3 * p + 2]);
            out[6] = 0.0f;
          }
          if (checking)
          {
            // Silhouette vertices: zero thickness, front and back alike.
            for (int v = 0; v < 4; ++v)
            {
              depths[2 * v] = depths[2 * v + 1] = this->ScreenLinear(point[v]->Depth);
            }
          }
        }

        float* thick = vert + thickSlot * FloatsPerVertex;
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
          thick[3] = lit(4, 0, c[0]);
          thick[4] = lit(4, 1, c[1]);
          thick[5] = lit(4, 2, c[2]);
          thick[6] = static_cast<float>(alpha);
          if (checking)
          {
            depths[2 * thickSlot] = this->ScreenLinear(this->LinearDepth(projected.Front));
            depths[2 * thickSlot + 1] = this->ScreenLinear(this->LinearDepth(projected.Back));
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
          if (checking)
          {
            depths[2 * thickSlot] = depths[2 * thickSlot + 1] = 0.0f;
          }
        }

        // The cell's triangles, appended in order (Triangles index 0-3 the
        // corners, ThickVertex the thick vertex).
        if (drawn)
        {
          std::uint32_t vertexIndex[VerticesPerTetrahedron];
          for (int v = 0; v < 4; ++v)
          {
            vertexIndex[v] = shared ? static_cast<std::uint32_t>(pts[v]) : ownBase + v;
          }
          vertexIndex[ThickVertex] = ownBase + thickSlot;
          for (int t = 0; t < projected.NumberOfTriangles; ++t)
          {
            for (int k = 0; k < 3; ++k)
            {
              idx[numIndices++] = vertexIndex[projected.Triangles[t][k]];
            }
          }
          localTriangles += projected.NumberOfTriangles;
        }
        if (isosurfaces && this->IsoTriangleStart[local + 1] > this->IsoTriangleStart[local])
        {
          numIndices += this->EmitIsosurfaces(frame, world, scalar, local,
            cells * cellVertices, firstCellVertex, idx + numIndices);
        }
      }
      this->ChunkIndices[static_cast<std::size_t>(chunk)] = numIndices;
    }
    triangles += localTriangles;
    behindEye += localBehind;
    degenerate += localDegenerate;
    transparent += localTransparent;
    outside += localOutside;
    noPixel += localNoPixel;
  });

  this->IndexCount = 0;
  for (const std::uint32_t n : this->ChunkIndices)
  {
    this->IndexCount += n;
  }

  CellCounts& counts = frame.Counts;
  counts.TrianglesDrawn += triangles;
  counts.OutsideView += outside;
  counts.BehindEye += behindEye;
  counts.Degenerate += degenerate;
  counts.Transparent += transparent;
  counts.NoPixelCentre += noPixel;
  return this->IndexCount > 0;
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
// checking) and drawn. Unshaded, the points' vertices go first, once a
// frame; the cells' vertices follow them.
bool ClassicPass::DrawBatch(vtkShaderProgram* program, const ABuffer* abuffer, vtkObject* owner)
{
  this->VAO->Bind();
  const std::size_t floatBytes = sizeof(float);
  const std::size_t pointFloats = this->SharedCorners ? this->PointVertices.size() : 0;
  const std::size_t pointDepthFloats =
    this->SharedCorners ? DepthFloatsPerVertex * static_cast<std::size_t>(this->NumberOfPoints) : 0;
  // Room for a full batch, so that the allocation lasts.
  const std::size_t batchVertices = static_cast<std::size_t>(CellsPerBatch) *
    (this->SharedCorners ? 1 : VerticesPerTetrahedron);
  // (Isosurfaces add vertices and triangles beyond it.)
  const std::size_t cellFloats = std::max(batchVertices * FloatsPerVertex, this->Vertices.size());
  const std::size_t depthBytes = (pointDepthFloats +
    std::max(batchVertices * DepthFloatsPerVertex, this->FrontBack.size())) * floatBytes;
  const std::size_t indexBytes = std::max(static_cast<std::size_t>(CellsPerBatch) *
      IndicesPerTetrahedron, this->Indices.size()) * sizeof(std::uint32_t);
  const std::size_t totalBytes = (pointFloats + cellFloats) * floatBytes + indexBytes +
    (this->Checking ? depthBytes : 0);

  // The vertices: the points' part (once a frame), then the batch's cells'.
  UploadVertexBuffer(this->VBO, (pointFloats + cellFloats) * floatBytes, this->VBOCapacity,
    this->PointVertices, pointFloats, this->PointsUploaded, this->Vertices);
  if (this->Checking)
  {
    UploadVertexBuffer(this->DepthVBO, depthBytes, this->DepthCapacity, this->PointFrontBack,
      pointDepthFloats, this->PointFrontBackUploaded, this->FrontBack);
  }
  // The indices: each chunk's triangles, in order.
  Reserve(this->IBO, GL_ELEMENT_ARRAY_BUFFER, indexBytes, this->IBOCapacity);
  std::size_t offset = 0;
  for (std::size_t c = 0; c < this->ChunkIndices.size(); ++c)
  {
    const std::size_t n = this->ChunkIndices[c];
    if (n > 0)
    {
      glBufferSubData(GL_ELEMENT_ARRAY_BUFFER,
        static_cast<GLintptr>(offset * sizeof(std::uint32_t)),
        static_cast<GLsizeiptr>(n * sizeof(std::uint32_t)),
        &this->Indices[this->ChunkIndexStart[c]]);
      offset += n;
    }
  }
  // A failed allocation shows in OpenGL's error flags (ptGLError.h).
  if (!CheckGLErrors(owner, "uploading the classic method's triangles", totalBytes))
  {
    this->VBOCapacity = this->IBOCapacity = this->DepthCapacity = 0;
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
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(this->IndexCount), GL_UNSIGNED_INT, nullptr);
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
  this->VBOCapacity = this->IBOCapacity = this->DepthCapacity = 0;
  this->PointsUploaded = this->PointFrontBackUploaded = false;
}

} // namespace pt
