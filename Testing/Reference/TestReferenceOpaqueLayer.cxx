// Opaque geometry in the reference: per-pixel depth limits (rays end at an
// opaque surface) and per-pixel background (the surface's colour), in the pt
// layer and through vtkPTReferenceRenderer::SetOpaqueLayer (colour image and
// window-space depth as VTK's depth buffer holds them).
//
// A slab [-1, 1] x [-1, 1] x [0, 1] with a field linear in z, against RK4 of
// the chord that ends at the surface: parallel projection (the surface at a
// constant depth on the left half of the image, none on the right half, in
// front of the near plane in one column), perspective (a surface at a view
// depth inside the slab for every pixel), and the VTK wrapper against the pt
// layer given the same depths directly.
#include "ptReferenceTestHelpers.h"
#include "vtkPTReferenceRenderer.h"

#include "vtkCallbackCommand.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"

#include <cstdio>
#include <limits>

namespace
{
const double S0 = -0.1; // scalar at z = 0
const double S1 = 1.1;  // scalar at z = 1
const double Inf = std::numeric_limits<double>::infinity();

double Field(const reftest::Vec& p)
{
  return S0 + (S1 - S0) * p[2];
}

reftest::PiecewiseTF MakeTF()
{
  reftest::PiecewiseTF tf;
  tf.CS = { 0.0, 0.45, 1.0 };
  tf.CV = { { 0.0, 0.1, 0.8 }, { 0.9, 0.9, 0.2 }, { 1.0, 0.3, 0.1 } };
  tf.OS = { 0.05, 0.5, 0.95 };
  tf.OV = { 0.1, 0.6, 0.3 };
  tf.D = 0.5;
  return tf;
}

// A per-pixel colour: what an opaque surface would show.
void SurfaceColor(int col, int row, double rgb[3])
{
  rgb[0] = (col % 7) / 7.0;
  rgb[1] = (row % 5) / 5.0;
  rgb[2] = 0.25 + 0.5 * ((col + row) % 2);
}

// C + T * bg of the slab's chord from z = zFront down to z = zBack over `length`.
void Expected(const reftest::PiecewiseTF& tf, double zFront, double zBack, double length,
  const double bg[3], double rgba[4])
{
  reftest::ChordAlongZ(tf, [](double z) { return Field({ 0, 0, z }); }, zFront, zBack, length,
    20000, bg, rgba);
}

double MaxAbs(const double* got, const double want[4])
{
  double e = 0.0;
  for (int k = 0; k < 4; ++k)
  {
    e = std::max(e, std::fabs(got[k] - want[k]));
  }
  return e;
}

void Parallel(const pt::ReferenceMesh& slab, const reftest::PiecewiseTF& tf)
{
  const int W = 40, H = 30;
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.0, 0.0, 3.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelProjection(true);
  camera->SetParallelScale(1.2);
  camera->SetClippingRange(0.5, 5.0);
  // Left half: a surface at depth 2.5 (z = 0.5, inside the slab); column 0:
  // at depth 0.3, in front of the near plane (nothing of the volume is seen);
  // right half: no surface.
  std::vector<double> depth(static_cast<std::size_t>(W) * H), background(3 * depth.size());
  for (int row = 0; row < H; ++row)
  {
    for (int col = 0; col < W; ++col)
    {
      const std::size_t i = static_cast<std::size_t>(row) * W + col;
      depth[i] = col == 0 ? 0.3 : (col < W / 2 ? 2.5 : Inf);
      SurfaceColor(col, row, &background[3 * i]);
    }
  }
  pt::ReferenceRenderer r;
  r.SetMesh(&slab);
  r.SetTransferFunction(tf.ToPT());
  r.SetCamera(pt::Camera::FromVTK(camera));
  r.SetSize(W, H);
  r.SetBackground(0.9, 0.9, 0.9); // replaced by the per-pixel background
  r.SetPixelDepthLimits(depth);
  r.SetPixelBackground(background);
  if (!REF_RENDER(r))
  {
    return;
  }
  double full[4], half[4];
  double maxErr = 0.0;
  int clipped = 0, unclipped = 0, hidden = 0, outside = 0;
  for (int row = 0; row < H; ++row)
  {
    for (int col = 0; col < W; ++col)
    {
      const double x = (2.0 * (col + 0.5) / W - 1.0) * 1.2 * W / H;
      const double y = (1.0 - 2.0 * (row + 0.5) / H) * 1.2;
      double bg[3];
      SurfaceColor(col, row, bg);
      double want[4] = { bg[0], bg[1], bg[2], 0.0 };
      const bool inSlab = std::fabs(x) < 0.999 && std::fabs(y) < 0.999;
      if (col == 0)
      {
        ++hidden;
      }
      else if (inSlab && col < W / 2)
      {
        Expected(tf, 1.0, 0.5, 0.5, bg, half);
        std::copy(half, half + 4, want);
        ++clipped;
      }
      else if (inSlab)
      {
        Expected(tf, 1.0, 0.0, 1.0, bg, full);
        std::copy(full, full + 4, want);
        ++unclipped;
      }
      else if (std::fabs(x) < 1.001 && std::fabs(y) < 1.001)
      {
        continue; // within rounding of the slab's sides
      }
      else
      {
        ++outside;
      }
      maxErr = std::max(maxErr, MaxAbs(r.GetPixel(col, row), want));
    }
  }
  std::printf("parallel: %d rays end at the surface inside the slab (alpha %.4f), %d cross it "
              "(alpha %.4f), %d behind a surface in front of the near plane, %d outside; max "
              "error %.3g\n",
    clipped, half[3], unclipped, full[3], hidden, outside, maxErr);
  PT_CHECK(clipped > 100 && unclipped > 100 && hidden == H && outside > 50);
  PT_CHECK(half[3] > 0.2 && full[3] > half[3] + 0.1);
  PT_CHECK(maxErr < 1e-6);

  // Bad layers are refused.
  std::string error;
  r.SetPixelDepthLimits(std::vector<double>(5, 1.0));
  PT_CHECK(!r.Render(error) && error.find("depth limits") != std::string::npos);
  std::vector<double> nan(depth.size(), 1.0);
  nan[7] = std::numeric_limits<double>::quiet_NaN();
  r.SetPixelDepthLimits(nan);
  PT_CHECK(!r.Render(error) && error.find("NaN") != std::string::npos);
  r.SetPixelDepthLimits({});
  r.SetPixelBackground(std::vector<double>(4, 0.0));
  PT_CHECK(!r.Render(error) && error.find("background") != std::string::npos);
  // Both removed: the single background again.
  r.SetPixelBackground({});
  PT_CHECK(REF_RENDER(r));
  const double* corner = r.GetPixel(0, 0);
  PT_CHECK(corner[0] == 0.9 && corner[1] == 0.9 && corner[2] == 0.9 && corner[3] == 0.0);
}

// View depth (along the direction of projection) of a point.
double ViewDepth(vtkCamera* camera, const reftest::Vec& p)
{
  double eye[3], dop[3];
  camera->GetPosition(eye);
  camera->GetDirectionOfProjection(dop);
  return (p[0] - eye[0]) * dop[0] + (p[1] - eye[1]) * dop[1] + (p[2] - eye[2]) * dop[2];
}

void Perspective(const pt::ReferenceMesh& slab, const reftest::PiecewiseTF& tf)
{
  const int W = 36, H = 36;
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.4, -0.3, 3.0);
  camera->SetFocalPoint(-0.1, 0.1, 0.0);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(35.0);
  camera->SetClippingRange(0.5, 6.0);
  reftest::CameraRays rays;
  rays.Set(camera, W, H);
  // The surface: the points of every ray halfway (in view depth) between its
  // crossings of z = 1 and z = 0.
  std::vector<double> depth(static_cast<std::size_t>(W) * H);
  std::vector<double> tSurface(depth.size());
  for (int row = 0; row < H; ++row)
  {
    for (int col = 0; col < W; ++col)
    {
      reftest::Vec p0, p1;
      rays.Pixel(col, row, p0, p1);
      const double t1 = (1.0 - p0[2]) / (p1[2] - p0[2]);
      const double t0 = (0.0 - p0[2]) / (p1[2] - p0[2]);
      const double t = 0.5 * (t0 + t1);
      const reftest::Vec q = { p0[0] + t * (p1[0] - p0[0]), p0[1] + t * (p1[1] - p0[1]),
        p0[2] + t * (p1[2] - p0[2]) };
      const std::size_t i = static_cast<std::size_t>(row) * W + col;
      depth[i] = ViewDepth(camera, q);
      tSurface[i] = t;
    }
  }
  pt::ReferenceRenderer r;
  reftest::Configure(r, slab, tf.ToPT(), camera, W, H, 0.2, 0.15, 0.1);
  r.SetPixelDepthLimits(depth);
  if (!REF_RENDER(r))
  {
    return;
  }
  const double bg[3] = { 0.2, 0.15, 0.1 };
  double maxErr = 0.0;
  int checked = 0;
  for (int row = 1; row < H; row += 3)
  {
    for (int col = 1; col < W; col += 3)
    {
      reftest::Vec p0, p1;
      rays.Pixel(col, row, p0, p1);
      const double t1 = (1.0 - p0[2]) / (p1[2] - p0[2]);
      const double tEnd = tSurface[static_cast<std::size_t>(row) * W + col];
      bool inside = true;
      for (double t : { t1, (0.0 - p0[2]) / (p1[2] - p0[2]) })
      {
        for (int k = 0; k < 2; ++k)
        {
          inside = inside && std::fabs(p0[k] + t * (p1[k] - p0[k])) < 0.999;
        }
      }
      if (!inside)
      {
        continue;
      }
      const double zEnd = p0[2] + tEnd * (p1[2] - p0[2]);
      const double length = (tEnd - t1) * reftest::Norm(reftest::Sub(p1, p0));
      double want[4];
      Expected(tf, 1.0, zEnd, length, bg, want);
      maxErr = std::max(maxErr, MaxAbs(r.GetPixel(col, row), want));
      ++checked;
    }
  }
  std::printf("perspective: %d oblique rays ending at a surface inside the slab, max error %.3g\n",
    checked, maxErr);
  PT_CHECK(checked >= 20);
  PT_CHECK(maxErr < 1e-6);
}

