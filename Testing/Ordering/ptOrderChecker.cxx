#include "ptOrderChecker.h"

#include "ptFaceAdjacency.h" // TetFaceNormal, TetFaceVertices

#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>

namespace pt
{

//------------------------------------------------------------------------------
// Order checker
//------------------------------------------------------------------------------

bool IsPermutation(const vtkIdType* order, vtkIdType size, vtkIdType numCells)
{
  if (size != numCells || (size > 0 && !order))
  {
    return false;
  }
  std::vector<unsigned char> seen(static_cast<std::size_t>(numCells), 0);
  for (vtkIdType i = 0; i < size; ++i)
  {
    const vtkIdType c = order[i];
    if (c < 0 || c >= numCells || seen[c])
    {
      return false;
    }
    seen[c] = 1;
  }
  return true;
}

bool IntersectRayTetrahedron(const double origin[3], const double dir[3],
  const double* const p[4], double tmin, double tmax, double t[2])
{
  for (int k = 0; k < 4; ++k)
  {
    double n[3];
    TetFaceNormal(p, k, n);
    const double* a = p[TetFaceVertices[k][0]];
    const double* opposite = p[k];
    double side = n[0] * (opposite[0] - a[0]) + n[1] * (opposite[1] - a[1]) +
      n[2] * (opposite[2] - a[2]);
    if (side == 0.0)
    {
      return false; // flat
    }
    if (side < 0)
    {
      n[0] = -n[0];
      n[1] = -n[1];
      n[2] = -n[2];
    }
    // Inside: n . (origin + t dir - a) >= 0.
    const double base = n[0] * (origin[0] - a[0]) + n[1] * (origin[1] - a[1]) +
      n[2] * (origin[2] - a[2]);
    const double rate = n[0] * dir[0] + n[1] * dir[1] + n[2] * dir[2];
    if (rate == 0.0)
    {
      if (base < 0)
      {
        return false;
      }
      continue;
    }
    const double tk = -base / rate;
    if (rate > 0)
    {
      tmin = std::max(tmin, tk);
    }
    else
    {
      tmax = std::min(tmax, tk);
    }
    if (tmin > tmax)
    {
      return false;
    }
  }
  t[0] = tmin;
  t[1] = tmax;
  return true;
}

namespace
{
constexpr double Pi = 3.14159265358979323846;

struct Vec
{
  double x, y, z;
};
inline Vec Sub(const double* a, const double* b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
inline double Dot(const Vec& a, const Vec& b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec Cross(const Vec& a, const Vec& b)
{
  return { a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x };
}
inline Vec Normalized(const Vec& a)
{
  const double l = std::sqrt(Dot(a, a));
  return l > 0 ? Vec{ a.x / l, a.y / l, a.z / l } : Vec{ 0, 0, 0 };
}

/// An orthonormal pair U, V perpendicular to the unit vector W.
void Basis(const Vec& w, Vec& u, Vec& v)
{
  const Vec helper = std::fabs(w.x) < 0.6 ? Vec{ 1, 0, 0 } : Vec{ 0, 1, 0 };
  u = Normalized(Cross(helper, w));
  v = Cross(w, u);
}

struct Rng
{
  std::uint64_t State;
  std::uint64_t Next()
  {
    std::uint64_t z = (this->State += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double Uniform() { return static_cast<double>(this->Next() >> 11) * 0x1.0p-53; }
};

struct P2
{
  double u, v;
};
inline double Cross2(const P2& o, const P2& a, const P2& b)
{
  return (a.u - o.u) * (b.v - o.v) - (a.v - o.v) * (b.u - o.u);
}

/// Convex hull (counter-clockwise) of 4 points; returns its size.
int Hull4(P2 in[4], P2 out[8])
{
  std::sort(in, in + 4, [](const P2& a, const P2& b) { return a.u < b.u || (a.u == b.u && a.v < b.v); });
  int k = 0;
  for (int i = 0; i < 4; ++i)
  {
    while (k >= 2 && Cross2(out[k - 2], out[k - 1], in[i]) <= 0)
    {
      --k;
    }
    out[k++] = in[i];
  }
  for (int i = 2, t = k + 1; i >= 0; --i)
  {
    while (k >= t && Cross2(out[k - 2], out[k - 1], in[i]) <= 0)
    {
      --k;
    }
    out[k++] = in[i];
  }
  return k - 1;
}

double Area(const P2* poly, int n)
{
  double a = 0;
  for (int i = 0; i < n; ++i)
  {
    const P2& p = poly[i];
    const P2& q = poly[(i + 1) % n];
    a += p.u * q.v - p.v * q.u;
  }
  return 0.5 * a;
}

/// Sutherland-Hodgman: the convex polygon subject clipped by the convex
/// counter-clockwise polygon clip. Returns the size of out (<= 16).
int ClipConvex(const P2* subject, int ns, const P2* clip, int nc, P2* out)
{
  P2 buffer[2][16];
  int n = ns;
  std::copy(subject, subject + ns, buffer[0]);
  int cur = 0;
  for (int e = 0; e < nc && n > 0; ++e)
  {
    const P2& a = clip[e];
    const P2& b = clip[(e + 1) % nc];
    const P2* in = buffer[cur];
    P2* res = buffer[1 - cur];
    int m = 0;
    for (int i = 0; i < n; ++i)
    {
      const P2& p = in[i];
      const P2& q = in[(i + 1) % n];
      const double sp = Cross2(a, b, p);
      const double sq = Cross2(a, b, q);
      if (sp >= 0)
      {
        if (m < 15)
        {
          res[m++] = p;
        }
      }
      if ((sp >= 0) != (sq >= 0))
      {
        const double t = sp / (sp - sq);
        if (m < 15)
        {
          res[m++] = { p.u + t * (q.u - p.u), p.v + t * (q.v - p.v) };
        }
      }
    }
    n = m;
    cur = 1 - cur;
  }
  std::copy(buffer[cur], buffer[cur] + n, out);
  return n;
}

bool InsideConvex(const P2* poly, int n, const P2& p, double margin)
{
  for (int i = 0; i < n; ++i)
  {
    if (Cross2(poly[i], poly[(i + 1) % n], p) <= margin)
    {
      return false;
    }
  }
  return true;
}

struct CellGeometry
{
  Vec Centre;
  double Radius;
  Vec Direction;   // perspective: unit vector eye -> centre
  double Distance; // perspective: |centre - eye|
  double Angle;    // perspective: angular radius of the bounding sphere (pi if eye inside)
  double U, V;     // parallel: centre across the view direction
};

struct PairVerdict
{
  int FirstInFront = 0;
  int SecondInFront = 0;
  int Intersecting = 0;
  int Rays = 0;
};

/// One ray through two cells: which one is in front.
void CastRay(const double o[3], const double d[3], double tmin, const double* const pi[4],
  const double* const pj[4], PairVerdict& verdict)
{
  ++verdict.Rays;
  double ti[2], tj[2];
  const double tmax = std::numeric_limits<double>::max();
  if (!IntersectRayTetrahedron(o, d, pi, tmin, tmax, ti) ||
    !IntersectRayTetrahedron(o, d, pj, tmin, tmax, tj))
  {
    return;
  }
  const double li = ti[1] - ti[0];
  const double lj = tj[1] - tj[0];
  const double scale = std::fabs(ti[0]) + std::fabs(ti[1]) + std::fabs(tj[0]) + std::fabs(tj[1]);
  const double eps = 1e-9 * scale;
  if (li <= eps || lj <= eps)
  {
    return; // grazing
  }
  if (ti[1] <= tj[0] + eps)
  {
    ++verdict.FirstInFront;
  }
  else if (tj[1] <= ti[0] + eps)
  {
    ++verdict.SecondInFront;
  }
  else
  {
    ++verdict.Intersecting;
  }
}

} // namespace

Occlusions FindOcclusions(const double* points, const vtkIdType* tets, vtkIdType numCells,
  const double eye[4], const OrderCheckOptions& options)
{
  Occlusions result;
  if (numCells < 2)
  {
    return result;
  }
  const bool parallel = eye[3] == 0.0;
  const Vec eyePoint = { eye[0], eye[1], eye[2] };
  const Vec view = Normalized({ -eye[0], -eye[1], -eye[2] }); // parallel: direction of projection
  Vec viewU, viewV;
  Basis(view, viewU, viewV);

  std::vector<CellGeometry> geometry(static_cast<std::size_t>(numCells));
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    CellGeometry& g = geometry[c];
    g.Centre = { 0, 0, 0 };
    for (int v = 0; v < 4; ++v)
    {
      const double* p = points + 3 * tets[4 * c + v];
      g.Centre.x += 0.25 * p[0];
      g.Centre.y += 0.25 * p[1];
      g.Centre.z += 0.25 * p[2];
    }
    g.Radius = 0;
    for (int v = 0; v < 4; ++v)
    {
      const double* p = points + 3 * tets[4 * c + v];
      const Vec d = { p[0] - g.Centre.x, p[1] - g.Centre.y, p[2] - g.Centre.z };
      g.Radius = std::max(g.Radius, std::sqrt(Dot(d, d)));
    }
    g.Radius *= 1.0 + 1e-9;
    if (parallel)
    {
      g.U = Dot(g.Centre, viewU);
      g.V = Dot(g.Centre, viewV);
    }
    else
    {
      const Vec d = { g.Centre.x - eyePoint.x, g.Centre.y - eyePoint.y, g.Centre.z - eyePoint.z };
      g.Distance = std::sqrt(Dot(d, d));
      g.Direction = Normalized(d);
      g.Angle = g.Distance > g.Radius ? std::asin(g.Radius / g.Distance) : Pi;
    }
  }
  std::vector<unsigned char> inList;
  if (options.Cells)
  {
    inList.assign(static_cast<std::size_t>(numCells), 0);
    for (vtkIdType c : *options.Cells)
    {
      if (c >= 0 && c < numCells)
      {
        inList[c] = 1;
      }
    }
  }
  std::vector<vtkIdType> rows;
  if (options.Cells)
  {
    for (vtkIdType c = 0; c < numCells; ++c)
    {
      if (inList[c])
      {
        rows.push_back(c);
      }
    }
  }
  else
  {
    rows.resize(static_cast<std::size_t>(numCells));
    for (vtkIdType c = 0; c < numCells; ++c)
    {
      rows[c] = c;
    }
  }

  std::atomic<vtkIdType> candidates(0), intersecting(0), rays(0);
  vtkSMPThreadLocal<std::vector<vtkIdType>> found;
  const int randomRays = std::max(0, options.RandomRays);
  vtkSMPTools::For(0, static_cast<vtkIdType>(rows.size()), [&](vtkIdType begin, vtkIdType end) {
    vtkIdType lCandidates = 0, lIntersecting = 0, lRays = 0;
    std::vector<vtkIdType>& pairs = found.Local();
    for (vtkIdType r = begin; r < end; ++r)
    {
      const vtkIdType i = rows[r];
      const CellGeometry& gi = geometry[i];
      const double* pi[4];
      for (int v = 0; v < 4; ++v)
      {
        pi[v] = points + 3 * tets[4 * i + v];
      }
      for (vtkIdType j = 0; j < numCells; ++j)
      {
        if (j == i || (options.Cells ? (inList[j] && j < i) : j < i))
        {
          continue;
        }
        const CellGeometry& gj = geometry[j];
        // Prefilter.
        if (parallel)
        {
          const double du = gi.U - gj.U, dv = gi.V - gj.V;
          const double rr = gi.Radius + gj.Radius;
          if (du * du + dv * dv > rr * rr)
          {
            continue;
          }
        }
        else if (gi.Angle + gj.Angle < Pi)
        {
          const double cosine = std::max(-1.0, std::min(1.0, Dot(gi.Direction, gj.Direction)));
          if (std::acos(cosine) > gi.Angle + gj.Angle + 1e-9)
          {
            continue;
          }
        }
        ++lCandidates;
        const double* pj[4];
        for (int v = 0; v < 4; ++v)
        {
          pj[v] = points + 3 * tets[4 * j + v];
        }
        Rng rng{ options.Seed * 0x2545F4914F6CDD1Dull ^
          (static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ull +
            static_cast<std::uint64_t>(j)) };
        PairVerdict verdict;

        // Projection plane of the pair.
        Vec w = view, u = viewU, v = viewV;
        bool planar = true;
        if (!parallel)
        {
          w = Normalized({ gi.Direction.x + gj.Direction.x, gi.Direction.y + gj.Direction.y,
            gi.Direction.z + gj.Direction.z });
          planar = Dot(w, w) > 0.5;
          for (int k = 0; k < 8 && planar; ++k)
          {
            const double* p = k < 4 ? pi[k] : pj[k - 4];
            const Vec d = Sub(p, eye);
            planar = Dot(d, w) > 1e-6 * std::sqrt(Dot(d, d));
          }
          if (planar)
          {
            Basis(w, u, v);
          }
        }
        if (planar)
        {
          auto project = [&](const double* p) {
            if (parallel)
            {
              const Vec q = { p[0], p[1], p[2] };
              return P2{ Dot(q, u), Dot(q, v) };
            }
            const Vec d = Sub(p, eye);
            const double depth = Dot(d, w);
            return P2{ Dot(d, u) / depth, Dot(d, v) / depth };
          };
          P2 qi[4], qj[4], hi[8], hj[8], overlap[16];
          P2 meanI = { 0, 0 }, meanJ = { 0, 0 };
          for (int k = 0; k < 4; ++k)
          {
            qi[k] = project(pi[k]);
            qj[k] = project(pj[k]);
            meanI.u += 0.25 * qi[k].u;
            meanI.v += 0.25 * qi[k].v;
            meanJ.u += 0.25 * qj[k].u;
            meanJ.v += 0.25 * qj[k].v;
          }
          const int ni = Hull4(qi, hi);
          const int nj = Hull4(qj, hj);
          if (ni < 3 || nj < 3)
          {
            continue;
          }
          const double ai = Area(hi, ni), aj = Area(hj, nj);
          const int no = ClipConvex(hi, ni, hj, nj, overlap);
          const double ao = no >= 3 ? Area(overlap, no) : 0.0;
          if (!(ao > 1e-9 * std::min(ai, aj)))
          {
            continue; // touching at most
          }
          // Sample points: overlap centroid, projected-vertex centroids
          // inside the overlap, random points of the overlap.
          P2 samples[32];
          int ns = 0;
          P2 mean = { 0, 0 };
          for (int k = 0; k < no; ++k)
          {
            mean.u += overlap[k].u / no;
            mean.v += overlap[k].v / no;
          }
          samples[ns++] = mean;
          const double margin = 1e-9 * ao;
          if (InsideConvex(overlap, no, meanI, margin))
          {
            samples[ns++] = meanI;
          }
          if (InsideConvex(overlap, no, meanJ, margin))
          {
            samples[ns++] = meanJ;
          }
          for (int s = 0; s < randomRays && ns < 32; ++s)
          {
            // A fan triangle by area, then a uniform point in it.
            double pick = rng.Uniform() * ao;
            int t = 1;
            for (; t < no - 2; ++t)
            {
              const P2 tri[3] = { overlap[0], overlap[t], overlap[t + 1] };
              const double at = Area(tri, 3);
              if (pick < at)
              {
                break;
              }
              pick -= at;
            }
            double a = rng.Uniform(), b = rng.Uniform();
            if (a + b > 1)
            {
              a = 1 - a;
              b = 1 - b;
            }
            const P2& o0 = overlap[0];
            const P2& o1 = overlap[t];
            const P2& o2 = overlap[t + 1];
            samples[ns++] = { o0.u + a * (o1.u - o0.u) + b * (o2.u - o0.u),
              o0.v + a * (o1.v - o0.v) + b * (o2.v - o0.v) };
          }
          for (int s = 0; s < ns; ++s)
          {
            const P2& q = samples[s];
            if (parallel)
            {
              const double o[3] = { q.u * u.x + q.v * v.x, q.u * u.y + q.v * v.y,
                q.u * u.z + q.v * v.z };
              const double d[3] = { w.x, w.y, w.z };
              CastRay(o, d, -std::numeric_limits<double>::max(), pi, pj, verdict);
            }
            else
            {
              const double d[3] = { w.x + q.u * u.x + q.v * v.x, w.y + q.u * u.y + q.v * v.y,
                w.z + q.u * u.z + q.v * v.z };
              CastRay(eye, d, 0.0, pi, pj, verdict);
            }
          }
        }
        else
        {
          // Near the eye: rays through the centroids and random points of both.
          for (int s = 0; s < 2 + 4 * randomRays; ++s)
          {
            const double* const* p = (s % 2 == 0) ? pi : pj;
            double bary[4] = { 0.25, 0.25, 0.25, 0.25 };
            if (s >= 2)
            {
              double x[3] = { rng.Uniform(), rng.Uniform(), rng.Uniform() };
              std::sort(x, x + 3);
              bary[0] = x[0];
              bary[1] = x[1] - x[0];
              bary[2] = x[2] - x[1];
              bary[3] = 1 - x[2];
            }
            double target[3] = { 0, 0, 0 };
            for (int k = 0; k < 4; ++k)
            {
              target[0] += bary[k] * p[k][0];
              target[1] += bary[k] * p[k][1];
              target[2] += bary[k] * p[k][2];
            }
            const double d[3] = { target[0] - eye[0], target[1] - eye[1], target[2] - eye[2] };
            CastRay(eye, d, 0.0, pi, pj, verdict);
          }
        }
        lRays += verdict.Rays;
        if (verdict.FirstInFront && verdict.SecondInFront)
        {
          ++lIntersecting; // both in front on different rays: not two disjoint convex cells
        }
        else if (verdict.FirstInFront || verdict.SecondInFront)
        {
          pairs.push_back(verdict.FirstInFront ? i : j); // in front
          pairs.push_back(verdict.FirstInFront ? j : i); // behind
        }
        else if (verdict.Intersecting)
        {
          ++lIntersecting;
        }
      }
    }
    candidates += lCandidates;
    intersecting += lIntersecting;
    rays += lRays;
  });
  std::vector<std::pair<vtkIdType, vtkIdType>> all;
  for (const auto& pairs : found)
  {
    for (std::size_t k = 0; k < pairs.size(); k += 2)
    {
      all.emplace_back(pairs[k], pairs[k + 1]);
    }
  }
  std::sort(all.begin(), all.end());
  result.FrontBack.reserve(2 * all.size());
  for (const auto& fb : all)
  {
    result.FrontBack.push_back(fb.first);
    result.FrontBack.push_back(fb.second);
  }
  result.CandidatePairs = candidates;
  result.IntersectingPairs = intersecting;
  result.Rays = rays;
  return result;
}

OrderCheckResult CountOrderViolations(const Occlusions& occlusions, const vtkIdType* order,
  vtkIdType orderSize, vtkIdType numCells)
{
  OrderCheckResult result;
  result.IsPermutation = IsPermutation(order, orderSize, numCells);
  result.CandidatePairs = occlusions.CandidatePairs;
  result.IntersectingPairs = occlusions.IntersectingPairs;
  result.Rays = occlusions.Rays;
  result.OverlappingPairs = static_cast<vtkIdType>(occlusions.FrontBack.size() / 2);
  if (!result.IsPermutation)
  {
    return result;
  }
  std::vector<vtkIdType> position(static_cast<std::size_t>(numCells));
  for (vtkIdType i = 0; i < numCells; ++i)
  {
    position[order[i]] = i;
  }
  for (std::size_t k = 0; k < occlusions.FrontBack.size(); k += 2)
  {
    // The cell in front drawn before the one behind it (back to front).
    if (position[occlusions.FrontBack[k]] < position[occlusions.FrontBack[k + 1]])
    {
      ++result.Violations;
    }
  }
  return result;
}

OrderCheckResult CountOrderViolations(const double* points, const vtkIdType* tets,
  vtkIdType numCells, const vtkIdType* order, vtkIdType orderSize, const double eye[4],
  const OrderCheckOptions& options)
{
  if (!IsPermutation(order, orderSize, numCells))
  {
    return OrderCheckResult();
  }
  return CountOrderViolations(
    FindOcclusions(points, tets, numCells, eye, options), order, orderSize, numCells);
}

} // namespace pt
