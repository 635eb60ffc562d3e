//VTK::System::Dec
// The `exact` method: each fragment integrates its own pixel ray through its
// own tetrahedron, exactly, for piecewise-linear transfer functions.
//
// The fragment's ray comes from its pixel centre alone (not from where the
// primitive drawn lies), so any primitive covering the pixel serves: the
// ray enters the cell at the last plane it crosses inwards (or at the near
// clipping plane) and leaves it at the first plane it crosses outwards (or
// at the far clipping plane, or at the opaque surface drawn before); a ray
// that misses the cell is discarded. The scalar is linear along the segment; the segment is split
// at the transfer function's control points; on each piece colour and
// opacity are linear in the scalar, the optical depth D(x) has a closed
// form for both opacity models, and the emission integral reduces by parts to
//   E = c0 - c1 exp(-D(h)) + (c1 - c0)/h * integral_0^h exp(-D(x)) dx,
// whose smooth integrand is integrated by two-point Gauss-Legendre
// quadrature on parts of the pieces whose extinction times length is at
// most 1/2.
//
// llvmpipe runs both sides of every branch for every fragment (masked), an
// untaken one too, so choices known per draw are made at compile time
// (PT_LINEAR_TAU: the opacity model, defined by ExactPass::Begin) and
// per-fragment ones avoid fetching on both sides.
flat in int vCell;

// The pixel ray's segment through the cell: CellSegment (ptCellRayFS.glsl).
//PT::CellRay::Dec
uniform samplerBuffer tfScalars;   // control points (union of colour and opacity)
uniform samplerBuffer tfValues;    // r, g, b, opacity at each control point
uniform int tfCount;
uniform float unitDistance;
uniform float maximumOpacity;
// Shading (ptShadingFS.glsl): ShadingFactors, ShadingRay.
//PT::Shading::Dec
// Embedded isosurfaces (ptIsosurfacesFS.glsl): IsoBegin, IsoNext, IsoComposite.
//PT::Isosurfaces::Dec
//PT::Output::Dec

// -ln(1 - a), a in [0, 1): a series for small a, where 1 - a would lose a's digits.
float MinusLog1m(float a)
{
  if (a < 0.05)
  {
    return a * (1.0 + a * (1.0 / 2.0 + a * (1.0 / 3.0 + a * (1.0 / 4.0 + a * (1.0 / 5.0 +
      a * (1.0 / 6.0 + a * (1.0 / 7.0 + a * (1.0 / 8.0))))))));
  }
  return -log(1.0 - a);
}

// ((1 + z) ln(1 + z) - z) / z, the mean of ln(1 + y) over y in [0, z] (z > -1);
// a series near 0, where the closed form cancels.
float MeanLog1p(float z)
{
  if (abs(z) < 0.1)
  {
    return z * (1.0 / 2.0 + z * (-1.0 / 6.0 + z * (1.0 / 12.0 + z * (-1.0 / 20.0 +
      z * (1.0 / 30.0 + z * (-1.0 / 42.0 + z * (1.0 / 56.0 + z * (-1.0 / 72.0))))))));
  }
  return ((1.0 + z) * log(1.0 + z) - z) / z;
}

float Extinction(float a)
{
  a = clamp(a, 0.0, 1.0);
#ifdef PT_LINEAR_TAU
  return a / unitDistance; // tau = a / d
#else
  return MinusLog1m(min(a, maximumOpacity)) / unitDistance; // tau = -ln(1 - a) / d
#endif
}

// Optical depth from the start of a piece of length h, opacity a0 -> a1, to
// the fraction u of it (no division by h: an empty piece is no special case).
float OpticalDepth(float u, float h, float a0, float a1, float tau0, float tau1)
{
#ifdef PT_LINEAR_TAU
  // tau linear in x.
  return u * h * (tau0 + 0.5 * u * (tau1 - tau0));
#else
  // tau = -ln(w)/d with w = 1 - a linear in x, w0 = 1 - a0:
  // D(x) = (x/d) (-ln w0 - mean of ln(w/w0) over [0, x]), in a form that
  // keeps its digits for small opacities and small changes of opacity.
  return u * h * (tau0 - MeanLog1p(-(a1 - a0) * u / (1.0 - a0)) / unitDistance);
#endif
}

