#include "ptExactPass.h"

#include "ptABuffer.h"
#include "ptCoveringPolygon.h"
#include "ptFaceAdjacency.h"
#include "ptFrameState.h"
#include "ptGLError.h"
#include "ptMeshCache.h"
#include "ptPixelCentres.h"
#include "ptPointGradients.h"
#include "ptTetraClassification.h"
#include "ptTetraGeometry.h"

#include "vtkCamera.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkSMPTools.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

// Shaders, embedded at build time from glsl/.
#include "ptCellRayFS.h"
#include "ptExactFS.h"
#include "ptExactVS.h"
#include "ptIsosurfacesFS.h"
#include "ptShadingFS.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

namespace pt
{

// The exact method, per frame: what each cell rasterizes, in visibility order.
// Its fragments find their cell's segment from their own pixel ray
// (glsl/ptExactFS.glsl), so a cell needs one fragment on every pixel whose
// centre its projection contains, and no more than one.
// - A cell wholly in front of the near plane draws its covering polygon
//   (pt::CoveringPolygon): the hull of its projected vertices grown by
//   CoverageMargin pixels, so that the rasterizer's vertex snapping cannot
//   take a pixel centre that lies in the projection away from it.
// - A cell reaching across the near plane (the eye inside it or near it),
//   or projecting far outside the window, draws its back faces, which
//   OpenGL clips in homogeneous coordinates: every ray through the cell
//   leaves it through one back face, whether the eye is outside the cell or
//   inside it (then all four faces are back faces).
// Each vertex is 5 floats: clip coordinates and the cell's index. Here
// (ProjectPoints), per point, what the cells' primitives are made of;
// MakeBatch makes them, a batch of cells at a time, as DrawBatch draws them.
namespace
{
constexpr double CoverageMargin = 1.0 / 32.0; // pixels; snapping moves vertices 1/512
// A covering quadrilateral whose bounding box is at most this many pixels
// on each side is drawn as one covering triangle (CoveringTriangle; twice
// its area for a parallelogram, less for most), a larger one as its two
// triangles: the extra pixels' fragments miss the cell and are discarded.
constexpr double MaxOneTriangleSide = 16.0;

bool SmallPolygon(const double polygon[4][2])
{
  double lo[2] = { polygon[0][0], polygon[0][1] };
  double hi[2] = { polygon[0][0], polygon[0][1] };
  for (int i = 1; i < 4; ++i)
  {
    for (int k = 0; k < 2; ++k)
    {
      lo[k] = std::min(lo[k], polygon[i][k]);
      hi[k] = std::max(hi[k], polygon[i][k]);
    }
  }
  return hi[0] - lo[0] <= MaxOneTriangleSide && hi[1] - lo[1] <= MaxOneTriangleSide;
}
constexpr double CoverageGuardBand = 64.0;    // |NDC| beyond which a cell draws its back faces
constexpr int ExactVertexFloats = 5;

// A 4x4 row-major double matrix as OpenGL's column-major floats.
void ToColumnMajor(const double m[16], float out[16])
{
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[4 * c + r] = static_cast<float>(m[4 * r + c]);
    }
  }
}
}

ExactPass::ExactPass() = default;
ExactPass::~ExactPass() = default;

void ExactPass::ProjectPoints(const MeshCache& mesh, const FrameState& frame)
{
  const vtkIdType numPoints = mesh.GetNumberOfPoints();
  const ViewTransform& view = frame.View;
  const int width = frame.Size[0], height = frame.Size[1];

  // Per point: clip coordinates, pixel position, frustum outcode, and
  // whether it may take part in a covering polygon.
  this->Outcode.resize(static_cast<std::size_t>(numPoints));
  this->Clip.resize(4 * static_cast<std::size_t>(numPoints));
  this->Pixel.resize(2 * static_cast<std::size_t>(numPoints));
  this->Coverable.resize(static_cast<std::size_t>(numPoints));
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      double* c = &this->Clip[4 * i];
      view.ToClip(&mesh.World[3 * i], c);
      this->Outcode[i] = ViewTransform::ClipOutcode(c);
      const bool inFront = c[3] > 0.0 && c[2] >= -c[3];
      const double x = inFront ? c[0] / c[3] : 0.0;
      const double y = inFront ? c[1] / c[3] : 0.0;
      this->Coverable[i] = inFront && std::abs(x) <= CoverageGuardBand &&
        std::abs(y) <= CoverageGuardBand;
      this->Pixel[2 * i] = 0.5 * (x + 1.0) * width;
      this->Pixel[2 * i + 1] = 0.5 * (y + 1.0) * height;
    }
  });
}

