/**
 * @file ptTransferFunction.h
 * @brief Piecewise-linear colour and extinction of a scalar, thread safe.
 *
 * The semantics of README.md, "Scene files": colour c(s) and opacity a(s)
 * piecewise linear between control points sorted by s, clamped outside
 * them. With scalar opacity unit distance d the extinction coefficient is
 *  - OpacityModel::Vtk:       tau(s) = -ln(1 - a(s)) / d   (a clamped below 1),
 *  - OpacityModel::LinearTau: tau(s) = a(s) / d.
 *
 * Built from a vtkVolumeProperty with FromVolumeProperty: control points are
 * taken as they are when the functions are plain piecewise-linear RGB (all
 * midpoints 0.5, sharpness 0); otherwise (HSV/Lab interpolation, midpoints,
 * sharpness) the functions are sampled at 4096 points and the samples become
 * the control points. Evaluation is a binary search, no lookup table.
 */
#ifndef ptTransferFunction_h
#define ptTransferFunction_h

#include "vtkPTRenderingModule.h" // For export macro

#include <array>
#include <string>
#include <vector>

class vtkVolumeProperty;

namespace pt
{

enum class OpacityModel
{
  Vtk,
  LinearTau
};

class VTKPTRENDERING_EXPORT TransferFunction
{
public:
  /// The largest opacity used under OpacityModel::Vtk (tau stays finite).
  static constexpr double MaximumOpacity = 1.0 - 1e-6;

  void SetColorPoints(const std::vector<double>& s, const std::vector<std::array<double, 3>>& rgb);
  void SetOpacityPoints(const std::vector<double>& s, const std::vector<double>& a);
  void SetUnitDistance(double d) { this->UnitDistance = d; }
  double GetUnitDistance() const { return this->UnitDistance; }
  void SetOpacityModel(OpacityModel m) { this->Model = m; }
  OpacityModel GetOpacityModel() const { return this->Model; }

  /**
   * Read component `component` of a volume property. Returns false and sets
   * `error` when the property has no usable opacity function.
   */
  bool FromVolumeProperty(vtkVolumeProperty* property, int component, std::string& error);

  void Color(double s, double rgb[3]) const;
  double Opacity(double s) const;
  double Extinction(double s) const;
  /**
   * The largest opacity over the scalar interval [s0, s1] (either order):
   * zero means a cell whose scalars all lie in it cannot change the image.
   */
  double MaximumOpacityOver(double s0, double s1) const;

  /// The highest opacity integrated: MaximumOpacity under OpacityModel::Vtk
  /// (an opacity of 1 is infinite extinction there), 1 under LinearTau.
  double GetUpperOpacity() const;
  /// Opacity(s) clamped to [0, GetUpperOpacity()]: what exact integration uses.
  double ClampedOpacity(double s) const;
  /**
   * Where a segment must be split for exact integration: the colour and
   * opacity control points, and the scalars where the linear opacity
   * crosses 0 or GetUpperOpacity() (the clamp's kinks); sorted, no repeats.
   * Between consecutive ones colour and clamped opacity are both linear.
   */
  std::vector<double> LinearPieceBreaks() const;

  const std::vector<double>& GetColorScalars() const { return this->ColorS; }
  const std::vector<std::array<double, 3>>& GetColorValues() const { return this->ColorValues; }
  const std::vector<double>& GetOpacityScalars() const { return this->OpacityS; }
  const std::vector<double>& GetOpacityValues() const { return this->OpacityValues; }

  /**
   * True when FromVolumeProperty sampled the colour (a colour space other
   * than RGB, as ParaView's default Diverging and Lab maps, or midpoints and
   * sharpness): SampleCount nodes then stand for a smooth curve.
   */
  bool IsColorSampled() const { return this->ColorSampled; }
  /// The number of nodes a sampled function gets.
  static constexpr int SampleCount = 4096;

  /**
   * A copy whose colour keeps only as many of these colour nodes as the
   * piecewise-linear colour needs to stay within `tolerance` (per channel)
   * of this one everywhere: the error is largest at a dropped node, where
   * it is checked. The end nodes are kept; opacity and everything else are
   * unchanged. Exact integration splits a segment at every colour node
   * (LinearPieceBreaks), so a sampled colour's 4096 nodes cost as many
   * pieces; a smooth map needs a few dozen within 1/1024.
   */
  TransferFunction WithColorWithin(double tolerance) const;

  /**
   * Component `component` of a volume property set to this function: an
   * RGB vtkColorTransferFunction and a vtkPiecewiseFunction, both clamped,
   * the unit distance, linear interpolation, no shading (the opacity model
   * is the mapper's, not the property's).
   */
  void ToVolumeProperty(vtkVolumeProperty* property, int component = 0) const;

private:
  std::vector<double> ColorS;
  std::vector<std::array<double, 3>> ColorValues;
  std::vector<double> OpacityS;
  std::vector<double> OpacityValues;
  double UnitDistance = 1.0;
  OpacityModel Model = OpacityModel::Vtk;
  bool ColorSampled = false;
};

} // namespace pt

#endif
