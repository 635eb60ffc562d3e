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
  // The tolerance: a cell's exit and its neighbour's entry on a shared face
  // come from different plane equations (exact) or vertices (classic), in
  // float, each a few roundings of about 6e-8 of the depth: they agree
  // within about 1e-6 of it; 1e-5 leaves a tenfold margin. A violation
  // within it cannot show: cells do not overlap, so a fragment behind the
  // nearest entry by at most 1e-5 of the depth means that the cell in front
  // is at most that thin there, and swapping two "over" operations changes
  // the pixel by at most the thinner one's opacity, below 1/255 unless the
  // extinction times the distance to the eye exceeds 390.
  float nearest = ptDepthFromBits(before);
  if (exit > nearest + 1.0e-5 * abs(nearest))
  {
    atomicCounterIncrement(ptOrderViolations);
  }
}

#ifdef PT_INTERLOCK
#define PT_OUTPUT(c, key, entry, exit) beginInvocationInterlockARB(); ptCheckOrder(c, entry, exit); endInvocationInterlockARB(); gl_FragData[0] = c
#else
#define PT_OUTPUT(c, key, entry, exit) ptCheckOrder(c, entry, exit); gl_FragData[0] = c
#endif