//------------------------------------------------------------------------------
// The exact method's primitives for the cells in slots [first, last) of the
// visibility order (see ProjectPoints), into ChunkVertices; adds to
// the frame's counters.
bool ExactPass::MakeBatch(const MeshCache& mesh, FrameState& frame, vtkIdType first, vtkIdType last)
{
  const double* eye = frame.View.GetEye();
  const int width = frame.Size[0], height = frame.Size[1];

  // The primitives of the cell in slot `slot` into out (room for 12
  // vertices): the number of vertices written, and why none were.
  enum Skip : int
  {
    DRAWN = 0,
    TRANSPARENT_CELL,
    OUTSIDE_VIEW,
    FLAT_CELL,
    NO_PIXEL_CENTRE
  };
  auto cellPrimitives = [&](vtkIdType slot, float* out, int& skip) -> int {
    const vtkIdType cell = frame.Order[slot];
    const vtkIdType* pts = &mesh.TetPoints[4 * cell];
    skip = DRAWN;
    if (!mesh.CellVisible[cell])
    {
      skip = TRANSPARENT_CELL;
      return 0;
    }
    if (this->Outcode[pts[0]] & this->Outcode[pts[1]] & this->Outcode[pts[2]] & this->Outcode[pts[3]])
    {
      skip = OUTSIDE_VIEW;
      return 0;
    }
    const bool coverable = this->Coverable[pts[0]] && this->Coverable[pts[1]] &&
      this->Coverable[pts[2]] && this->Coverable[pts[3]];
    double pixels[4][2];
    if (coverable)
    {
      for (int v = 0; v < 4; ++v)
      {
        pixels[v][0] = this->Pixel[2 * pts[v]];
        pixels[v][1] = this->Pixel[2 * pts[v] + 1];
      }
      // In front of the near plane: a fragment's ray meets the cell only
      // where its pixel centre lies in the cell's projection.
      if (!BoxCoversPixelCentre(pixels, 4, width, height))
      {
        skip = NO_PIXEL_CENTRE;
        return 0;
      }
    }
    double world[4][3];
    for (int v = 0; v < 4; ++v)
    {
      std::copy(&mesh.World[3 * pts[v]], &mesh.World[3 * pts[v]] + 3, world[v]);
    }
    // A covering polygon needs only to know that the cell is not flat;
    // the back faces need the classification's marks.
    TetraClassification cls;
    bool flat;
    if (coverable)
    {
      flat = IsFlatTetrahedron(world);
    }
    else
    {
      cls = ClassifyTetrahedron(world, eye);
      flat = cls.NumberOfPlus + cls.NumberOfMinus + cls.NumberOfZero == 0;
    }
    if (flat)
    {
      skip = FLAT_CELL;
      return 0;
    }
    // The cell travels as an integer attribute (its bits in the fifth
    // float): a float holds every integer only below 2^24, and
    // int(index + 0.5) already rounded odd cells from 2^23 up to their
    // neighbour.
    const std::int32_t cellIndex = static_cast<std::int32_t>(cell);
    auto emit = [&](int n, const double* clip) {
      float* o = out + ExactVertexFloats * n;
      for (int k = 0; k < 4; ++k)
      {
        o[k] = static_cast<float>(clip[k]);
      }
      std::memcpy(o + 4, &cellIndex, sizeof(cellIndex));
    };
    if (coverable)
    {
      double polygon[4][2];
      int n = CoveringPolygon(pixels, CoverageMargin, polygon);
      if (n == 4 && SmallPolygon(polygon))
      {
        // One triangle instead of two (ptCoveringPolygon.h): on small
        // cells the two share most of the blocks the rasterizer shades.
        double triangle[3][2];
        if (CoveringTriangle(polygon, triangle))
        {
          std::copy(&triangle[0][0], &triangle[0][0] + 6, &polygon[0][0]);
          n = 3;
        }
      }
      static const int fan[2][3] = { { 0, 1, 2 }, { 0, 2, 3 } };
      for (int t = 0; t < n - 2; ++t)
      {
        for (int k = 0; k < 3; ++k)
        {
          const double* q = polygon[fan[t][k]];
          const double clip[4] = { 2.0 * q[0] / width - 1.0, 2.0 * q[1] / height - 1.0, 0.0, 1.0 };
          emit(3 * t + k, clip);
        }
      }
      return 3 * (n - 2);
    }
    int count = 0;
    for (int f = 0; f < 4; ++f)
    {
      if (cls.Face[f] < 0)
      {
        for (int k = 0; k < 3; ++k)
        {
          emit(count++, &this->Clip[4 * pts[TetraFaceVertices[f][k]]]);
        }
      }
    }
    return count;
  };

  // One pass over the cells: the batch's slots in chunks, each chunk's
  // primitives appended to its own buffer (in parallel), the buffers
  // concatenated in chunk order as DrawBatch uploads them, so that the
  // output stays in visibility order. Reading a cell's points in visibility
  // order is a random access: the cells a few slots ahead are prefetched.
  const vtkIdType batch = last - first;
  constexpr vtkIdType CellsPerChunk = 4096;
  constexpr vtkIdType PrefetchAhead = 16;
  const vtkIdType numChunks = (batch + CellsPerChunk - 1) / CellsPerChunk;
  if (static_cast<vtkIdType>(this->ChunkVertices.size()) < numChunks)
  {
    this->ChunkVertices.resize(static_cast<std::size_t>(numChunks));
  }
  std::atomic<vtkIdType> degenerate(0), transparent(0), outside(0), noPixel(0);
  vtkSMPTools::For(0, numChunks, 1, [&](vtkIdType chunkBegin, vtkIdType chunkEnd) {
    vtkIdType counts[5] = { 0, 0, 0, 0, 0 };
    float cellVertices[12 * ExactVertexFloats];
    for (vtkIdType chunk = chunkBegin; chunk < chunkEnd; ++chunk)
    {
      std::vector<float>& out = this->ChunkVertices[static_cast<std::size_t>(chunk)];
      out.clear();
      out.reserve(static_cast<std::size_t>(CellsPerChunk) * 12 * ExactVertexFloats);
      const vtkIdType begin = first + chunk * CellsPerChunk;
      const vtkIdType end = std::min(last, begin + CellsPerChunk);
      for (vtkIdType slot = begin; slot < end; ++slot)
      {
#if defined(__GNUC__)
        if (slot + 2 * PrefetchAhead < end)
        {
          __builtin_prefetch(&mesh.TetPoints[4 * frame.Order[slot + 2 * PrefetchAhead]]);
        }
        if (slot + PrefetchAhead < end)
        {
          // The points of the cell PrefetchAhead slots on, whose ids came
          // in PrefetchAhead slots ago.
          const vtkIdType* ahead = &mesh.TetPoints[4 * frame.Order[slot + PrefetchAhead]];
          for (int v = 0; v < 4; ++v)
          {
            __builtin_prefetch(&this->Pixel[2 * ahead[v]]);
            __builtin_prefetch(&mesh.World[3 * ahead[v]]);
            __builtin_prefetch(&this->Outcode[ahead[v]]);
          }
        }
#endif
        int skip;
        const int n = cellPrimitives(slot, cellVertices, skip);
        out.insert(out.end(), cellVertices, cellVertices + ExactVertexFloats * n);
        ++counts[skip];
      }
    }
    transparent += counts[TRANSPARENT_CELL];
    outside += counts[OUTSIDE_VIEW];
    degenerate += counts[FLAT_CELL];
    noPixel += counts[NO_PIXEL_CENTRE];
  });
  this->BatchChunks = static_cast<std::size_t>(numChunks);
  std::size_t floats = 0;
  for (std::size_t c = 0; c < this->BatchChunks; ++c)
  {
    floats += this->ChunkVertices[c].size();
  }
  this->BatchVertices = floats / ExactVertexFloats;
  const std::size_t vertices = this->BatchVertices;
  CellCounts& counts = frame.Counts;
  counts.TrianglesDrawn += static_cast<vtkIdType>(vertices / 3);
  counts.Degenerate += degenerate;
  counts.Transparent += transparent;
  counts.OutsideView += outside;
  counts.NoPixelCentre += noPixel;
  return vertices > 0;
}

