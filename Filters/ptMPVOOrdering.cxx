#include "ptMPVOOrdering.h"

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
// MPVOOrdering
//------------------------------------------------------------------------------

namespace
{
inline bool HeapLess(double ka, vtkIdType ia, double kb, vtkIdType ib)
{
  // Max-heap on the key (farthest first); ties: smaller id first.
  return ka < kb || (ka == kb && ia > ib);
}

inline double EyeKey(const double eye[4], const double p[3])
{
  if (eye[3] == 0.0)
  {
    return -(p[0] * eye[0] + p[1] * eye[1] + p[2] * eye[2]);
  }
  const double d[3] = { p[0] - eye[0], p[1] - eye[1], p[2] - eye[2] };
  return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

/// Index of the highest set bit of x != 0.
inline int HighestBit(std::uint64_t x)
{
#if defined(__GNUC__) || defined(__clang__)
  return 63 - __builtin_clzll(x);
#else
  int b = 0;
  while (x >>= 1)
  {
    ++b;
  }
  return b;
#endif
}

/// Index of the lowest set bit of x != 0 (x < 16: the four faces).
inline int LowestBit(unsigned int x)
{
#if defined(__GNUC__) || defined(__clang__)
  return __builtin_ctz(x);
#else
  int b = 0;
  while (!(x & 1u))
  {
    x >>= 1;
    ++b;
  }
  return b;
#endif
}
} // namespace

void MPVOOrdering::PushReady(vtkIdType c)
{
  const std::size_t buckets = this->BucketHead.size();
  double f = (this->Keys[c] - this->KeyMin) * this->KeyScale;
  std::size_t b = f > 0 ? static_cast<std::size_t>(f) : 0;
  b = std::min(b, buckets - 1);
  if (this->BucketHead[b] < 0)
  {
    this->BucketBits[b >> 6] |= std::uint64_t(1) << (b & 63);
    this->BucketSummary[b >> 12] |= std::uint64_t(1) << ((b >> 6) & 63);
    this->SummaryTop = std::max(this->SummaryTop, b >> 12);
  }
  this->BucketNext[c] = this->BucketHead[b];
  this->BucketHead[b] = c;
  ++this->ReadyCount;
}

vtkIdType MPVOOrdering::TopReady(std::size_t& bucket)
{
  std::size_t s = this->SummaryTop;
  while (!this->BucketSummary[s])
  {
    --s; // ReadyCount > 0: some word below is non-zero
  }
  this->SummaryTop = s;
  const std::size_t w = (s << 6) + HighestBit(this->BucketSummary[s]);
  bucket = (w << 6) + HighestBit(this->BucketBits[w]);
  return this->BucketHead[bucket];
}

void MPVOOrdering::PopReady(std::size_t b)
{
  const vtkIdType c = this->BucketHead[b];
  this->BucketHead[b] = this->BucketNext[c];
  if (this->BucketHead[b] < 0)
  {
    const std::size_t w = b >> 6;
    this->BucketBits[w] &= ~(std::uint64_t(1) << (b & 63));
    if (!this->BucketBits[w])
    {
      this->BucketSummary[w >> 6] &= ~(std::uint64_t(1) << (w & 63));
    }
  }
  --this->ReadyCount;
}

double MPVOOrdering::CellKey(vtkIdType c) const
{
  const vtkIdType* tet = this->Tets + 4 * c;
  double centre[3] = { 0, 0, 0 };
  for (int v = 0; v < 4; ++v)
  {
    const double* p = this->Points + 3 * tet[v];
    centre[0] += 0.25 * p[0];
    centre[1] += 0.25 * p[1];
    centre[2] += 0.25 * p[2];
  }
  return EyeKey(this->Eye, centre);
}

double MPVOOrdering::SourceKey(vtkIdType c) const
{
  const vtkIdType* tet = this->Tets + 4 * c;
  bool any = false;
  double key = 0;
  for (int k = 0; k < 4; ++k)
  {
    const vtkIdType cf = 4 * c + k;
    if (this->Adjacency->Twin[cf] >= 0 || this->Relation[cf] <= 0)
    {
      continue;
    }
    // A back-facing boundary face: the view leaves the mesh through it.
    double centre[3] = { 0, 0, 0 };
    for (int v = 0; v < 3; ++v)
    {
      const double* p = this->Points + 3 * tet[TetFaceVertices[k][v]];
      centre[0] += p[0] / 3.0;
      centre[1] += p[1] / 3.0;
      centre[2] += p[2] / 3.0;
    }
    const double faceKey = EyeKey(this->Eye, centre);
    key = any ? std::max(key, faceKey) : faceKey;
    any = true;
  }
  return any ? key : this->CellKey(c);
}

void MPVOOrdering::PushHeap(double key, vtkIdType id)
{
  this->Heap.push_back({ key, id });
  std::push_heap(this->Heap.begin(), this->Heap.end(), [](const HeapEntry& a, const HeapEntry& b) {
    return HeapLess(a.Key, a.Id, b.Key, b.Id);
  });
}

void MPVOOrdering::Compute(const double* points, const vtkIdType* tets,
  const TetFaceAdjacency& adjacency, const double eye[4], QueuePolicy policy,
  double edgeOnTolerance)
{
  this->Prepare(points, tets, adjacency, eye, policy, edgeOnTolerance);
  this->Traverse();
}

void MPVOOrdering::Prepare(const double* points, const vtkIdType* tets,
  const TetFaceAdjacency& adjacency, const double eye[4], QueuePolicy policy,
  double edgeOnTolerance)
{
  this->Policy = policy;
  this->Points = points;
  this->Tets = tets;
  this->Adjacency = &adjacency;
  std::copy(eye, eye + 4, this->Eye);
  this->Statistics = MPVOStatistics();
  this->CyclesSearched = false;
  const vtkIdType numCells = adjacency.NumberOfCells;
  const std::size_t n = static_cast<std::size_t>(numCells);
  this->Relation.resize(4 * n);
  this->Behind.resize(n);
  this->Front.resize(n);
  this->Order.resize(n);
  this->Placed.assign(n, 0);
  this->Heap.clear();
  this->Tail = 0;
  this->ReadyCount = 0;
  if (numCells == 0)
  {
    return;
  }

  // 1. Every face evaluated once, by its owner, for both of its sides.
  const bool parallel = eye[3] == 0.0;
  const double tol2 = edgeOnTolerance * edgeOnTolerance;
  const double eyeNorm2 = eye[0] * eye[0] + eye[1] * eye[1] + eye[2] * eye[2];
  const vtkIdType* twins = adjacency.Twin.data();
  const unsigned char* info = adjacency.Info.data();
  signed char* relation = this->Relation.data();
  std::atomic<vtkIdType> edgeOn(0);
  vtkSMPTools::For(0, numCells, [&](vtkIdType begin, vtkIdType end) {
    vtkIdType localEdgeOn = 0;
    for (vtkIdType c = begin; c < end; ++c)
    {
#if defined(__GNUC__) || defined(__clang__)
      // The cells in id order, their points at random: fetch those of a
      // cell a few ids ahead.
      if (c + 8 < end)
      {
        for (int v = 0; v < 4; ++v)
        {
          __builtin_prefetch(points + 3 * tets[4 * (c + 8) + v]);
        }
      }
#endif
      const vtkIdType* tet = tets + 4 * c;
      const double* p[4] = { points + 3 * tet[0], points + 3 * tet[1], points + 3 * tet[2],
        points + 3 * tet[3] };
      for (int k = 0; k < 4; ++k)
      {
        const vtkIdType cf = 4 * c + k;
        const vtkIdType twin = twins[cf];
        if (twin >= 0 && (twin >> 2) < c)
        {
          continue; // the neighbour owns this face
        }
        signed char r = 0;
        if (info[cf] & TetFaceAdjacency::Valid)
        {
          double nrm[3];
          TetFaceNormal(p, k, nrm);
          const double* a = p[TetFaceVertices[k][0]];
          double s, ref;
          if (parallel)
          {
            s = nrm[0] * eye[0] + nrm[1] * eye[1] + nrm[2] * eye[2];
            ref = eyeNorm2;
          }
          else
          {
            const double d[3] = { eye[0] - a[0], eye[1] - a[1], eye[2] - a[2] };
            s = nrm[0] * d[0] + nrm[1] * d[1] + nrm[2] * d[2];
            ref = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
          }
          const double nn = nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2];
          if (s * s > tol2 * nn * ref)
          {
            const bool eyePositive = s > 0;
            const bool cellPositive = (info[cf] & TetFaceAdjacency::PositiveSide) != 0;
            // +1: the eye is on this cell's side: the neighbour is behind.
            r = eyePositive == cellPositive ? 1 : -1;
          }
          else
          {
            ++localEdgeOn;
          }
        }
        relation[cf] = r;
        if (twin >= 0)
        {
          relation[twin] = static_cast<signed char>(-r);
        }
      }
    }
    edgeOn += localEdgeOn;
  });
  this->Statistics.EdgeOnFaces = edgeOn;

