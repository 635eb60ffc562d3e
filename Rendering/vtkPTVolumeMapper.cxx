#include "vtkPTVolumeMapper.h"

#include "ptCoveringPolygon.h"
#include "ptRayIntegration.h"
#include "ptTetraGeometry.h"
#include "ptTetraClassification.h"
#include "ptThickPoint.h"
#include "ptTransferFunction.h"
#include "ptViewTransform.h"
#include "ptViewpoint.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellDataToPointData.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPTCellCentroidSort.h"
#include "vtkPTMPVOSort.h"
#include "vtkPTTetrahedralize.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

// Shaders, embedded at build time from glsl/.
#include "ptABufferDec.h"
#include "ptABufferFS.h"
#include "ptABufferResolveCS.h"
#include "ptCompositeFS.h"
#include "ptExactFS.h"
#include "ptExactVS.h"
#include "ptFullScreenVS.h"
#include "ptTrianglesFS.h"
#include "ptTrianglesVS.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace
{
// One vertex of the triangle buffer: NDC position, colour, opacity.
constexpr int FloatsPerVertex = 7;
// Each tetrahedron owns 5 vertices (its 4 corners and the thick vertex) and
// 4 triangle slots; unused slots are collapsed onto one vertex.
constexpr int VerticesPerTetrahedron = 5;
constexpr int IndicesPerTetrahedron = 12;
// Both methods make and draw the cells' primitives in batches of this many
// cells (in visibility order), so that the per-frame buffers stay the same
// size whatever the mesh's: classic 188 bytes a cell, 49 MB a batch, exact
// about half that, and as much again in the OpenGL driver's copy.
constexpr vtkIdType CellsPerBatch = 1 << 18;

// The frame's cells a batch at a time, in visibility order: make(first,
// last) fills the buffers with the primitives of slots [first, last) and
// says whether there is anything to draw; draw() draws them, and the driver
// is let start on them while the next batch is made. Making counts to
// makeTime (the decompose stage). After each batch goOn(fraction of the
// cells done) reports progress and, between two batches, says whether to go
// on (abort); returns false when it stopped the frame.
template <typename Make, typename Draw, typename GoOn>
bool InBatches(vtkIdType numCells, double& makeTime, Make make, Draw draw, GoOn goOn)
{
  vtkNew<vtkTimerLog> timer;
  for (vtkIdType first = 0; first < numCells; first += CellsPerBatch)
  {
    const vtkIdType last = std::min(numCells, first + CellsPerBatch);
    timer->StartTimer();
    const bool any = make(first, last);
    timer->StopTimer();
    makeTime += timer->GetElapsedTime();
    if (any)
    {
      draw();
      glFlush();
    }
    if (!goOn(static_cast<double>(last) / static_cast<double>(numCells)) && last < numCells)
    {
      return false;
    }
  }
  return true;
}
}

struct vtkPTVolumeMapper::Internals
{
  // --- Mesh (changes with the input) ---
  vtkSmartPointer<vtkUnstructuredGrid> Tetrahedra;
  vtkMTimeType MeshBuiltFrom = 0; // input MTime the mesh was built from
  vtkDataSet* MeshInput = nullptr;
  std::vector<vtkIdType> TetPoints; // 4 point ids per tetrahedron
  std::vector<double> Scalars;      // one per point
  std::string ScalarKey;            // array selection the scalars came from

  // --- Colours (change with the property or the scalars) ---
  pt::TransferFunction Transfer;
  vtkMTimeType ColorsBuiltFrom = 0;
  std::vector<float> PointColor; // rgb per point
  std::vector<double> PointTau;  // extinction per point
  // Cells whose whole scalar range maps to zero opacity cannot change the
  // image: they are neither decomposed nor drawn.
  std::vector<unsigned char> CellVisible;

  // --- The orderings (the user's VisibilitySort, when set, replaces them) ---
  vtkNew<vtkPTCellCentroidSort> CentroidSort;
  vtkNew<vtkPTMPVOSort> MPVOSort;

  // --- Per-frame buffers, kept allocated between frames ---
  std::vector<double> World; // world coordinates per point
  vtkMTimeType WorldBuiltFrom = 0;
  std::vector<double> NDC;       // view coordinates per point
  std::vector<unsigned char> InFront; // vertex in front of the eye plane
  std::vector<unsigned char> Outcode; // frustum planes a vertex lies outside of
  std::vector<vtkIdType> Order;  // back-to-front cell order (generic sorts)
  const vtkIdType* OrderPtr = nullptr;
  std::vector<float> Vertices;           // one batch of the classic method's
  std::vector<std::uint32_t> Indices;    // triangles (CellsPerBatch cells)
  double BatchDecomposeTime = 0;         // this frame's time decomposing batches

  // --- The exact method ---
  double Center[3] = { 0, 0, 0 };          // origin of the GPU's coordinates
  vtkMTimeType ExactGeometryBuiltFrom = 0; // world points' stamp
  std::vector<float> CellData;             // 6 vec4 per cell: ptTetraGeometry about the centroid, centroid
  std::vector<double> Clip;                // per frame, per point: clip coordinates
  std::vector<double> Pixel;               // per frame, per point: window position
  std::vector<unsigned char> Coverable;    // per frame, per point: usable in a covering polygon
  std::vector<std::size_t> ExactOffsets;   // per frame, per slot: first vertex
  std::vector<float> ExactVertices;        // per frame: clip position and cell (exact below 2^24)
  vtkMTimeType ExactTransferBuiltFrom = 0;
  std::vector<float> TransferScalars;      // union of control points
  std::vector<float> TransferValues;       // r, g, b, opacity at each

  // --- OpenGL resources ---
  vtkNew<vtkOpenGLBufferObject> VBO;
  vtkNew<vtkOpenGLBufferObject> IBO;
  vtkNew<vtkOpenGLVertexArrayObject> VAO;
  vtkShaderProgram* TriangleProgram = nullptr;
  vtkShaderProgram* AttributesBoundFor = nullptr;
  vtkNew<vtkOpenGLFramebufferObject> Framebuffer;
  vtkNew<vtkTextureObject> SceneDepth;
  vtkNew<vtkOpenGLVertexArrayObject> FullScreenVAO;
  vtkNew<vtkOpenGLVertexArrayObject> ExactVAO;
  vtkShaderProgram* ExactAttributesBoundFor = nullptr;
  vtkNew<vtkOpenGLBufferObject> ExactVertexBuffer;
  vtkNew<vtkOpenGLBufferObject> CellDataBuffer;
  vtkNew<vtkTextureObject> CellDataTexture;
  vtkNew<vtkOpenGLBufferObject> TransferScalarBuffer;
  vtkNew<vtkTextureObject> TransferScalarTexture;
  vtkNew<vtkOpenGLBufferObject> TransferValueBuffer;
  vtkNew<vtkTextureObject> TransferValueTexture;
  bool ExactUploaded = false;
  // The A-buffer: per-pixel list heads, two counters, fragment nodes.
  GLuint ABufferHeads = 0;
  GLuint ABufferCounters = 0;
  GLuint ABufferNodes = 0;
  std::size_t ABufferCapacity = 0; // nodes
  GLuint ResolveProgram = 0;
  bool WarnedNoABuffer = false;
  int ABufferSize[2] = { 0, 0 };

  int BufferSize[2] = { 0, 0 };
  int DepthFormat = -1;
  vtkNew<vtkImageData> VolumeImage; // CaptureVolumeImage: the float buffer read back
  bool DepthAttached = false;
  vtkWindow* Context = nullptr;
};

namespace
{
// Section 2.3: the renderer's camera as a world -> clip transform, with the
// eye as a point (perspective) or the direction towards the viewer (parallel).
pt::ViewTransform CameraView(vtkRenderer* ren)
{
  vtkCamera* cam = ren->GetActiveCamera();
  int width, height, x0, y0;
  ren->GetTiledSizeAndOrigin(&width, &height, &x0, &y0);
  const double aspect = height > 0 ? static_cast<double>(width) / height : 1.0;
  double worldToClip[16];
  vtkMatrix4x4::DeepCopy(worldToClip, cam->GetCompositeProjectionTransformMatrix(aspect, -1, 1));
  pt::ViewTransform view;
  view.SetWorldToClip(worldToClip);
  double eye[4];
  pt::ViewpointInDataCoordinates(cam, nullptr, eye); // world coordinates: no model transform
  view.SetEye(eye);
  return view;
}

// A fragment shader with PT_OUTPUT bound to blending into the colour buffer,
// or to appending to the A-buffer (which needs GLSL 4.30).
std::string FragmentSource(const char* source, bool abuffer)
{
  std::string fs = source;
  if (abuffer)
  {
    vtkShaderProgram::Substitute(fs, "//VTK::System::Dec", "#version 430 core");
    vtkShaderProgram::Substitute(fs, "//PT::Output::Dec", ptABufferFS);
    vtkShaderProgram::Substitute(fs, "//PT::ABuffer::Dec", ptABufferDec);
  }
  else
  {
    vtkShaderProgram::Substitute(
      fs, "//PT::Output::Dec", "//VTK::Output::Dec\n#define PT_OUTPUT(c, key) gl_FragData[0] = c");
  }
  return fs;
}

// The vertex shader to go with FragmentSource.
std::string VertexSource(const char* source, bool abuffer)
{
  std::string vs = source;
  if (abuffer)
  {
    vtkShaderProgram::Substitute(vs, "//VTK::System::Dec", "#version 430 core");
  }
  return vs;
}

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
} // namespace

