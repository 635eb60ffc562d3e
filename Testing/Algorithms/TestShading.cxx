// Shading (ptShading.h): VTK 9.2's GPU ray cast lighting model against
// values computed by hand, the tetrahedron's gradient, and how the
// renderer's lights become the model (MakeShading).
#include "ptShading.h"
#include "ptTestUtilities.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkNew.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <string>

namespace
{
void Factors(const pt::ShadingModel& m, double gx, double gy, double gz, double scale[3],
  double offset[3])
{
  const double g[3] = { gx, gy, gz };
  const double ray[3] = { 0.0, 0.0, -1.0 }; // looking down -z
  m.Factors(g, ray, scale, offset);
}

pt::ShadingModel Model(bool defaultLighting)
{
  pt::ShadingModel m;
  m.Enabled = true;
  m.DefaultLighting = defaultLighting;
  m.Ambient = 0.1;
  m.Diffuse = 0.7;
  m.Specular = 0.2;
  m.SpecularPower = 10.0;
  m.NumberOfLights = 1;
  return m;
}
}

int main()
{
  const double s3 = std::sqrt(3.0) / 2.0; // cos 30 degrees
  const double r2 = std::sqrt(0.5);
  double scale[3], offset[3];

  // Off: the colour unchanged.
  {
    pt::ShadingModel off;
    Factors(off, 1, 2, 3, scale, offset);
    PT_NEAR(scale[0], 1.0, 0.0);
    PT_NEAR(offset[2], 0.0, 0.0);
  }

  // --- Default lighting (one headlight of intensity 1): light and view along the ray.
  pt::ShadingModel d = Model(true);
  // The gradient points away from the viewer (scalar increasing into the
  // screen): the face towards the viewer is lit head on. n.l = 1, the
  // reflection is the view: c' = (ka + kd) c + ks.
  Factors(d, 0, 0, -2, scale, offset);
  PT_NEAR(scale[0], 0.8, 1e-15);
  PT_NEAR(offset[0], 0.2, 1e-15);
  // Tilted 30 degrees: n.l = cos 30, the reflection 60 degrees off the view:
  // c' = (0.1 + 0.7 cos 30) c + 0.2 * 0.5^10.
  Factors(d, 0.5, 0, -s3, scale, offset);
  PT_NEAR(scale[1], 0.1 + 0.7 * s3, 1e-14);
  PT_NEAR(offset[1], 0.2 / 1024.0, 1e-15);
  // Tilted 60 degrees: the reflection 120 degrees off the view, no specular.
  Factors(d, s3, 0, -0.5, scale, offset);
  PT_NEAR(scale[2], 0.1 + 0.7 * 0.5, 1e-14);
  PT_NEAR(offset[2], 0.0, 0.0);
  // Specular power 0: max(r.v, 0)^0 = 1 even where r.v <= 0.
  {
    pt::ShadingModel p0 = d;
    p0.SpecularPower = 0.0;
    Factors(p0, s3, 0, -0.5, scale, offset);
    PT_NEAR(offset[0], 0.2, 1e-15);
  }
  // The gradient towards the viewer: two-sided (default) lights it as the
  // front; one-sided leaves the ambient alone.
  Factors(d, 0, 0, 3, scale, offset);
  PT_NEAR(scale[0], 0.8, 1e-15);
  PT_NEAR(offset[0], 0.2, 1e-15);
  {
    pt::ShadingModel one = d;
    one.TwoSided = false;
    Factors(one, 0, 0, 3, scale, offset);
    PT_NEAR(scale[0], 0.1, 1e-15);
    PT_NEAR(offset[0], 0.0, 0.0);
  }
  // The headlight's colours scale diffuse and specular, not the ambient.
  {
    pt::ShadingModel red = d;
    red.Lights[0].Diffuse[1] = 0.5;
    red.Lights[0].Specular[2] = 0.25;
    Factors(red, 0, 0, -1, scale, offset);
    PT_NEAR(scale[0], 0.8, 1e-15);
    PT_NEAR(scale[1], 0.1 + 0.35, 1e-15);
    PT_NEAR(offset[2], 0.05, 1e-15);
  }
  // A zero gradient (constant scalar): no normal, ambient only.
  Factors(d, 0, 0, 0, scale, offset);
  PT_NEAR(scale[0], 0.1, 0.0);
  PT_NEAR(offset[0], 0.0, 0.0);
  // Not finite (a near-flat cell): the same, and never NaN.
  Factors(d, INFINITY, 0, 0, scale, offset);
  PT_NEAR(scale[0], 0.1, 0.0);
  Factors(d, NAN, 1, 0, scale, offset);
  PT_NEAR(scale[0], 0.1, 0.0);
  PT_NEAR(offset[0], 0.0, 0.0);
  // Huge but finite: normalized without overflow (30 degrees, scaled by 1e308).
  Factors(d, 0.5e308, 0, -s3 * 1e308, scale, offset);
  PT_NEAR(scale[0], 0.1 + 0.7 * s3, 1e-14);

  // --- General lighting: directional lights, ambient not times the colour.
  pt::ShadingModel g = Model(false);
  g.Lights[0].Direction[0] = 0.0;
  g.Lights[0].Direction[1] = 0.0;
  g.Lights[0].Direction[2] = -1.0; // travelling into the screen, as a headlight
  for (int k = 0; k < 3; ++k)
  {
    g.Lights[0].Diffuse[k] = g.Lights[0].Specular[k] = 0.5; // intensity 0.5
  }
  g.Lights[0].Ambient[0] = 0.2;
  g.Lights[0].Ambient[1] = 0.1;
  // Head on: diffuse 0.5, specular 0.5 (r.v = 1): c' = 0.35 c + (ka La + 0.1).
  Factors(g, 0, 0, -1, scale, offset);
  PT_NEAR(scale[0], 0.35, 1e-15);
  PT_NEAR(offset[0], 0.02 + 0.1, 1e-15);
  PT_NEAR(offset[1], 0.01 + 0.1, 1e-15);
  PT_NEAR(offset[2], 0.1, 1e-15);
  // Zero gradient: the ambient term alone, no colour.
  Factors(g, 0, 0, 0, scale, offset);
  PT_NEAR(scale[0], 0.0, 0.0);
  PT_NEAR(offset[0], 0.02, 1e-15);
  // Back-lit under two-sided lighting: n.l flipped before the reflection
  // vector 2 (n.l) N - L is formed, which then points away from the view:
  // diffuse but no specular (VTK's expression, kept).
  Factors(g, 0, 0, 1, scale, offset);
  PT_NEAR(scale[0], 0.35, 1e-15);
  PT_NEAR(offset[2], 0.0, 0.0);
  // Two white lights: along the view, and from +x; the normal halfway.
  {
    pt::ShadingModel two = Model(false);
    two.NumberOfLights = 2;
    two.Lights[1].Direction[0] = -1.0;
    two.Lights[1].Direction[1] = 0.0;
    two.Lights[1].Direction[2] = 0.0;
    // n = (-1, 0, -1)/sqrt 2: n.l = 1/sqrt 2 for both; the first reflects
    // to (-1, 0, 0), normal to the view (no specular), the second to the
    // view (r.v = 1).
    Factors(two, -1, 0, -1, scale, offset);
    PT_NEAR(scale[0], 0.7 * 2.0 * r2, 1e-14);
    PT_NEAR(offset[0], 0.2, 1e-14);
    // No light: nothing emitted.
    two.NumberOfLights = 0;
    Factors(two, -1, 0, -1, scale, offset);
    PT_NEAR(scale[0], 0.0, 0.0);
    PT_NEAR(offset[0], 0.0, 0.0);
  }

  // --- The gradient of a linear field: s = 1 + 2x + 3y - 4z.
  {
    const double p[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
    const double s[4] = { 1.0, 3.0, 4.0, -3.0 };
    double grad[3];
    PT_CHECK(pt::TetraScalarGradient(p, s, grad));
    PT_NEAR(grad[0], 2.0, 1e-15);
    PT_NEAR(grad[1], 3.0, 1e-15);
    PT_NEAR(grad[2], -4.0, 1e-15);
    // Any vertex order.
    const double q[4][3] = { { 0, 0, 1 }, { 0, 1, 0 }, { 1, 0, 0 }, { 0, 0, 0 } };
    const double t[4] = { -3.0, 4.0, 3.0, 1.0 };
    PT_CHECK(pt::TetraScalarGradient(q, t, grad));
    PT_NEAR(grad[2], -4.0, 1e-15);
    // Flat: false, zero.
    const double flat[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 } };
    PT_CHECK(!pt::TetraScalarGradient(flat, s, grad));
    PT_NEAR(grad[0], 0.0, 0.0);
  }

  // --- MakeShading: the property and the renderer's lights.
  {
    vtkNew<vtkVolumeProperty> property;
    vtkNew<vtkCamera> camera;
    camera->SetPosition(5, 0, 0);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 0, 1);
    std::string warning;
    PT_CHECK(!pt::MakeShading(property, nullptr, camera, true, warning).Enabled);
    property->ShadeOn();
    property->SetAmbient(0.3);
    property->SetDiffuse(0.6);
    property->SetSpecular(0.5);
    property->SetSpecularPower(20);
    pt::ShadingModel m = pt::MakeShading(property, nullptr, camera, false, warning);
    PT_CHECK(m.Enabled && m.DefaultLighting && !m.TwoSided && warning.empty());
    PT_NEAR(m.Ambient, 0.3, 1e-15);
    PT_NEAR(m.SpecularPower, 20.0, 0.0);

    vtkNew<vtkLightCollection> lights;
    vtkNew<vtkLight> head;
    head->SetLightTypeToHeadlight();
    lights->AddItem(head);
    m = pt::MakeShading(property, lights, camera, true, warning);
    PT_CHECK(m.DefaultLighting && m.NumberOfLights == 1);
    // Intensity other than 1: the general path, along the camera's view.
    head->SetIntensity(0.5);
    m = pt::MakeShading(property, lights, camera, true, warning);
    PT_CHECK(!m.DefaultLighting && m.NumberOfLights == 1);
    PT_NEAR(m.Lights[0].Direction[0], -1.0, 1e-15);
    PT_NEAR(m.Lights[0].Diffuse[1], 0.5, 1e-15);
    head->SetIntensity(1.0);
    // A switched-off scene light after the headlight still ends VTK's
    // default lighting (its test runs for every light).
    vtkNew<vtkLight> off;
    off->SwitchOff();
    lights->AddItem(off);
    m = pt::MakeShading(property, lights, camera, true, warning);
    PT_CHECK(!m.DefaultLighting && m.NumberOfLights == 1);
    // A camera light at (0, 0, 1) aiming at (0, 0, 0) in camera coordinates
    // shines along the view; a scene light from +y shines along -y.
    vtkNew<vtkLight> cameraLight;
    cameraLight->SetLightTypeToCameraLight();
    cameraLight->SetPosition(0, 0, 1);
    cameraLight->SetFocalPoint(0, 0, 0);
    vtkNew<vtkLight> scene;
    scene->SetLightTypeToSceneLight();
    scene->SetPosition(0, 3, 0);
    scene->SetFocalPoint(0, 0, 0);
    scene->SetAmbientColor(0.1, 0.2, 0.3);
    vtkNew<vtkLightCollection> kit;
    kit->AddItem(cameraLight);
    kit->AddItem(scene);
    m = pt::MakeShading(property, kit, camera, true, warning);
    PT_CHECK(!m.DefaultLighting && m.NumberOfLights == 2 && warning.empty());
    PT_NEAR(m.Lights[0].Direction[0], -1.0, 1e-12);
    PT_NEAR(m.Lights[1].Direction[1], -1.0, 1e-15);
    PT_NEAR(m.Lights[1].Ambient[2], 0.3, 1e-15);
    // Positional lights are lit as directional ones, and said so.
    scene->PositionalOn();
    m = pt::MakeShading(property, kit, camera, true, warning);
    PT_CHECK(m.NumberOfLights == 2 && warning.find("positional") != std::string::npos);
    // Beyond MaxShadingLights: the first ones, and said so.
    vtkNew<vtkLightCollection> many;
    vtkNew<vtkLight> each[pt::MaxShadingLights + 1];
    for (auto& l : each)
    {
      many->AddItem(l);
    }
    m = pt::MakeShading(property, many, camera, true, warning);
    PT_CHECK(m.NumberOfLights == pt::MaxShadingLights && warning.find("left out") != std::string::npos);
    // No light switched on: nothing emitted.
    vtkNew<vtkLightCollection> none;
    none->AddItem(off);
    m = pt::MakeShading(property, none, camera, true, warning);
    PT_CHECK(m.Enabled && !m.DefaultLighting && m.NumberOfLights == 0);
  }
  return pttest::Finish("TestShading");
}