  // 2. Per cell: how many neighbours are behind it, which are in front.
  signed char* behind = this->Behind.data();
  unsigned char* front = this->Front.data();
  vtkSMPTools::For(0, numCells, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType c = begin; c < end; ++c)
    {
      signed char count = 0;
      unsigned char mask = 0;
      for (int k = 0; k < 4; ++k)
      {
        const vtkIdType cf = 4 * c + k;
        if (twins[cf] < 0)
        {
          continue;
        }
        if (relation[cf] > 0)
        {
          ++count;
        }
        else if (relation[cf] < 0)
        {
          mask = static_cast<unsigned char>(mask | (1u << k));
        }
      }
      behind[c] = count;
      front[c] = mask;
    }
  });

  if (policy == QueuePolicy::FarthestReady)
  {
    this->Keys.resize(n);
    this->BucketNext.resize(n);
    double* keys = this->Keys.data();
    vtkSMPTools::For(0, numCells, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType c = begin; c < end; ++c)
      {
#if defined(__GNUC__) || defined(__clang__)
        if (c + 8 < end)
        {
          for (int v = 0; v < 4; ++v)
          {
            __builtin_prefetch(points + 3 * tets[4 * (c + 8) + v]);
          }
        }
#endif
        keys[c] = this->CellKey(c);
      }
    });
    double lo = keys[0], hi = keys[0];
    for (vtkIdType c = 1; c < numCells; ++c)
    {
      lo = std::min(lo, keys[c]);
      hi = std::max(hi, keys[c]);
    }
    const std::size_t buckets =
      std::size_t(64) * std::max<std::size_t>(1, std::min<std::size_t>(1024, (n + 4095) / 4096));
    this->BucketHead.assign(buckets, -1);
    this->BucketBits.assign(buckets / 64, 0);
    this->BucketSummary.assign((buckets / 64 + 63) / 64, 0);
    this->KeyMin = lo;
    this->KeyScale = hi > lo ? (static_cast<double>(buckets) * (1.0 - 1e-12)) / (hi - lo) : 0.0;
    this->ReadyCount = 0;
    this->SummaryTop = 0;
  }

  // 3. Sources.
  vtkIdType sources = 0;
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    if (behind[c] == 0)
    {
      ++sources;
      if (policy == QueuePolicy::FarthestSources)
      {
        this->Heap.push_back({ this->SourceKey(c), c });
      }
      else if (policy == QueuePolicy::FarthestReady)
      {
        this->PushReady(c);
      }
      else
      {
        this->Order[this->Tail++] = c;
        this->Placed[c] = 1;
      }
    }
  }
  this->Statistics.Sources = sources;
  std::make_heap(this->Heap.begin(), this->Heap.end(), [](const HeapEntry& a, const HeapEntry& b) {
    return HeapLess(a.Key, a.Id, b.Key, b.Id);
  });
}

