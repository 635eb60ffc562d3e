// vtkPTGridBarsSource, the paper's grid bars (section 4) as polygons.
// Asserts, on a box with unequal sides and the unit cube:
// - the count: 3 (N + 2)^2 bars of 6 quadrilaterals and 24 points each, for
//   N = 0 (the box's 12 edges), 1, 2, 5; GetNumberOfBars agrees;
// - every bar is a box of square cross section, side Width x diagonal,
//   centred on a grid line (the other two coordinates among the N + 2 evenly
//   spaced positions, faces included), reaching half a side past the box;
//   the set of grid lines is exactly the lattice's (each once);
// - every quadrilateral is planar, wound counter-clockwise seen from outside,
//   its point normals the face's outward unit normal;
// - point-in-bars: the box's edges and the planes' grid lines are covered,
//   the middle of a grid cell is not;
// - a flat box (zero extent in z): 2 (N + 2) bars, none along z;
// - bounds not finite or not ordered: one error, empty output; Width 0:
//   empty output, no error; PrintSelf.
#include "ptFilterTestUtilities.h"

#include "vtkPTGridBarsSource.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using pttest::Check;
using pttest::EventCounter;

namespace
{
struct Bar
{
  double Lo[3], Hi[3];
};

// The bars of the output: each run of 6 cells (24 points) as its box.
std::vector<Bar> Bars(vtkPolyData* out)
{
  std::vector<Bar> bars;
  const vtkIdType cells = out->GetNumberOfCells();
  for (vtkIdType first = 0; first + 6 <= cells; first += 6)
  {
    Bar bar;
    for (int k = 0; k < 3; ++k)
    {
      bar.Lo[k] = std::numeric_limits<double>::max();
      bar.Hi[k] = -std::numeric_limits<double>::max();
    }
    for (vtkIdType c = first; c < first + 6; ++c)
    {
      vtkNew<vtkIdList> ids;
      out->GetCellPoints(c, ids);
      for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
      {
        double p[3];
        out->GetPoint(ids->GetId(i), p);
        for (int k = 0; k < 3; ++k)
        {
          bar.Lo[k] = std::min(bar.Lo[k], p[k]);
          bar.Hi[k] = std::max(bar.Hi[k], p[k]);
        }
      }
    }
    bars.push_back(bar);
  }
  return bars;
}

bool Near(double a, double b, double tolerance)
{
  return std::abs(a - b) <= tolerance;
}

bool InsideAnyBar(const std::vector<Bar>& bars, double x, double y, double z)
{
  const double p[3] = { x, y, z };
  for (const Bar& bar : bars)
  {
    bool inside = true;
    for (int k = 0; k < 3 && inside; ++k)
    {
      inside = p[k] >= bar.Lo[k] && p[k] <= bar.Hi[k];
    }
    if (inside)
    {
      return true;
    }
  }
  return false;
}

// Every quadrilateral planar, counter-clockwise seen from outside its bar,
// its point normals the face's outward unit normal.
void CheckFaces(vtkPolyData* out, const std::vector<Bar>& bars, const std::string& what)
{
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  if (!Check(normals && normals->GetNumberOfComponents() == 3 &&
        normals->GetNumberOfTuples() == out->GetNumberOfPoints(),
        what + ": point normals, one per point"))
  {
    return;
  }
  int bad = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    vtkNew<vtkIdList> ids;
    out->GetCellPoints(c, ids);
    if (ids->GetNumberOfIds() != 4)
    {
      ++bad;
      continue;
    }
    double p[4][3], n[3];
    for (int i = 0; i < 4; ++i)
    {
      out->GetPoint(ids->GetId(i), p[i]);
    }
    normals->GetTuple(ids->GetId(0), n);
    const Bar& bar = bars[static_cast<std::size_t>(c / 6)];
    double centre[3], faceCentre[3], e1[3], e2[3], cross[3];
    for (int k = 0; k < 3; ++k)
    {
      centre[k] = 0.5 * (bar.Lo[k] + bar.Hi[k]);
      faceCentre[k] = 0.25 * (p[0][k] + p[1][k] + p[2][k] + p[3][k]);
      e1[k] = p[1][k] - p[0][k];
      e2[k] = p[2][k] - p[0][k];
    }
    cross[0] = e1[1] * e2[2] - e1[2] * e2[1];
    cross[1] = e1[2] * e2[0] - e1[0] * e2[2];
    cross[2] = e1[0] * e2[1] - e1[1] * e2[0];
    double outward = 0, winding = 0, length = 0, planar = 0;
    for (int k = 0; k < 3; ++k)
    {
      outward += n[k] * (faceCentre[k] - centre[k]);
      winding += n[k] * cross[k];
      length += n[k] * n[k];
      planar = std::max(planar, std::abs(n[k] * (p[3][k] - p[0][k])));
    }
    double same = 0;
    for (int i = 1; i < 4; ++i)
    {
      double ni[3];
      normals->GetTuple(ids->GetId(i), ni);
      same = std::max({ same, std::abs(ni[0] - n[0]), std::abs(ni[1] - n[1]),
        std::abs(ni[2] - n[2]) });
    }
    if (!(outward > 0 && winding > 0 && Near(length, 1.0, 1e-12) && planar < 1e-12 && same == 0))
    {
      ++bad;
    }
  }
  Check(bad == 0, what + ": every face planar, counter-clockwise from outside, outward unit "
                         "normals (" + std::to_string(bad) + " not)");
}

