// Section 2.4: thick point, thickness and front/back scalars against values
// computed by hand, under parallel and perspective projection.
#include "ptTestUtilities.h"
#include "ptThickPoint.h"
#include "ptViewTransform.h"

#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"

#include <cmath>

namespace
{
// Parallel view looking down -z: NDC = (x, y, -z), so that a smaller NDC z
// is nearer the viewer, as in VTK.
pt::ViewTransform TopView()
{
  const double m[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1 };
  pt::ViewTransform view;
  view.SetWorldToClip(m);
  const double towardsViewer[4] = { 0, 0, 1, 0 };
  view.SetEye(towardsViewer);
  return view;
}

pt::ProjectedTetrahedron Decompose(const double p[4][3], const double s[4],
  const pt::ViewTransform& view, pt::TetraClass expected, int line)
{
  double ndc[4][3];
  for (int v = 0; v < 4; ++v)
  {
    view.Project(p[v], ndc[v]);
  }
  const pt::TetraClassification c = pt::ClassifyTetrahedron(p, view.GetEye());
  pttest::Check(c.Class == expected, "classification", line);
  pt::ProjectedTetrahedron out;
  pttest::Check(pt::DecomposeTetrahedron(c, p, ndc, s, view, out), "decomposition", line);
  return out;
}

double Distance(const double a[3], const double b[3])
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
    (a[2] - b[2]) * (a[2] - b[2]));
}

// Every triangle uses the thick vertex or, for class 3, covers the outline;
// the triangles' projected areas add up to the outline's area.
double ProjectedArea(const pt::ProjectedTetrahedron& t, const double p[4][3],
  const pt::ViewTransform& view)
{
  double ndc[5][3];
  for (int v = 0; v < 4; ++v)
  {
    view.Project(p[v], ndc[v]);
  }
  for (int k = 0; k < 3; ++k)
  {
    ndc[pt::ThickVertex][k] = t.ThickNDC[k];
  }
  double area = 0;
  for (int i = 0; i < t.NumberOfTriangles; ++i)
  {
    const double* a = ndc[t.Triangles[i][0]];
    const double* b = ndc[t.Triangles[i][1]];
    const double* c = ndc[t.Triangles[i][2]];
    area += 0.5 * std::fabs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
  }
  return area;
}
} // namespace