void MPVOOrdering::Traverse(const std::function<void(vtkIdType)>& placed)
{
  const vtkIdType numCells = static_cast<vtkIdType>(this->Order.size());
#if defined(__GNUC__) || defined(__clang__)
  const vtkIdType* twins = this->Adjacency ? this->Adjacency->Twin.data() : nullptr;
  const unsigned char* front = this->Front.data();
#endif
  // 4. Kahn. Order[head, Tail) is the first-in first-out queue; Order[0,
  // Tail) is final.
  vtkIdType head = 0;
  vtkIdType told = 0;
  while (head < numCells)
  {
    if (placed && this->Tail - told >= PlacedInterval)
    {
      told = this->Tail;
      placed(told);
    }
    if (head < this->Tail)
    {
#if defined(__GNUC__) || defined(__clang__)
      // The queue's cells lie at random in memory: fetch the faces of one
      // a few places ahead.
      if (head + 8 < this->Tail)
      {
        const vtkIdType ahead = this->Order[head + 8];
        __builtin_prefetch(twins + 4 * ahead);
        __builtin_prefetch(front + ahead);
      }
#endif
      this->Relax(this->Order[head++]);
      continue;
    }
    if (this->ReadyCount > 0)
    {
      std::size_t bucket;
      const vtkIdType top = this->TopReady(bucket);
      if (this->Heap.empty() || this->Keys[top] >= this->Heap.front().Key)
      {
        this->PopReady(bucket);
        this->Order[this->Tail++] = top;
        this->Placed[top] = 1;
        continue;
      }
    }
    if (!this->Heap.empty())
    {
      std::pop_heap(this->Heap.begin(), this->Heap.end(),
        [](const HeapEntry& a, const HeapEntry& b) { return HeapLess(a.Key, a.Id, b.Key, b.Id); });
      const HeapEntry top = this->Heap.back();
      this->Heap.pop_back();
      if (top.Id >= 0)
      {
        this->Order[this->Tail++] = top.Id;
        this->Placed[top.Id] = 1;
      }
      else
      {
        this->EmitComponent(-top.Id - 1);
      }
      continue;
    }
    // Stuck: the cells left hold cycles.
    this->FindCycles();
    if (this->Heap.empty())
    {
      this->ForceOne(); // never expected; guarantees progress
    }
  }
  if (placed)
  {
    placed(numCells);
  }
}

