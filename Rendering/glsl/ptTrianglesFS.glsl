//VTK::System::Dec
// Section 2.6: C_new = alpha C + (1 - alpha) C_old with premultiplied output
// and blending (ONE, ONE_MINUS_SRC_ALPHA), into a 32-bit float buffer.
// Section 4: opaque geometry drawn before the volume occludes it through the
// depth test against its depth, blitted from the render window.
noperspective in vec4 vColorAlpha;
noperspective in vec2 vFrontBack;
uniform int parallelProjection;
//PT::Output::Dec

void main()
{
  float alpha = clamp(vColorAlpha.a, 0.0, 1.0);
  // Linear depths of the cell's front and back, for the order check.
  vec2 depth = (parallelProjection != 0) ? vFrontBack : 1.0 / vFrontBack;
  // They are interpolated over the triangle from its vertices, whose
  // positions the rasterizer holds to 1/256 pixel (8 subpixel bits, as
  // llvmpipe and most GPUs), so each is known within that distance times
  // its gradient: large on slivers, where the thick vertex falls next to a
  // corner and a face is seen almost edge on (1/depth is what is linear:
  // d depth = d(1/depth) depth^2).
  vec2 gradient = fwidth(vFrontBack);
  if (parallelProjection == 0)
  {
    gradient *= depth * depth;
  }
  const float subpixel = 1.0 / 256.0;
  float depthError = subpixel * max(gradient.x, gradient.y);
  PT_OUTPUT(vec4(vColorAlpha.rgb * alpha, alpha), gl_FragCoord.z, depth.x, depth.y, depthError);
}
