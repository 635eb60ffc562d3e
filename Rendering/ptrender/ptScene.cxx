#include "ptScene.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPTReferenceRenderer.h"
#include "vtkPTVolumeMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

// clang-format off
#include "vtk_nlohmannjson.h"
#include VTK_NLOHMANN_JSON(json.hpp)
// clang-format on

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace ptrender
{
namespace
{
using json = nlohmann::json;
using ordered_json = nlohmann::ordered_json;

[[noreturn]] void Fail(const std::string& file, const std::string& what)
{
  throw Error(2, file + ": " + what);
}

json Parse(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    Fail(path, std::string("cannot open (") + std::strerror(errno) + ")");
  }
  std::stringstream text;
  text << in.rdbuf();
  try
  {
    json doc = json::parse(text.str());
    if (!doc.is_object())
    {
      Fail(path, "must be a JSON object { ... }");
    }
    return doc;
  }
  // parse_error, and out_of_range for a number beyond double's range
  // ("number overflow parsing '1e600'"): both are malformed input.
  catch (const json::exception& e)
  {
    // "[json.exception.parse_error.101] parse error at line 1, column 2: ..."
    std::string msg = e.what();
    const auto bracket = msg.find("] ");
    if (msg.rfind("[json.exception", 0) == 0 && bracket != std::string::npos)
    {
      msg = msg.substr(bracket + 2);
    }
    Fail(path, "invalid JSON: " + msg);
  }
}

bool IsFiniteNumber(const json& v)
{
  return v.is_number() && std::isfinite(v.get<double>());
}

/// A list of exactly n finite numbers.
bool IsNumberList(const json& v, size_t n)
{
  if (!v.is_array() || v.size() != n)
  {
    return false;
  }
  for (const auto& x : v)
  {
    if (!IsFiniteNumber(x))
    {
      return false;
    }
  }
  return true;
}

const json& Require(const json& doc, const std::string& path, const char* key, const char* shape)
{
  auto it = doc.find(key);
  if (it == doc.end())
  {
    Fail(path, std::string("missing \"") + key + "\" (" + shape + ")");
  }
  return *it;
}

std::array<double, 3> Vector3(const json& doc, const std::string& path, const char* key)
{
  const json& v = Require(doc, path, key, "a list of 3 numbers [x, y, z]");
  if (!IsNumberList(v, 3))
  {
    Fail(path, std::string(key) + " must be a list of 3 numbers [x, y, z]");
  }
  return { { v[0].get<double>(), v[1].get<double>(), v[2].get<double>() } };
}

double Number(const json& doc, const std::string& path, const char* key)
{
  const json& v = Require(doc, path, key, "a number");
  if (!IsFiniteNumber(v))
  {
    Fail(path, std::string(key) + " must be a number");
  }
  return v.get<double>();
}

/// Control points [[s, v1, ...], ...]: n numbers each, at least one, sorted by s, values in [0, 1].
template <size_t N>
std::vector<std::array<double, N>> ControlPoints(
  const json& doc, const std::string& path, const char* key, const char* shape)
{
  const std::string must = std::string(key) + " must be a list of " + shape;
  const json& list = Require(doc, path, key, shape);
  if (!list.is_array() || list.empty())
  {
    Fail(path, must);
  }
  std::vector<std::array<double, N>> points;
  for (const auto& p : list)
  {
    if (!IsNumberList(p, N))
    {
      Fail(path, must);
    }
    std::array<double, N> point;
    for (size_t i = 0; i < N; ++i)
    {
      point[i] = p[i].get<double>();
    }
    for (size_t i = 1; i < N; ++i)
    {
      if (point[i] < 0 || point[i] > 1)
      {
        std::ostringstream msg;
        msg << key << ": values must be in [0, 1] (point at s = " << point[0] << ")";
        Fail(path, msg.str());
      }
    }
    if (!points.empty() && point[0] < points.back()[0])
    {
      Fail(path, std::string(key) + " must be sorted by s");
    }
    points.push_back(point);
  }
  return points;
}

bool IsParallel(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  double cross[3];
  vtkMath::Cross(a.data(), b.data(), cross);
  return vtkMath::Norm(cross) <= 1e-12 * vtkMath::Norm(a.data()) * vtkMath::Norm(b.data());
}
} // namespace