vtkStandardNewMacro(vtkPTVolumeMapper);

vtkPTVolumeMapper::vtkPTVolumeMapper()
  : Impl(new Internals)
{
}

vtkPTVolumeMapper::~vtkPTVolumeMapper()
{
  this->SetVisibilitySort(nullptr);
}

vtkCxxSetObjectMacro(vtkPTVolumeMapper, VisibilitySort, vtkVisibilitySort);

const char* vtkPTVolumeMapper::GetMethodName(int method)
{
  switch (method)
  {
    case CLASSIC:
      return "classic";
    case EXACT:
      return "exact";
    default:
      return nullptr;
  }
}

const char* vtkPTVolumeMapper::GetOrderingName(int ordering)
{
  switch (ordering)
  {
    case ORDERING_AUTOMATIC:
      return "automatic";
    case ORDERING_CENTROID:
      return "centroid";
    case ORDERING_MPVO:
      return "mpvo";
    case ORDERING_ORDER_INDEPENDENT:
      return "order-independent";
    case ORDERING_CUSTOM:
      return "custom";
    default:
      return nullptr;
  }
}

int vtkPTVolumeMapper::GetOrderingFromName(const char* name)
{
  for (int ordering = ORDERING_AUTOMATIC; ordering <= ORDERING_ORDER_INDEPENDENT; ++ordering)
  {
    if (name && std::string(name) == GetOrderingName(ordering))
    {
      return ordering;
    }
  }
  return -1;
}

int vtkPTVolumeMapper::GetMethodFromName(const char* name)
{
  for (int method = CLASSIC; method <= EXACT; ++method)
  {
    if (name && std::string(name) == GetMethodName(method))
    {
      return method;
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
// Section 2.1: the method works on tetrahedra with point scalars. Anything
// else is tetrahedralized once per input change; cell scalars are refused or
// averaged to the points.
bool vtkPTVolumeMapper::UpdateMesh()
{
  Internals& impl = *this->Impl;
  vtkDataSet* input = this->GetDataSetInput();
  if (!input)
  {
    vtkErrorMacro("No input.");
    return false;
  }
  const std::string key = std::to_string(this->ScalarMode) + "|" +
    std::to_string(this->ArrayAccessMode) + "|" + std::to_string(this->ArrayId) + "|" +
    (this->ArrayName ? this->ArrayName : "") + "|" + std::to_string(this->VectorMode) + "|" +
    std::to_string(this->VectorComponent) + "|" + std::to_string(this->CellScalarsToPoints);
  if (impl.Tetrahedra && impl.MeshInput == input && impl.MeshBuiltFrom == input->GetMTime() &&
    impl.ScalarKey == key)
  {
    return true;
  }
  impl.Tetrahedra = nullptr;
  impl.ColorsBuiltFrom = 0;
  impl.WorldBuiltFrom = 0;

  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(
    input, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
  if (!scalars)
  {
    vtkErrorMacro("No scalars to render: the input has no "
      << (this->ArrayName && *this->ArrayName ? std::string("array named '") + this->ArrayName + "'"
                                               : std::string("active point scalars"))
      << ". Select a point array with SelectScalarArray and SetScalarModeToUsePointFieldData.");
    return false;
  }
  const int numComponents = scalars->GetNumberOfComponents();
  if (this->VectorMode == COMPONENT && this->VectorComponent >= numComponents)
  {
    vtkErrorMacro("VectorComponent " << this->VectorComponent << " is out of range: array '"
                                     << (scalars->GetName() ? scalars->GetName() : "") << "' has "
                                     << numComponents << " component(s).");
    return false;
  }

  vtkSmartPointer<vtkDataSet> pointSource = input;
  if (cellFlag != 0)
  {
    if (!this->CellScalarsToPoints)
    {
      vtkErrorMacro("Scalars '" << (scalars->GetName() ? scalars->GetName() : "")
                                << "' are cell data; projected tetrahedra interpolate point "
                                   "scalars. Convert them with vtkCellDataToPointData (ParaView: "
                                   "Cell Data to Point Data) or turn CellScalarsToPoints on.");
      return false;
    }
    // Average the cell array to the points, on a shallow copy: the input is
    // never modified.
    vtkSmartPointer<vtkDataSet> copy = vtk::TakeSmartPointer(input->NewInstance());
    copy->ShallowCopy(input);
    copy->GetPointData()->Initialize();
    copy->GetCellData()->Initialize();
    copy->GetCellData()->AddArray(scalars);
    vtkNew<vtkCellDataToPointData> toPoints;
    toPoints->SetInputData(copy);
    toPoints->Update();
    pointSource = toPoints->GetOutput();
    scalars = pointSource->GetPointData()->GetArray(scalars->GetName());
    if (!scalars)
    {
      vtkErrorMacro("Averaging the cell scalars to the points failed.");
      return false;
    }
  }

  // Tetrahedra: pass through, or split.
  vtkUnstructuredGrid* ug = vtkUnstructuredGrid::SafeDownCast(pointSource);
  bool allTetrahedra = false;
  if (ug)
  {
    vtkUnsignedCharArray* types = ug->GetDistinctCellTypesArray();
    allTetrahedra = ug->GetNumberOfCells() == 0 ||
      (types && types->GetNumberOfTuples() == 1 && types->GetValue(0) == VTK_TETRA);
  }
  if (allTetrahedra)
  {
    impl.Tetrahedra = ug;
  }
  else
  {
    vtkNew<vtkPTTetrahedralize> tetrahedralize;
    tetrahedralize->SetInputData(pointSource);
    tetrahedralize->Update();
    impl.Tetrahedra = tetrahedralize->GetOutput();
    if (!impl.Tetrahedra || impl.Tetrahedra->GetNumberOfPoints() != pointSource->GetNumberOfPoints())
    {
      vtkErrorMacro("Tetrahedralizing the input failed.");
      impl.Tetrahedra = nullptr;
      return false;
    }
  }

  vtkUnstructuredGrid* tets = impl.Tetrahedra;
  const vtkIdType numTets = tets->GetNumberOfCells();
  impl.TetPoints.resize(4 * static_cast<std::size_t>(numTets));
  vtkCellArray* cells = tets->GetCells();
  {
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < numTets; ++c)
    {
      vtkIdType npts;
      const vtkIdType* pts;
      cells->GetCellAtId(c, npts, pts, ids);
      if (npts != 4)
      {
        vtkErrorMacro("Cell " << c << " of the tetrahedral mesh has " << npts << " points.");
        impl.Tetrahedra = nullptr;
        return false;
      }
      std::copy(pts, pts + 4, impl.TetPoints.begin() + 4 * c);
    }
  }

  const vtkIdType numPoints = tets->GetNumberOfPoints();
  impl.Scalars.resize(static_cast<std::size_t>(numPoints));
  const bool magnitude = this->VectorMode == MAGNITUDE && numComponents > 1;
  const int component = std::min(this->VectorComponent, numComponents - 1);
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    if (magnitude)
    {
      double sum = 0;
      for (int k = 0; k < numComponents; ++k)
      {
        const double v = scalars->GetComponent(i, k);
        sum += v * v;
      }
      impl.Scalars[i] = std::sqrt(sum);
    }
    else
    {
      impl.Scalars[i] = scalars->GetComponent(i, component);
    }
  }

  impl.MeshInput = input;
  impl.MeshBuiltFrom = input->GetMTime();
  impl.ScalarKey = key;
  return true;
}

//------------------------------------------------------------------------------
// The transfer function (section 2.5's particle colour and density tables):
// colour and extinction at every vertex, once per property change.
bool vtkPTVolumeMapper::UpdateColors(vtkVolume* vol)
{
  Internals& impl = *this->Impl;
  vtkVolumeProperty* property = vol->GetProperty();
  const vtkMTimeType stamp = std::max(property->GetMTime(), this->GetMTime());
  if (impl.ColorsBuiltFrom != 0 && impl.ColorsBuiltFrom >= stamp)
  {
    return true;
  }
  std::string error;
  if (!impl.Transfer.FromVolumeProperty(property, 0, error))
  {
    vtkErrorMacro("Bad volume property: " << error << ".");
    return false;
  }
  impl.Transfer.SetOpacityModel(this->OpacityModel == OPACITY_MODEL_LINEAR_TAU
      ? pt::OpacityModel::LinearTau
      : pt::OpacityModel::Vtk);
  const vtkIdType numPoints = static_cast<vtkIdType>(impl.Scalars.size());
  impl.PointColor.resize(3 * static_cast<std::size_t>(numPoints));
  impl.PointTau.resize(static_cast<std::size_t>(numPoints));
  const pt::TransferFunction& tf = impl.Transfer;
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    double rgb[3];
    for (vtkIdType i = begin; i < end; ++i)
    {
      tf.Color(impl.Scalars[i], rgb);
      impl.PointColor[3 * i + 0] = static_cast<float>(rgb[0]);
      impl.PointColor[3 * i + 1] = static_cast<float>(rgb[1]);
      impl.PointColor[3 * i + 2] = static_cast<float>(rgb[2]);
      impl.PointTau[i] = tf.Extinction(impl.Scalars[i]);
    }
  });
  const vtkIdType numTets = static_cast<vtkIdType>(impl.TetPoints.size() / 4);
  impl.CellVisible.resize(static_cast<std::size_t>(numTets));
  vtkSMPTools::For(0, numTets, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType c = begin; c < end; ++c)
    {
      const vtkIdType* pts = &impl.TetPoints[4 * c];
      double lo = impl.Scalars[pts[0]], hi = lo;
      for (int v = 1; v < 4; ++v)
      {
        lo = std::min(lo, impl.Scalars[pts[v]]);
        hi = std::max(hi, impl.Scalars[pts[v]]);
      }
      impl.CellVisible[c] = tf.MaximumOpacityOver(lo, hi) > 0.0;
    }
  });
  impl.ColorsBuiltFrom = stamp;
  return true;
}