//------------------------------------------------------------------------------
// The exact method's fragments integrate the pixel ray through their cell:
// see glsl/ptExactFS.glsl.
vtkShaderProgram* ExactPass::Begin(vtkOpenGLRenderWindow* renWin, const MeshCache& mesh,
  const FrameState& frame, vtkTextureObject* sceneDepth, const ABuffer* abuffer, vtkObject* owner)
{
  renWin->GetState()->vtkglDisable(GL_DEPTH_TEST);
  // Shading: the exact method's own shader only (the intensity modes are
  // not lit, as in VTK). The smoothed gradient (ptPointGradients.h) takes
  // 3 texels more a cell: an affine map of the position, as the scalar.
  const bool shaded = !this->FragmentShader && frame.Shading.Enabled;
  const bool smoothed = shaded && frame.Shading.SmoothedGradient;
  const vtkIdType texelsPerCell = smoothed ? 9 : 6;
  // Every cell's planes, gradient and centroid live in texture buffers of
  // 6 texels a cell (9 smoothed), at most the driver's limit each (2^27
  // texels on llvmpipe: 22.4 million cells; creating a larger one crashes
  // it), at most MaxCellChunks of them: a larger mesh is refused, with one
  // error per mesh.
  GLint maxTexels = 0;
  glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxTexels);
  const vtkIdType cellsPerChunk =
    maxTexels > 0 ? maxTexels / texelsPerCell : VTK_INT_MAX / texelsPerCell;
  const vtkIdType numCells = mesh.GetNumberOfCells();
  if (numCells > MaxCellChunks * cellsPerChunk)
  {
    if (this->RefusedMesh != mesh.MeshBuiltFrom)
    {
      vtkErrorWithObjectMacro(owner, "The exact method keeps "
          << texelsPerCell << " texels a tetrahedron in at most " << MaxCellChunks
          << " texture buffers of this OpenGL's limit of " << maxTexels
          << " texels (" << MaxCellChunks * cellsPerChunk << " tetrahedra); this mesh has "
          << numCells << ". Render it with the classic method.");
      this->RefusedMesh = mesh.MeshBuiltFrom;
    }
    return nullptr;
  }
  if (cellsPerChunk != this->CellsPerChunk)
  {
    this->CellsPerChunk = cellsPerChunk;
    this->Uploaded = false;
  }
  // Isosurfaces need each cell's interior faces (UploadCells).
  const bool isosurfacesDrawn = !this->FragmentShader && !frame.Isosurfaces.empty();
  if (isosurfacesDrawn && this->InteriorFacesFor != mesh.MeshBuiltFrom)
  {
    this->Uploaded = false;
  }
  if (smoothed != this->UploadedSmoothed)
  {
    this->Uploaded = false;
  }
  if ((this->GeometryBuiltFrom != mesh.WorldBuiltFrom || !this->Uploaded) &&
    !this->UploadCells(renWin, mesh, owner, isosurfacesDrawn, smoothed))
  {
    return nullptr;
  }
  if (this->TransferBuiltFrom != mesh.ColorsBuiltFrom &&
    !this->UploadTransferFunction(renWin, mesh, owner))
  {
    return nullptr;
  }
  std::string fragment = this->FragmentShader ? this->FragmentShader : ptExactFS;
  // Isosurfaces: their count compiled in (the cell ray then keeps its
  // entry and exit faces), none of their code without them.
  const int isosurfaces = isosurfacesDrawn
    ? static_cast<int>(std::min<std::size_t>(frame.Isosurfaces.size(), MaxIsosurfaces))
    : 0;
  if (isosurfacesDrawn && frame.Isosurfaces.size() > MaxIsosurfaces && !this->WarnedIsosurfaces)
  {
    vtkWarningWithObjectMacro(owner, "The exact method draws at most "
        << MaxIsosurfaces << " isosurfaces; " << frame.Isosurfaces.size()
        << " are set: those of the " << MaxIsosurfaces << " lowest values are drawn.");
    this->WarnedIsosurfaces = true;
  }
  const std::string isosurfaceDefine =
    isosurfaces > 0 ? "#define PT_ISOSURFACES " + std::to_string(isosurfaces) + "\n" : "";
  vtkShaderProgram::Substitute(fragment, "//PT::CellRay::Dec",
    "#define PT_CELL_CHUNKS " + std::to_string(std::max(1, this->NumberOfChunks)) +
      "\n#define PT_CELL_TEXELS " + std::to_string(texelsPerCell) + "\n" +
      (smoothed ? "#define PT_SMOOTH_GRADIENT 1\n" : "") +
      (this->LinearTau ? "#define PT_LINEAR_TAU 1\n" : "") +
      (frame.OpaqueScene ? "#define PT_SCENE_DEPTH 1\n" : "") + isosurfaceDefine + ptCellRayFS);
  vtkShaderProgram::Substitute(fragment, "//PT::Isosurfaces::Dec",
    isosurfaces > 0 ? std::string(ptIsosurfacesFS) : std::string("\n"));
  // The lighting path and the number of lights are compiled in (llvmpipe
  // runs every branch of every fragment): one program per light count.
  vtkShaderProgram::Substitute(fragment, "//PT::Shading::Dec",
    shaded ? "#define PT_SHADING 1\n#define PT_SHADING_DEFAULT " +
        std::to_string(frame.Shading.DefaultLighting ? 1 : 0) + "\n#define PT_SHADING_LIGHTS " +
        std::to_string(frame.Shading.NumberOfLights) + "\n" + ptShadingFS
           : std::string("\n"));
  vtkShaderProgram* program =
    ABuffer::ReadyProgram(renWin, ptExactVS, fragment.c_str(), abuffer != nullptr);
  if (!program)
  {
    vtkErrorWithObjectMacro(owner, "Could not compile the exact method's shaders.");
    return nullptr;
  }
  this->SetCameraUniforms(program, frame);

  program->SetUniformi("tfCount", static_cast<int>(this->TransferScalars.size()));
  // Single precision holds unit distances in [1e-30, 1e30]; beyond them the
  // extinction of any visible opacity is as good as infinite (or zero)
  // over a cell either way, and 1e-300 would be 0 (a division by zero).
  program->SetUniformf("unitDistance",
    static_cast<float>(std::min(std::max(mesh.Transfer.GetUnitDistance(), 1e-30), 1e30)));
  program->SetUniformf("maximumOpacity", static_cast<float>(TransferFunction::MaximumOpacity));
  if (shaded)
  {
    this->SetShadingUniforms(program, frame.Shading);
  }
  if (isosurfaces > 0)
  {
    this->SetIsosurfaceUniforms(program, frame, isosurfaces);
  }

  // Every sampler bound: those of absent chunks to the first one's unit
  // (never read; two samplers of different types on one unit would be an
  // error).
  for (int k = 0; k < this->NumberOfChunks; ++k)
  {
    this->CellDataTexture[k]->Activate();
  }
  for (int k = 0; k < MaxCellChunks; ++k)
  {
    const int chunk = k < this->NumberOfChunks ? k : 0;
    program->SetUniformi(
      ("tetData" + std::to_string(k)).c_str(), this->CellDataTexture[chunk]->GetTextureUnit());
  }
  program->SetUniformi("cellsPerChunk", static_cast<int>(this->CellsPerChunk));
  this->TransferScalarTexture->Activate();
  program->SetUniformi("tfScalars", this->TransferScalarTexture->GetTextureUnit());
  this->TransferValueTexture->Activate();
  program->SetUniformi("tfValues", this->TransferValueTexture->GetTextureUnit());
  this->SceneDepth = sceneDepth;
  this->SceneDepth->Activate();
  program->SetUniformi("sceneDepth", this->SceneDepth->GetTextureUnit());

  if (abuffer)
  {
    abuffer->SetUniforms(program);
  }
  // The fragments clip their segments to the clipping range themselves
  // (ptExactFS.glsl), exactly; OpenGL's clipping at the near and far planes
  // would instead cut the covering polygons, whose depths are not the
  // segments', and under an extreme range (near 1e-300, far 1e300) every
  // vertex's depth rounds onto the far plane in single precision and may be
  // clipped. The side planes still clip (they keep w > 0).
  this->DepthClampWasOn = glIsEnabled(GL_DEPTH_CLAMP) == GL_TRUE;
  glEnable(GL_DEPTH_CLAMP);
  return program;
}

