/**
 * @file ptIsosurfaces.h
 * @brief Embedded transparent isosurfaces (the paper's section 4, future
 *        work: "rendered separately or embedded in the volume ... with any
 *        degree of transparency"), GL-free.
 *
 * The isovalues are vtkVolumeProperty's own (GetIsoSurfaceValues(), the
 * vtkContourValues VTK's GPU ray cast mapper and ParaView's image Volume
 * representation use); what VTK lacks, an opacity and a colour for each,
 * is an IsosurfaceStyle the mapper and the reference renderer keep.
 *
 * What "an isosurface of value v, colour c and opacity a" means in the
 * composite (README, "Isosurfaces"): an infinitely thin surface. Along a
 * pixel's ray the scalar is piecewise linear (linear on each cell's
 * segment); wherever it crosses v, the surface is composited there, "over",
 * between the volume in front of it and the volume behind it:
 *   C += T a c,   T *= 1 - a,
 * with C the premultiplied colour and T the transmittance accumulated in
 * front of the crossing. A segment whose scalar goes from s0 (front) to s1
 * (back) crosses v when (s0 >= v) != (s1 >= v): where the scalar only
 * touches v, or stays at v, nothing is drawn, and a crossing at a shared
 * face is counted once (by the segment in which the scalar leaves the side
 * it was on). Crossings along a segment come in the order of the values
 * (increasing when s1 > s0), so the segment is split at them and its pieces
 * integrated exactly as before: the result is exact. Shading lights the
 * surface as the volume around it (the cell's gradient is the surface's
 * normal; the lit map C' = Scale C + Offset (1 - T) is linear, so it
 * applies to the segment's composite with its surfaces at once).
 *
 * Defaults, as VTK's GPU ray cast mapper's isosurface blend: the colour is
 * the transfer function's colour at v, the opacity its scalar opacity at v
 * (clamped to [0, 1]); IsosurfaceStyle overrides either, for all values
 * (DefaultOpacity) or one (by its index in the property's values).
 * A NaN isovalue is an error (MakeIsosurfaces says so; it draws nothing);
 * an infinite one, or one outside the scalar range, is never crossed: it
 * draws nothing, and is no error. Surfaces of opacity 0 are dropped.
 */
#ifndef ptIsosurfaces_h
#define ptIsosurfaces_h

#include "vtkPTRenderingModule.h" // For export macro

#include <array>
#include <cstddef>
#include <string>
#include <vector>

class vtkContourValues;

namespace pt
{
class TransferFunction;

/// One isosurface, ready to composite.
struct VTKPTRENDERING_EXPORT Isosurface
{
  double Value = 0.0;
  double Opacity = 1.0;                 ///< in (0, 1]
  std::array<double, 3> Color{ { 1.0, 1.0, 1.0 } };
};

/// The opacities and colours VTK's property lacks (see the file comment).
struct VTKPTRENDERING_EXPORT IsosurfaceStyle
{
  /// Every isosurface's opacity, in [0, 1]; negative (default -1): the
  /// transfer function's scalar opacity at its value.
  double DefaultOpacity = -1.0;
  /// Per index of the property's isovalues: opacity (negative: DefaultOpacity).
  std::vector<double> Opacity;
  /// Per index: colour (a negative red: the transfer function's colour).
  std::vector<std::array<double, 3>> Color;

  void SetOpacity(int index, double opacity);
  double GetOpacity(int index) const;
  void SetColor(int index, double r, double g, double b);
  /// The override, or (-1, -1, -1).
  std::array<double, 3> GetColor(int index) const;
  void Clear();
};

/**
 * The isosurfaces of `values` (may be nullptr: none) styled by `style`,
 * sorted by value (stably), those of opacity 0 dropped. A NaN value is
 * left out and `error` says which index it had (the others are kept);
 * returns false then.
 */
VTKPTRENDERING_EXPORT bool MakeIsosurfaces(vtkContourValues* values, const TransferFunction& tf,
  const IsosurfaceStyle& style, std::vector<Isosurface>& surfaces, std::string& error);

/// The same from plain values (index i of `values` styled as index i).
VTKPTRENDERING_EXPORT bool MakeIsosurfaces(const std::vector<double>& values,
  const TransferFunction& tf, const IsosurfaceStyle& style, std::vector<Isosurface>& surfaces,
  std::string& error);

/**
 * The surfaces a segment with scalar s0 at its front and s1 at its back
 * crosses ((s0 >= v) != (s1 >= v)): indices [first, last) of the sorted
 * `surfaces`, met in increasing order when s1 > s0, decreasing otherwise.
 * Two binary searches.
 *
 * `snap` (>= 0): an end within `snap` of an isovalue is taken as exactly
 * on it. Two cells sharing a face compute the scalar where a ray crosses
 * it each in its own rounding; when the isovalue is that scalar (an
 * isovalue equal to vertex values, as with integer data, or a surface
 * through the mesh's faces) the two could both count the crossing, or
 * neither; snapped, exactly one does.
 */
VTKPTRENDERING_EXPORT void IsosurfaceCrossings(const std::vector<Isosurface>& surfaces,
  double s0, double s1, std::size_t& first, std::size_t& last, double snap = 0.0);

} // namespace pt

#endif
