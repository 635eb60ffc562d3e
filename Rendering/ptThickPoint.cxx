#include "ptThickPoint.h"

#include "ptViewTransform.h"

#include "vtkMath.h"

#include <algorithm>
#include <cmath>

namespace pt
{
namespace
{
// Parameter t in [0, 1] of the world point w on segment a-b (w lies on it up
// to rounding), so that scalars interpolate exactly in world space.
double WorldEdgeParameter(const double a[3], const double b[3], const double w[3])
{
  const double ab[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double aw[3] = { w[0] - a[0], w[1] - a[1], w[2] - a[2] };
  const double len2 = vtkMath::Dot(ab, ab);
  if (len2 == 0.0)
  {
    return 0.0;
  }
  return std::min(1.0, std::max(0.0, vtkMath::Dot(aw, ab) / len2));
}

// Barycentric coordinates of world point w on triangle a, b, c (w on its plane).
void WorldBarycentric(
  const double a[3], const double b[3], const double c[3], const double w[3], double bary[3])
{
  const double v0[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v1[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double v2[3] = { w[0] - a[0], w[1] - a[1], w[2] - a[2] };
  const double d00 = vtkMath::Dot(v0, v0), d01 = vtkMath::Dot(v0, v1), d11 = vtkMath::Dot(v1, v1);
  const double d20 = vtkMath::Dot(v2, v0), d21 = vtkMath::Dot(v2, v1);
  const double den = d00 * d11 - d01 * d01;
  if (den == 0.0)
  {
    bary[0] = 1.0;
    bary[1] = bary[2] = 0.0;
    return;
  }
  const double u = (d11 * d20 - d01 * d21) / den;
  const double v = (d00 * d21 - d01 * d20) / den;
  bary[0] = 1.0 - u - v;
  bary[1] = u;
  bary[2] = v;
}

void Lerp3(const double a[3], const double b[3], double t, double r[3])
{
  for (int k = 0; k < 3; ++k)
  {
    r[k] = a[k] + t * (b[k] - a[k]);
  }
}

// 2-D cross product of (b - a) and (c - a) in NDC x, y.
inline double Orient2D(const double a[3], const double b[3], const double c[3])
{
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

// Fill front/back from two candidate world points with their NDC depths.
void SetFrontBack(ProjectedTetrahedron& out, const double ndcXY[3], const double pA[3],
  double zA, double sA, const double pB[3], double zB, double sB)
{
  const bool aFront = zA <= zB;
  const double* f = aFront ? pA : pB;
  const double* b = aFront ? pB : pA;
  for (int k = 0; k < 3; ++k)
  {
    out.Front[k] = f[k];
    out.Back[k] = b[k];
  }
  out.FrontScalar = aFront ? sA : sB;
  out.BackScalar = aFront ? sB : sA;
  out.ThickNDC[0] = ndcXY[0];
  out.ThickNDC[1] = ndcXY[1];
  out.ThickNDC[2] = std::min(zA, zB);
  const double d[3] = { f[0] - b[0], f[1] - b[1], f[2] - b[2] };
  out.Thickness = std::sqrt(vtkMath::Dot(d, d));
}

void SetTriangle(ProjectedTetrahedron& out, int t, int a, int b, int c)
{
  out.Triangles[t][0] = static_cast<unsigned char>(a);
  out.Triangles[t][1] = static_cast<unsigned char>(b);
  out.Triangles[t][2] = static_cast<unsigned char>(c);
}

// Class 1 (Figure 5): interior vertex k, opposite face (a, b, c).
bool DecomposeClass1(int k, const double world[4][3], const double ndc[4][3],
  const double scalar[4], const ViewTransform& view, ProjectedTetrahedron& out)
{
  int face[3], n = 0;
  for (int i = 0; i < 4; ++i)
  {
    if (i != k)
    {
      face[n++] = i;
    }
  }
  const double* A = ndc[face[0]];
  const double* B = ndc[face[1]];
  const double* C = ndc[face[2]];
  const double* I = ndc[k];
  // Solve P_T = A + u (B - A) + v (C - A) in x and y.
  const double det = (B[0] - A[0]) * (C[1] - A[1]) - (B[1] - A[1]) * (C[0] - A[0]);
  if (det == 0.0)
  {
    return false;
  }
  const double u = ((I[0] - A[0]) * (C[1] - A[1]) - (I[1] - A[1]) * (C[0] - A[0])) / det;
  const double v = ((B[0] - A[0]) * (I[1] - A[1]) - (B[1] - A[1]) * (I[0] - A[0])) / det;
  const double ptNDC[3] = { I[0], I[1], A[2] + u * (B[2] - A[2]) + v * (C[2] - A[2]) };
  double ptWorld[3];
  view.Unproject(ptNDC, ptWorld);
  double bary[3];
  WorldBarycentric(world[face[0]], world[face[1]], world[face[2]], ptWorld, bary);
  const double sT =
    bary[0] * scalar[face[0]] + bary[1] * scalar[face[1]] + bary[2] * scalar[face[2]];
  SetFrontBack(out, I, world[k], I[2], scalar[k], ptWorld, ptNDC[2], sT);
  out.NumberOfTriangles = 3;
  SetTriangle(out, 0, ThickVertex, face[0], face[1]);
  SetTriangle(out, 1, ThickVertex, face[1], face[2]);
  SetTriangle(out, 2, ThickVertex, face[2], face[0]);
  return true;
}

// Class 2 (Figure 6): front edge (i, j) crosses back edge (k, l) in projection.
bool DecomposeClass2(int i, int j, int k, int l, const double world[4][3],
  const double ndc[4][3], const double scalar[4], const ViewTransform& view,
  ProjectedTetrahedron& out)
{
  const double* P = ndc[i];
  const double* Q = ndc[j];
  const double* R = ndc[k];
  const double* S = ndc[l];
  // P + t (Q - P) = R + s (S - R) in x, y.
  const double d1[2] = { Q[0] - P[0], Q[1] - P[1] };
  const double d2[2] = { S[0] - R[0], S[1] - R[1] };
  const double den = d1[0] * d2[1] - d1[1] * d2[0];
  if (den == 0.0)
  {
    return false;
  }
  const double rp[2] = { R[0] - P[0], R[1] - P[1] };
  const double t = std::min(1.0, std::max(0.0, (rp[0] * d2[1] - rp[1] * d2[0]) / den));
  const double s = std::min(1.0, std::max(0.0, (rp[0] * d1[1] - rp[1] * d1[0]) / den));
  double e1NDC[3], e2NDC[3];
  Lerp3(P, Q, t, e1NDC);
  Lerp3(R, S, s, e2NDC);
  double e1World[3], e2World[3];
  view.Unproject(e1NDC, e1World);
  view.Unproject(e2NDC, e2World);
  const double tw = WorldEdgeParameter(world[i], world[j], e1World);
  const double sw = WorldEdgeParameter(world[k], world[l], e2World);
  const double s1 = scalar[i] + tw * (scalar[j] - scalar[i]);
  const double s2 = scalar[k] + sw * (scalar[l] - scalar[k]);
  SetFrontBack(out, e1NDC, e1World, e1NDC[2], s1, e2World, e2NDC[2], s2);
  // The outline visits the edges' end points alternately: i, k, j, l.
  out.NumberOfTriangles = 4;
  SetTriangle(out, 0, ThickVertex, i, k);
  SetTriangle(out, 1, ThickVertex, k, j);
  SetTriangle(out, 2, ThickVertex, j, l);
  SetTriangle(out, 3, ThickVertex, l, i);
  return true;
}

// Class 3: the face opposite d is edge on; m projects onto edge (a, c).
bool DecomposeClass3(int m, int a, int c, int d, const double world[4][3],
  const double ndc[4][3], const double scalar[4], const ViewTransform& view,
  ProjectedTetrahedron& out)
{
  const double* A = ndc[a];
  const double* C = ndc[c];
  const double* M = ndc[m];
  const double ac[2] = { C[0] - A[0], C[1] - A[1] };
  const double len2 = ac[0] * ac[0] + ac[1] * ac[1];
  if (len2 == 0.0)
  {
    return false;
  }
  const double t =
    std::min(1.0, std::max(0.0, ((M[0] - A[0]) * ac[0] + (M[1] - A[1]) * ac[1]) / len2));
  double eNDC[3];
  Lerp3(A, C, t, eNDC);
  double eWorld[3];
  view.Unproject(eNDC, eWorld);
  const double tw = WorldEdgeParameter(world[a], world[c], eWorld);
  const double sE = scalar[a] + tw * (scalar[c] - scalar[a]);
  SetFrontBack(out, M, world[m], M[2], scalar[m], eWorld, eNDC[2], sE);
  out.NumberOfTriangles = 2;
  SetTriangle(out, 0, a, ThickVertex, d);
  SetTriangle(out, 1, ThickVertex, c, d);
  return true;
}

// Class 4: edge (a, b) points at the eye; c and d complete the outline.
bool DecomposeClass4(int a, int b, int c, int d, const double world[4][3],
  const double ndc[4][3], const double scalar[4], ProjectedTetrahedron& out)
{
  SetFrontBack(out, ndc[a], world[a], ndc[a][2], scalar[a], world[b], ndc[b][2], scalar[b]);
  out.NumberOfTriangles = 1;
  SetTriangle(out, 0, ThickVertex, c, d);
  return true;
}
} // namespace

bool DecomposeTetrahedron(const TetraClassification& c, const double world[4][3],
  const double ndc[4][3], const double scalar[4], const ViewTransform& view,
  ProjectedTetrahedron& out)
{
  out.NumberOfTriangles = 0;
  const signed char* f = c.Face;
  bool ok = false;
  switch (c.Class)
  {
    case TetraClass::Class1a:
    case TetraClass::Class1b:
    {
      // The odd face out is the face below (1a) or above (1b) the interior
      // vertex, which is the vertex opposite that face.
      const signed char odd = (c.Class == TetraClass::Class1a) ? -1 : +1;
      int k = 0;
      while (f[k] != odd)
      {
        ++k;
      }
      ok = DecomposeClass1(k, world, ndc, scalar, view, out);
      break;
    }
    case TetraClass::Class2:
    {
      // The two '+' faces (opposite i, j) share edge (k, l), the front edge;
      // the two '-' faces share edge (i, j), the back edge.
      int plus[2], minus[2], np = 0, nm = 0;
      for (int v = 0; v < 4; ++v)
      {
        if (f[v] > 0)
        {
          plus[np++] = v;
        }
        else
        {
          minus[nm++] = v;
        }
      }
      ok = DecomposeClass2(minus[0], minus[1], plus[0], plus[1], world, ndc, scalar, view, out);
      break;
    }
    case TetraClass::Class3:
    {
      // d: opposite the edge-on face. Among the other three faces the one
      // with the odd sign is opposite the middle vertex m.
      int d = 0;
      while (f[d] != 0)
      {
        ++d;
      }
      int others[3], n = 0, sum = 0;
      for (int v = 0; v < 4; ++v)
      {
        if (v != d)
        {
          others[n++] = v;
          sum += f[v];
        }
      }
      const signed char oddSign = (sum > 0) ? -1 : +1; // '++-' -> '-', '+--' -> '+'
      int m = -1, a = -1, cc = -1;
      for (int v : others)
      {
        if (f[v] == oddSign && m < 0)
        {
          m = v;
        }
        else if (a < 0)
        {
          a = v;
        }
        else
        {
          cc = v;
        }
      }
      ok = DecomposeClass3(m, a, cc, d, world, ndc, scalar, view, out);
      break;
    }
    case TetraClass::Class4:
    {
      // The edge-on faces are opposite c and d; they share edge (a, b).
      int zero[2], nonzero[2], nz = 0, nn = 0;
      for (int v = 0; v < 4; ++v)
      {
        if (f[v] == 0)
        {
          zero[nz++] = v;
        }
        else
        {
          nonzero[nn++] = v;
        }
      }
      ok = DecomposeClass4(nonzero[0], nonzero[1], zero[0], zero[1], world, ndc, scalar, out);
      break;
    }
    default:
      break;
  }
  if (!ok)
  {
    out.NumberOfTriangles = 0;
    return false;
  }
  // Drop triangles without projected area (numerically degenerate input).
  int kept = 0;
  for (int t = 0; t < out.NumberOfTriangles; ++t)
  {
    const unsigned char* tri = out.Triangles[t];
    const double* p0 = tri[0] == ThickVertex ? out.ThickNDC : ndc[tri[0]];
    const double* p1 = tri[1] == ThickVertex ? out.ThickNDC : ndc[tri[1]];
    const double* p2 = tri[2] == ThickVertex ? out.ThickNDC : ndc[tri[2]];
    if (Orient2D(p0, p1, p2) != 0.0)
    {
      for (int k = 0; k < 3; ++k)
      {
        out.Triangles[kept][k] = tri[k];
      }
      ++kept;
    }
  }
  out.NumberOfTriangles = kept;
  return kept > 0;
}

} // namespace pt