namespace
{
template <typename Target>
void ApplyIsosurfacesTo(const TransferFunctionFile& tf, vtkVolumeProperty* property, Target* target)
{
  vtkContourValues* values = property->GetIsoSurfaceValues();
  values->SetNumberOfContours(static_cast<int>(tf.Isosurfaces.size()));
  target->RemoveAllIsosurfaceStyles();
  for (std::size_t i = 0; i < tf.Isosurfaces.size(); ++i)
  {
    const IsosurfaceEntry& e = tf.Isosurfaces[i];
    const int index = static_cast<int>(i);
    values->SetValue(index, e.Value);
    target->SetIsosurfaceOpacity(index, e.Opacity);
    target->SetIsosurfaceColor(index, e.Color[0], e.Color[1], e.Color[2]);
  }
  target->SetEmbeddedIsosurfaces(tf.Isosurfaces.empty() ? 0 : 1);
}
} // namespace

void ApplyIsosurfaces(
  const TransferFunctionFile& tf, vtkVolumeProperty* property, vtkPTVolumeMapper* mapper)
{
  ApplyIsosurfacesTo(tf, property, mapper);
}

void ApplyIsosurfaces(
  const TransferFunctionFile& tf, vtkVolumeProperty* property, vtkPTReferenceRenderer* reference)
{
  ApplyIsosurfacesTo(tf, property, reference);
}

int OpacityModelFromName(const std::string& name)
{
  if (name == "vtk")
  {
    return vtkPTVolumeMapper::OPACITY_MODEL_VTK;
  }
  if (name == "linear-tau")
  {
    return vtkPTVolumeMapper::OPACITY_MODEL_LINEAR_TAU;
  }
  return -1;
}

void SetOpacityModel(TransferFunctionFile& tf, const std::string& name)
{
  tf.Function.SetOpacityModel(OpacityModelFromName(name) == vtkPTVolumeMapper::OPACITY_MODEL_LINEAR_TAU
      ? pt::OpacityModel::LinearTau
      : pt::OpacityModel::Vtk);
  tf.HasOpacityModel = true;
}

namespace
{
/// The control points as tf.json lists them, [s, r, g, b] and [s, a].
void SetControlPoints(pt::TransferFunction& f, const std::vector<std::array<double, 4>>& colors,
  const std::vector<std::array<double, 2>>& opacities)
{
  std::vector<double> cs, os, a;
  std::vector<std::array<double, 3>> rgb;
  for (const auto& c : colors)
  {
    cs.push_back(c[0]);
    rgb.push_back({ { c[1], c[2], c[3] } });
  }
  for (const auto& o : opacities)
  {
    os.push_back(o[0]);
    a.push_back(o[1]);
  }
  f.SetColorPoints(cs, rgb);
  f.SetOpacityPoints(os, a);
}
} // namespace

TransferFunctionFile ReadTransferFunction(const std::string& path)
{
  const json doc = Parse(path);
  TransferFunctionFile tf;
  SetControlPoints(tf.Function, ControlPoints<4>(doc, path, "color", "[s, r, g, b]"),
    ControlPoints<2>(doc, path, "opacity", "[s, a]"));
  const double unitDistance = Number(doc, path, "unit_distance");
  if (!(unitDistance > 0))
  {
    Fail(path, "unit_distance must be > 0");
  }
  tf.Function.SetUnitDistance(unitDistance);
  const json& bg = Require(doc, path, "background", "[r, g, b]");
  if (!IsNumberList(bg, 3))
  {
    Fail(path, "background must be a list of 3 numbers [r, g, b]");
  }
  for (int i = 0; i < 3; ++i)
  {
    tf.Background[i] = bg[i].get<double>();
    if (tf.Background[i] < 0 || tf.Background[i] > 1)
    {
      Fail(path, "background: values must be in [0, 1]");
    }
  }
  auto iso = doc.find("isosurfaces");
  if (iso != doc.end())
  {
    const std::string must =
      "isosurfaces must be a list of [v, a] or [v, a, r, g, b] (a, r, g, b in [0, 1])";
    if (!iso->is_array())
    {
      Fail(path, must);
    }
    for (const json& e : *iso)
    {
      if (!(IsNumberList(e, 2) || IsNumberList(e, 5)))
      {
        Fail(path, must);
      }
      IsosurfaceEntry entry;
      entry.Value = e[0].get<double>();
      entry.Opacity = e[1].get<double>();
      bool ok = entry.Opacity >= 0.0 && entry.Opacity <= 1.0;
      for (std::size_t k = 2; k < e.size(); ++k)
      {
        entry.Color[k - 2] = e[k].get<double>();
        ok = ok && entry.Color[k - 2] >= 0.0 && entry.Color[k - 2] <= 1.0;
      }
      if (!ok)
      {
        Fail(path, must);
      }
      tf.Isosurfaces.push_back(entry);
    }
  }
  auto model = doc.find("opacity_model");
  if (model != doc.end())
  {
    if (!model->is_string() || OpacityModelFromName(model->get<std::string>()) < 0)
    {
      Fail(path, "opacity_model must be \"vtk\" or \"linear-tau\"");
    }
    SetOpacityModel(tf, model->get<std::string>());
  }
  return tf;
}

