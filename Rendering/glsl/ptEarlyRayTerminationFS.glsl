// Front to back with early ray termination (ptEarlyRayTermination.h). The
// pixel's colour so far, read as framebuffer data in primitive order
// (GL_EXT_shader_framebuffer_fetch) and written back composited: blending
// is off.
layout(location = 0) inout vec4 ptColor;
// The fragments discarded on saturated pixels.
layout(binding = 2, offset = 0) uniform atomic_uint ptSaturatedFragments;

// Premultiplied "under": the fragment c behind what the pixel holds, the
// mirror of section 2.6's "over" (the same image in the reverse order).
void ptCompositeUnder(vec4 c)
{
  ptColor += (1.0 - ptColor.a) * c;
}

#ifndef PT_ORDER_CHECK
// Saturated: whatever lies behind changes the pixel by at most
// 1 - PT_SATURATED_ALPHA. (The order check defines its own, in order too.)
#define PT_SKIP_SATURATED(entry, exit, depthError) if (ptColor.a >= PT_SATURATED_ALPHA) { atomicCounterIncrement(ptSaturatedFragments); discard; }
#define PT_OUTPUT(c, key, entry, exit, depthError) ptCompositeUnder(c)
#endif