void MPVOOrdering::Relax(vtkIdType c)
{
  unsigned int mask = this->Front[c];
  const vtkIdType* twins = this->Adjacency->Twin.data() + 4 * c;
  const vtkIdType compC = this->CyclesSearched ? this->Component[c] : -1;
  while (mask)
  {
    const int k = LowestBit(mask);
    mask &= mask - 1;
    const vtkIdType d = twins[k] >> 2;
    // A placed cell has no neighbour behind it left (every emission sets
    // or finds its count at 0), so the count alone says whether d waits.
    if (this->Behind[d] <= 0)
    {
      continue;
    }
    --this->Behind[d];
    const vtkIdType compD = this->CyclesSearched ? this->Component[d] : -1;
    if (compD >= 0)
    {
      if (compD != compC && --this->ExternalBehind[compD] == 0)
      {
        double key = -std::numeric_limits<double>::max();
        for (vtkIdType i = this->ComponentStart[compD]; i < this->ComponentStart[compD + 1]; ++i)
        {
          key = std::max(key, this->CellKey(this->ComponentCells[i]));
        }
        this->PushHeap(key, -compD - 1);
      }
    }
    else if (this->Behind[d] == 0)
    {
#if defined(__GNUC__) || defined(__clang__)
      // d is relaxed soon (a bucket is last in first out): fetch its faces.
      __builtin_prefetch(this->Adjacency->Twin.data() + 4 * d);
#endif
      if (this->Policy == QueuePolicy::FarthestReady)
      {
        this->PushReady(d);
      }
      else
      {
        this->Order[this->Tail++] = d;
        this->Placed[d] = 1;
      }
    }
  }
}

template <typename Visit>
void MPVOOrdering::ForEachFrontInComponent(vtkIdType c, vtkIdType component, Visit visit) const
{
  const vtkIdType* twins = this->Adjacency->Twin.data() + 4 * c;
  unsigned int mask = this->Front[c];
  while (mask)
  {
    const int k = LowestBit(mask);
    mask &= mask - 1;
    const vtkIdType d = twins[k] >> 2;
    if (!this->Placed[d] && this->Component[d] == component)
    {
      visit(d);
    }
  }
}