Camera ReadCamera(const std::string& path)
{
  const json doc = Parse(path);
  Camera cam;
  cam.HasClippingRange = false; // unless the file gives one
  cam.Position = Vector3(doc, path, "position");
  cam.FocalPoint = Vector3(doc, path, "focal_point");
  cam.ViewUp = Vector3(doc, path, "view_up");
  auto parallel = doc.find("parallel_projection");
  if (parallel != doc.end())
  {
    if (!parallel->is_boolean())
    {
      Fail(path, "parallel_projection must be true or false");
    }
    cam.ParallelProjection = parallel->get<bool>();
  }
  // The key that matters for the projection is required, the other optional.
  if (!cam.ParallelProjection || doc.contains("view_angle"))
  {
    cam.ViewAngle = Number(doc, path, "view_angle");
    if (!(cam.ViewAngle > 0 && cam.ViewAngle < 180))
    {
      Fail(path, "view_angle must be in (0, 180) degrees");
    }
  }
  if (cam.ParallelProjection || doc.contains("parallel_scale"))
  {
    cam.ParallelScale = Number(doc, path, "parallel_scale");
    if (!(cam.ParallelScale > 0))
    {
      Fail(path, "parallel_scale must be > 0");
    }
  }
  std::array<double, 3> direction;
  for (int i = 0; i < 3; ++i)
  {
    direction[i] = cam.FocalPoint[i] - cam.Position[i];
  }
  if (vtkMath::Norm(direction.data()) == 0)
  {
    Fail(path, "position and focal_point must differ");
  }
  if (vtkMath::Norm(cam.ViewUp.data()) == 0 || IsParallel(direction, cam.ViewUp))
  {
    Fail(path, "view_up must be non-zero and not parallel to the view direction");
  }
  auto clip = doc.find("clipping_range");
  if (clip != doc.end())
  {
    if (!IsNumberList(*clip, 2))
    {
      Fail(path, "clipping_range must be a list of 2 numbers [near, far]");
    }
    cam.HasClippingRange = true;
    cam.ClippingRange = { { (*clip)[0].get<double>(), (*clip)[1].get<double>() } };
    if (!(cam.ClippingRange[0] < cam.ClippingRange[1]) ||
      (!cam.ParallelProjection && !(cam.ClippingRange[0] > 0)))
    {
      Fail(path,
        cam.ParallelProjection ? "clipping_range must have near < far"
                               : "clipping_range must have 0 < near < far");
    }
  }
  return cam;
}

TransferFunctionFile DefaultTransferFunction(double lo, double hi, double unitDistance)
{
  if (!(hi > lo))
  {
    hi = lo + 1;
  }
  const double r = hi - lo;
  TransferFunctionFile tf;
  SetControlPoints(tf.Function,
    { { { lo, 0.05, 0.08, 0.35 } }, { { lo + 0.5 * r, 1.0, 0.5, 0.05 } }, { { hi, 1.0, 1.0, 1.0 } } },
    { { { lo, 0.0 } }, { { lo + 0.05 * r, 0.0 } }, { { hi, 0.6 } } });
  tf.Function.SetUnitDistance(unitDistance > 0 ? unitDistance : 1.0);
  tf.Background = { { 0.0, 0.0, 0.0 } };
  return tf;
}