//------------------------------------------------------------------------------
// Mesh data, once per mesh and model matrix: per cell its centroid
// relative to the mesh centre, and its planes and scalar gradient relative
// to the centroid (single precision stays accurate for thin cells).
bool ExactPass::UploadCells(vtkOpenGLRenderWindow* renWin, const MeshCache& mesh,
  vtkObject* owner, bool interiorFaces, bool smoothed)
{
  // Isosurfaces: which of each cell's faces it shares with another cell
  // (bit k: face k, opposite vertex k), once per mesh; only there does a
  // segment's end snap onto an isovalue (glsl/ptIsosurfacesFS.glsl).
  if (interiorFaces && this->InteriorFacesFor != mesh.MeshBuiltFrom)
  {
    TetFaceAdjacency adjacency;
    BuildTetFaceAdjacency(mesh.TetPoints.data(), mesh.GetNumberOfCells(), mesh.World.data(),
      adjacency);
    this->InteriorFaces.assign(static_cast<std::size_t>(mesh.GetNumberOfCells()), 0);
    for (std::size_t c = 0; c < this->InteriorFaces.size(); ++c)
    {
      for (int k = 0; k < 4; ++k)
      {
        this->InteriorFaces[c] |= adjacency.Twin[4 * c + k] >= 0 ? (1u << k) : 0u;
      }
    }
    this->InteriorFacesFor = mesh.MeshBuiltFrom;
  }
  const bool faces = this->InteriorFacesFor == mesh.MeshBuiltFrom &&
    this->InteriorFaces.size() == static_cast<std::size_t>(mesh.GetNumberOfCells());
  const vtkIdType numPoints = mesh.GetNumberOfPoints();
  const vtkIdType numTets = mesh.GetNumberOfCells();
  double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  double hi[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], mesh.World[3 * i + k]);
      hi[k] = std::max(hi[k], mesh.World[3 * i + k]);
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    this->Center[k] = numPoints > 0 ? 0.5 * (lo[k] + hi[k]) : 0.0;
  }
  // Scalars, too, reach the GPU about the middle of their range and scaled
  // to [-1, 1], in double first: temperatures in kelvin or pressures with a
  // large offset keep their variation in single precision, and scalars
  // near 1e300 or 1e-300 (beyond single precision's range) their values.
  // The transfer function's scalars are mapped the same way
  // (UploadTransferFunction).
  double sLo = VTK_DOUBLE_MAX, sHi = -VTK_DOUBLE_MAX;
  for (double v : mesh.Scalars)
  {
    sLo = std::min(sLo, v);
    sHi = std::max(sHi, v);
  }
  if (mesh.Scalars.empty())
  {
    sLo = sHi = 0.0;
  }
  const double scalarOrigin = 0.5 * sLo + 0.5 * sHi; // no overflow near the double's limits
  const double halfRange = 0.5 * sHi - 0.5 * sLo;
  const double scalarScale = halfRange > 0.0 && std::isfinite(1.0 / halfRange) ? 1.0 / halfRange : 1.0;
  if (scalarOrigin != this->ScalarOrigin || scalarScale != this->ScalarScale ||
    sLo != this->ScalarRange[0] || sHi != this->ScalarRange[1])
  {
    this->ScalarOrigin = scalarOrigin;
    this->ScalarScale = scalarScale;
    this->ScalarRange[0] = sLo;
    this->ScalarRange[1] = sHi;
    this->TransferBuiltFrom = 0; // its scalars must move with the mapping
  }
  // The smoothed gradient: per point (ptPointGradients.h), in the GPU's
  // scalar units (a positive scale: the same normals).
  std::vector<double> pointGradients;
  if (smoothed)
  {
    ComputePointGradients(mesh.World.data(), numPoints, mesh.TetPoints.data(), numTets,
      mesh.Scalars.data(), scalarOrigin, scalarScale, pointGradients);
  }
  const std::size_t floatsPerCell = smoothed ? 36 : 24;
  // A chunk at a time, so that the CPU holds one chunk's copy at most.
  for (int k = 0; k < this->NumberOfChunks; ++k)
  {
    this->CellDataBuffer[k]->ReleaseGraphicsResources();
    this->CellDataTexture[k]->ReleaseGraphicsResources(renWin);
  }
  this->NumberOfChunks = 0;
  std::vector<float> cellData;
  for (vtkIdType chunkStart = 0; chunkStart < numTets; chunkStart += this->CellsPerChunk)
  {
    const vtkIdType chunkEnd = std::min(numTets, chunkStart + this->CellsPerChunk);
    cellData.assign(floatsPerCell * static_cast<std::size_t>(chunkEnd - chunkStart), 0.0f);
    vtkSMPTools::For(chunkStart, chunkEnd, [&](vtkIdType begin, vtkIdType end) {
      double p[4][3], sv[4];
      for (vtkIdType c = begin; c < end; ++c)
      {
        // The cell's centroid (rounded to float, as the shader sees it) is
        // the origin of its planes and gradient: the shader's distances to
        // the planes are then small numbers with all their digits.
        const vtkIdType* pts = &mesh.TetPoints[4 * c];
        float centroid[3];
        for (int k = 0; k < 3; ++k)
        {
          double sum = 0.0;
          for (int v = 0; v < 4; ++v)
          {
            sum += mesh.World[3 * pts[v] + k];
          }
          centroid[k] = static_cast<float>(0.25 * sum - this->Center[k]);
        }
        for (int v = 0; v < 4; ++v)
        {
          for (int k = 0; k < 3; ++k)
          {
            p[v][k] = mesh.World[3 * pts[v] + k] - this->Center[k] - centroid[k];
          }
          sv[v] = (mesh.Scalars[pts[v]] - scalarOrigin) * scalarScale;
        }
        TetraGeometry g;
        if (ComputeTetraGeometry(p, sv, g))
        {
          float* out = &cellData[floatsPerCell * static_cast<std::size_t>(c - chunkStart)];
          std::copy(&g.Planes[0][0], &g.Planes[0][0] + 16, out);
          std::copy(g.Gradient, g.Gradient + 4, out + 16);
          std::copy(centroid, centroid + 3, out + 20);
          out[23] = faces ? static_cast<float>(this->InteriorFaces[static_cast<std::size_t>(c)]) : 0.0f;
          if (smoothed)
          {
            // Texels 6 to 8: component i of the barycentric interpolation
            // of the points' gradients, linear in the position about the
            // centroid: G_i(x) = a_i . x + b_i (the linear field through
            // the 4 points' values, as the scalar's).
            for (int i = 0; i < 3; ++i)
            {
              double gi[4], a[3];
              for (int v = 0; v < 4; ++v)
              {
                gi[v] = pointGradients[3 * static_cast<std::size_t>(pts[v]) + i];
              }
              TetraScalarGradient(p, gi, a);
              float* row = out + 24 + 4 * i;
              for (int k = 0; k < 3; ++k)
              {
                row[k] = static_cast<float>(a[k]);
              }
              row[3] =
                static_cast<float>(gi[0] - (a[0] * p[0][0] + a[1] * p[0][1] + a[2] * p[0][2]));
            }
          }
        }
        else
        {
          // Flat: a plane no ray is inside (0 x + 1 > 0), or the zero
          // planes would hold every ray from the near plane to the far one.
          cellData[floatsPerCell * static_cast<std::size_t>(c - chunkStart) + 3] = 1.0f;
        }
      }
    });
    const int chunk = this->NumberOfChunks++;
    const bool uploaded =
      this->CellDataBuffer[chunk]->Upload(cellData, vtkOpenGLBufferObject::TextureBuffer);
    this->CellDataTexture[chunk]->SetContext(renWin);
    // A failed upload leaves the buffer without storage: every cell of the
    // chunk would read zeros (ptGLError.h).
    if (!uploaded ||
      !this->CellDataTexture[chunk]->CreateTextureBuffer(
        static_cast<unsigned int>(floatsPerCell / 4 * (chunkEnd - chunkStart)), 4, VTK_FLOAT,
        this->CellDataBuffer[chunk]) ||
      !CheckGLErrors(owner, "uploading the exact method's cell data",
        cellData.size() * sizeof(float)))
    {
      if (!uploaded)
      {
        vtkErrorWithObjectMacro(owner, "Could not upload the exact method's cell data.");
      }
      this->Uploaded = false;
      return false;
    }
  }
  this->GeometryBuiltFrom = mesh.WorldBuiltFrom;
  this->Uploaded = true;
  this->UploadedSmoothed = smoothed;
  return true;
}