//------------------------------------------------------------------------------
// World coordinates of the mesh points through the volume's model matrix,
// kept while the mesh and the matrix are unchanged.
void vtkPTVolumeMapper::UpdateWorldPoints(vtkVolume* vol)
{
  Internals& impl = *this->Impl;
  vtkUnstructuredGrid* tets = impl.Tetrahedra;
  const vtkIdType numPoints = tets->GetNumberOfPoints();
  vtkMatrix4x4* model = vol->GetMatrix();
  const vtkMTimeType worldStamp = std::max(model->GetMTime(), impl.MeshBuiltFrom);
  if (impl.WorldBuiltFrom != worldStamp || impl.World.size() != 3 * static_cast<std::size_t>(numPoints))
  {
    impl.World.resize(3 * static_cast<std::size_t>(numPoints));
    vtkPoints* points = tets->GetPoints();
    double m[16];
    vtkMatrix4x4::DeepCopy(m, model);
    vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
      double p[3];
      for (vtkIdType i = begin; i < end; ++i)
      {
        points->GetPoint(i, p);
        double* w = &impl.World[3 * i];
        const double h = m[12] * p[0] + m[13] * p[1] + m[14] * p[2] + m[15];
        for (int r = 0; r < 3; ++r)
        {
          w[r] = (m[4 * r] * p[0] + m[4 * r + 1] * p[1] + m[4 * r + 2] * p[2] + m[4 * r + 3]) / h;
        }
      }
    });
    impl.WorldBuiltFrom = worldStamp;
  }

}

vtkPTMPVOSort* vtkPTVolumeMapper::GetMPVOSort()
{
  return this->Impl->MPVOSort;
}

//------------------------------------------------------------------------------
bool vtkPTVolumeMapper::SortCells(vtkRenderer* ren, vtkVolume* vol)
{
  Internals& impl = *this->Impl;
  // The sort: the user's, else the one Ordering names. The A-buffer needs
  // an order only for its fallback, and MPVO is also what tells automatic
  // ordering whether the mesh is convex and acyclic.
  vtkVisibilitySort* sort = this->VisibilitySort;
  if (!sort)
  {
    sort = (this->Ordering == ORDERING_CENTROID)
      ? static_cast<vtkVisibilitySort*>(impl.CentroidSort)
      : static_cast<vtkVisibilitySort*>(impl.MPVOSort);
  }
  sort->SetInput(impl.Tetrahedra);
  sort->SetCamera(ren->GetActiveCamera());
  sort->SetModelTransform(vol->GetMatrix());
  sort->SetDirectionToBackToFront();
  this->LastNumberOfCellsInCycles = 0;
  if (auto* centroid = vtkPTCellCentroidSort::SafeDownCast(sort))
  {
    // Fast path: the whole order at once, no batching.
    centroid->InitTraversal();
    impl.OrderPtr = centroid->GetOrder();
    this->LastOrderingUsed = ORDERING_CENTROID;
    return centroid->GetOrderSize() == impl.Tetrahedra->GetNumberOfCells();
  }
  if (auto* mpvo = vtkPTMPVOSort::SafeDownCast(sort))
  {
    mpvo->InitTraversal();
    impl.OrderPtr = mpvo->GetOrder();
    this->LastNumberOfCellsInCycles = mpvo->GetNumberOfCellsInCycles();
    this->LastOrderingUsed = ORDERING_MPVO;
    if (this->Ordering == ORDERING_ORDER_INDEPENDENT ||
      (this->Ordering == ORDERING_AUTOMATIC && !this->VisibilitySort &&
        (!mpvo->GetMeshIsConvex() || this->LastNumberOfCellsInCycles > 0)))
    {
      this->LastOrderingUsed = ORDERING_ORDER_INDEPENDENT;
    }
    return impl.OrderPtr && mpvo->GetOrderSize() == impl.Tetrahedra->GetNumberOfCells();
  }
  sort->SetMaxCellsReturned(VTK_INT_MAX);
  sort->InitTraversal();
  impl.Order.clear();
  while (vtkIdTypeArray* batch = sort->GetNextCells())
  {
    const vtkIdType* ids = batch->GetPointer(0);
    impl.Order.insert(impl.Order.end(), ids, ids + batch->GetNumberOfTuples());
  }
  impl.OrderPtr = impl.Order.data();
  this->LastOrderingUsed =
    this->Ordering == ORDERING_ORDER_INDEPENDENT ? ORDERING_ORDER_INDEPENDENT : ORDERING_CUSTOM;
  if (static_cast<vtkIdType>(impl.Order.size()) != impl.Tetrahedra->GetNumberOfCells())
  {
    vtkErrorMacro("The visibility sort returned " << impl.Order.size() << " cells for a mesh of "
                                                  << impl.Tetrahedra->GetNumberOfCells() << ".");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
// Section 2.3 for every point, once per frame: view coordinates, in front of
// the eye or not, frustum outcode. The cells are decomposed afterwards, a
// batch at a time, as they are drawn (DecomposeTetrahedra).
void vtkPTVolumeMapper::ProjectTetrahedra(vtkRenderer* ren)
{
  Internals& impl = *this->Impl;
  vtkUnstructuredGrid* tets = impl.Tetrahedra;
  const vtkIdType numPoints = tets->GetNumberOfPoints();

  // Section 2.3: the view transform and the eye.
  const pt::ViewTransform view = CameraView(ren);
  const double* eye = view.GetEye();

  impl.NDC.resize(3 * static_cast<std::size_t>(numPoints));
  impl.InFront.resize(static_cast<std::size_t>(numPoints));
  impl.Outcode.resize(static_cast<std::size_t>(numPoints));
  const bool parallel = eye[3] == 0.0;
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      const double w = view.Project(&impl.World[3 * i], &impl.NDC[3 * i]);
      impl.InFront[i] = parallel || w > 0.0;
      impl.Outcode[i] = view.Outcode(&impl.World[3 * i]);
    }
  });
  this->ResetCellCounters();
}

// The counts of the frame's cells, before a pass over them adds to them.
void vtkPTVolumeMapper::ResetCellCounters()
{
  this->NumberOfTrianglesDrawn = 0;
  this->NumberOfCellsOutsideView = 0;
  this->NumberOfCellsBehindEye = 0;
  this->NumberOfDegenerateCells = 0;
  this->NumberOfTransparentCells = 0;
}

