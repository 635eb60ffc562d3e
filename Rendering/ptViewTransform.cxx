#include "ptViewTransform.h"

#include <cmath>
#include <cstring>

namespace pt
{
namespace
{
// Gauss-Jordan inverse with partial pivoting of a row-major 4x4 matrix.
bool Invert4x4(const double in[16], double out[16])
{
  double a[4][8];
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      a[r][c] = in[4 * r + c];
      a[r][c + 4] = (r == c) ? 1.0 : 0.0;
    }
  }
  for (int col = 0; col < 4; ++col)
  {
    int pivot = col;
    for (int r = col + 1; r < 4; ++r)
    {
      if (std::fabs(a[r][col]) > std::fabs(a[pivot][col]))
      {
        pivot = r;
      }
    }
    if (a[pivot][col] == 0.0)
    {
      return false;
    }
    if (pivot != col)
    {
      for (int c = 0; c < 8; ++c)
      {
        std::swap(a[pivot][c], a[col][c]);
      }
    }
    const double inv = 1.0 / a[col][col];
    for (int c = 0; c < 8; ++c)
    {
      a[col][c] *= inv;
    }
    for (int r = 0; r < 4; ++r)
    {
      if (r != col && a[r][col] != 0.0)
      {
        const double f = a[r][col];
        for (int c = 0; c < 8; ++c)
        {
          a[r][c] -= f * a[col][c];
        }
      }
    }
  }
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[4 * r + c] = a[r][c + 4];
    }
  }
  return true;
}
} // namespace

bool ViewTransform::SetWorldToClip(const double worldToClip[16])
{
  std::memcpy(this->M, worldToClip, sizeof(this->M));
  return Invert4x4(this->M, this->Inverse);
}

void ViewTransform::SetEye(const double eye[4])
{
  std::memcpy(this->Eye, eye, sizeof(this->Eye));
}

namespace
{
// Homogeneous clip coordinates of world point p under row-major matrix m.
inline void ClipOf(const double m[16], const double p[3], double clip[4])
{
  for (int r = 0; r < 4; ++r)
  {
    clip[r] = m[4 * r] * p[0] + m[4 * r + 1] * p[1] + m[4 * r + 2] * p[2] + m[4 * r + 3];
  }
}
} // namespace

double ViewTransform::Project(const double p[3], double ndc[3]) const
{
  double c[4];
  ClipOf(this->M, p, c);
  const double iw = (c[3] != 0.0) ? 1.0 / c[3] : 0.0;
  ndc[0] = c[0] * iw;
  ndc[1] = c[1] * iw;
  ndc[2] = c[2] * iw;
  return c[3];
}

unsigned char ViewTransform::Outcode(const double p[3]) const
{
  double c[4];
  ClipOf(this->M, p, c);
  return ClipOutcode(c);
}

void ViewTransform::ToClip(const double world[3], double clip[4]) const
{
  ClipOf(this->M, world, clip);
}

unsigned char ViewTransform::ClipOutcode(const double c[4])
{
  const double w = c[3];
  return static_cast<unsigned char>((c[0] < -w) | ((c[0] > w) << 1) | ((c[1] < -w) << 2) |
    ((c[1] > w) << 3) | ((c[2] < -w) << 4) | ((c[2] > w) << 5));
}

void ViewTransform::Unproject(const double ndc[3], double p[3]) const
{
  double c[4];
  ClipOf(this->Inverse, ndc, c);
  const double iw = (c[3] != 0.0) ? 1.0 / c[3] : 0.0;
  p[0] = c[0] * iw;
  p[1] = c[1] * iw;
  p[2] = c[2] * iw;
}

} // namespace pt