// The transfer function's control points, where the reference splits its
// segments too (TransferFunction::LinearPieceBreaks), with colour and
// clamped opacity evaluated there: exactly piecewise linear between
// consecutive points. (Under VTK's opacity model an opacity of 1 is
// infinite extinction; the clamp keeps it finite, as the reference does.)
//
// A sampled colour (ParaView's default Diverging map, Lab maps: 4096 nodes,
// each a split of every segment) is first fitted within ColorFitTolerance
// per channel (TransferFunction::WithColorWithin), so the cost of a frame
// does not depend on the colour space. The pixel moves by at most that much:
// it is the colour weighted by opacities that sum to at most 1.
bool ExactPass::UploadTransferFunction(
  vtkOpenGLRenderWindow* renWin, const MeshCache& mesh, vtkObject* owner)
{
  constexpr double ColorFitTolerance = 1.0 / 1024.0; // a quarter of an 8-bit step
  const TransferFunction tf = mesh.Transfer.IsColorSampled()
    ? mesh.Transfer.WithColorWithin(ColorFitTolerance)
    : mesh.Transfer;
  // Only the part over the mesh's scalar range is ever evaluated (a cell's
  // scalars interpolate its vertices'): the nodes inside it and the
  // function's values at its ends, so that no node's mapped scalar
  // overflows single precision however far outside the range it lies.
  std::vector<double> nodes{ this->ScalarRange[0] };
  for (double x : tf.LinearPieceBreaks())
  {
    if (x > this->ScalarRange[0] && x < this->ScalarRange[1])
    {
      nodes.push_back(x);
    }
  }
  if (this->ScalarRange[1] > this->ScalarRange[0])
  {
    nodes.push_back(this->ScalarRange[1]);
  }
  this->TransferScalars.clear();
  this->TransferValues.clear();
  for (double x : nodes)
  {
    double rgb[3];
    tf.Color(x, rgb);
    this->TransferScalars.push_back(
      static_cast<float>((x - this->ScalarOrigin) * this->ScalarScale));
    this->TransferValues.push_back(static_cast<float>(rgb[0]));
    this->TransferValues.push_back(static_cast<float>(rgb[1]));
    this->TransferValues.push_back(static_cast<float>(rgb[2]));
    this->TransferValues.push_back(static_cast<float>(tf.ClampedOpacity(x)));
  }
  this->TransferScalarTexture->SetContext(renWin);
  this->TransferValueTexture->SetContext(renWin);
  if (!this->TransferScalarBuffer->Upload(
        this->TransferScalars, vtkOpenGLBufferObject::TextureBuffer) ||
    !this->TransferScalarTexture->CreateTextureBuffer(static_cast<unsigned int>(nodes.size()), 1,
      VTK_FLOAT, this->TransferScalarBuffer) ||
    !this->TransferValueBuffer->Upload(this->TransferValues, vtkOpenGLBufferObject::TextureBuffer) ||
    !this->TransferValueTexture->CreateTextureBuffer(static_cast<unsigned int>(nodes.size()), 4,
      VTK_FLOAT, this->TransferValueBuffer))
  {
    vtkErrorWithObjectMacro(owner, "Could not upload the exact method's transfer function.");
    this->TransferBuiltFrom = 0;
    return false;
  }
  if (!CheckGLErrors(owner, "uploading the exact method's transfer function",
        (this->TransferScalars.size() + this->TransferValues.size()) * sizeof(float)))
  {
    this->TransferBuiltFrom = 0;
    return false;
  }
  this->TransferBuiltFrom = mesh.ColorsBuiltFrom;
  return true;
}