// The bars of `bounds` with N planes: counted, shaped, on the lattice's lines.
std::vector<Bar> CheckGrid(const double bounds[6], int planes, double width)
{
  const std::string what =
    "N = " + std::to_string(planes) + " on [" + std::to_string(bounds[1] - bounds[0]) + " x " +
    std::to_string(bounds[3] - bounds[2]) + " x " + std::to_string(bounds[5] - bounds[4]) + "]";
  vtkNew<vtkPTGridBarsSource> source;
  source->SetBounds(const_cast<double*>(bounds));
  source->SetNumberOfPlanes(planes);
  source->SetWidth(width);
  EventCounter errors(source, vtkCommand::ErrorEvent);
  source->Update();
  vtkPolyData* out = source->GetOutput();
  const vtkIdType expected = 3 * (planes + 2) * (planes + 2);
  std::printf("%s: %lld bars, %lld cells, %lld points\n", what.c_str(),
    static_cast<long long>(source->GetNumberOfBars()),
    static_cast<long long>(out->GetNumberOfCells()),
    static_cast<long long>(out->GetNumberOfPoints()));
  Check(errors.Count == 0, what + ": no error");
  Check(source->GetNumberOfBars() == expected, what + ": GetNumberOfBars is 3 (N + 2)^2");
  Check(out->GetNumberOfCells() == 6 * expected && out->GetNumberOfPolys() == 6 * expected,
    what + ": 6 quadrilaterals a bar");
  Check(out->GetNumberOfPoints() == 24 * expected, what + ": 24 points a bar");
  const std::vector<Bar> bars = Bars(out);
  CheckFaces(out, bars, what);

  double diagonal = 0;
  for (int a = 0; a < 3; ++a)
  {
    diagonal += (bounds[2 * a + 1] - bounds[2 * a]) * (bounds[2 * a + 1] - bounds[2 * a]);
  }
  const double side = width * std::sqrt(diagonal);
  const double tol = 1e-12 * std::sqrt(diagonal);
  // Each bar: along one axis the whole box plus half a side at each end,
  // across it a square of `side` centred on a lattice position.
  std::set<std::array<long, 3>> lines; // (axis, index on b, index on c)
  int badShape = 0, offGrid = 0;
  for (const Bar& bar : bars)
  {
    int axis = -1;
    for (int a = 0; a < 3; ++a)
    {
      if (bar.Hi[a] - bar.Lo[a] > side * 1.5)
      {
        axis = a;
      }
    }
    if (axis < 0)
    {
      ++badShape;
      continue;
    }
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    if (!Near(bar.Lo[axis], bounds[2 * axis] - side / 2, tol) ||
      !Near(bar.Hi[axis], bounds[2 * axis + 1] + side / 2, tol) ||
      !Near(bar.Hi[b] - bar.Lo[b], side, tol) || !Near(bar.Hi[c] - bar.Lo[c], side, tol))
    {
      ++badShape;
    }
    long index[2] = { -1, -1 };
    const int across[2] = { b, c };
    for (int j = 0; j < 2; ++j)
    {
      const int k = across[j];
      const double centre = 0.5 * (bar.Lo[k] + bar.Hi[k]);
      for (int i = 0; i <= planes + 1; ++i)
      {
        const double position =
          bounds[2 * k] + (bounds[2 * k + 1] - bounds[2 * k]) * i / (planes + 1);
        if (Near(centre, position, tol))
        {
          index[j] = i;
        }
      }
    }
    if (index[0] < 0 || index[1] < 0)
    {
      ++offGrid;
      continue;
    }
    lines.insert({ axis, index[0], index[1] });
  }
  Check(badShape == 0, what + ": every bar a box of square section Width x diagonal reaching "
                              "half a side past the box (" + std::to_string(badShape) + " not)");
  Check(offGrid == 0, what + ": every bar centred on a grid line");
  Check(static_cast<vtkIdType>(lines.size()) == expected,
    what + ": every grid line of the lattice has its bar, once");
  return bars;
}
} // namespace

