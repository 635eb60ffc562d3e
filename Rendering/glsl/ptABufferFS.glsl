// The order-independent mode: instead of blending in cell order, every
// fragment is appended to its pixel's list (the A-buffer the paper mentions
// in section 2), sorted per pixel and composited by ptABufferResolveCS.
// Included into a fragment shader in place of its output: PT_OUTPUT(c, key,
// entry, exit, depthError) stores premultiplied colour c with sort key `key` (larger is
// farther); the depths are for the order check (ptOrderCheckFS.glsl).
layout(early_fragment_tests) in;

//PT::ABuffer::Dec
// Allocation through an atomic counter (bound to the first counter's
// word): llvmpipe's SSBO atomicAdd gives lanes hitting one address the same
// value, which corrupts the lists.
layout(binding = 0, offset = 0) uniform atomic_uint ptAllocated;
uniform uint abufferCapacity;
uniform int abufferWidth;

void StoreFragment(vec4 color, float key)
{
  if (color.a <= 0.0)
  {
    return;
  }
  uint index = atomicCounterIncrement(ptAllocated);
  if (index >= abufferCapacity)
  {
    atomicAdd(fragmentsLost, 1u);
    return;
  }
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  uint head = uint(pixel.y * abufferWidth + pixel.x);
  nodes[index].color = color;
  nodes[index].key = key;
  nodes[index].next = atomicExchange(heads[head], index);
}
#define PT_OUTPUT(c, key, entry, exit, depthError) StoreFragment(c, key)