//------------------------------------------------------------------------------
// Sections 2.2 to 2.5 for the cells in slots [first, last) of the visibility
// order: classify, decompose around the thick point, integrate at the thick
// vertex. Slot i of the batch's buffers belongs to the (first + i)-th cell
// of the order, so drawing the buffers in sequence composites back to
// front. Adds to the frame's counters.
void vtkPTVolumeMapper::DecomposeTetrahedra(vtkRenderer* ren, vtkIdType first, vtkIdType last)
{
  Internals& impl = *this->Impl;
  const pt::ViewTransform view = CameraView(ren);
  const double* eye = view.GetEye();
  const std::size_t batch = static_cast<std::size_t>(last - first);
  impl.Vertices.resize(batch * VerticesPerTetrahedron * FloatsPerVertex);
  impl.Indices.resize(batch * IndicesPerTetrahedron);

  std::atomic<vtkIdType> triangles(0), behindEye(0), degenerate(0), transparent(0), outside(0);
  const pt::IntegrationForm form =
    this->IntegrationForm == LINEAR ? pt::IntegrationForm::Linear : pt::IntegrationForm::Exponential;
  const vtkIdType* order = impl.OrderPtr;
  const pt::TransferFunction& tf = impl.Transfer;

  vtkSMPTools::For(first, last, [&](vtkIdType begin, vtkIdType end) {
    vtkIdType localTriangles = 0, localBehind = 0, localDegenerate = 0, localTransparent = 0,
              localOutside = 0;
    double world[4][3], ndc[4][3], scalar[4];
    for (vtkIdType slot = begin; slot < end; ++slot)
    {
      const vtkIdType cell = order[slot];
      const vtkIdType* pts = &impl.TetPoints[4 * cell];
      const std::size_t local = static_cast<std::size_t>(slot - first);
      float* vert = &impl.Vertices[local * VerticesPerTetrahedron * FloatsPerVertex];
      std::uint32_t* idx = &impl.Indices[local * IndicesPerTetrahedron];
      const std::uint32_t base = static_cast<std::uint32_t>(local * VerticesPerTetrahedron);

      bool inFront = true;
      for (int v = 0; v < 4; ++v)
      {
        const vtkIdType p = pts[v];
        inFront = inFront && impl.InFront[p];
        for (int k = 0; k < 3; ++k)
        {
          world[v][k] = impl.World[3 * p + k];
          ndc[v][k] = impl.NDC[3 * p + k];
        }
        scalar[v] = impl.Scalars[p];
      }

      pt::ProjectedTetrahedron projected;
      bool drawn = false;
      if (!impl.CellVisible[cell])
      {
        ++localTransparent;
      }
      else if (impl.Outcode[pts[0]] & impl.Outcode[pts[1]] & impl.Outcode[pts[2]] &
        impl.Outcode[pts[3]])
      {
        ++localOutside;
      }
      else if (!inFront)
      {
        ++localBehind;
      }
      else
      {
        // Section 2.2. A near-degenerate case the tolerance cannot place in
        // one of the five classes is classified again with exact signs.
        pt::TetraClassification cls = pt::ClassifyTetrahedron(world, eye);
        if (cls.Class == pt::TetraClass::Degenerate && cls.NumberOfPlus + cls.NumberOfMinus > 0)
        {
          cls = pt::ClassifyTetrahedron(world, eye, 0.0);
        }
        if (!pt::DecomposeTetrahedron(cls, world, ndc, scalar, view, projected))
        {
          ++localDegenerate;
        }
        else
        {
          drawn = true;
        }
      }

      // The four corners: on the outline, zero thickness, opacity 0, the
      // colour of their own scalar (section 2.6).
      for (int v = 0; v < 4; ++v)
      {
        const vtkIdType p = pts[v];
        float* out = vert + v * FloatsPerVertex;
        out[0] = static_cast<float>(ndc[v][0]);
        out[1] = static_cast<float>(ndc[v][1]);
        out[2] = static_cast<float>(ndc[v][2]);
        out[3] = impl.PointColor[3 * p + 0];
        out[4] = impl.PointColor[3 * p + 1];
        out[5] = impl.PointColor[3 * p + 2];
        out[6] = 0.0f;
      }

      float* thick = vert + pt::ThickVertex * FloatsPerVertex;
      double alpha = 0.0;
      if (drawn)
      {
        // Section 2.5 at the thick vertex.
        const double tauFront = tf.Extinction(projected.FrontScalar);
        const double tauBack = tf.Extinction(projected.BackScalar);
        alpha = pt::SegmentOpacity(form, projected.Thickness, tauFront, tauBack);
        double cFront[3], cBack[3], c[3];
        tf.Color(projected.FrontScalar, cFront);
        tf.Color(projected.BackScalar, cBack);
        pt::SegmentColor(cFront, cBack, c);
        thick[0] = static_cast<float>(projected.ThickNDC[0]);
        thick[1] = static_cast<float>(projected.ThickNDC[1]);
        thick[2] = static_cast<float>(projected.ThickNDC[2]);
        thick[3] = static_cast<float>(c[0]);
        thick[4] = static_cast<float>(c[1]);
        thick[5] = static_cast<float>(c[2]);
        thick[6] = static_cast<float>(alpha);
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
  });

  // Keep only the triangles that exist, in order: empty slots cost the
  // rasterizer triangle setup even though they cover no pixel.
  std::size_t kept = 0;
  std::uint32_t* indices = impl.Indices.data();
  const std::size_t numSlots = impl.Indices.size() / 3;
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
  impl.Indices.resize(3 * kept);

  this->NumberOfTrianglesDrawn += triangles;
  this->NumberOfCellsOutsideView += outside;
  this->NumberOfCellsBehindEye += behindEye;
  this->NumberOfDegenerateCells += degenerate;
  this->NumberOfTransparentCells += transparent;
}

//------------------------------------------------------------------------------
// Section 2.6: draw the triangles back to front into a float RGBA buffer,
// testing against the depth of the opaque geometry already drawn, then
// composite that buffer over the render window.
bool vtkPTVolumeMapper::DrawTriangles(vtkRenderer* ren)
{
  Internals& impl = *this->Impl;
  vtkOpenGLRenderWindow* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!renWin)
  {
    vtkErrorMacro("vtkPTVolumeMapper needs an OpenGL render window.");
    return false;
  }
  if (impl.Context && impl.Context != renWin)
  {
    this->ReleaseGraphicsResources(impl.Context);
  }
  impl.Context = renWin;
  vtkOpenGLState* ostate = renWin->GetState();

  int width, height, x0, y0;
  ren->GetTiledSizeAndOrigin(&width, &height, &x0, &y0);
  if (width <= 0 || height <= 0)
  {
    return true;
  }

  // The opaque scene's depth: blitted from the framebuffer the renderer
  // draws into (it may be multisampled, so no texture copy) into a depth
  // attachment of the same format, which then depth tests our triangles.
  GLint depthBits = 24, depthComponentType = GL_UNSIGNED_NORMALIZED;
  glGetFramebufferAttachmentParameteriv(GL_READ_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
    GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depthBits);
  glGetFramebufferAttachmentParameteriv(GL_READ_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
    GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &depthComponentType);
  int depthFormat = vtkTextureObject::Fixed24;
  if (depthComponentType == GL_FLOAT)
  {
    depthFormat = vtkTextureObject::Float32;
  }
  else if (depthBits == 32)
  {
    depthFormat = vtkTextureObject::Fixed32;
  }
  else if (depthBits == 16)
  {
    depthFormat = vtkTextureObject::Fixed16;
  }

  // The framebuffer the renderer draws into; PopulateFramebuffer below binds
  // ours to both targets, so the blit must name the scene's again.
  GLint sceneFramebuffer = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &sceneFramebuffer);
  ostate->PushFramebufferBindings();
  impl.Framebuffer->SetContext(renWin);
  impl.Framebuffer->Bind(GL_DRAW_FRAMEBUFFER);
  if (impl.BufferSize[0] != width || impl.BufferSize[1] != height ||
    impl.DepthFormat != depthFormat)
  {
    // 32-bit float colour: the paper warns that 8-bit alpha ruins small opacities.
    if (!impl.Framebuffer->PopulateFramebuffer(width, height, true, 1, VTK_FLOAT, false, 0, 0))
    {
      ostate->PopFramebufferBindings();
      vtkErrorMacro("Could not create a floating-point framebuffer of " << width << " x " << height);
      return false;
    }
    impl.SceneDepth->ReleaseGraphicsResources(renWin);
    impl.SceneDepth->SetContext(renWin);
    impl.SceneDepth->AllocateDepth(width, height, depthFormat);
    impl.Framebuffer->AddDepthAttachment(impl.SceneDepth);
    impl.DepthAttached = true;
    impl.BufferSize[0] = width;
    impl.BufferSize[1] = height;
    impl.DepthFormat = depthFormat;
  }
  impl.Framebuffer->Bind(GL_DRAW_FRAMEBUFFER);
  impl.Framebuffer->ActivateDrawBuffers(1);
  if (!impl.DepthAttached)
  {
    impl.Framebuffer->AddDepthAttachment(impl.SceneDepth);
    impl.Framebuffer->Bind(GL_DRAW_FRAMEBUFFER);
    impl.DepthAttached = true;
  }
  ostate->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<unsigned int>(sceneFramebuffer));
  ostate->vtkglBlitFramebuffer(
    x0, y0, x0 + width, y0 + height, 0, 0, width, height, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  if (this->Method == EXACT)
  {
    // The exact method reads the depth in its fragment shader: it must not
    // stay attached to the framebuffer being drawn.
    impl.Framebuffer->RemoveDepthAttachment();
    impl.Framebuffer->Bind(GL_DRAW_FRAMEBUFFER);
    impl.DepthAttached = false;
  }
  bool ok = true;

  {
    vtkOpenGLState::ScopedglViewport savedViewport(ostate);
    vtkOpenGLState::ScopedglClearColor savedClear(ostate);
    vtkOpenGLState::ScopedglEnableDisable savedScissor(ostate, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglEnableDisable savedDepthTest(ostate, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable savedBlend(ostate, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable savedCull(ostate, GL_CULL_FACE);
    vtkOpenGLState::ScopedglBlendFuncSeparate savedBlendFunc(ostate);
    vtkOpenGLState::ScopedglDepthMask savedDepthMask(ostate);
    vtkOpenGLState::ScopedglDepthFunc savedDepthFunc(ostate);

    ostate->vtkglViewport(0, 0, width, height);
    ostate->vtkglDisable(GL_SCISSOR_TEST);
    ostate->vtkglClearColor(0.f, 0.f, 0.f, 0.f);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
    ostate->vtkglDepthMask(GL_FALSE);
    ostate->vtkglDisable(GL_CULL_FACE);
    ostate->vtkglEnable(GL_BLEND);
    // Premultiplied "over": C_new = alpha C + (1 - alpha) C_old.
    ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

    this->LastFrameFellBack = false;
    // The A-buffer needs OpenGL 4.3 (shader storage buffers, compute
    // shaders); without it the frame is drawn in MPVO order.
    if (this->LastOrderingUsed == ORDERING_ORDER_INDEPENDENT && !GLEW_VERSION_4_3)
    {
      if (!impl.WarnedNoABuffer)
      {
        vtkWarningMacro("The order-independent A-buffer needs OpenGL 4.3; this context has "
          "less, so cells are drawn in MPVO order.");
        impl.WarnedNoABuffer = true;
      }
      this->LastOrderingUsed = ORDERING_MPVO;
    }
    const bool orderIndependent = this->LastOrderingUsed == ORDERING_ORDER_INDEPENDENT;
    // The A-buffer; a second try when the lists outgrew their storage but
    // the budget allows more.
    bool resolved = false;
    for (int attempt = 0; orderIndependent && !resolved && !this->LastFrameFellBack &&
         !this->LastRenderAborted && attempt < 2;
         ++attempt)
    {
      if (!this->BeginABuffer(width, height))
      {
        this->LastFrameFellBack = true;
        break;
      }
      ostate->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      ok = this->Method == EXACT ? this->DrawExact(ren) : this->DrawClassic(ren);
      ostate->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      resolved = ok && !this->LastRenderAborted && this->ResolveABuffer(ren, width, height);
    }
    if (orderIndependent && !resolved && !this->LastRenderAborted)
    {
      this->LastFrameFellBack = true;
    }
    if ((this->LastFrameFellBack || !orderIndependent) && !this->LastRenderAborted)
    {
      // Cell order (also the fallback when the A-buffer overflowed).
      ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
      ok = this->Method == EXACT ? this->DrawExact(ren) : this->DrawClassic(ren);
    }
  }
  if (ok && this->CaptureVolumeImage)
  {
    // Whichever path drew it (cell order, the A-buffer's resolve, or the
    // fallback), the float buffer holds the volume now, and only until the
    // next frame clears it.
    this->ReadVolumeImage(width, height);
  }
  ostate->PopFramebufferBindings();
  if (!ok || this->LastRenderAborted)
  {
    return ok; // an aborted frame shows none of the volume, not part of it
  }

  // Composite over the render window (its viewport was restored above).
  {
    vtkOpenGLState::ScopedglEnableDisable savedDepthTest(ostate, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable savedBlend(ostate, GL_BLEND);
    vtkOpenGLState::ScopedglBlendFuncSeparate savedBlendFunc(ostate);
    vtkOpenGLState::ScopedglDepthMask savedDepthMask(ostate);
    ostate->vtkglDisable(GL_DEPTH_TEST);
    ostate->vtkglDepthMask(GL_FALSE);
    ostate->vtkglEnable(GL_BLEND);
    ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    vtkShaderProgram* composite =
      renWin->GetShaderCache()->ReadyShaderProgram(ptFullScreenVS, ptCompositeFS, "");
    if (!composite)
    {
      vtkErrorMacro("Could not compile the compositing shader.");
      return false;
    }
    vtkTextureObject* color = impl.Framebuffer->GetColorAttachmentAsTextureObject(0);
    color->Activate();
    composite->SetUniformi("volumeColor", color->GetTextureUnit());
    const int origin[2] = { x0, y0 };
    composite->SetUniform2i("viewportOrigin", origin);
    impl.FullScreenVAO->Bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    impl.FullScreenVAO->Release();
    color->Deactivate();
  }
  if (this->SynchronizeTiming)
  {
    glFinish();
  }
  return true;
}

//------------------------------------------------------------------------------
// After a batch: progress, then, unless it was the last (fraction 1), the
// render window's abort check (its AbortCheckEvent, at most 5 a second) and
// the mapper's AbortExecute. Observers may render or change the context, so
// the framebuffer bindings are saved around them and the batches' program is
// bound again.
bool vtkPTVolumeMapper::ContinueFrame(
  vtkOpenGLRenderWindow* renWin, vtkShaderProgram* program, double fraction)
{
  vtkOpenGLState* ostate = renWin->GetState();
  ostate->PushFramebufferBindings();
  this->UpdateProgress(fraction);
  const bool abort = fraction < 1.0 && (renWin->CheckAbortStatus() || this->CheckAbort());
  renWin->MakeCurrent();
  ostate->PopFramebufferBindings();
  renWin->GetShaderCache()->ReadyShaderProgram(program);
  if (abort)
  {
    this->LastRenderAborted = true;
  }
  return !abort;
}

//------------------------------------------------------------------------------
// Section 2.6 for the classic method: the triangles carry colour and opacity
// per vertex, Gouraud shaded; the hardware depth test against the opaque
// scene's depth (section 4) keeps what lies behind opaque surfaces out.
bool vtkPTVolumeMapper::DrawClassic(vtkRenderer* ren)
{
  Internals& impl = *this->Impl;
  vtkOpenGLRenderWindow* renWin = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow());
  vtkOpenGLState* ostate = renWin->GetState();
  // Depth tested against the opaque geometry, never written: the triangles
  // are transparent and overlap.
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_LEQUAL);
  const bool abuffer =
    this->LastOrderingUsed == ORDERING_ORDER_INDEPENDENT && !this->LastFrameFellBack;
  vtkShaderProgram* program = renWin->GetShaderCache()->ReadyShaderProgram(
    VertexSource(ptTrianglesVS, abuffer).c_str(), FragmentSource(ptTrianglesFS, abuffer).c_str(), "");
  if (!program)
  {
    vtkErrorMacro("Could not compile the projected-tetrahedra shaders.");
    return false;
  }
  this->ResetCellCounters();
  InBatches(
    impl.Tetrahedra->GetNumberOfCells(), impl.BatchDecomposeTime,
    [&](vtkIdType first, vtkIdType last) {
      this->DecomposeTetrahedra(ren, first, last);
      return !impl.Indices.empty();
    },
    [&]() {
      impl.VAO->Bind();
      impl.VBO->Upload(impl.Vertices, vtkOpenGLBufferObject::ArrayBuffer);
      impl.IBO->Upload(impl.Indices, vtkOpenGLBufferObject::ElementArrayBuffer);
      this->DrawBatch(program, abuffer);
    },
    [&](double fraction) { return this->ContinueFrame(renWin, program, fraction); });
  return true;
}

// One batch of the classic method's triangles, uploaded in VBO and IBO.
void vtkPTVolumeMapper::DrawBatch(vtkShaderProgram* program, bool abuffer)
{
  Internals& impl = *this->Impl;
  if (impl.AttributesBoundFor != program)
  {
    impl.VAO->ReleaseGraphicsResources();
    impl.VAO->Bind();
    const size_t stride = FloatsPerVertex * sizeof(float);
    impl.VAO->AddAttributeArray(program, impl.VBO, "ndcPosition", 0, stride, VTK_FLOAT, 3, false);
    impl.VAO->AddAttributeArray(
      program, impl.VBO, "colorAlpha", 3 * sizeof(float), stride, VTK_FLOAT, 4, false);
    impl.AttributesBoundFor = program;
  }
  if (abuffer)
  {
    program->SetUniformi("abufferWidth", impl.BufferSize[0]);
    glUniform1ui(program->FindUniform("abufferCapacity"), static_cast<GLuint>(impl.ABufferCapacity));
  }
  impl.IBO->Bind();
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(impl.Indices.size()), GL_UNSIGNED_INT, nullptr);
  impl.IBO->Release();
  impl.VAO->Release();
}

//------------------------------------------------------------------------------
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
// Each vertex is 5 floats: clip coordinates and the cell's index. Here, per
// point, what the cells' primitives are made of; SelectExactBatch makes
// them, a batch of cells at a time, as DrawExact draws them.
namespace
{
constexpr double CoverageMargin = 1.0 / 32.0; // pixels; snapping moves vertices 1/512
constexpr double CoverageGuardBand = 64.0;    // |NDC| beyond which a cell draws its back faces
constexpr int ExactVertexFloats = 5;
}

void vtkPTVolumeMapper::SelectExactPrimitives(vtkRenderer* ren)
{
  Internals& impl = *this->Impl;
  const vtkIdType numPoints = impl.Tetrahedra->GetNumberOfPoints();
  const pt::ViewTransform view = CameraView(ren);
  int width, height, x0, y0;
  ren->GetTiledSizeAndOrigin(&width, &height, &x0, &y0);

  // Per point: clip coordinates, pixel position, frustum outcode, and
  // whether it may take part in a covering polygon.
  impl.Outcode.resize(static_cast<std::size_t>(numPoints));
  impl.Clip.resize(4 * static_cast<std::size_t>(numPoints));
  impl.Pixel.resize(2 * static_cast<std::size_t>(numPoints));
  impl.Coverable.resize(static_cast<std::size_t>(numPoints));
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      double* c = &impl.Clip[4 * i];
      view.ToClip(&impl.World[3 * i], c);
      impl.Outcode[i] = pt::ViewTransform::ClipOutcode(c);
      const bool inFront = c[3] > 0.0 && c[2] >= -c[3];
      const double x = inFront ? c[0] / c[3] : 0.0;
      const double y = inFront ? c[1] / c[3] : 0.0;
      impl.Coverable[i] = inFront && std::abs(x) <= CoverageGuardBand &&
        std::abs(y) <= CoverageGuardBand;
      impl.Pixel[2 * i] = 0.5 * (x + 1.0) * width;
      impl.Pixel[2 * i + 1] = 0.5 * (y + 1.0) * height;
    }
  });
  this->ResetCellCounters();
}