TransferFunctionFile TransferFunctionFromProperty(
  vtkVolumeProperty* property, const double background[3])
{
  std::vector<std::array<double, 4>> colors;
  vtkColorTransferFunction* color = property->GetRGBTransferFunction(0);
  for (int i = 0; i < color->GetSize(); ++i)
  {
    double node[6]; // x, r, g, b, midpoint, sharpness
    color->GetNodeValue(i, node);
    colors.push_back({ { node[0], node[1], node[2], node[3] } });
  }
  std::vector<std::array<double, 2>> opacities;
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  for (int i = 0; i < opacity->GetSize(); ++i)
  {
    double node[4]; // x, y, midpoint, sharpness
    opacity->GetNodeValue(i, node);
    opacities.push_back({ { node[0], node[1] } });
  }
  TransferFunctionFile tf;
  SetControlPoints(tf.Function, colors, opacities);
  tf.Function.SetUnitDistance(property->GetScalarOpacityUnitDistance(0));
  tf.Background = { { background[0], background[1], background[2] } };
  return tf;
}

namespace
{
/// One key per line, each value on one line: control points stay readable.
std::string DumpKeyPerLine(const ordered_json& doc)
{
  std::string text = "{";
  const char* separator = "\n";
  for (const auto& item : doc.items())
  {
    text += separator;
    text += "  " + json(item.key()).dump() + ": " + item.value().dump();
    separator = ",\n";
  }
  return text + "\n}\n";
}
} // namespace

std::string ToJSON(const TransferFunctionFile& tf)
{
  ordered_json doc;
  const pt::TransferFunction& f = tf.Function;
  std::vector<std::array<double, 4>> colors;
  for (std::size_t i = 0; i < f.GetColorScalars().size(); ++i)
  {
    const auto& rgb = f.GetColorValues()[i];
    colors.push_back({ { f.GetColorScalars()[i], rgb[0], rgb[1], rgb[2] } });
  }
  std::vector<std::array<double, 2>> opacities;
  for (std::size_t i = 0; i < f.GetOpacityScalars().size(); ++i)
  {
    opacities.push_back({ { f.GetOpacityScalars()[i], f.GetOpacityValues()[i] } });
  }
  doc["color"] = colors;
  doc["opacity"] = opacities;
  doc["unit_distance"] = f.GetUnitDistance();
  doc["background"] = tf.Background;
  if (tf.HasOpacityModel)
  {
    doc["opacity_model"] =
      f.GetOpacityModel() == pt::OpacityModel::LinearTau ? "linear-tau" : "vtk";
  }
  if (!tf.Isosurfaces.empty())
  {
    // [v, a] or [v, a, r, g, b]; a default opacity (--isosurface V) is
    // written as the transfer function's at v, which it is.
    std::vector<std::vector<double>> iso;
    for (const IsosurfaceEntry& e : tf.Isosurfaces)
    {
      std::vector<double> entry{ e.Value,
        e.Opacity >= 0.0 ? e.Opacity : std::min(std::max(f.Opacity(e.Value), 0.0), 1.0) };
      if (e.Color[0] >= 0.0)
      {
        entry.insert(entry.end(), e.Color.begin(), e.Color.end());
      }
      iso.push_back(entry);
    }
    doc["isosurfaces"] = iso;
  }
  return DumpKeyPerLine(doc);
}

std::string ToJSON(const Camera& camera)
{
  ordered_json doc;
  doc["position"] = camera.Position;
  doc["focal_point"] = camera.FocalPoint;
  doc["view_up"] = camera.ViewUp;
  doc["view_angle"] = camera.ViewAngle;
  doc["parallel_projection"] = camera.ParallelProjection;
  doc["parallel_scale"] = camera.ParallelScale;
  if (camera.HasClippingRange)
  {
    doc["clipping_range"] = camera.ClippingRange;
  }
  return DumpKeyPerLine(doc);
}

void WriteTextFile(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary);
  if (!out || !(out << text) || !(out.flush()))
  {
    throw Error(2, path + ": cannot write (" + std::strerror(errno) + ")");
  }
}

} // namespace ptrender
