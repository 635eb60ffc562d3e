// Shading (vtkVolumeProperty::GetShade): VTK 9.2's GPU ray cast lighting
// model, line for line as pt::ShadingModel::Factors (ptShading.cxx; the
// model and why it is exact: ptShading.h). ExactPass::Begin substitutes it
// for //PT::Shading::Dec, after the cell ray's declarations, and defines
// PT_SHADING when the frame is shaded, with PT_SHADING_DEFAULT (1: VTK's
// default lighting) and PT_SHADING_LIGHTS (the number of lights), so that
// only the path in use is compiled. The lit emission of a cell whose
// scalar gradient is `gradient`, seen along the unit pixel ray `ray`, is
// scale * c + offset.
#define PT_MAX_LIGHTS 8
uniform int shadingTwoSided;
uniform vec4 shadingCoefficients;    // ambient, diffuse, specular, specular power
uniform vec3 shadingLightDirection[PT_MAX_LIGHTS]; // where each light travels, unit, world
uniform vec3 shadingLightAmbient[PT_MAX_LIGHTS];   // colours times intensity
uniform vec3 shadingLightDiffuse[PT_MAX_LIGHTS];
uniform vec3 shadingLightSpecular[PT_MAX_LIGHTS];

// x^p for x >= 0, 0^0 = 1 (GLSL's pow is undefined at 0).
float SpecularPow(float x, float p)
{
  return x > 0.0 ? pow(x, p) : (p == 0.0 ? 1.0 : 0.0);
}

// Zero for a zero or non-finite gradient; scaled by its largest component
// first, so that a huge one does not overflow.
vec3 UnitNormal(vec3 g)
{
  float m = max(max(abs(g.x), abs(g.y)), abs(g.z));
  if (any(isnan(g)) || any(isinf(g)) || !(m > 0.0))
  {
    return vec3(0.0);
  }
  return normalize(g / m);
}

void ShadingFactors(vec3 gradient, vec3 ray, out vec3 scale, out vec3 offset)
{
  float ka = shadingCoefficients.x;
  float kd = shadingCoefficients.y;
  float ks = shadingCoefficients.z;
  float p = shadingCoefficients.w;
  bool twoSided = shadingTwoSided != 0;
  vec3 normal = UnitNormal(gradient);
  scale = vec3(1.0);
  offset = vec3(0.0);
#if PT_SHADING_DEFAULT
  {
    vec3 ldir = -ray;
    vec3 vdir = ldir;
    float nDotL = dot(normal, -ldir);
    vec3 r = normalize(2.0 * nDotL * normal + ldir);
    float vDotR = dot(r, -vdir);
    if (nDotL < 0.0 && twoSided)
    {
      nDotL = -nDotL;
    }
    scale = vec3(ka);
    if (nDotL > 0.0)
    {
      vDotR = max(vDotR, 0.0);
      scale += nDotL * kd * shadingLightDiffuse[0];
      offset = SpecularPow(vDotR, p) * ks * shadingLightSpecular[0];
    }
  }
#else
  vec3 ambient = vec3(0.0);
  vec3 diffuse = vec3(0.0);
  vec3 specular = vec3(0.0);
  for (int i = 0; i < PT_SHADING_LIGHTS; ++i)
  {
    vec3 vertLightDirection = shadingLightDirection[i];
    float nDotL = dot(normal, vertLightDirection);
    if (nDotL < 0.0 && twoSided)
    {
      nDotL = -nDotL;
    }
    if (nDotL > 0.0)
    {
      diffuse += nDotL * shadingLightDiffuse[i];
      vec3 r = normalize(2.0 * nDotL * normal - vertLightDirection);
      float rDotV = dot(ray, r);
      if (rDotV > 0.0)
      {
        specular += SpecularPow(rDotV, p) * shadingLightSpecular[i];
      }
    }
    ambient += shadingLightAmbient[i];
  }
  scale = kd * diffuse;
  offset = ka * ambient + ks * specular;
#endif
}

// The pixel's ray, unit, as CellSegment (ptCellRayFS.glsl) makes it.
vec3 ShadingRay()
{
  vec2 ndcXY = 2.0 * gl_FragCoord.xy / viewport.zw - 1.0;
  return (parallelProjection != 0) ? viewDirection : normalize(pixelDirection * vec3(ndcXY, 1.0));
}
