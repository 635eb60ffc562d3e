#include "ptTetraClassification.h"

#include "vtkMath.h"

#include <cmath>
#include <limits>

namespace pt
{
const int TetraFaceVertices[4][3] = { { 1, 2, 3 }, { 0, 2, 3 }, { 0, 1, 3 }, { 0, 1, 2 } };

const char* TetraClassName(TetraClass c)
{
  switch (c)
  {
    case TetraClass::Class1a:
      return "1a";
    case TetraClass::Class1b:
      return "1b";
    case TetraClass::Class2:
      return "2";
    case TetraClass::Class3:
      return "3";
    case TetraClass::Class4:
      return "4";
    default:
      return "degenerate";
  }
}

TetraClassification ClassifyTetrahedron(
  const double p[4][3], const double eye[4], double tolerance)
{
  TetraClassification out;
  for (int f = 0; f < 4; ++f)
  {
    const double* q = p[TetraFaceVertices[f][0]];
    double e1[3], e2[3], n[3];
    vtkMath::Subtract(p[TetraFaceVertices[f][1]], q, e1);
    vtkMath::Subtract(p[TetraFaceVertices[f][2]], q, e2);
    vtkMath::Cross(e1, e2, n);

    // F(x) = n . (x - q); for the eye in homogeneous form, n . e - w (n . q).
    double toEye[3];
    if (eye[3] != 0.0)
    {
      vtkMath::Subtract(eye, q, toEye);
    }
    else
    {
      toEye[0] = eye[0];
      toEye[1] = eye[1];
      toEye[2] = eye[2];
    }
    const double fEye = vtkMath::Dot(n, toEye);
    double toOpposite[3];
    vtkMath::Subtract(p[f], q, toOpposite);
    const double fOpposite = vtkMath::Dot(n, toOpposite);

    const double nn = vtkMath::Dot(n, n);
    if (fOpposite == 0.0 || nn == 0.0)
    {
      // Flat tetrahedron: no volume to project.
      out.Class = TetraClass::Degenerate;
      out.NumberOfPlus = out.NumberOfMinus = out.NumberOfZero = 0;
      return out;
    }
    // '0' when |F(eye)| <= tolerance |n| |eye - q|. Squared first: where
    // F(eye)^2 exceeds 4 (tolerance |n| |eye - q|)^2 rounding cannot make
    // the test true, and the two square roots are spared (almost every
    // face); otherwise, or out of the normal range, the test itself.
    const double ee = vtkMath::Dot(toEye, toEye);
    const double lhs = fEye * fEye;
    const double rhs = tolerance * tolerance * nn * ee;
    const bool clear = lhs > 4.0 * rhs && rhs >= std::numeric_limits<double>::min() &&
      lhs <= std::numeric_limits<double>::max();
    signed char mark;
    if (!clear && std::fabs(fEye) <= tolerance * std::sqrt(nn) * std::sqrt(ee))
    {
      mark = 0;
    }
    else
    {
      mark = ((fEye > 0) == (fOpposite > 0)) ? -1 : +1;
    }
    out.Face[f] = mark;
    out.NumberOfPlus += (mark > 0);
    out.NumberOfMinus += (mark < 0);
    out.NumberOfZero += (mark == 0);
  }

  const int np = out.NumberOfPlus, nm = out.NumberOfMinus, nz = out.NumberOfZero;
  if (nz == 0 && np == 3 && nm == 1)
  {
    out.Class = TetraClass::Class1a;
  }
  else if (nz == 0 && np == 1 && nm == 3)
  {
    out.Class = TetraClass::Class1b;
  }
  else if (nz == 0 && np == 2 && nm == 2)
  {
    out.Class = TetraClass::Class2;
  }
  else if (nz == 1 && np + nm == 3 && np >= 1 && nm >= 1)
  {
    out.Class = TetraClass::Class3;
  }
  else if (nz == 2 && np == 1 && nm == 1)
  {
    out.Class = TetraClass::Class4;
  }
  else
  {
    out.Class = TetraClass::Degenerate;
  }
  return out;
}

bool IsFlatTetrahedron(const double p[4][3])
{
  for (int f = 0; f < 4; ++f)
  {
    const double* q = p[TetraFaceVertices[f][0]];
    double e1[3], e2[3], n[3], toOpposite[3];
    vtkMath::Subtract(p[TetraFaceVertices[f][1]], q, e1);
    vtkMath::Subtract(p[TetraFaceVertices[f][2]], q, e2);
    vtkMath::Cross(e1, e2, n);
    vtkMath::Subtract(p[f], q, toOpposite);
    if (vtkMath::Dot(n, toOpposite) == 0.0 || vtkMath::Dot(n, n) == 0.0)
    {
      return true;
    }
  }
  return false;
}

} // namespace pt
