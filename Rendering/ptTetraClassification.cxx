#include "ptTetraClassification.h"

#include "vtkMath.h"

#include <cmath>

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

    const double nLen = std::sqrt(vtkMath::Dot(n, n));
    const double eyeLen = std::sqrt(vtkMath::Dot(toEye, toEye));
    if (fOpposite == 0.0 || nLen == 0.0)
    {
      // Flat tetrahedron: no volume to project.
      out.Class = TetraClass::Degenerate;
      out.NumberOfPlus = out.NumberOfMinus = out.NumberOfZero = 0;
      return out;
    }
    signed char mark;
    if (std::fabs(fEye) <= tolerance * nLen * eyeLen)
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

} // namespace pt