// The VTK wrapper: colour and window depth as VTK renders them.
void Wrapper(const pt::ReferenceMesh& slab, const reftest::PiecewiseTF& tf)
{
  const int W = 32, H = 24;
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> scalars;
  scalars->SetName("f");
  for (std::size_t i = 0; i < slab.Points.size(); ++i)
  {
    points->InsertNextPoint(slab.Points[i].data());
    scalars->InsertNextValue(slab.Scalars[i]);
  }
  grid->SetPoints(points);
  for (const auto& t : slab.Tetrahedra)
  {
    const vtkIdType ids[4] = { t[0], t[1], t[2], t[3] };
    grid->InsertNextCell(VTK_TETRA, 4, ids);
  }
  grid->GetPointData()->SetScalars(scalars);
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkColorTransferFunction> color;
  for (std::size_t i = 0; i < tf.CS.size(); ++i)
  {
    color->AddRGBPoint(tf.CS[i], tf.CV[i][0], tf.CV[i][1], tf.CV[i][2]);
  }
  vtkNew<vtkPiecewiseFunction> opacity;
  for (std::size_t i = 0; i < tf.OS.size(); ++i)
  {
    opacity->AddPoint(tf.OS[i], tf.OV[i]);
  }
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(tf.D);

  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.5, -0.7, 3.2);
  camera->SetFocalPoint(0.0, 0.0, 0.4);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(40.0);
  camera->SetClippingRange(1.0, 6.0);

  // A "surface" z = 0.3 + 0.2 x: its window depth, as VTK's depth buffer
  // would hold it (float, rows bottom first), where it is inside the view;
  // the colour image bottom first too, unsigned char.
  reftest::CameraRays rays;
  rays.Set(camera, W, H);
  vtkNew<vtkMatrix4x4> projection;
  projection->DeepCopy(camera->GetCompositeProjectionTransformMatrix(double(W) / H, -1, 1));
  vtkNew<vtkFloatArray> zbuffer;
  zbuffer->SetNumberOfTuples(W * H);
  vtkNew<vtkImageData> image;
  image->SetDimensions(W, H, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::vector<double> depth(static_cast<std::size_t>(W) * H, Inf), background(3 * depth.size());
  for (int row = 0; row < H; ++row)
  {
    const int y = H - 1 - row;
    for (int col = 0; col < W; ++col)
    {
      reftest::Vec p0, p1;
      rays.Pixel(col, row, p0, p1);
      // p(t) = p0 + t (p1 - p0) on z = 0.3 + 0.2 x
      const reftest::Vec d = reftest::Sub(p1, p0);
      const double t = (0.3 + 0.2 * p0[0] - p0[2]) / (d[2] - 0.2 * d[0]);
      float z = 1.0f;
      const std::size_t i = static_cast<std::size_t>(row) * W + col;
      if (t > 0.0 && t < 1.0 && col % 5 != 0)
      {
        const double q[4] = { p0[0] + t * d[0], p0[1] + t * d[1], p0[2] + t * d[2], 1.0 };
        double c[4];
        projection->MultiplyPoint(q, c);
        z = static_cast<float>(0.5 * (c[2] / c[3] + 1.0));
        // The depth the pt layer gets: from that float, as the wrapper must.
        const double qz[4] = { 2.0 * (col + 0.5) / W - 1.0, 2.0 * (y + 0.5) / H - 1.0,
          2.0 * z - 1.0, 1.0 };
        const reftest::Vec back = rays.Unproject(qz[0], qz[1], qz[2]);
        depth[i] = ViewDepth(camera, back);
      }
      zbuffer->SetValue(static_cast<vtkIdType>(y) * W + col, z);
      unsigned char* px = static_cast<unsigned char*>(image->GetScalarPointer(col, y, 0));
      double rgb[3];
      SurfaceColor(col, row, rgb);
      for (int k = 0; k < 3; ++k)
      {
        px[k] = static_cast<unsigned char>(std::lround(255.0 * rgb[k]));
        background[3 * i + k] = px[k] / 255.0;
      }
    }
  }

  vtkNew<vtkPTReferenceRenderer> ref;
  ref->SetInputData(grid);
  ref->SetVolumeProperty(property);
  ref->SetCamera(camera);
  ref->SetSize(W, H);
  ref->SetOpaqueLayer(image, zbuffer);
  PT_CHECK(ref->Render() == 1);
  pt::ReferenceRenderer r;
  r.SetMesh(&slab);
  r.SetTransferFunction(tf.ToPT());
  r.SetCamera(pt::Camera::FromVTK(camera));
  r.SetSize(W, H);
  r.SetPixelDepthLimits(depth);
  r.SetPixelBackground(background);
  if (!REF_RENDER(r))
  {
    return;
  }
  // A copy: every Render() makes a new image array.
  const std::vector<float> got(
    ref->GetImage()->GetPointer(0), ref->GetImage()->GetPointer(0) + 4 * W * H);
  double maxErr = 0.0;
  int surface = 0;
  for (std::size_t i = 0; i < depth.size(); ++i)
  {
    surface += depth[i] < Inf;
    for (int k = 0; k < 4; ++k)
    {
      maxErr = std::max(maxErr, std::fabs(got[4 * i + k] - r.GetImage()[4 * i + k]));
    }
  }
  // Without the layer the image differs.
  vtkNew<vtkPTReferenceRenderer> plain;
  plain->SetInputData(grid);
  plain->SetVolumeProperty(property);
  plain->SetCamera(camera);
  plain->SetSize(W, H);
  PT_CHECK(plain->Render() == 1);
  double change = 0.0;
  for (vtkIdType i = 0; i < 4 * W * H; ++i)
  {
    change = std::max(change, std::fabs(double(got[i]) - plain->GetImage()->GetValue(i)));
  }
  std::printf("wrapper: %d pixels on the surface, largest difference to the pt layer %.3g, the "
              "layer changes the image by up to %.3f\n",
    surface, maxErr, change);
  PT_CHECK(surface > 200);
  PT_CHECK(maxErr < 1e-6);
  PT_CHECK(change > 0.2);

  // The same through a depth image (vtkWindowToImageFilter's Z buffer output).
  vtkNew<vtkImageData> zimage;
  zimage->SetDimensions(W, H, 1);
  zimage->GetPointData()->SetScalars(zbuffer);
  ref->SetOpaqueLayerImages(image, zimage);
  PT_CHECK(ref->Render() == 1);
  double again = 0.0;
  for (vtkIdType i = 0; i < 4 * W * H; ++i)
  {
    again = std::max(again, std::fabs(double(ref->GetImage()->GetValue(i)) - got[i]));
  }
  PT_CHECK(again == 0.0);

  // Bad layers: errors, Render() returns 0.
  int errors = 0;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback(
    [](vtkObject*, unsigned long, void* data, void*) { ++*static_cast<int*>(data); });
  observer->SetClientData(&errors);
  ref->AddObserver(vtkCommand::ErrorEvent, observer);
  vtkNew<vtkFloatArray> shortDepth;
  shortDepth->SetNumberOfTuples(10);
  shortDepth->FillValue(0.5f);
  ref->SetOpaqueLayer(image, shortDepth);
  PT_CHECK(ref->Render() == 0 && errors == 1);
  vtkNew<vtkFloatArray> badDepth;
  badDepth->DeepCopy(zbuffer);
  badDepth->SetValue(3, 1.5f);
  ref->SetOpaqueLayer(nullptr, badDepth);
  PT_CHECK(ref->Render() == 0 && errors == 2);
  vtkNew<vtkImageData> small;
  small->SetDimensions(W - 1, H, 1);
  small->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  ref->SetOpaqueLayer(small, nullptr);
  PT_CHECK(ref->Render() == 0 && errors == 3);
  ref->ClearOpaqueLayer();
  PT_CHECK(ref->Render() == 1 && errors == 3);
  double cleared = 0.0;
  for (vtkIdType i = 0; i < 4 * W * H; ++i)
  {
    cleared = std::max(cleared,
      std::fabs(double(ref->GetImage()->GetValue(i)) - plain->GetImage()->GetValue(i)));
  }
  PT_CHECK(cleared == 0.0);
}
} // namespace

int main()
{
  const reftest::PiecewiseTF tf = MakeTF();
  const pt::ReferenceMesh slab = reftest::GridMesh(3, 2, 2, { -1, -1, 0 }, { 1, 1, 1 }, 5, Field);
  Parallel(slab, tf);
  Perspective(slab, tf);
  Wrapper(slab, tf);
  return pttest::Finish("TestReferenceOpaqueLayer");
}
