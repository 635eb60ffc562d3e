#version 430 core
// The order-independent mode's second pass, a compute shader (one
// invocation a pixel of the region drawn through the lists: the whole
// target, or the box a checked frame repairs): each pixel's fragments
// sorted front to back by key and composited with "over", premultiplied,
// into the float colour buffer.
// Pixels with more than PT_MAX_FRAGMENTS fragments are counted
// (pixelsTruncated): the mapper then draws the frame in cell order instead.
// A compute pass, not a full-screen draw: on llvmpipe a fragment pass
// walking the lists lost the pixels along its triangles' seams.
#define PT_MAX_FRAGMENTS 384
layout(local_size_x = 8, local_size_y = 8) in;
layout(rgba32f, binding = 0) uniform writeonly image2D volumeColor;
uniform ivec4 region; // x0, y0, x1, y1 (exclusive)

//PT::ABuffer::Dec
uniform int abufferWidth;

void main()
{
  ivec2 pixel = region.xy + ivec2(gl_GlobalInvocationID.xy);
  if (pixel.x >= region.z || pixel.y >= region.w)
  {
    return;
  }
  uint index = heads[pixel.y * abufferWidth + pixel.x];
  vec4 color[PT_MAX_FRAGMENTS];
  float key[PT_MAX_FRAGMENTS];
  int count = 0;
  bool overflow = false;
  // Insertion sort while walking the list; keep the nearest when full.
  while (index != 0xFFFFFFFFu)
  {
    ptFragment f = nodes[index];
    index = f.next;
    if (count == PT_MAX_FRAGMENTS)
    {
      overflow = true;
      if (f.key >= key[count - 1])
      {
        continue;
      }
      count -= 1;
    }
    int j = count;
    while (j > 0 && key[j - 1] > f.key)
    {
      key[j] = key[j - 1];
      color[j] = color[j - 1];
      j -= 1;
    }
    key[j] = f.key;
    color[j] = f.color;
    count += 1;
  }
  vec4 result = vec4(0.0);
  for (int i = 0; i < count; ++i)
  {
    result += (1.0 - result.a) * color[i];
  }
  imageStore(volumeColor, pixel, result);
  if (overflow)
  {
    atomicAdd(pixelsTruncated, 1u);
  }
}
