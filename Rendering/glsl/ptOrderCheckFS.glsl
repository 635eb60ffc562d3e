// Verified cell order (ptOrderCheck.h): blend as usual, and check that the
// fragment lies entirely in front of every fragment its pixel composited
// before it. Included into a fragment shader in place of its output:
// PT_OUTPUT(c, key, entry, exit) blends premultiplied colour c; entry and
// exit are the fragment's linear depths (along the view direction) where
// its ray enters and leaves the cell.
//VTK::Output::Dec
// Fragments behind opaque geometry are not checked: they are not drawn.
layout(early_fragment_tests) in;
#ifdef PT_INTERLOCK
layout(pixel_interlock_ordered) in;
#endif
// Per pixel the nearest entry depth so far, as ordered bits (below);
// 0xFFFFFFFF: none yet.
layout(binding = 1, r32ui) coherent uniform uimage2D ptNearestEntry;
layout(binding = 1, offset = 0) uniform atomic_uint ptOrderViolations;
// A depth interval too short to hold visible opacity: (0.5/255) / the
// transfer function's largest extinction (OrderCheck::InvisibleLength).
layout(std140, binding = 3) uniform ptOrderCheckParameters
{
  float ptInvisibleLength;
};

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

void ptCheckOrder(vec4 color, float entry, float exit)
{
  // A fragment whose output is exactly zero cannot change the image, where
  // ever it lies.
  if (color == vec4(0.0))
  {
    return;
  }
  uint before = imageAtomicMin(ptNearestEntry, ivec2(gl_FragCoord.xy), ptOrderedBits(entry));
  if (before == 0xFFFFFFFFu)
  {
    return;
  }
  // The tolerance. Cells do not overlap, so a fragment out of order lies
  // entirely behind a fragment drawn before it: its exit lies at least its
  // own length (exit - entry) behind the nearest entry. Half of that length
  // as tolerance still finds every such fragment, and absorbs the rounding
  // of the two depths on a shared face (different plane equations in the
  // exact method, the rasterizer's snapping and interpolation in the
  // classic one: up to about 1e-3 of the depth on faces seen at grazing
  // angles, measured). Below ptInvisibleLength the fragments involved all
  // lie in a depth interval that short, whose opacity is at most
  // tau_max * length < 0.5/255: reordering them cannot show.
  float nearest = ptDepthFromBits(before);
  if (exit > nearest + max(ptInvisibleLength, 0.5 * (exit - entry)))
  {
    atomicCounterIncrement(ptOrderViolations);
  }
}

#ifdef PT_INTERLOCK
#define PT_OUTPUT(c, key, entry, exit) beginInvocationInterlockARB(); ptCheckOrder(c, entry, exit); endInvocationInterlockARB(); gl_FragData[0] = c
#else
#define PT_OUTPUT(c, key, entry, exit) ptCheckOrder(c, entry, exit); gl_FragData[0] = c
#endif
