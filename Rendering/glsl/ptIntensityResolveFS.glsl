//VTK::System::Dec
// The intensity blend modes' resolve (pt::IntensityResolve), one fragment a
// pixel: what pt::IntensityPass reduced into `intensity` becomes the
// volume's premultiplied RGBA in the float render target, with VTK's GPU
// ray cast semantics:
//  - maximum / minimum: s the extreme scalar, colour c(s) a(s), alpha a(s),
//    a the scalar opacity (no unit distance), c and a piecewise linear
//    between the nodes tfScalars / tfValues;
//  - average: v = clamp(integral / length, 0, 1), (v, v, v, 1);
// a pixel no cell covered (average: no length in the range) stays empty.
uniform sampler2D intensity;
uniform int blendMode;             // 1 maximum, 2 minimum, 3 average
uniform samplerBuffer tfScalars;   // mapped scalars
uniform samplerBuffer tfValues;    // r, g, b, opacity
uniform int tfCount;
//VTK::Output::Dec

vec4 TransferAt(float s)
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
  int k = lo - 1;
  if (k < 0)
  {
    return texelFetch(tfValues, 0);
  }
  if (k >= tfCount - 1)
  {
    return texelFetch(tfValues, tfCount - 1);
  }
  float s0 = texelFetch(tfScalars, k).r;
  float s1 = texelFetch(tfScalars, k + 1).r;
  float t = (s1 > s0) ? clamp((s - s0) / (s1 - s0), 0.0, 1.0) : 0.0;
  return mix(texelFetch(tfValues, k), texelFetch(tfValues, k + 1), t);
}

void main()
{
  vec4 v = texelFetch(intensity, ivec2(gl_FragCoord.xy), 0);
  if (blendMode == 3)
  {
    if (!(v.g > 0.0))
    {
      gl_FragData[0] = vec4(0.0);
      return;
    }
    float grey = clamp(v.r / v.g, 0.0, 1.0);
    gl_FragData[0] = vec4(vec3(grey), 1.0);
    return;
  }
  if (!(v.g > 0.5))
  {
    gl_FragData[0] = vec4(0.0);
    return;
  }
  vec4 tf = TransferAt(blendMode == 2 ? -v.r : v.r);
  float a = clamp(tf.a, 0.0, 1.0);
  gl_FragData[0] = vec4(tf.rgb * a, a);
}
