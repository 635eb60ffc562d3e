//VTK::System::Dec
// The intensity blend modes (pt::IntensityPass): each fragment of a cell's
// primitive (the exact method's, pt::ExactPass) finds its pixel ray's
// segment through the cell (ptCellRayFS.glsl), along which the scalar is
// linear, and writes what the pixel's reduction needs into a float target:
//  - maximum: (max(sFront, sBack), 1) under GL_MAX blending (the extreme of
//    a linear function is at an end), the second channel saying "covered";
//  - minimum: (-min(sFront, sBack), 1), the same GL_MAX;
//  - average: (integral of a(s) n(s), length) over the part whose scalar
//    lies in averageRange, under additive blending; a is the scalar opacity
//    (piecewise linear: opacityScalars / opacityValues, kinks included), n
//    the scalar normalized over the data's range, so a n is piecewise
//    quadratic and Simpson's rule is exact on each piece.
// No visibility order: max, min and sums do not depend on it.
flat in int vCell;
//PT::CellRay::Dec
uniform int blendMode;              // 1 maximum, 2 minimum, 3 average
uniform vec2 averageRange;          // mapped scalars
uniform vec2 normalization;         // n(s) = s * x + y (mapped s)
uniform samplerBuffer opacityScalars;
uniform samplerBuffer opacityValues;
uniform int opacityCount;
//PT::Output::Dec

// The number of opacity nodes <= s.
int NodesAtOrBelow(float s)
{
  int lo = 0;
  int hi = opacityCount;
  while (lo < hi)
  {
    int mid = (lo + hi) / 2;
    if (texelFetch(opacityScalars, mid).r <= s)
    {
      lo = mid + 1;
    }
    else
    {
      hi = mid;
    }
  }
  return lo;
}

float OpacityAt(float s)
{
  int k = NodesAtOrBelow(s) - 1;
  if (k < 0)
  {
    return texelFetch(opacityValues, 0).r;
  }
  if (k >= opacityCount - 1)
  {
    return texelFetch(opacityValues, opacityCount - 1).r;
  }
  float s0 = texelFetch(opacityScalars, k).r;
  float s1 = texelFetch(opacityScalars, k + 1).r;
  float t = (s1 > s0) ? clamp((s - s0) / (s1 - s0), 0.0, 1.0) : 0.0;
  return mix(texelFetch(opacityValues, k).r, texelFetch(opacityValues, k + 1).r, t);
}

float Weighted(float s)
{
  return OpacityAt(s) * (s * normalization.x + normalization.y);
}

void main()
{
  float sFront, sBack, segmentLength, entryDepth, exitDepth;
  if (!CellSegment(vCell, sFront, sBack, segmentLength, entryDepth, exitDepth))
  {
    discard;
  }
  if (blendMode == 1)
  {
    PT_OUTPUT(vec4(max(sFront, sBack), 1.0, 0.0, 0.0), 0.0, 0.0, 0.0, 0.0);
    return;
  }
  if (blendMode == 2)
  {
    PT_OUTPUT(vec4(-min(sFront, sBack), 1.0, 0.0, 0.0), 0.0, 0.0, 0.0, 0.0);
    return;
  }
  float lo = max(min(sFront, sBack), averageRange.x);
  float hi = min(max(sFront, sBack), averageRange.y);
  if (lo > hi)
  {
    discard;
  }
  float ds = abs(sBack - sFront);
  if (!(ds > 0.0))
  {
    PT_OUTPUT(vec4(segmentLength * Weighted(sFront), segmentLength, 0.0, 0.0), 0.0, 0.0, 0.0, 0.0);
    return;
  }
  // Simpson's rule on each piece between opacity nodes; the mean of a n over
  // [lo, hi] times the length in the range.
  float sum = 0.0;
  float a = lo;
  int next = NodesAtOrBelow(lo);
  for (int guard = 0; guard < 4096 && a < hi; ++guard)
  {
    float b = hi;
    if (next < opacityCount)
    {
      float sn = texelFetch(opacityScalars, next).r;
      if (sn < hi)
      {
        b = sn;
      }
      ++next;
    }
    sum += (b - a) * (Weighted(a) + 4.0 * Weighted(0.5 * (a + b)) + Weighted(b));
    a = b;
  }
  float inRange = segmentLength * (hi - lo) / ds;
  float mean = (hi > lo) ? sum / (6.0 * (hi - lo)) : Weighted(lo);
  PT_OUTPUT(vec4(inRange * mean, inRange, 0.0, 0.0), 0.0, 0.0, 0.0, 0.0);
}