//------------------------------------------------------------------------------
// The exact method's primitives for the cells in slots [first, last) of the
// visibility order (see SelectExactPrimitives), into ExactVertices; adds to
// the frame's counters.
void vtkPTVolumeMapper::SelectExactBatch(vtkRenderer* ren, vtkIdType first, vtkIdType last)
{
  Internals& impl = *this->Impl;
  const pt::ViewTransform view = CameraView(ren);
  const double* eye = view.GetEye();
  int width, height, x0, y0;
  ren->GetTiledSizeAndOrigin(&width, &height, &x0, &y0);

  // The primitives of the cell in slot `slot`: the number of vertices, and
  // the vertices themselves when out is given. Counted once, then written
  // at each slot's offset, so that the output stays in visibility order.
  enum Skip : int
  {
    DRAWN = 0,
    TRANSPARENT_CELL,
    OUTSIDE_VIEW,
    FLAT_CELL
  };
  auto cellPrimitives = [&](vtkIdType slot, float* out, int& skip) -> int {
    const vtkIdType cell = impl.OrderPtr[slot];
    const vtkIdType* pts = &impl.TetPoints[4 * cell];
    skip = DRAWN;
    if (!impl.CellVisible[cell])
    {
      skip = TRANSPARENT_CELL;
      return 0;
    }
    if (impl.Outcode[pts[0]] & impl.Outcode[pts[1]] & impl.Outcode[pts[2]] & impl.Outcode[pts[3]])
    {
      skip = OUTSIDE_VIEW;
      return 0;
    }
    double world[4][3];
    for (int v = 0; v < 4; ++v)
    {
      std::copy(&impl.World[3 * pts[v]], &impl.World[3 * pts[v]] + 3, world[v]);
    }
    const pt::TetraClassification cls = pt::ClassifyTetrahedron(world, eye);
    if (cls.NumberOfPlus + cls.NumberOfMinus + cls.NumberOfZero == 0)
    {
      skip = FLAT_CELL;
      return 0;
    }
    const float cellIndex = static_cast<float>(cell);
    auto emit = [&](int n, const double* clip) {
      if (out)
      {
        float* o = out + ExactVertexFloats * n;
        for (int k = 0; k < 4; ++k)
        {
          o[k] = static_cast<float>(clip[k]);
        }
        o[4] = cellIndex;
      }
    };
    if (impl.Coverable[pts[0]] && impl.Coverable[pts[1]] && impl.Coverable[pts[2]] &&
      impl.Coverable[pts[3]])
    {
      double pixels[4][2], polygon[4][2];
      for (int v = 0; v < 4; ++v)
      {
        pixels[v][0] = impl.Pixel[2 * pts[v]];
        pixels[v][1] = impl.Pixel[2 * pts[v] + 1];
      }
      const int n = pt::CoveringPolygon(pixels, CoverageMargin, polygon);
      if (out)
      {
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
          emit(count++, &impl.Clip[4 * pts[pt::TetraFaceVertices[f][k]]]);
        }
      }
    }
    return count;
  };

  // Offsets are local to the batch: slot first + i at ExactOffsets[i].
  const vtkIdType batch = last - first;
  impl.ExactOffsets.resize(static_cast<std::size_t>(batch) + 1);
  std::atomic<vtkIdType> degenerate(0), transparent(0), outside(0);
  vtkSMPTools::For(first, last, [&](vtkIdType begin, vtkIdType end) {
    vtkIdType counts[4] = { 0, 0, 0, 0 };
    for (vtkIdType slot = begin; slot < end; ++slot)
    {
      int skip;
      impl.ExactOffsets[slot - first + 1] =
        static_cast<std::size_t>(cellPrimitives(slot, nullptr, skip));
      ++counts[skip];
    }
    transparent += counts[TRANSPARENT_CELL];
    outside += counts[OUTSIDE_VIEW];
    degenerate += counts[FLAT_CELL];
  });
  impl.ExactOffsets[0] = 0;
  for (vtkIdType i = 0; i < batch; ++i)
  {
    impl.ExactOffsets[i + 1] += impl.ExactOffsets[i];
  }
  const std::size_t vertices = impl.ExactOffsets[batch];
  impl.ExactVertices.resize(ExactVertexFloats * vertices);
  vtkSMPTools::For(first, last, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType slot = begin; slot < end; ++slot)
    {
      const std::size_t offset = impl.ExactOffsets[slot - first];
      if (impl.ExactOffsets[slot - first + 1] > offset)
      {
        int skip;
        cellPrimitives(slot, &impl.ExactVertices[ExactVertexFloats * offset], skip);
      }
    }
  });
  this->NumberOfTrianglesDrawn += static_cast<vtkIdType>(vertices / 3);
  this->NumberOfDegenerateCells += degenerate;
  this->NumberOfTransparentCells += transparent;
  this->NumberOfCellsOutsideView += outside;
}