// Front-to-back composite of one piece: colour c0 -> c1, opacity a0 -> a1,
// extinction tau0 -> tau1 over length h, whose largest extinction times h
// is at most 1/2 (the walk in main splits thicker pieces). Updates
// premultiplied colour C and transmittance T.
//
// integral_0^h exp(-D(x)) dx / h by two-point Gauss-Legendre quadrature:
// its error is h^5 / 4320 max |f''''| for f = exp(-D), where f'''' / f is
// D'^4 (D' = tau) plus terms in D''. With tau h <= 1/2 the relative error
// is 1.5e-5 where tau is constant and at most 2.2e-4 where it rises from 0
// across the part (the worst of linear tau, computed), so the pixel is off
// by 0.06/255 at most (the accuracy tests measure 0.012/255 at most).
// No branch and no loop: llvmpipe runs both sides of a branch for every
// fragment, and a 2-point path beside a 4-point loop for thick pieces cost
// every piece both.
void IntegratePiece(float h, vec3 c0, vec3 c1, float a0, float a1, float tau0, float tau1,
  inout vec3 C, inout float T)
{
  const float g2 = 0.5773502692;
  float Th = exp(-OpticalDepth(1.0, h, a0, a1, tau0, tau1));
  float meanT = 0.5 *
    (exp(-OpticalDepth(0.5 * (1.0 - g2), h, a0, a1, tau0, tau1)) +
      exp(-OpticalDepth(0.5 * (1.0 + g2), h, a0, a1, tau0, tau1)));
  // A transparent or empty piece: Th = meanT = 1, E = 0.
  vec3 E = c0 - c1 * Th + (c1 - c0) * meanT;
  C += T * E;
  T *= Th;
}

// The interval of control points holding s: the number of points <= s,
// minus one (-1 before the first point, tfCount - 1 after the last).
int Interval(float s)
{
  int lo = 0;
  int hi = tfCount;
  while (lo < hi)
  {
    int mid = (lo + hi) / 2;
    if (texelFetch(tfScalars, mid).r <= s)
    {
      lo = mid + 1;
    }
    else
    {
      hi = mid;
    }
  }
  return lo - 1;
}

// The transfer function at s, known to lie in interval k (constant beyond
// the ends, where the clamps make both points the end one); at a control
// point s_j of interval j - 1 or j, exactly its value (t is 1 or 0).
vec4 EvaluateIn(int k, float s)
{
  int j0 = clamp(k, 0, tfCount - 1);
  int j1 = min(j0 + 1, tfCount - 1);
  float s0 = texelFetch(tfScalars, j0).r;
  float s1 = texelFetch(tfScalars, j1).r;
  float t = (s1 > s0) ? clamp((s - s0) / (s1 - s0), 0.0, 1.0) : 0.0;
  return mix(texelFetch(tfValues, j0), texelFetch(tfValues, j1), t);
}

