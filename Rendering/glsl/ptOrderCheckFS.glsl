// Verified cell order (ptOrderCheck.h): blend as usual, and check that the
// fragment lies entirely in front of every fragment its pixel composited
// before it (front to back: entirely behind). Included into a fragment
// shader in place of its output:
// PT_OUTPUT(c, key, entry, exit, depthError) blends premultiplied colour c;
// entry and exit are the fragment's linear depths (along the view
// direction) where its ray enters and leaves the cell, each within
// depthError of the true one.
//VTK::Output::Dec
// Fragments behind opaque geometry are not checked: they are not drawn.
layout(early_fragment_tests) in;
#ifdef PT_INTERLOCK
layout(pixel_interlock_ordered) in;
#endif
#ifdef PT_FRAMEBUFFER_FETCH
// Per pixel, as framebuffer data read and written in primitive order: the
// nearest entry depth so far (+infinity: none yet; front to back the
// farthest exit, negated), and the opacity of its fragments found out of
// order.
layout(location = 1) inout vec4 ptCheckData;
#else
// Per pixel the nearest entry depth so far, as ordered bits (below);
// 0xFFFFFFFF: none yet.
layout(binding = 1, r32ui) coherent uniform uimage2D ptNearestEntry;
// Per pixel the opacity of its fragments found out of order, in units of
// 2^-24.
layout(binding = 2, r32ui) coherent uniform uimage2D ptMisorderedOpacity;
#endif
#ifdef PT_FRONT_TO_BACK
#ifndef PT_FRAMEBUFFER_FETCH
#error "front to back (ptEarlyRayTermination.h) is checked with framebuffer fetch only"
#endif
// Front to back, the mirror of the test in ptCheckOrder: in order when the
// entry lies at most half the fragment's length in front of the farthest
// exit so far (kept negated in ptCheckData.x: the clear's +infinity is none
// yet).
bool ptInOrder(float entry, float exit, float depthError)
{
  return entry + depthError >= -ptCheckData.x - 0.5 * (exit - entry);
}
#endif
// Pixels whose out-of-order fragments hold more than PT_VIOLATION_OPACITY
// (0.5/255, defined by OrderCheck::BindOutput) of opacity.
layout(binding = 1, offset = 0) uniform atomic_uint ptOrderViolations;

// Float bits mapped so that they order as uints as the floats do, negative
// depths (possible under parallel projection) included.
uint ptOrderedBits(float depth)
{
  uint bits = floatBitsToUint(depth);
  return (bits & 0x80000000u) != 0u ? ~bits : (bits | 0x80000000u);
}

float ptDepthFromBits(uint bits)
{
  return uintBitsToFloat((bits & 0x80000000u) != 0u ? (bits & 0x7FFFFFFFu) : ~bits);
}

void ptCheckOrder(vec4 color, float entry, float exit, float depthError)
{
  // A fragment whose output is exactly zero cannot change the image, where
  // ever it lies.
  if (color == vec4(0.0))
  {
    return;
  }
  // Out of order? Cells do not overlap, so a fragment out of order lies
  // entirely behind one drawn before it: its exit lies at least its own
  // length (exit - entry) behind the nearest entry so far. Half that length
  // as tolerance finds every such fragment and absorbs the rounding of the
  // two depths of a shared face (different plane equations in the exact
  // method, the rasterizer's snapping and interpolation in the classic one:
  // up to about 1e-3 of the depth on faces seen at grazing angles). Depths
  // known only within depthError are taken at the end of their range that
  // is in order: the entry kept as the nearest at its farthest, the exit at
  // its nearest. Front to back (ptInOrder), the mirror: the entry against
  // the farthest exit so far, the exit kept at its nearest, the entry taken
  // at its farthest.
#if defined(PT_FRONT_TO_BACK)
  bool inOrder = ptInOrder(entry, exit, depthError);
  ptCheckData.x = min(ptCheckData.x, depthError - exit);
#else
#ifdef PT_FRAMEBUFFER_FETCH
  float nearest = ptCheckData.x;
  ptCheckData.x = min(nearest, entry + depthError);
#else
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  uint before = imageAtomicMin(ptNearestEntry, pixel, ptOrderedBits(entry + depthError));
  if (before == 0xFFFFFFFFu)
  {
    return;
  }
  float nearest = ptDepthFromBits(before);
#endif
  bool inOrder = exit - depthError <= nearest + 0.5 * (exit - entry);
#endif
  if (inOrder)
  {
    return;
  }
  // Does it show? Moving one premultiplied fragment B across others X
  // changes the pixel by |a_B c_X - a_X c_B| <= a_B; the fragments found in
  // order are in order among themselves, so putting each one found out of
  // order back in its place changes the pixel by at most the sum of their
  // opacities. A pixel is a violation when that sum passes 0.5/255 (counted
  // once, as it passes); thin fragments near a cell's outline, where the
  // rounding is largest, have almost no opacity. (Of a pair out of order,
  // back to front finds the fragment behind, front to back the one in
  // front; either's opacity bounds the change, so a pair of one faint and
  // one opaque fragment can count in one direction and not the other.)
#ifdef PT_FRAMEBUFFER_FETCH
  const float threshold = PT_VIOLATION_OPACITY;
  float opacity = clamp(color.a, 0.0, 1.0);
  float sum = ptCheckData.y;
  ptCheckData.y = sum + opacity;
#else
  const uint threshold = uint(PT_VIOLATION_OPACITY * 16777216.0);
  uint opacity = uint(clamp(color.a, 0.0, 1.0) * 16777216.0);
  uint sum = imageAtomicAdd(ptMisorderedOpacity, pixel, opacity);
#endif
  if (sum < threshold && sum + opacity >= threshold)
  {
    atomicCounterIncrement(ptOrderViolations);
  }
}

#if defined(PT_FRONT_TO_BACK)
// A fragment in order on a saturated pixel changes it by at most
// 1 - PT_SATURATED_ALPHA and is skipped; one out of order is drawn and checked.
#define PT_SKIP_SATURATED(entry, exit, depthError) if (ptColor.a >= PT_SATURATED_ALPHA && ptInOrder(entry, exit, depthError)) { atomicCounterIncrement(ptSaturatedFragments); discard; }
#define PT_OUTPUT(c, key, entry, exit, depthError) ptCheckOrder(c, entry, exit, depthError); ptCompositeUnder(c)
#elif defined(PT_INTERLOCK)
#define PT_OUTPUT(c, key, entry, exit, depthError) beginInvocationInterlockARB(); ptCheckOrder(c, entry, exit, depthError); endInvocationInterlockARB(); gl_FragData[0] = c
#else
#define PT_OUTPUT(c, key, entry, exit, depthError) ptCheckOrder(c, entry, exit, depthError); gl_FragData[0] = c
#endif