//------------------------------------------------------------------------------
// The exact method's fragments integrate the pixel ray through their cell:
// see glsl/ptExactFS.glsl.
bool vtkPTVolumeMapper::DrawExact(vtkRenderer* ren)
{
  Internals& impl = *this->Impl;
  vtkOpenGLRenderWindow* renWin = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow());
  vtkOpenGLState* ostate = renWin->GetState();
  ostate->vtkglDisable(GL_DEPTH_TEST);

  // Mesh data, once per mesh and model matrix: per cell its centroid
  // relative to the mesh centre, and its planes and scalar gradient relative
  // to the centroid (single precision stays accurate for thin cells).
  if (impl.ExactGeometryBuiltFrom != impl.WorldBuiltFrom || !impl.ExactUploaded)
  {
    const vtkIdType numPoints = impl.Tetrahedra->GetNumberOfPoints();
    const vtkIdType numTets = impl.Tetrahedra->GetNumberOfCells();
    double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
    double hi[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
    for (vtkIdType i = 0; i < numPoints; ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = std::min(lo[k], impl.World[3 * i + k]);
        hi[k] = std::max(hi[k], impl.World[3 * i + k]);
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      impl.Center[k] = numPoints > 0 ? 0.5 * (lo[k] + hi[k]) : 0.0;
    }
    impl.CellData.assign(24 * static_cast<std::size_t>(numTets), 0.0f);
    vtkSMPTools::For(0, numTets, [&](vtkIdType begin, vtkIdType end) {
      double p[4][3], sv[4];
      for (vtkIdType c = begin; c < end; ++c)
      {
        // The cell's centroid (rounded to float, as the shader sees it) is
        // the origin of its planes and gradient: the shader's distances to
        // the planes are then small numbers with all their digits.
        const vtkIdType* pts = &impl.TetPoints[4 * c];
        float centroid[3];
        for (int k = 0; k < 3; ++k)
        {
          double sum = 0.0;
          for (int v = 0; v < 4; ++v)
          {
            sum += impl.World[3 * pts[v] + k];
          }
          centroid[k] = static_cast<float>(0.25 * sum - impl.Center[k]);
        }
        for (int v = 0; v < 4; ++v)
        {
          for (int k = 0; k < 3; ++k)
          {
            p[v][k] = impl.World[3 * pts[v] + k] - impl.Center[k] - centroid[k];
          }
          sv[v] = impl.Scalars[pts[v]];
        }
        pt::TetraGeometry g;
        if (pt::ComputeTetraGeometry(p, sv, g))
        {
          float* out = &impl.CellData[24 * static_cast<std::size_t>(c)];
          std::copy(&g.Planes[0][0], &g.Planes[0][0] + 16, out);
          std::copy(g.Gradient, g.Gradient + 4, out + 16);
          std::copy(centroid, centroid + 3, out + 20);
        }
      }
    });
    impl.CellDataBuffer->Upload(impl.CellData, vtkOpenGLBufferObject::TextureBuffer);
    impl.CellDataTexture->SetContext(renWin);
    impl.CellDataTexture->CreateTextureBuffer(
      static_cast<unsigned int>(6 * numTets), 4, VTK_FLOAT, impl.CellDataBuffer);
    impl.ExactGeometryBuiltFrom = impl.WorldBuiltFrom;
    impl.ExactUploaded = true;
  }

  // The transfer function's control points, where the reference splits its
  // segments too (pt::TransferFunction::LinearPieceBreaks), with colour and
  // clamped opacity evaluated there: exactly piecewise linear between
  // consecutive points. (Under VTK's opacity model an opacity of 1 is
  // infinite extinction; the clamp keeps it finite, as the reference does.)
  if (impl.ExactTransferBuiltFrom != impl.ColorsBuiltFrom)
  {
    const pt::TransferFunction& tf = impl.Transfer;
    const std::vector<double> nodes = tf.LinearPieceBreaks();
    impl.TransferScalars.clear();
    impl.TransferValues.clear();
    for (double x : nodes)
    {
      double rgb[3];
      tf.Color(x, rgb);
      impl.TransferScalars.push_back(static_cast<float>(x));
      impl.TransferValues.push_back(static_cast<float>(rgb[0]));
      impl.TransferValues.push_back(static_cast<float>(rgb[1]));
      impl.TransferValues.push_back(static_cast<float>(rgb[2]));
      impl.TransferValues.push_back(static_cast<float>(tf.ClampedOpacity(x)));
    }
    impl.TransferScalarBuffer->Upload(impl.TransferScalars, vtkOpenGLBufferObject::TextureBuffer);
    impl.TransferScalarTexture->SetContext(renWin);
    impl.TransferScalarTexture->CreateTextureBuffer(static_cast<unsigned int>(nodes.size()), 1,
      VTK_FLOAT, impl.TransferScalarBuffer);
    impl.TransferValueBuffer->Upload(impl.TransferValues, vtkOpenGLBufferObject::TextureBuffer);
    impl.TransferValueTexture->SetContext(renWin);
    impl.TransferValueTexture->CreateTextureBuffer(static_cast<unsigned int>(nodes.size()), 4,
      VTK_FLOAT, impl.TransferValueBuffer);
    impl.ExactTransferBuiltFrom = impl.ColorsBuiltFrom;
  }
  const bool abuffer =
    this->LastOrderingUsed == ORDERING_ORDER_INDEPENDENT && !this->LastFrameFellBack;
  vtkShaderProgram* program = renWin->GetShaderCache()->ReadyShaderProgram(
    VertexSource(ptExactVS, abuffer).c_str(), FragmentSource(ptExactFS, abuffer).c_str(), "");
  if (!program)
  {
    vtkErrorMacro("Could not compile the exact method's shaders.");
    return false;
  }

  // Camera, relative to the mesh centre.
  const pt::ViewTransform view = CameraView(ren);
  double shift[16] = { 1, 0, 0, impl.Center[0], 0, 1, 0, impl.Center[1], 0, 0, 1, impl.Center[2],
    0, 0, 0, 1 };
  double worldToClip[16], clipToWorld[16];
  vtkMatrix4x4::Multiply4x4(view.GetWorldToClip(), shift, worldToClip);
  vtkMatrix4x4::Invert(worldToClip, clipToWorld);
  float clipToWorldGL[16];
  ToColumnMajor(clipToWorld, clipToWorldGL);
  program->SetUniformMatrix4x4("clipToWorld", clipToWorldGL);

  vtkCamera* cam = ren->GetActiveCamera();
  double position[3], dop[3], range[2];
  cam->GetPosition(position);
  cam->GetDirectionOfProjection(dop);
  cam->GetClippingRange(range);
  // Each fragment's own ray, as a matrix applied to (NDC x, NDC y, 1): the
  // near-plane point unprojects to h = x C0 + y C1 + (C3 - C2) (C: columns
  // of clipToWorld). Under perspective the direction from the eye,
  // h.xyz - eye h.w, is linear in (x, y, 1); under parallel projection the
  // ray's origin h.xyz / h.w is (h.w is constant). Computed in double.
  {
    const bool parallel = cam->GetParallelProjection() != 0;
    const double eyeRel[3] = { position[0] - impl.Center[0], position[1] - impl.Center[1],
      position[2] - impl.Center[2] };
    double column[3][4];
    for (int r = 0; r < 4; ++r)
    {
      column[0][r] = clipToWorld[4 * r + 0];
      column[1][r] = clipToWorld[4 * r + 1];
      column[2][r] = clipToWorld[4 * r + 3] - clipToWorld[4 * r + 2];
    }
    double ray[3][3];
    for (int c = 0; c < 3; ++c)
    {
      for (int k = 0; k < 3; ++k)
      {
        ray[c][k] = parallel ? column[c][k] / column[2][3] : column[c][k] - eyeRel[k] * column[c][3];
      }
    }
    // The direction must point away from the eye (h.w's sign is the inverse's choice).
    const double sign = (!parallel && vtkMath::Dot(ray[2], dop) < 0.0) ? -1.0 : 1.0;
    float rayGL[9];
    for (int c = 0; c < 3; ++c)
    {
      for (int k = 0; k < 3; ++k)
      {
        rayGL[3 * c + k] = static_cast<float>(sign * ray[c][k]);
      }
    }
    program->SetUniformMatrix3x3("pixelRay", rayGL);
  }
  const float eyeRelative[3] = { static_cast<float>(position[0] - impl.Center[0]),
    static_cast<float>(position[1] - impl.Center[1]),
    static_cast<float>(position[2] - impl.Center[2]) };
  const float viewDirection[3] = { static_cast<float>(dop[0]), static_cast<float>(dop[1]),
    static_cast<float>(dop[2]) };
  program->SetUniform3f("eye", eyeRelative);
  program->SetUniform3f("viewDirection", viewDirection);
  program->SetUniformi("parallelProjection", cam->GetParallelProjection() ? 1 : 0);
  program->SetUniformf("nearDistance", static_cast<float>(range[0]));
  int width, height, x0, y0;
  ren->GetTiledSizeAndOrigin(&width, &height, &x0, &y0);
  const float viewport[4] = { 0.0f, 0.0f, static_cast<float>(width), static_cast<float>(height) };
  program->SetUniform4f("viewport", viewport);

  program->SetUniformi("tfCount", static_cast<int>(impl.TransferScalars.size()));
  program->SetUniformf("unitDistance", static_cast<float>(impl.Transfer.GetUnitDistance()));
  program->SetUniformi("opacityModel", this->OpacityModel == OPACITY_MODEL_LINEAR_TAU ? 1 : 0);
  program->SetUniformf("maximumOpacity", static_cast<float>(pt::TransferFunction::MaximumOpacity));

  impl.CellDataTexture->Activate();
  program->SetUniformi("tetData", impl.CellDataTexture->GetTextureUnit());
  impl.TransferScalarTexture->Activate();
  program->SetUniformi("tfScalars", impl.TransferScalarTexture->GetTextureUnit());
  impl.TransferValueTexture->Activate();
  program->SetUniformi("tfValues", impl.TransferValueTexture->GetTextureUnit());
  impl.SceneDepth->Activate();
  program->SetUniformi("sceneDepth", impl.SceneDepth->GetTextureUnit());

  if (abuffer)
  {
    program->SetUniformi("abufferWidth", impl.BufferSize[0]);
    glUniform1ui(program->FindUniform("abufferCapacity"), static_cast<GLuint>(impl.ABufferCapacity));
  }
  this->ResetCellCounters();
  InBatches(
    impl.Tetrahedra->GetNumberOfCells(), impl.BatchDecomposeTime,
    [&](vtkIdType first, vtkIdType last) {
      this->SelectExactBatch(ren, first, last);
      return !impl.ExactVertices.empty();
    },
    [&]() {
      impl.ExactVertexBuffer->Upload(impl.ExactVertices, vtkOpenGLBufferObject::ArrayBuffer);
      impl.ExactVAO->Bind();
      if (impl.ExactAttributesBoundFor != program)
      {
        impl.ExactVAO->ReleaseGraphicsResources();
        impl.ExactVAO->Bind();
        const int stride = ExactVertexFloats * sizeof(float);
        impl.ExactVAO->AddAttributeArray(
          program, impl.ExactVertexBuffer, "clipPosition", 0, stride, VTK_FLOAT, 4, false);
        impl.ExactVAO->AddAttributeArray(program, impl.ExactVertexBuffer, "cellIndex",
          4 * sizeof(float), stride, VTK_FLOAT, 1, false);
        impl.ExactAttributesBoundFor = program;
      }
      glDrawArrays(
        GL_TRIANGLES, 0, static_cast<GLsizei>(impl.ExactVertices.size() / ExactVertexFloats));
      impl.ExactVAO->Release();
    },
    [&](double fraction) { return this->ContinueFrame(renWin, program, fraction); });

  impl.SceneDepth->Deactivate();
  impl.TransferValueTexture->Deactivate();
  impl.TransferScalarTexture->Deactivate();
  impl.CellDataTexture->Deactivate();
  return true;
}