void MPVOOrdering::FindCycles()
{
  const vtkIdType numCells = this->Adjacency->NumberOfCells;
  const std::size_t n = static_cast<std::size_t>(numCells);
  const vtkIdType* twins = this->Adjacency->Twin.data();
  this->Component.assign(n, -1);
  this->TarjanIndex.assign(n, -1);
  this->TarjanLow.resize(n);
  this->OnStack.assign(n, 0);
  this->TarjanStack.clear();
  this->CallStack.clear();
  this->ComponentStart.assign(1, 0);
  this->ComponentCells.clear();
  this->ExternalBehind.clear();
  this->CyclesSearched = true;

  vtkIdType counter = 0;
  for (vtkIdType root = 0; root < numCells; ++root)
  {
    if (this->Placed[root] || this->TarjanIndex[root] >= 0)
    {
      continue;
    }
    this->TarjanIndex[root] = this->TarjanLow[root] = counter++;
    this->TarjanStack.push_back(root);
    this->OnStack[root] = 1;
    this->CallStack.emplace_back(root, 0);
    while (!this->CallStack.empty())
    {
      auto& frame = this->CallStack.back();
      const vtkIdType v = frame.first;
      if (frame.second < 4)
      {
        const int k = frame.second++;
        if (!(this->Front[v] & (1u << k)))
        {
          continue;
        }
        const vtkIdType w = twins[4 * v + k] >> 2;
        if (this->Placed[w])
        {
          continue;
        }
        if (this->TarjanIndex[w] < 0)
        {
          this->TarjanIndex[w] = this->TarjanLow[w] = counter++;
          this->TarjanStack.push_back(w);
          this->OnStack[w] = 1;
          this->CallStack.emplace_back(w, 0); // invalidates frame
        }
        else if (this->OnStack[w])
        {
          this->TarjanLow[v] = std::min(this->TarjanLow[v], this->TarjanIndex[w]);
        }
        continue;
      }
      this->CallStack.pop_back();
      if (!this->CallStack.empty())
      {
        const vtkIdType u = this->CallStack.back().first;
        this->TarjanLow[u] = std::min(this->TarjanLow[u], this->TarjanLow[v]);
      }
      if (this->TarjanLow[v] != this->TarjanIndex[v])
      {
        continue;
      }
      // v is the root of a strongly connected component.
      const std::size_t first = this->ComponentCells.size();
      vtkIdType w;
      do
      {
        w = this->TarjanStack.back();
        this->TarjanStack.pop_back();
        this->OnStack[w] = 0;
        this->ComponentCells.push_back(w);
      } while (w != v);
      if (this->ComponentCells.size() - first < 2)
      {
        this->ComponentCells.resize(first); // a single cell: no cycle
        continue;
      }
      const vtkIdType id = static_cast<vtkIdType>(this->ComponentStart.size()) - 1;
      std::sort(this->ComponentCells.begin() + first, this->ComponentCells.end());
      for (std::size_t i = first; i < this->ComponentCells.size(); ++i)
      {
        this->Component[this->ComponentCells[i]] = id;
      }
      this->ComponentStart.push_back(static_cast<vtkIdType>(this->ComponentCells.size()));
    }
  }

  // Behind counts from outside each component; ready ones become sources.
  const vtkIdType numComponents = static_cast<vtkIdType>(this->ComponentStart.size()) - 1;
  this->ExternalBehind.assign(static_cast<std::size_t>(numComponents), 0);
  for (vtkIdType s = 0; s < numComponents; ++s)
  {
    vtkIdType external = 0;
    double key = -std::numeric_limits<double>::max();
    for (vtkIdType i = this->ComponentStart[s]; i < this->ComponentStart[s + 1]; ++i)
    {
      const vtkIdType c = this->ComponentCells[i];
      external += this->Behind[c];
      this->ForEachFrontInComponent(c, s, [&](vtkIdType) { --external; }); // internal edges
      key = std::max(key, this->CellKey(c));
    }
    this->ExternalBehind[s] = external;
    this->Statistics.Cycles += 1;
    this->Statistics.CellsInCycles += this->ComponentStart[s + 1] - this->ComponentStart[s];
    if (external == 0)
    {
      this->PushHeap(key, -s - 1);
    }
  }
}

