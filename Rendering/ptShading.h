/**
 * @file ptShading.h
 * @brief Shading (vtkVolumeProperty::GetShade): the emission lit with the
 * renderer's lights from each tetrahedron's constant scalar gradient, with
 * the lighting model of VTK 9.2's GPU ray cast mapper for image data
 * (vtkVolumeShaderComposer.h, ComputeLightingDeclaration), copied term by
 * term. Plain C++, shared by the reference (ptReferenceRenderer) and the
 * classic method (ptClassicPass), and mirrored line by line in
 * glsl/ptShadingFS.glsl for the exact method. The gradient is the cell's
 * own, or with SmoothedGradient the interpolated per-point one at each
 * segment's midpoint (ptPointGradients.h): constant on the segment too.
 *
 * Why it is exact here: a linear tetrahedron's scalar gradient is constant,
 * and for a directional light the light, the view and the normal are
 * constant along a pixel's segment through the cell; so the lit emission is
 * an affine map of the transfer function's colour, c' = Scale c + Offset,
 * constant on the segment. The emission integral is linear in c, and
 * integral T tau dt over the segment is 1 - T(segment): the lit segment is
 *   C' = Scale C + Offset (1 - T),
 * with C, T the unlit segment's premultiplied colour and transmittance.
 * Opacity is not changed (VTK's computeLighting keeps color.a).
 *
 * VTK's model (VTK 9.2), which this copies:
 *  - The normal is the scalar gradient normalized; it points towards
 *    increasing scalar ("inside the volume"), and every dot product below
 *    is taken so that the lit side faces decreasing scalar. A zero gradient
 *    gives a zero normal: no diffuse and no specular term (VTK's default
 *    path sets it to 0; its general path normalizes a zero vector, NaN,
 *    whose comparisons fail the same way). A gradient that is not finite
 *    (a near-flat cell) is taken as zero, so that no NaN reaches the image.
 *  - Default lighting: exactly one light switched on, a headlight of
 *    intensity 1 (VTK checks every light of the collection after the first
 *    switched-on one, as copied in MakeShading). The light sits at the
 *    camera and the view is the camera's: both are taken along the pixel's
 *    own ray (for perspective this is VTK's, which takes them from the
 *    ray's entry point to the camera position; for parallel projection VTK
 *    aims them at the camera position, which moves along a ray, and here
 *    they are the direction of projection: the camera at infinity).
 *      c' = ka c + [n.l > 0] (kd (n.l) Ld c + ks max(r.v, 0)^p Ls)
 *    (two-sided: n.l taken as |n.l|; r the reflection of the light about
 *    the normal). The light's ambient colour is not used.
 *  - General lighting (any other set of lights: ParaView's light kit, scene
 *    lights, two lights, a headlight of intensity other than 1): every
 *    switched-on light as a directional light along (focal point -
 *    position), colours times intensity:
 *      c' = ka sum La + kd (sum [n.l > 0] (n.l) Ld) c
 *           + ks sum [n.l > 0][r.v > 0] (r.v)^p Ls
 *    where two-sided lighting flips n.l before the reflection vector
 *    r = normalize(2 (n.l) N - L) is formed (VTK's exact expression, which
 *    for a back-lit face is not the mirror reflection), and the view is
 *    the pixel's ray. The ambient term is not multiplied by the colour.
 *  - No light switched on: no emission at all (VTK's shader then leaves
 *    the colour black).
 *  - Positional lights (point and spot lights): VTK attenuates them with
 *    distance and cone, which changes along a segment and so is not exact
 *    here; they are lit as directional lights along (focal point -
 *    position), without attenuation or cone (MakeShading says so in its
 *    warning).
 *  - x^p for x = 0 is 0, and 1 when p = 0 (std::pow's; GLSL's pow is
 *    undefined there, the shader spells it out).
 * The specular term is added, not multiplied by the colour; the result is
 * not clamped (VTK's is not either, before compositing).
 */
#ifndef ptShading_h
#define ptShading_h

#include "vtkPTRenderingModule.h" // For export macro

#include <string>

class vtkCamera;
class vtkLightCollection;
class vtkVolumeProperty;

namespace pt
{

/// The lights the shader holds at most; MakeShading keeps the first ones.
constexpr int MaxShadingLights = 8;

/// One light, in world coordinates, colours multiplied by its intensity.
struct VTKPTRENDERING_EXPORT ShadingLight
{
  double Direction[3] = { 0.0, 0.0, -1.0 }; ///< where the light travels: unit, focal point - position
  double Ambient[3] = { 0.0, 0.0, 0.0 };
  double Diffuse[3] = { 1.0, 1.0, 1.0 };
  double Specular[3] = { 1.0, 1.0, 1.0 };
};

/// What lights the emission (see the file comment); off by default.
struct VTKPTRENDERING_EXPORT ShadingModel
{
  bool Enabled = false;
  /// VTK's default lighting: one headlight, along each pixel's ray (Lights[0]'s colours).
  bool DefaultLighting = false;
  bool TwoSided = true; ///< vtkRenderer::GetTwoSidedLighting
  // vtkVolumeProperty's (component 0), VTK's defaults.
  double Ambient = 0.0;
  double Diffuse = 0.7;
  double Specular = 0.2;
  double SpecularPower = 10.0;
  int NumberOfLights = 0;
  ShadingLight Lights[MaxShadingLights];
  /// Which gradient lights a cell: false (default) its constant one; true
  /// the smoothed per-point gradient interpolated at each segment's
  /// midpoint (ptPointGradients.h). Factors is the same either way.
  bool SmoothedGradient = false;

  /**
   * The lit emission of a cell with scalar gradient `gradient` seen along
   * the unit pixel ray `ray` (from the eye into the scene): c' = scale c +
   * offset, per channel. Disabled: scale 1, offset 0.
   */
  void Factors(const double gradient[3], const double ray[3], double scale[3],
    double offset[3]) const;
};

/**
 * The scalar gradient of the linear field on tetrahedron p with vertex
 * scalars s, in double. Returns false, and a zero gradient, for a flat
 * tetrahedron (zero volume) or a non-finite result.
 */
VTKPTRENDERING_EXPORT bool TetraScalarGradient(
  const double p[4][3], const double s[4], double gradient[3]);

/**
 * The model of a frame: the property's Shade, Ambient, Diffuse, Specular
 * and SpecularPower (component 0), and the lights in world coordinates.
 * `lights` nullptr stands for the headlight a vtkRenderer creates when it
 * has none (AutomaticLightCreation); a collection is taken as it is (no
 * switched-on light: no emission). Headlights follow `camera` (position and
 * focal point), camera lights go through its camera light transform, scene
 * lights are taken as they are (their own TransformMatrix applied), as
 * vtkRenderer places them before drawing. The lights are filled in even
 * when the property's Shade is off (Enabled false), so that a caller may
 * switch shading on with coefficients of its own. `warning` is set (else cleared)
 * for what is lit differently from VTK: positional lights, lights beyond
 * MaxShadingLights (left out).
 */
VTKPTRENDERING_EXPORT ShadingModel MakeShading(vtkVolumeProperty* property,
  vtkLightCollection* lights, vtkCamera* camera, bool twoSided, std::string& warning);

} // namespace pt

#endif