//------------------------------------------------------------------------------
// The order-independent mode, first pass: empty lists, zero counters.
bool vtkPTVolumeMapper::BeginABuffer(int width, int height)
{
  Internals& impl = *this->Impl;
  if (!impl.ABufferHeads)
  {
    GLuint buffers[3];
    glGenBuffers(3, buffers);
    impl.ABufferHeads = buffers[0];
    impl.ABufferCounters = buffers[1];
    impl.ABufferNodes = buffers[2];
  }
  const std::size_t nodeBytes = 32;
  const std::size_t budgetNodes =
    static_cast<std::size_t>(this->ABufferMemoryBudget) * 1024 * 1024 / nodeBytes;
  if (impl.ABufferSize[0] != width || impl.ABufferSize[1] != height)
  {
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, impl.ABufferHeads);
    glBufferData(GL_SHADER_STORAGE_BUFFER,
      static_cast<GLsizeiptr>(sizeof(GLuint)) * width * height, nullptr, GL_DYNAMIC_DRAW);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, impl.ABufferCounters);
    glBufferData(GL_SHADER_STORAGE_BUFFER, 3 * sizeof(GLuint), nullptr, GL_DYNAMIC_DRAW);
    impl.ABufferSize[0] = width;
    impl.ABufferSize[1] = height;
  }
  // Start at 8 fragments a pixel; grown from the last frame's count.
  std::size_t wanted = std::max<std::size_t>(impl.ABufferCapacity,
    std::min<std::size_t>(budgetNodes, static_cast<std::size_t>(8) * width * height));
  if (static_cast<std::size_t>(this->LastABufferFragments) > wanted)
  {
    wanted = std::min<std::size_t>(budgetNodes, 2 * static_cast<std::size_t>(this->LastABufferFragments));
  }
  if (wanted != impl.ABufferCapacity)
  {
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, impl.ABufferNodes);
    glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(wanted * nodeBytes), nullptr,
      GL_DYNAMIC_DRAW);
    impl.ABufferCapacity = wanted;
  }
  const GLuint empty = 0xFFFFFFFFu;
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, impl.ABufferHeads);
  glClearBufferData(GL_SHADER_STORAGE_BUFFER, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &empty);
  const GLuint zero[3] = { 0, 0, 0 };
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, impl.ABufferCounters);
  glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(zero), zero);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, impl.ABufferHeads);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, impl.ABufferCounters);
  glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, 0, impl.ABufferCounters);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, impl.ABufferNodes);
  return true;
}

