#include "ptMarchingTetrahedron.h"

namespace pt
{

int MarchingTetrahedron(
  const double p[4][3], const double s[4], double v, double out[4][3], int edges[4][2])
{
  int above[4], below[4];
  int na = 0, nb = 0;
  for (int k = 0; k < 4; ++k)
  {
    if (s[k] >= v)
    {
      above[na++] = k;
    }
    else if (s[k] < v)
    {
      below[nb++] = k;
    }
  }
  if (na == 0 || nb == 0 || na + nb != 4) // all on one side, or a NaN scalar
  {
    return 0;
  }
  // The edges in cyclic order: around the lone vertex for a triangle; for
  // a quadrilateral (a0, b0), (a0, b1), (a1, b1), (a1, b0), consecutive
  // edges sharing a vertex, hence a face.
  int pairs[4][2];
  int n = 0;
  if (na == 1 || nb == 1)
  {
    const bool loneAbove = na == 1;
    const int lone = loneAbove ? above[0] : below[0];
    const int* others = loneAbove ? below : above;
    for (int i = 0; i < 3; ++i)
    {
      pairs[n][0] = loneAbove ? lone : others[i];
      pairs[n][1] = loneAbove ? others[i] : lone;
      ++n;
    }
  }
  else
  {
    const int order[4][2] = { { above[0], below[0] }, { above[0], below[1] },
      { above[1], below[1] }, { above[1], below[0] } };
    for (; n < 4; ++n)
    {
      pairs[n][0] = order[n][0];
      pairs[n][1] = order[n][1];
    }
  }
  for (int i = 0; i < n; ++i)
  {
    const int a = pairs[i][0];
    const int b = pairs[i][1];
    const double t = (v - s[b]) / (s[a] - s[b]); // in (0, 1]
    for (int k = 0; k < 3; ++k)
    {
      out[i][k] = p[b][k] + t * (p[a][k] - p[b][k]);
    }
    if (edges)
    {
      edges[i][0] = a;
      edges[i][1] = b;
    }
  }
  return n;
}

} // namespace pt