void MPVOOrdering::EmitComponent(vtkIdType s)
{
  this->LocalCells.clear();
  for (vtkIdType i = this->ComponentStart[s]; i < this->ComponentStart[s + 1]; ++i)
  {
    const vtkIdType c = this->ComponentCells[i];
    if (!this->Placed[c])
    {
      this->TarjanIndex[c] = static_cast<vtkIdType>(this->LocalCells.size()); // local index
      this->LocalCells.push_back(c);
    }
  }
  const std::size_t size = this->LocalCells.size();
  this->LocalBehind.assign(size, 0);
  for (vtkIdType c : this->LocalCells)
  {
    this->ForEachFrontInComponent(c, s, [&](vtkIdType d) {
      ++this->LocalBehind[static_cast<std::size_t>(this->TarjanIndex[d])];
    });
  }
  // Min-heap on (behind, farther first, id).
  auto worse = [](const LocalEntry& a, const LocalEntry& b) {
    if (a.Behind != b.Behind)
    {
      return a.Behind > b.Behind;
    }
    if (a.Key != b.Key)
    {
      return a.Key < b.Key;
    }
    return a.Id > b.Id;
  };
  this->LocalHeap.clear();
  for (std::size_t i = 0; i < size; ++i)
  {
    const vtkIdType c = this->LocalCells[i];
    this->LocalHeap.push_back({ this->LocalBehind[i], this->CellKey(c), c });
  }
  std::make_heap(this->LocalHeap.begin(), this->LocalHeap.end(), worse);
  while (!this->LocalHeap.empty())
  {
    std::pop_heap(this->LocalHeap.begin(), this->LocalHeap.end(), worse);
    const LocalEntry top = this->LocalHeap.back();
    this->LocalHeap.pop_back();
    const std::size_t li = static_cast<std::size_t>(this->TarjanIndex[top.Id]);
    if (this->Placed[top.Id] || this->LocalBehind[li] != top.Behind)
    {
      continue; // stale
    }
    this->Statistics.BrokenConstraints += top.Behind;
    this->Order[this->Tail++] = top.Id;
    this->Placed[top.Id] = 1;
    this->Behind[top.Id] = 0;
    this->ForEachFrontInComponent(top.Id, s, [&](vtkIdType d) {
      const std::size_t ld = static_cast<std::size_t>(this->TarjanIndex[d]);
      --this->LocalBehind[ld];
      this->LocalHeap.push_back({ this->LocalBehind[ld], this->CellKey(d), d });
      std::push_heap(this->LocalHeap.begin(), this->LocalHeap.end(), worse);
    });
  }
}

void MPVOOrdering::ForceOne()
{
  const vtkIdType numCells = this->Adjacency->NumberOfCells;
  vtkIdType best = -1;
  double bestKey = 0;
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    if (this->Placed[c])
    {
      continue;
    }
    const double key = this->CellKey(c);
    if (best < 0 || this->Behind[c] < this->Behind[best] ||
      (this->Behind[c] == this->Behind[best] && key > bestKey))
    {
      best = c;
      bestKey = key;
    }
  }
  if (best >= 0)
  {
    this->Statistics.BrokenConstraints += this->Behind[best];
    this->Behind[best] = 0;
    this->Order[this->Tail++] = best;
    this->Placed[best] = 1;
  }
}

void MPVOOrdering::Reverse()
{
  std::reverse(this->Order.begin(), this->Order.end());
}

std::size_t MPVOOrdering::GetMemorySize() const
{
  return this->Keys.capacity() * sizeof(double) +
    (this->BucketNext.capacity() + this->BucketHead.capacity()) * sizeof(vtkIdType) +
    (this->BucketBits.capacity() + this->BucketSummary.capacity()) * sizeof(std::uint64_t) +
    this->Relation.capacity() + this->Behind.capacity() + this->Front.capacity() +
    this->Placed.capacity() + this->Order.capacity() * sizeof(vtkIdType) +
    this->Heap.capacity() * sizeof(HeapEntry) +
    (this->Component.capacity() + this->TarjanIndex.capacity() + this->TarjanLow.capacity() +
      this->TarjanStack.capacity() + this->ComponentStart.capacity() +
      this->ComponentCells.capacity() + this->ExternalBehind.capacity() +
      this->LocalCells.capacity()) *
    sizeof(vtkIdType) +
    this->OnStack.capacity() + this->CallStack.capacity() * sizeof(std::pair<vtkIdType, int>) +
    this->LocalBehind.capacity() * sizeof(int) + this->LocalHeap.capacity() * sizeof(LocalEntry);
}

} // namespace pt