// The camera, relative to the mesh centre.
void ExactPass::SetCameraUniforms(vtkShaderProgram* program, const FrameState& frame)
{
  const ViewTransform& view = frame.View;
  double shift[16] = { 1, 0, 0, this->Center[0], 0, 1, 0, this->Center[1], 0, 0, 1, this->Center[2],
    0, 0, 0, 1 };
  double worldToClip[16], clipToWorld[16];
  vtkMatrix4x4::Multiply4x4(view.GetWorldToClip(), shift, worldToClip);
  vtkMatrix4x4::Invert(worldToClip, clipToWorld);
  float clipToWorldGL[16];
  ToColumnMajor(clipToWorld, clipToWorldGL);
  program->SetUniformMatrix4x4("clipToWorld", clipToWorldGL);

  vtkCamera* cam = frame.Camera;
  double position[3], dop[3], range[2];
  cam->GetPosition(position);
  cam->GetDirectionOfProjection(dop);
  cam->GetClippingRange(range);
  // Each fragment's own ray, as two matrices applied to (NDC x, NDC y, 1),
  // computed in double; positions relative to the mesh centre. The
  // near-plane point of a pixel unprojects to h = x C0 + y C1 + (C3 - C2)
  // (C: columns of clipToWorld), h.w the same for every pixel. Perspective:
  // the direction from the eye, d = h.xyz - eye h.w, is linear in
  // (x, y, 1), and d . v is constant (v: the direction of projection; the
  // near plane is normal to it), so the ray's crossing of the plane through
  // the mesh centre normal to v, eye - d (eye . v) / (d . v), is linear too.
  // Parallel: the near-plane point h.xyz / h.w is linear; moved along v
  // onto that plane it still is. The shader's ray starts at that crossing,
  // near the mesh, not at an eye that may be a million units away, whose
  // digits the ray's closest point to a cell would lose in single precision.
  // The rays do not depend on the clipping range, but an extreme range makes
  // the projection singular even in double (near 1e-300 and far 1e300: its
  // z and w rows agree), so they are taken from a copy of the camera with
  // a moderate one.
  {
    const bool parallel = cam->GetParallelProjection() != 0;
    const double eyeRel[3] = { position[0] - this->Center[0], position[1] - this->Center[1],
      position[2] - this->Center[2] };
    vtkNew<vtkCamera> rayCamera;
    rayCamera->DeepCopy(cam);
    rayCamera->SetClippingRange(0.5 * cam->GetDistance(), 2.0 * cam->GetDistance());
    // The renderer's aspect, as the projection's (a reduced image keeps it).
    const double aspect = frame.ViewportSize[1] > 0
      ? static_cast<double>(frame.ViewportSize[0]) / frame.ViewportSize[1]
      : 1.0;
    double rayWorldToClip[16], rayClipToWorld[16];
    vtkMatrix4x4::Multiply4x4(
      rayCamera->GetCompositeProjectionTransformMatrix(aspect, -1, 1)->GetData(), shift,
      rayWorldToClip);
    vtkMatrix4x4::Invert(rayWorldToClip, rayClipToWorld);
    double column[3][4];
    for (int r = 0; r < 4; ++r)
    {
      column[0][r] = rayClipToWorld[4 * r + 0];
      column[1][r] = rayClipToWorld[4 * r + 1];
      column[2][r] = rayClipToWorld[4 * r + 3] - rayClipToWorld[4 * r + 2];
    }
    double direction[3][3]; // perspective: h.xyz - eye h.w
    double origin[3][3];    // the crossing of the mesh centre's plane
    for (int c = 0; c < 3; ++c)
    {
      for (int k = 0; k < 3; ++k)
      {
        direction[c][k] = column[c][k] - eyeRel[k] * column[c][3];
      }
    }
    // Any positive multiple of the direction serves (the shader normalises
    // it, and the crossing below does not depend on it): scaled to at most 1,
    // as an extreme clipping range (near 1e-300) makes clipToWorld's entries
    // overflow single precision.
    double largest = 0.0;
    for (const auto& col : direction)
    {
      for (double v : col)
      {
        largest = std::max(largest, std::abs(v));
      }
    }
    if (largest > 0.0 && std::isfinite(largest))
    {
      for (auto& col : direction)
      {
        for (double& v : col)
        {
          v /= largest;
        }
      }
    }
    if (parallel)
    {
      // Near-plane points h.xyz / h.w, moved along the view onto the plane.
      for (int c = 0; c < 3; ++c)
      {
        double p[3];
        for (int k = 0; k < 3; ++k)
        {
          p[k] = column[c][k] / column[2][3];
        }
        // (The x and y columns are normal to v already: this keeps them.)
        const double along = vtkMath::Dot(p, dop);
        for (int k = 0; k < 3; ++k)
        {
          origin[c][k] = p[k] - along * dop[k];
        }
      }
    }
    else
    {
      const double dv = vtkMath::Dot(direction[2], dop);
      const double scale = dv != 0.0 ? -vtkMath::Dot(eyeRel, dop) / dv : 0.0;
      for (int c = 0; c < 3; ++c)
      {
        for (int k = 0; k < 3; ++k)
        {
          origin[c][k] = scale * direction[c][k] + (c == 2 ? eyeRel[k] : 0.0);
        }
      }
    }
    // The direction must point away from the eye (h.w's sign is the inverse's choice).
    const double sign = (!parallel && vtkMath::Dot(direction[2], dop) < 0.0) ? -1.0 : 1.0;
    float directionGL[9], originGL[9];
    for (int c = 0; c < 3; ++c)
    {
      for (int k = 0; k < 3; ++k)
      {
        directionGL[3 * c + k] = static_cast<float>(sign * direction[c][k]);
        originGL[3 * c + k] = static_cast<float>(origin[c][k]);
      }
    }
    program->SetUniformMatrix3x3("pixelDirection", directionGL);
    program->SetUniformMatrix3x3("pixelOrigin", originGL);
  }
  // The clipping planes' distances along v from the mesh centre's plane:
  // differences of large numbers when the eye is far, taken in double.
  const double centerRel[3] = { this->Center[0] - position[0], this->Center[1] - position[1],
    this->Center[2] - position[2] };
  const float viewDirection[3] = { static_cast<float>(dop[0]), static_cast<float>(dop[1]),
    static_cast<float>(dop[2]) };
  program->SetUniform3f("viewDirection", viewDirection);
  const double centerDepth = vtkMath::Dot(centerRel, dop);
  program->SetUniformf("nearOffset", static_cast<float>(range[0] - centerDepth));
  program->SetUniformf("farOffset", static_cast<float>(range[1] - centerDepth));
  program->SetUniformi("parallelProjection", cam->GetParallelProjection() ? 1 : 0);
  const float viewport[4] = { 0.0f, 0.0f, static_cast<float>(frame.Size[0]),
    static_cast<float>(frame.Size[1]) };
  program->SetUniform4f("viewport", viewport);
}

