//VTK::System::Dec
// Composite the float volume buffer (premultiplied RGBA) over the render
// window: blending (ONE, ONE_MINUS_SRC_ALPHA) gives C_vol + (1 - a_vol) C_win.
// A full frame reads its own texel. A reduced frame (ptRenderTarget.h) is
// scaled up with bilinear weights over the four nearest coarse pixels,
// leaving out those whose volume reached deeper (volumeDepth, the nearest
// opaque depth of their block) than this pixel's opaque surface
// (viewportDepth): volume from behind an opaque object never spills over
// its edge. The pixel's own coarse pixel always qualifies (its block holds
// this pixel), and is taken alone when the weights left sum to nothing.
uniform sampler2D volumeColor;
uniform ivec2 viewportOrigin;
uniform int reduced;              // 0: volumeColor has the viewport's size
uniform ivec2 volumeSize;         // reduced: the coarse grid
uniform ivec2 viewportSize;       // reduced: the viewport's size
uniform sampler2D volumeDepth;    // reduced: coarse, the depth the volume stopped at
uniform sampler2D viewportDepth;  // reduced: the window's depth, viewport sized
//VTK::Output::Dec

void main()
{
  ivec2 pixel = ivec2(gl_FragCoord.xy) - viewportOrigin;
  if (reduced == 0)
  {
    gl_FragData[0] = texelFetch(volumeColor, pixel, 0);
    return;
  }
  // Both depths come from textures of the same format: the tolerance only
  // absorbs the write back of a depth through gl_FragDepth (a few units of
  // a 24-bit depth).
  const float depthTolerance = 4.0e-7;
  float opaque = texelFetch(viewportDepth, pixel, 0).r;
  vec2 q = (vec2(pixel) + 0.5) * vec2(volumeSize) / vec2(viewportSize) - 0.5;
  ivec2 base = ivec2(floor(q));
  vec2 f = q - vec2(base);
  vec4 sum = vec4(0.0);
  float weights = 0.0;
  for (int k = 0; k < 4; ++k)
  {
    ivec2 o = ivec2(k & 1, k >> 1);
    ivec2 t = clamp(base + o, ivec2(0), volumeSize - 1);
    float w = (o.x == 1 ? f.x : 1.0 - f.x) * (o.y == 1 ? f.y : 1.0 - f.y);
    if (texelFetch(volumeDepth, t, 0).r <= opaque + depthTolerance)
    {
      sum += w * texelFetch(volumeColor, t, 0);
      weights += w;
    }
  }
  // The coarse pixel whose block holds this one (ptDepthReduceFS's blocks).
  ivec2 own = min((2 * pixel + 1) * volumeSize / (2 * viewportSize), volumeSize - 1);
  gl_FragData[0] = weights > 1.0e-6 ? sum / weights : texelFetch(volumeColor, own, 0);
}
