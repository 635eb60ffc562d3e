#include "ptShading.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pt
{
namespace
{
// x^p with x >= 0 as std::pow gives it (0^0 = 1); the shader spells it out
// the same way (GLSL's pow is undefined at 0).
double SpecularPow(double x, double p)
{
  return x > 0.0 ? std::pow(x, p) : (p == 0.0 ? 1.0 : 0.0);
}

// The unit normal of a gradient: zero for a zero or non-finite gradient.
// Scaled by its largest component first, so that a huge finite gradient
// (a near-flat cell) does not overflow to infinity on the way.
void UnitNormal(const double g[3], double n[3])
{
  n[0] = n[1] = n[2] = 0.0;
  const double m = std::max(std::max(std::abs(g[0]), std::abs(g[1])), std::abs(g[2]));
  if (!(m > 0.0) || !std::isfinite(m) || !std::isfinite(g[0] + g[1] + g[2]))
  {
    return;
  }
  double v[3] = { g[0] / m, g[1] / m, g[2] / m };
  const double length = std::sqrt(vtkMath::Dot(v, v));
  for (int k = 0; k < 3; ++k)
  {
    n[k] = v[k] / length;
  }
}

void Normalized(const double v[3], double out[3])
{
  const double length = std::sqrt(vtkMath::Dot(v, v));
  for (int k = 0; k < 3; ++k)
  {
    out[k] = length > 0.0 ? v[k] / length : 0.0;
  }
}
}

//------------------------------------------------------------------------------
// VTK 9.2's computeLighting (vtkVolumeShaderComposer.h), its variable names
// kept; ptShadingFS.glsl is the same, line for line.
void ShadingModel::Factors(
  const double gradient[3], const double ray[3], double scale[3], double offset[3]) const
{
  for (int k = 0; k < 3; ++k)
  {
    scale[k] = 1.0;
    offset[k] = 0.0;
  }
  if (!this->Enabled)
  {
    return;
  }
  double normal[3];
  UnitNormal(gradient, normal);
  if (this->DefaultLighting)
  {
    // g_ldir and g_vdir: from the sample towards the light and the eye.
    const double ldir[3] = { -ray[0], -ray[1], -ray[2] };
    const double* vdir = ldir;
    // "normal is oriented inside the volume, so we take -g_ldir/-g_vdir"
    double nDotL = -vtkMath::Dot(normal, ldir);
    double r[3] = { 2.0 * nDotL * normal[0] + ldir[0], 2.0 * nDotL * normal[1] + ldir[1],
      2.0 * nDotL * normal[2] + ldir[2] };
    Normalized(r, r);
    double vDotR = -vtkMath::Dot(r, vdir);
    if (nDotL < 0.0 && this->TwoSided)
    {
      nDotL = -nDotL;
    }
    const ShadingLight& light = this->Lights[0];
    for (int k = 0; k < 3; ++k)
    {
      scale[k] = this->Ambient;
    }
    if (nDotL > 0.0)
    {
      vDotR = std::max(vDotR, 0.0);
      const double specular = SpecularPow(vDotR, this->SpecularPower) * this->Specular;
      for (int k = 0; k < 3; ++k)
      {
        scale[k] += nDotL * this->Diffuse * light.Diffuse[k];
        offset[k] = specular * light.Specular[k];
      }
    }
    return;
  }
  // The general path: directional lights; viewDirection is towards the eye,
  // so -viewDirection is the ray.
  double ambient[3] = { 0.0, 0.0, 0.0 };
  double diffuse[3] = { 0.0, 0.0, 0.0 };
  double specular[3] = { 0.0, 0.0, 0.0 };
  for (int i = 0; i < this->NumberOfLights; ++i)
  {
    const ShadingLight& light = this->Lights[i];
    const double* vertLightDirection = light.Direction;
    double nDotL = vtkMath::Dot(normal, vertLightDirection);
    if (nDotL < 0.0 && this->TwoSided)
    {
      nDotL = -nDotL;
    }
    if (nDotL > 0.0)
    {
      const double df = nDotL;
      double r[3];
      for (int k = 0; k < 3; ++k)
      {
        diffuse[k] += df * light.Diffuse[k];
        r[k] = 2.0 * nDotL * normal[k] - vertLightDirection[k];
      }
      Normalized(r, r);
      const double rDotV = vtkMath::Dot(ray, r);
      if (rDotV > 0.0)
      {
        const double sf = SpecularPow(rDotV, this->SpecularPower);
        for (int k = 0; k < 3; ++k)
        {
          specular[k] += sf * light.Specular[k];
        }
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      ambient[k] += light.Ambient[k];
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    scale[k] = this->Diffuse * diffuse[k];
    offset[k] = this->Ambient * ambient[k] + this->Specular * specular[k];
  }
}

//------------------------------------------------------------------------------
bool TetraScalarGradient(const double p[4][3], const double s[4], double gradient[3])
{
  // Solve [p1 - p0; p2 - p0; p3 - p0] g = [s1 - s0; s2 - s0; s3 - s0] by
  // Cramer's rule: g = (ds1 (e2 x e3) + ds2 (e3 x e1) + ds3 (e1 x e2)) / det.
  double e[3][3], ds[3];
  for (int v = 0; v < 3; ++v)
  {
    for (int k = 0; k < 3; ++k)
    {
      e[v][k] = p[v + 1][k] - p[0][k];
    }
    ds[v] = s[v + 1] - s[0];
  }
  double c[3][3];
  vtkMath::Cross(e[1], e[2], c[0]);
  vtkMath::Cross(e[2], e[0], c[1]);
  vtkMath::Cross(e[0], e[1], c[2]);
  const double det = vtkMath::Dot(e[0], c[0]);
  gradient[0] = gradient[1] = gradient[2] = 0.0;
  if (!(det != 0.0) || !std::isfinite(det))
  {
    return false;
  }
  double g[3];
  for (int k = 0; k < 3; ++k)
  {
    g[k] = (ds[0] * c[0][k] + ds[1] * c[1][k] + ds[2] * c[2][k]) / det;
  }
  if (!std::isfinite(g[0]) || !std::isfinite(g[1]) || !std::isfinite(g[2]))
  {
    return false;
  }
  std::copy(g, g + 3, gradient);
  return true;
}

//------------------------------------------------------------------------------
namespace
{
// Where vtkRenderer puts a light before drawing (UpdateLightsGeometryToFollowCamera):
// the direction it travels, world coordinates.
void LightDirection(vtkLight* light, vtkCamera* camera, double direction[3])
{
  double position[3], focal[3];
  if (light->LightTypeIsHeadlight() && camera)
  {
    camera->GetPosition(position);
    camera->GetFocalPoint(focal);
  }
  else if (light->LightTypeIsCameraLight() && camera)
  {
    vtkMatrix4x4* m = camera->GetCameraLightTransformMatrix();
    double p[4] = { 0, 0, 0, 1 }, f[4] = { 0, 0, 0, 1 };
    light->GetPosition(p);
    light->GetFocalPoint(f);
    m->MultiplyPoint(p, p);
    m->MultiplyPoint(f, f);
    std::copy(p, p + 3, position);
    std::copy(f, f + 3, focal);
  }
  else
  {
    light->GetTransformedPosition(position);
    light->GetTransformedFocalPoint(focal);
  }
  double d[3];
  vtkMath::Subtract(focal, position, d);
  Normalized(d, direction);
}
}

ShadingModel MakeShading(vtkVolumeProperty* property, vtkLightCollection* lights,
  vtkCamera* camera, bool twoSided, std::string& warning)
{
  warning.clear();
  ShadingModel model;
  model.TwoSided = twoSided;
  if (property)
  {
    model.Enabled = property->GetShade(0) != 0;
    model.Ambient = property->GetAmbient(0);
    model.Diffuse = property->GetDiffuse(0);
    model.Specular = property->GetSpecular(0);
    model.SpecularPower = property->GetSpecularPower(0);
  }
  if (!lights)
  {
    // vtkRenderer::CreateLight: a white headlight of intensity 1.
    model.DefaultLighting = true;
    model.NumberOfLights = 1;
    return model;
  }
  // vtkOpenGLGPUVolumeRayCastMapper::ReplaceShaderValues' light count and
  // default-lighting test, as written there: the test runs for every light
  // once a switched-on light has been seen.
  int total = 0;
  int positional = 0;
  int omitted = 0;
  bool defaultLighting = false;
  vtkCollectionSimpleIterator it;
  vtkLight* light;
  for (lights->InitTraversal(it); (light = lights->GetNextLight(it));)
  {
    if (light->GetSwitch() > 0)
    {
      if (total == 0)
      {
        defaultLighting = true;
      }
      ++total;
      positional += light->GetPositional() ? 1 : 0;
      if (model.NumberOfLights < MaxShadingLights)
      {
        ShadingLight& out = model.Lights[model.NumberOfLights++];
        const double intensity = light->GetIntensity();
        for (int k = 0; k < 3; ++k)
        {
          out.Ambient[k] = light->GetAmbientColor()[k] * intensity;
          out.Diffuse[k] = light->GetDiffuseColor()[k] * intensity;
          out.Specular[k] = light->GetSpecularColor()[k] * intensity;
        }
        LightDirection(light, camera, out.Direction);
      }
      else
      {
        ++omitted;
      }
    }
    if (defaultLighting &&
      (total > 1 || light->GetIntensity() != 1.0 || light->GetLightType() != VTK_LIGHT_TYPE_HEADLIGHT))
    {
      defaultLighting = false;
    }
  }
  model.DefaultLighting = defaultLighting;
  std::ostringstream text;
  if (positional > 0)
  {
    text << positional
         << " positional light(s) lit as directional lights from their position towards their "
            "focal point, without attenuation or cone";
  }
  if (omitted > 0)
  {
    text << (positional > 0 ? "; " : "") << omitted << " light(s) beyond the first "
         << MaxShadingLights << " left out";
  }
  warning = text.str();
  return model;
}

} // namespace pt