// The lighting model's uniforms (glsl/ptShadingFS.glsl), world coordinates
// (the shader's are the world's shifted to the mesh centre: directions are
// the same).
void ExactPass::SetShadingUniforms(vtkShaderProgram* program, const ShadingModel& shading)
{
  program->SetUniformi("shadingTwoSided", shading.TwoSided ? 1 : 0);
  const float coefficients[4] = { static_cast<float>(shading.Ambient),
    static_cast<float>(shading.Diffuse), static_cast<float>(shading.Specular),
    static_cast<float>(shading.SpecularPower) };
  program->SetUniform4f("shadingCoefficients", coefficients);
  float direction[MaxShadingLights][3], ambient[MaxShadingLights][3],
    diffuse[MaxShadingLights][3], specular[MaxShadingLights][3];
  for (int i = 0; i < MaxShadingLights; ++i)
  {
    const ShadingLight& light = shading.Lights[i];
    for (int k = 0; k < 3; ++k)
    {
      direction[i][k] = static_cast<float>(light.Direction[k]);
      ambient[i][k] = static_cast<float>(light.Ambient[k]);
      diffuse[i][k] = static_cast<float>(light.Diffuse[k]);
      specular[i][k] = static_cast<float>(light.Specular[k]);
    }
  }
  program->SetUniform3fv("shadingLightDirection", MaxShadingLights, direction);
  program->SetUniform3fv("shadingLightAmbient", MaxShadingLights, ambient);
  program->SetUniform3fv("shadingLightDiffuse", MaxShadingLights, diffuse);
  program->SetUniform3fv("shadingLightSpecular", MaxShadingLights, specular);
}