//------------------------------------------------------------------------------
// The order-independent mode, second pass: sort and composite every pixel's
// list into the float colour buffer; a frame whose fragments did not fit is
// flagged so that it is drawn again in cell order.
bool vtkPTVolumeMapper::ResolveABuffer(vtkRenderer* ren, int width, int height)
{
  Internals& impl = *this->Impl;
  vtkOpenGLRenderWindow* renWin = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow());
  vtkOpenGLState* ostate = renWin->GetState();
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_ATOMIC_COUNTER_BARRIER_BIT);
  GLuint counters[3] = { 0, 0, 0 };
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, impl.ABufferCounters);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(counters), counters);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  this->LastABufferFragments = counters[0];
  if (counters[1] > 0 || counters[0] > impl.ABufferCapacity)
  {
    const std::size_t budgetNodes =
      static_cast<std::size_t>(this->ABufferMemoryBudget) * 1024 * 1024 / 32;
    if (impl.ABufferCapacity >= budgetNodes)
    {
      vtkWarningMacro("The A-buffer needs " << counters[0] << " fragments ("
                                            << (counters[0] * 32.0 / (1024 * 1024))
                                            << " MiB), over the budget of "
                                            << this->ABufferMemoryBudget
                                            << " MiB: this frame is drawn in cell order.");
      this->LastFrameFellBack = true;
    }
    return false; // BeginABuffer grows the storage from LastABufferFragments
  }
  // VTK 9.2's shader classes have no compute stage: compiled here, once.
  if (!impl.ResolveProgram)
  {
    GLuint shader = glCreateShader(GL_COMPUTE_SHADER);
    std::string resolveSource = ptABufferResolveCS;
    vtkShaderProgram::Substitute(resolveSource, "//PT::ABuffer::Dec", ptABufferDec);
    const char* source = resolveSource.c_str();
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint compiled = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
    GLuint program = glCreateProgram();
    glAttachShader(program, shader);
    glLinkProgram(program);
    GLint linked = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &linked);
    glDeleteShader(shader);
    if (!compiled || !linked)
    {
      char log[2048] = "";
      glGetProgramInfoLog(program, sizeof(log), nullptr, log);
      glDeleteProgram(program);
      vtkErrorMacro("Could not build the A-buffer resolve shader: " << log);
      return false;
    }
    impl.ResolveProgram = program;
  }
  renWin->GetShaderCache()->ReleaseCurrentShader();
  glUseProgram(impl.ResolveProgram);
  glUniform1i(glGetUniformLocation(impl.ResolveProgram, "abufferWidth"), width);
  glUniform1i(glGetUniformLocation(impl.ResolveProgram, "abufferHeight"), height);
  vtkTextureObject* color = impl.Framebuffer->GetColorAttachmentAsTextureObject(0);
  glBindImageTexture(0, color->GetHandle(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
  glDispatchCompute((width + 7) / 8, (height + 7) / 8, 1);
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
    GL_FRAMEBUFFER_BARRIER_BIT);
  glBindImageTexture(0, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
  glUseProgram(0);
  (void)ostate;
  // A pixel with more fragments than the resolve can sort would lose its
  // farthest ones: draw the frame in cell order instead.
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, impl.ABufferCounters);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(counters), counters);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  if (counters[2] > 0)
  {
    vtkWarningMacro(<< counters[2] << " pixels have more fragments than the A-buffer resolve "
                    << "sorts: this frame is drawn in cell order.");
    this->LastFrameFellBack = true;
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
// CaptureVolumeImage: the float buffer, bound as the read framebuffer while
// DrawTriangles still holds it (the resolve's memory barrier covers reads
// through the framebuffer), into VolumeImage. The caller restores the bindings.
void vtkPTVolumeMapper::ReadVolumeImage(int width, int height)
{
  Internals& impl = *this->Impl;
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("VolumeRGBA");
  rgba->SetNumberOfComponents(4);
  if (!rgba->SetNumberOfValues(static_cast<vtkIdType>(width) * height * 4))
  {
    vtkErrorMacro("Could not allocate the volume image of " << width << " x " << height);
    return;
  }
  impl.Framebuffer->Bind(GL_READ_FRAMEBUFFER);
  impl.Framebuffer->ActivateReadBuffer(0);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, rgba->GetPointer(0));
  impl.VolumeImage->SetDimensions(width, height, 1);
  impl.VolumeImage->GetPointData()->SetScalars(rgba);
}

vtkImageData* vtkPTVolumeMapper::GetLastVolumeImage()
{
  return this->Impl->VolumeImage;
}

//------------------------------------------------------------------------------
void vtkPTVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  vtkNew<vtkTimerLog> total;
  total->StartTimer();
  this->Impl->VolumeImage->Initialize(); // empty unless this frame captures one
  this->NumberOfTrianglesDrawn = 0;
  // As vtkAlgorithm's executive does before each execution.
  this->AbortExecute = 0;
  this->LastRenderAborted = false;
  if (this->BlendMode != COMPOSITE_BLEND)
  {
    vtkErrorMacro("Only composite blending is supported: projected tetrahedra composite "
                  "back to front (section 2.6).");
    return;
  }
  if (!this->UpdateMesh() || !this->UpdateColors(vol))
  {
    return;
  }
  Internals& impl = *this->Impl;
  this->NumberOfTetrahedra = impl.Tetrahedra->GetNumberOfCells();
  if (this->NumberOfTetrahedra == 0)
  {
    return;
  }

  this->UpdateWorldPoints(vol);
  vtkNew<vtkTimerLog> stage;
  stage->StartTimer();
  if (!this->SortCells(ren, vol))
  {
    return;
  }
  stage->StopTimer();
  this->LastSortTime = stage->GetElapsedTime();

  stage->StartTimer();
  if (this->Method == EXACT)
  {
    this->SelectExactPrimitives(ren);
  }
  else
  {
    this->ProjectTetrahedra(ren);
  }
  stage->StopTimer();
  this->LastDecomposeTime = stage->GetElapsedTime();

  // The classic method decomposes its cells batch by batch while drawing:
  // that time counts to the decompose stage, not to the draw.
  this->Impl->BatchDecomposeTime = 0.0;
  stage->StartTimer();
  this->DrawTriangles(ren);
  stage->StopTimer();
  this->LastDecomposeTime += this->Impl->BatchDecomposeTime;
  this->LastDrawTime = stage->GetElapsedTime() - this->Impl->BatchDecomposeTime;

  total->StopTimer();
  this->LastRenderTime = total->GetElapsedTime();
  this->TimeToDraw = this->LastRenderTime;
}

void vtkPTVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  Internals& impl = *this->Impl;
  impl.VBO->ReleaseGraphicsResources();
  impl.IBO->ReleaseGraphicsResources();
  impl.VAO->ReleaseGraphicsResources();
  impl.AttributesBoundFor = nullptr;
  impl.ExactVAO->ReleaseGraphicsResources();
  impl.ExactAttributesBoundFor = nullptr;
  impl.ExactVertexBuffer->ReleaseGraphicsResources();
  impl.CellDataBuffer->ReleaseGraphicsResources();
  impl.CellDataTexture->ReleaseGraphicsResources(window);
  impl.TransferScalarBuffer->ReleaseGraphicsResources();
  impl.TransferScalarTexture->ReleaseGraphicsResources(window);
  impl.TransferValueBuffer->ReleaseGraphicsResources();
  impl.TransferValueTexture->ReleaseGraphicsResources(window);
  impl.ExactUploaded = false;
  impl.ExactTransferBuiltFrom = 0;
  if (impl.ABufferHeads)
  {
    GLuint buffers[3] = { impl.ABufferHeads, impl.ABufferCounters, impl.ABufferNodes };
    glDeleteBuffers(3, buffers);
    impl.ABufferHeads = impl.ABufferCounters = impl.ABufferNodes = 0;
    impl.ABufferCapacity = 0;
    impl.ABufferSize[0] = impl.ABufferSize[1] = 0;
  }
  if (impl.ResolveProgram)
  {
    glDeleteProgram(impl.ResolveProgram);
    impl.ResolveProgram = 0;
  }

  impl.Framebuffer->ReleaseGraphicsResources(window);
  impl.SceneDepth->ReleaseGraphicsResources(window);
  impl.FullScreenVAO->ReleaseGraphicsResources();
  impl.BufferSize[0] = impl.BufferSize[1] = 0;
  impl.DepthFormat = -1;
  impl.DepthAttached = false;
  impl.Context = nullptr;
}

void vtkPTVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << GetMethodName(this->Method) << "\n";
  os << indent << "IntegrationForm: " << (this->IntegrationForm == LINEAR ? "linear" : "exponential")
     << "\n";
  os << indent << "OpacityModel: "
     << (this->OpacityModel == OPACITY_MODEL_LINEAR_TAU ? "linear-tau" : "vtk") << "\n";
  os << indent << "VectorMode: " << (this->VectorMode == MAGNITUDE ? "magnitude" : "component")
     << "\n";
  os << indent << "VectorComponent: " << this->VectorComponent << "\n";
  os << indent << "CellScalarsToPoints: " << this->CellScalarsToPoints << "\n";
  os << indent << "SynchronizeTiming: " << this->SynchronizeTiming << "\n";
  const int* imageSize = this->Impl->VolumeImage->GetDimensions();
  os << indent << "CaptureVolumeImage: " << this->CaptureVolumeImage << " (last image "
     << imageSize[0] << " x " << imageSize[1] << ")\n";
  os << indent << "Ordering: " << GetOrderingName(this->Ordering) << " (last frame "
     << GetOrderingName(this->LastOrderingUsed) << ", " << this->LastNumberOfCellsInCycles
     << " cells in cycles)\n";
  os << indent << "A-buffer: budget "
     << this->ABufferMemoryBudget << " MiB, last frame " << this->LastABufferFragments
     << " fragments" << (this->LastFrameFellBack ? ", fell back to cell order" : "") << "\n";
  os << indent << "VisibilitySort: " << this->VisibilitySort << "\n";
  os << indent << "Last stage times (s): sort " << this->LastSortTime << ", decompose "
     << this->LastDecomposeTime << ", draw " << this->LastDrawTime << ", total "
     << this->LastRenderTime << "\n";
  os << indent << "Tetrahedra: " << this->NumberOfTetrahedra << ", triangles drawn "
     << this->NumberOfTrianglesDrawn << ", behind the eye " << this->NumberOfCellsBehindEye
     << ", degenerate " << this->NumberOfDegenerateCells << ", transparent "
     << this->NumberOfTransparentCells << ", outside the view " << this->NumberOfCellsOutsideView
     << "\n";
}
