//VTK::System::Dec
// A reduced frame (ptRenderTarget.h): the opaque scene's depth on the
// coarse grid. Coarse pixel t covers the viewport pixels j whose centres
// j + 0.5 lie in [t W / w, (t + 1) W / w) along each axis (W the viewport's
// size, w the coarse one, W >= w: never empty); it keeps the nearest of
// their depths, so that the volume drawn there stops at the nearest opaque
// surface of its block. Integer arithmetic: the blocks tile the viewport
// exactly as the composite's (ptCompositeFS) own-pixel rule reads them.
uniform sampler2D viewportDepth; // the viewport's depth, its own size
uniform ivec2 viewportSize;
uniform ivec2 reducedSize;
//VTK::Output::Dec

void main()
{
  ivec2 t = ivec2(gl_FragCoord.xy);
  // First j with (2j + 1) w >= 2 t W; last j with (2j + 1) w < 2 (t + 1) W.
  ivec2 first = (2 * t * viewportSize + reducedSize - 1) / (2 * reducedSize);
  ivec2 last = (2 * (t + 1) * viewportSize - 1 - reducedSize) / (2 * reducedSize);
  last = min(last, viewportSize - 1);
  float nearest = 1.0;
  for (int y = first.y; y <= last.y; ++y)
  {
    for (int x = first.x; x <= last.x; ++x)
    {
      nearest = min(nearest, texelFetch(viewportDepth, ivec2(x, y), 0).r);
    }
  }
  gl_FragDepth = nearest;
}