// The isosurfaces' uniforms (glsl/ptIsosurfacesFS.glsl): values mapped as
// the scalars ((s - origin) * scale, in [-1, 1]), premultiplied colours.
// An end on an interior face within 8 float steps of 1 of an isovalue
// snaps onto it: above the rounding of a shared face's scalar in the two
// cells (isosurfaces on the faces of integer data are drawn once,
// Accuracy_isosurfaces_layers_faces), and small, since a ray whose scalar
// only comes that close to v and turns back is then taken to touch it
// (two crossings where there are none).
void ExactPass::SetIsosurfaceUniforms(
  vtkShaderProgram* program, const FrameState& frame, int count)
{
  std::vector<float> values(static_cast<std::size_t>(count));
  std::vector<float> colors(4 * static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i)
  {
    const Isosurface& s = frame.Isosurfaces[static_cast<std::size_t>(i)];
    values[i] = static_cast<float>((s.Value - this->ScalarOrigin) * this->ScalarScale);
    for (int k = 0; k < 3; ++k)
    {
      colors[4 * i + k] = static_cast<float>(s.Opacity * s.Color[k]);
    }
    colors[4 * i + 3] = static_cast<float>(s.Opacity);
  }
  program->SetUniform1fv("isoValues", count, values.data());
  program->SetUniform4fv("isoColors", count, reinterpret_cast<const float(*)[4]>(colors.data()));
  program->SetUniformf("isoSnap", 8.0f * std::numeric_limits<float>::epsilon());
}

bool ExactPass::DrawBatch(vtkShaderProgram* program, const ABuffer*, vtkObject* owner)
{
  // The chunks' vertices, concatenated in order by the upload itself: the
  // buffer is allocated, then filled a chunk at a time.
  const std::size_t floatBytes = sizeof(float);
  this->VertexBuffer->GenerateBuffer(vtkOpenGLBufferObject::ArrayBuffer);
  this->VertexBuffer->Bind();
  const std::size_t vertexBytes = ExactVertexFloats * this->BatchVertices * floatBytes;
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertexBytes), nullptr, GL_STREAM_DRAW);
  if (!CheckGLErrors(owner, "allocating the exact method's vertex buffer", vertexBytes))
  {
    return false;
  }
  std::size_t offset = 0;
  for (std::size_t c = 0; c < this->BatchChunks; ++c)
  {
    const std::vector<float>& chunk = this->ChunkVertices[c];
    if (!chunk.empty())
    {
      glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(offset * floatBytes),
        static_cast<GLsizeiptr>(chunk.size() * floatBytes), chunk.data());
      offset += chunk.size();
    }
  }
  this->VAO->Bind();
  if (this->AttributesBoundFor != program)
  {
    this->VAO->ReleaseGraphicsResources();
    this->VAO->Bind();
    const int stride = ExactVertexFloats * sizeof(float);
    this->VAO->AddAttributeArray(
      program, this->VertexBuffer, "clipPosition", 0, stride, VTK_FLOAT, 4, false);
    // An integer attribute needs glVertexAttribIPointer, which the VAO
    // class does not issue; set on the bound VAO, it is recorded there.
    const GLint location =
      glGetAttribLocation(static_cast<GLuint>(program->GetHandle()), "cellIndex");
    if (location >= 0)
    {
      this->VertexBuffer->Bind();
      glEnableVertexAttribArray(static_cast<GLuint>(location));
      glVertexAttribIPointer(static_cast<GLuint>(location), 1, GL_INT, stride,
        reinterpret_cast<const void*>(4 * sizeof(float)));
    }
    this->AttributesBoundFor = program;
  }
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(this->BatchVertices));
  this->VAO->Release();
  return true;
}

void ExactPass::End()
{
  if (!this->DepthClampWasOn)
  {
    glDisable(GL_DEPTH_CLAMP);
  }
  this->SceneDepth->Deactivate();
  this->SceneDepth = nullptr;
  this->TransferValueTexture->Deactivate();
  this->TransferScalarTexture->Deactivate();
  for (int k = 0; k < this->NumberOfChunks; ++k)
  {
    this->CellDataTexture[k]->Deactivate();
  }
}

void ExactPass::ReleaseGraphicsResources(vtkWindow* window)
{
  this->VAO->ReleaseGraphicsResources();
  this->AttributesBoundFor = nullptr;
  this->VertexBuffer->ReleaseGraphicsResources();
  for (int k = 0; k < MaxCellChunks; ++k)
  {
    this->CellDataBuffer[k]->ReleaseGraphicsResources();
    this->CellDataTexture[k]->ReleaseGraphicsResources(window);
  }
  this->NumberOfChunks = 0;
  this->TransferScalarBuffer->ReleaseGraphicsResources();
  this->TransferScalarTexture->ReleaseGraphicsResources(window);
  this->TransferValueBuffer->ReleaseGraphicsResources();
  this->TransferValueTexture->ReleaseGraphicsResources(window);
  this->Uploaded = false;
  this->TransferBuiltFrom = 0;
}

} // namespace pt