int main()
{
  const double s[4] = { 0, 1, 2, 3 };
  const pt::ViewTransform top = TopView();

  // Class 1: apex (0.25, 0.25, 1) over the base triangle z = 0. The ray
  // through the apex meets the base at (0.25, 0.25, 0): thickness 1; the
  // base point's scalar is 0.5*0 + 0.25*1 + 0.25*2 = 0.75.
  const double apex[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0.25, 0.25, 1 } };
  {
    const pt::ProjectedTetrahedron t = Decompose(apex, s, top, pt::TetraClass::Class1a, __LINE__);
    PT_CHECK(t.NumberOfTriangles == 3);
    PT_NEAR(t.Thickness, 1.0, 1e-12);
    PT_NEAR(t.FrontScalar, 3.0, 1e-12);
    PT_NEAR(t.BackScalar, 0.75, 1e-12);
    PT_NEAR(t.Back[0], 0.25, 1e-12);
    PT_NEAR(t.Back[1], 0.25, 1e-12);
    PT_NEAR(t.Back[2], 0.0, 1e-12);
    PT_NEAR(t.ThickNDC[0], 0.25, 1e-12);
    PT_NEAR(t.ThickNDC[2], -1.0, 1e-12); // drawn at the front point's depth
    PT_NEAR(ProjectedArea(t, apex, top), 0.5, 1e-12);
  }

  // Class 2: edges P0P1 (z = 0) and P2P3 (z = 1) cross over (0.5, 0.5).
  // Front point (0.5, 0.5, 1) halfway along P2P3: scalar 2.5; back point
  // halfway along P0P1: scalar 0.5; thickness 1.
  const double skew[4][3] = { { 0, 0, 0 }, { 1, 1, 0 }, { 1, 0, 1 }, { 0, 1, 1 } };
  {
    const pt::ProjectedTetrahedron t = Decompose(skew, s, top, pt::TetraClass::Class2, __LINE__);
    PT_CHECK(t.NumberOfTriangles == 4);
    PT_NEAR(t.Thickness, 1.0, 1e-12);
    PT_NEAR(t.FrontScalar, 2.5, 1e-12);
    PT_NEAR(t.BackScalar, 0.5, 1e-12);
    PT_NEAR(t.Front[2], 1.0, 1e-12);
    PT_NEAR(ProjectedArea(t, skew, top), 1.0, 1e-12); // the unit square
  }

  // Class 3: P3 = (0.5, 0, 1) projects onto edge P0P1 of the outline... it
  // does when seen from +y; here: looking down -z, vertex P2 = (0.5, 0, 0.5)
  // sits right above the midpoint of edge P0P1 of the base.
  const double onEdge[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0.5, 0, 1 }, { 0.5, 1, 0 } };
  {
    const pt::ProjectedTetrahedron t = Decompose(onEdge, s, top, pt::TetraClass::Class3, __LINE__);
    PT_CHECK(t.NumberOfTriangles == 2);
    // P2 (scalar 2) above (0.5, 0, 0) on P0P1 (scalar 0.5): thickness 1.
    PT_NEAR(t.Thickness, 1.0, 1e-12);
    PT_NEAR(t.FrontScalar, 2.0, 1e-12);
    PT_NEAR(t.BackScalar, 0.5, 1e-12);
    PT_NEAR(ProjectedArea(t, onEdge, top), 0.5, 1e-12);
  }

  // Class 4: edge P0P3 is vertical: the thick vertex is P3 over P0,
  // thickness |P0P3| = 2.
  const double vertical[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 2 } };
  {
    const pt::ProjectedTetrahedron t =
      Decompose(vertical, s, top, pt::TetraClass::Class4, __LINE__);
    PT_CHECK(t.NumberOfTriangles == 1);
    PT_NEAR(t.Thickness, 2.0, 1e-12);
    PT_NEAR(t.FrontScalar, 3.0, 1e-12);
    PT_NEAR(t.BackScalar, 0.0, 1e-12);
  }

  // Perspective: the eye at (0.6, 0.4, 5) looking down -z at the apex
  // tetrahedron. The ray from the eye through the apex A = (0.25, 0.25, 1)
  // meets z = 0 at A + t (A - E) with t = 1 / (5 - 1) = 0.25:
  // (0.1625, 0.2125, 0). Thickness sqrt(0.0875^2 + 0.0375^2 + 1).
  {
    vtkNew<vtkCamera> cam;
    cam->SetPosition(0.6, 0.4, 5);
    cam->SetFocalPoint(0.6, 0.4, 0);
    cam->SetViewUp(0, 1, 0);
    cam->SetViewAngle(40);
    cam->SetClippingRange(1, 10);
    double m[16];
    vtkMatrix4x4::DeepCopy(m, cam->GetCompositeProjectionTransformMatrix(1.0, -1, 1));
    pt::ViewTransform persp;
    PT_CHECK(persp.SetWorldToClip(m));
    const double eye[4] = { 0.6, 0.4, 5, 1 };
    persp.SetEye(eye);
    const pt::ProjectedTetrahedron t =
      Decompose(apex, s, persp, pt::TetraClass::Class1a, __LINE__);
    PT_CHECK(t.NumberOfTriangles == 3);
    const double back[3] = { 0.1625, 0.2125, 0 };
    PT_NEAR(t.Back[0], back[0], 1e-9);
    PT_NEAR(t.Back[1], back[1], 1e-9);
    PT_NEAR(t.Back[2], back[2], 1e-9);
    PT_NEAR(t.Thickness, std::sqrt(0.0875 * 0.0875 + 0.0375 * 0.0375 + 1.0), 1e-9);
    PT_NEAR(t.Thickness, Distance(apex[3], back), 1e-9);
    // Back scalar: barycentric of (0.1625, 0.2125) on the base: weights
    // (1 - 0.1625 - 0.2125, 0.1625, 0.2125) on scalars (0, 1, 2).
    PT_NEAR(t.BackScalar, 0.1625 * 1 + 0.2125 * 2, 1e-9);

    // Class 2 under perspective: the crossing point found in NDC lies on
    // both world edges, on one eye ray.
    const pt::ProjectedTetrahedron u =
      Decompose(skew, s, persp, pt::TetraClass::Class2, __LINE__);
    const double dirF[3] = { u.Front[0] - eye[0], u.Front[1] - eye[1], u.Front[2] - eye[2] };
    const double dirB[3] = { u.Back[0] - eye[0], u.Back[1] - eye[1], u.Back[2] - eye[2] };
    const double cross[3] = { dirF[1] * dirB[2] - dirF[2] * dirB[1],
      dirF[2] * dirB[0] - dirF[0] * dirB[2], dirF[0] * dirB[1] - dirF[1] * dirB[0] };
    PT_NEAR(std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]), 0.0, 1e-9);
    PT_NEAR(u.Front[2], 1.0, 1e-9); // on edge P2P3
    PT_NEAR(u.Back[2], 0.0, 1e-9);  // on edge P0P1
    PT_NEAR(u.Front[0] + u.Front[1], 1.0, 1e-9); // P2P3: x + y = 1
    PT_NEAR(u.Back[0] - u.Back[1], 0.0, 1e-9);   // P0P1: x = y
    // Scalars linear along the edges in world space.
    PT_NEAR(u.FrontScalar, 2.0 + (1.0 - u.Front[0]), 1e-9);
    PT_NEAR(u.BackScalar, u.Back[0], 1e-9);
  }

  // Degenerate input gives no triangles.
  {
    const double flat[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0.2, 0.2, 0 } };
    double ndc[4][3];
    for (int v = 0; v < 4; ++v)
    {
      top.Project(flat[v], ndc[v]);
    }
    const pt::TetraClassification c = pt::ClassifyTetrahedron(flat, top.GetEye());
    pt::ProjectedTetrahedron out;
    PT_CHECK(!pt::DecomposeTetrahedron(c, flat, ndc, s, top, out));
    PT_CHECK(out.NumberOfTriangles == 0);
  }

  // Section 2.3's map in clip coordinates: ToClip then the divide is
  // Project, and the frustum outcode is the same from clip coordinates.
  {
    vtkNew<vtkCamera> camera;
    camera->SetPosition(0.3, -2.0, 1.5);
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetViewUp(0, 0, 1);
    camera->SetClippingRange(0.5, 6.0);
    double m[16];
    vtkMatrix4x4::DeepCopy(m, camera->GetCompositeProjectionTransformMatrix(1.0, -1, 1));
    pt::ViewTransform view;
    PT_CHECK(view.SetWorldToClip(m));
    const double points[4][3] = { { 0, 0, 0 }, { 5, 0, 0 }, { 0, 0, -9 }, { 0.3, -1.8, 1.35 } };
    const unsigned char inside[4] = { 1, 0, 0, 0 };
    for (int i = 0; i < 4; ++i)
    {
      double clip[4], ndc[3];
      view.ToClip(points[i], clip);
      const double w = view.Project(points[i], ndc);
      PT_NEAR(clip[3], w, 1e-15);
      for (int k = 0; k < 3; ++k)
      {
        PT_NEAR(clip[k] / clip[3], ndc[k], 1e-12);
      }
      PT_CHECK(pt::ViewTransform::ClipOutcode(clip) == view.Outcode(points[i]));
      PT_CHECK((view.Outcode(points[i]) == 0) == (inside[i] == 1));
    }
  }

  return pttest::Finish("TestThickPoint");
}