void main()
{
  float sFront, sBack, length, entryDepth, exitDepth;
  if (!CellSegment(vCell, sFront, sBack, length, entryDepth, exitDepth))
  {
    discard;
  }
#ifdef PT_SKIP_SATURATED
  // Front to back: no integral where the pixel is already saturated
  // (ptEarlyRayTermination.h).
  PT_SKIP_SATURATED(entryDepth, exitDepth, 0.0);
#endif
  // Walk the pieces from front to back, one search for the first interval;
  // after that the control points come in order.
  vec3 C = vec3(0.0);
  float T = 1.0;
#ifdef PT_ISOSURFACES
  // Once per piece between the isosurfaces the segment crosses, each
  // composited behind its piece (ptIsosurfacesFS.glsl).
  IsoWalk iso = IsoBegin(vCell, sFront, sBack, length);
  for (int piece = 0; piece <= PT_ISOSURFACES && IsoNext(iso, T, sFront, sBack, length); ++piece)
  {
#endif
  int interval = Interval(sFront);
  vec4 vA = EvaluateIn(interval, sFront);
  bool increasing = sBack > sFront;
  // The next control point along the segment: the first above sFront, or
  // the last strictly below it.
  int next = increasing ? interval + 1 : interval;
  if (!increasing && next >= 0 && texelFetch(tfScalars, next).r >= sFront)
  {
    next -= 1;
  }
  float ds = sBack - sFront;
  float xA = 0.0; // where the piece being integrated starts along the segment
  float tauA = Extinction(vA.a);
  for (int guard = 0; guard < 8192; ++guard)
  {
    float sB = sBack;
    bool atNode = false;
    if (next >= 0 && next < tfCount)
    {
      float sn = texelFetch(tfScalars, next).r;
      if ((increasing && sn < sBack) || (!increasing && sn > sBack))
      {
        sB = sn;
        atNode = true;
      }
    }
    // Between control points next - 1 and next (increasing), or next and next + 1.
    vec4 vB = EvaluateIn(increasing ? next - 1 : next, sB);
    float xB = (abs(ds) > 0.0) ? length * clamp((sB - sFront) / ds, 0.0, 1.0) : length;
    float h = max(xB - xA, 0.0);
    float tauB = Extinction(vB.a);
    // The longest first part, a fraction u of the piece, whose largest
    // extinction times its length is at most 1/2 (IntegratePiece's bound):
    // tau lies below its chord from tauA to tauB (linear in x, or convex in
    // x for the exponential model), so with tA = tauA h and the chord's rise
    // r = max(tauB - tauA, 0) h, u needs (tA + r u) u <= 1/2, and u is
    // 1 / (tA + sqrt(tA^2 + 2r)), written so that no square overflows (a
    // unit distance of 1e-30 makes tau 1e30). A thicker piece is integrated
    // a part at a time, the rest on the next turn: colour and opacity are
    // linear in x across it.
    float tA = min(tauA * h, 1e30);
    float r = min(max(tauB - tauA, 0.0) * h, 1e30);
    float root = (tA >= 1.0) ? tA * (1.0 + sqrt(1.0 + 2.0 * (r / tA) / tA))
                             : tA + sqrt(tA * tA + 2.0 * r);
    bool split = root > 1.0;
    float u = 1.0 / max(root, 1.0);
    vec4 vEnd = split ? mix(vA, vB, u) : vB;
    float tauEnd = split ? Extinction(vEnd.a) : tauB;
    float hPart = u * h;
    IntegratePiece(hPart, vA.rgb, vEnd.rgb, vA.a, vEnd.a, tauA, tauEnd, C, T);
    if ((!atNode && !split) || T < 1e-7)
    {
      break;
    }
    xA += hPart;
    vA = vEnd;
    tauA = tauEnd;
    next += split ? 0 : (increasing ? 1 : -1);
  }
#ifdef PT_ISOSURFACES
    IsoComposite(iso, C, T);
  }
#endif
#ifdef PT_SHADING
  // Lit: the colour's affine map, constant on the segment (ptShading.h):
  // C' = scale C + offset (1 - T).
  // The cell's constant gradient, or (PT_SMOOTH_GRADIENT) the barycentric
  // interpolation of its points' smoothed gradients at the segment's
  // midpoint (ptPointGradients.h): texels 6 to 8, affine in the position.
#ifdef PT_SMOOTH_GRADIENT
  vec4 gx = CellTexel(vCell, 6);
  vec4 gy = CellTexel(vCell, 7);
  vec4 gz = CellTexel(vCell, 8);
  vec3 shadeGradient = vec3(dot(gx.xyz, cellMidpoint) + gx.w, dot(gy.xyz, cellMidpoint) + gy.w,
    dot(gz.xyz, cellMidpoint) + gz.w);
#else
  vec3 shadeGradient = CellTexel(vCell, 4).xyz;
#endif
  vec3 shadeScale, shadeOffset;
  ShadingFactors(shadeGradient, ShadingRay(), shadeScale, shadeOffset);
  C = shadeScale * C + shadeOffset * (1.0 - T);
#endif
  // The A-buffer sorts a pixel's segments by where they end: cells do not
  // overlap. The order check takes the depths of both ends, found from the
  // pixel centre itself (no error beyond rounding).
  PT_OUTPUT(vec4(C, 1.0 - T), exitDepth, entryDepth, exitDepth, 0.0);
}