int main()
{
  // A box with unequal sides, off the origin.
  const double box[6] = { -1.0, 3.0, 2.0, 3.0, -0.5, 0.25 };
  for (int planes : { 0, 1, 2, 5 })
  {
    CheckGrid(box, planes, 0.01);
  }

  // The unit cube with the defaults (N = 2, Width 0.005): which points the bars cover.
  const double cube[6] = { 0, 1, 0, 1, 0, 1 };
  vtkNew<vtkPTGridBarsSource> defaults;
  Check(defaults->GetNumberOfPlanes() == 2 && defaults->GetWidth() == 0.005,
    "defaults: 2 planes, width 0.005 of the diagonal");
  const std::vector<Bar> bars = CheckGrid(cube, 2, 0.005);
  const double third = 1.0 / 3.0;
  Check(InsideAnyBar(bars, 0.5, 0, 0) && InsideAnyBar(bars, 1, 0.7, 1) &&
      InsideAnyBar(bars, 0, 0, 0.2),
    "the box's edges are covered");
  Check(InsideAnyBar(bars, 0.5, third, 2 * third) && InsideAnyBar(bars, third, 0.1, 0) &&
      InsideAnyBar(bars, 2 * third, third, 0.9),
    "the planes' grid lines are covered");
  Check(!InsideAnyBar(bars, 0.5, 0.5, 0.5) && !InsideAnyBar(bars, 0.5, 0.5, 0) &&
      !InsideAnyBar(bars, 0.2, 0.5, third),
    "the middles of the grid's cells are not");

  // A flat box: the rectangle's grid, no bars along z.
  {
    vtkNew<vtkPTGridBarsSource> flat;
    flat->SetBounds(0, 2, 0, 1, 0.5, 0.5);
    flat->SetNumberOfPlanes(3);
    flat->Update();
    const std::vector<Bar> flatBars = Bars(flat->GetOutput());
    Check(flat->GetNumberOfBars() == 10 && flatBars.size() == 10,
      "a flat box with 3 planes: 2 (3 + 2) bars");
    bool noneAlongZ = true;
    for (const Bar& bar : flatBars)
    {
      noneAlongZ = noneAlongZ && bar.Hi[2] - bar.Lo[2] < 0.02;
    }
    Check(noneAlongZ, "a flat box: no bar along its zero extent");
  }

  // Bad input.
  {
    vtkNew<vtkPTGridBarsSource> bad;
    EventCounter errors(bad, vtkCommand::ErrorEvent);
    bad->SetBounds(1, 0, 0, 1, 0, 1);
    bad->Update();
    Check(errors.Count == 1 && bad->GetOutput()->GetNumberOfCells() == 0 &&
        bad->GetNumberOfBars() == 0,
      "xmin > xmax: one error, no bars");
    errors.Reset();
    bad->SetBounds(0, std::numeric_limits<double>::quiet_NaN(), 0, 1, 0, 1);
    bad->Update();
    Check(errors.Count == 1 && bad->GetOutput()->GetNumberOfCells() == 0,
      "a NaN bound: one error, no bars");
    Check(errors.LastMessage.find("finite and ordered") != std::string::npos,
      "the error says what is wrong");
    errors.Reset();
    bad->SetBounds(0, 1, 0, 1, 0, 1);
    bad->SetWidth(0);
    bad->Update();
    Check(errors.Count == 0 && bad->GetOutput()->GetNumberOfCells() == 0 &&
        bad->GetNumberOfBars() == 0,
      "width 0: no bars, no error");
    bad->SetNumberOfPlanes(1000);
    Check(bad->GetNumberOfPlanes() == 100, "NumberOfPlanes clamped to 100");
  }

  std::ostringstream printed;
  defaults->Print(printed);
  Check(printed.str().find("NumberOfPlanes: 2") != std::string::npos &&
      printed.str().find("Width: 0.005") != std::string::npos,
    "PrintSelf");
  return pttest::ExitCode();
}
