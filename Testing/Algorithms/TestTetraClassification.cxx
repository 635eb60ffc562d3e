// Section 2.2: each of the six classes built explicitly, from the face marks
// the paper defines ('+' toward the eye, '-' away, '0' edge on).
#include "ptTestUtilities.h"
#include "ptTetraClassification.h"

#include <cmath>
#include <random>
#include <string>

using pt::TetraClass;

namespace
{
// The unit corner tetrahedron: faces x = 0 (opposite P1), y = 0 (opposite
// P2), z = 0 (opposite P3) and x + y + z = 1 (opposite P0).
const double Unit[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };

std::string Marks(const pt::TetraClassification& c)
{
  std::string s;
  for (int f = 0; f < 4; ++f)
  {
    s += c.Face[f] > 0 ? '+' : (c.Face[f] < 0 ? '-' : '0');
  }
  return s;
}

void Expect(const double p[4][3], const double eye[4], TetraClass cls, const char* marks, int line)
{
  const pt::TetraClassification c = pt::ClassifyTetrahedron(p, eye);
  const bool ok = c.Class == cls && Marks(c) == marks;
  if (!ok)
  {
    std::printf("FAIL (line %d): class %s marks %s, want class %s marks %s\n", line,
      pt::TetraClassName(c.Class), Marks(c).c_str(), pt::TetraClassName(cls), marks);
    ++pttest::Failures();
  }
  else
  {
    std::printf("ok: eye (%g, %g, %g, %g) -> class %s '%s'\n", eye[0], eye[1], eye[2], eye[3],
      pt::TetraClassName(c.Class), marks);
  }
}
// The '0' test as the header states it, |F(eye)| <= tolerance |n| |eye - q|,
// evaluated directly: the mark of face f, or 2 for a flat tetrahedron.
int DirectMark(const double p[4][3], const double eye[4], int f, double tolerance)
{
  const double* q = p[pt::TetraFaceVertices[f][0]];
  const double* a = p[pt::TetraFaceVertices[f][1]];
  const double* b = p[pt::TetraFaceVertices[f][2]];
  const double e1[3] = { a[0] - q[0], a[1] - q[1], a[2] - q[2] };
  const double e2[3] = { b[0] - q[0], b[1] - q[1], b[2] - q[2] };
  const double n[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
    e1[0] * e2[1] - e1[1] * e2[0] };
  double toEye[3];
  for (int k = 0; k < 3; ++k)
  {
    toEye[k] = eye[3] != 0.0 ? eye[k] - q[k] : eye[k];
  }
  const double fEye = n[0] * toEye[0] + n[1] * toEye[1] + n[2] * toEye[2];
  const double fOpposite =
    n[0] * (p[f][0] - q[0]) + n[1] * (p[f][1] - q[1]) + n[2] * (p[f][2] - q[2]);
  const double nLen = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  const double eyeLen = std::sqrt(toEye[0] * toEye[0] + toEye[1] * toEye[1] + toEye[2] * toEye[2]);
  if (fOpposite == 0.0 || nLen == 0.0)
  {
    return 2;
  }
  if (std::fabs(fEye) <= tolerance * nLen * eyeLen)
  {
    return 0;
  }
  return ((fEye > 0) == (fOpposite > 0)) ? -1 : +1;
}

// Random tetrahedra seen from eyes placed on a face's plane and moved off it
// by multiples of the tolerance's threshold (0 to 4 times, either side),
// where the classification decides '0' or not: every mark is the direct
// test's, and IsFlatTetrahedron says flat exactly when no face is marked.
void CheckMarksNearTheThreshold()
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double tolerance = pt::DefaultClassificationTolerance;
  int checked = 0, zeros = 0, mismatches = 0;
  for (int trial = 0; trial < 4000; ++trial)
  {
    double p[4][3];
    for (int v = 0; v < 4; ++v)
    {
      for (int k = 0; k < 3; ++k)
      {
        p[v][k] = unit(random) * (trial % 3 == 0 ? 1e-4 : 1.0);
      }
    }
    if (trial % 50 == 0)
    {
      std::copy(p[0], p[0] + 3, p[1]); // two vertices at one point: flat
    }
    // An eye in the plane of face f, then moved along its normal.
    const int f = trial % 4;
    const double* q = p[pt::TetraFaceVertices[f][0]];
    const double* a = p[pt::TetraFaceVertices[f][1]];
    const double* b = p[pt::TetraFaceVertices[f][2]];
    const double s = 3.0 * unit(random), t = 3.0 * unit(random);
    double eye[4] = { 0, 0, 0, 1 };
    for (int k = 0; k < 3; ++k)
    {
      eye[k] = q[k] + s * (a[k] - q[k]) + t * (b[k] - q[k]);
    }
    const double e1[3] = { a[0] - q[0], a[1] - q[1], a[2] - q[2] };
    const double e2[3] = { b[0] - q[0], b[1] - q[1], b[2] - q[2] };
    double n[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
      e1[0] * e2[1] - e1[1] * e2[0] };
    const double nLen = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double dist = std::sqrt((eye[0] - q[0]) * (eye[0] - q[0]) +
      (eye[1] - q[1]) * (eye[1] - q[1]) + (eye[2] - q[2]) * (eye[2] - q[2]));
    const double offset = (trial % 17) / 4.0 * (trial % 2 ? 1.0 : -1.0) * tolerance * dist;
    for (int k = 0; k < 3 && nLen > 0.0; ++k)
    {
      eye[k] += offset * n[k] / nLen;
    }
    if (trial % 7 == 0)
    {
      eye[3] = 0.0; // parallel projection: the direction itself
      for (int k = 0; k < 3; ++k)
      {
        eye[k] = s * e1[k] + t * e2[k] + (nLen > 0.0 ? offset * n[k] / nLen : 0.0);
      }
    }
    const pt::TetraClassification c = pt::ClassifyTetrahedron(p, eye);
    bool flat = false;
    for (int g = 0; g < 4; ++g)
    {
      const int direct = DirectMark(p, eye, g, tolerance);
      if (direct == 2)
      {
        flat = true;
        break;
      }
      zeros += direct == 0;
      ++checked;
      mismatches += c.Face[g] != direct;
    }
    const bool noMarks = c.NumberOfPlus + c.NumberOfMinus + c.NumberOfZero == 0;
    mismatches += flat && !noMarks;
    mismatches += pt::IsFlatTetrahedron(p) != noMarks;
  }
  std::printf("%d face marks checked near the threshold (%d '0'): %d differ\n", checked, zeros,
    mismatches);
  PT_CHECK(mismatches == 0);
  PT_CHECK(zeros > 0 && zeros < checked);
}
} // namespace

int main()
{
  // 1a '+++-': the eye sees the three coordinate faces, the slanted face is behind.
  const double eye1a[4] = { -1, -1, -1, 1 };
  Expect(Unit, eye1a, TetraClass::Class1a, "-+++", __LINE__);

  // 1b '---+': from beyond the slanted face only that face is visible.
  const double eye1b[4] = { 2, 2, 2, 1 };
  Expect(Unit, eye1b, TetraClass::Class1b, "+---", __LINE__);

  // 2 '++--': two skew edges, P0P1 at z = 0 and P2P3 at z = 1, cross in
  // projection when seen from above.
  const double skew[4][3] = { { 0, 0, 0 }, { 1, 1, 0 }, { 1, 0, 1 }, { 0, 1, 1 } };
  const double eye2[4] = { 0.5, 0.5, 10, 1 };
  Expect(skew, eye2, TetraClass::Class2, "++--", __LINE__);

  // 3: the eye lies in the plane z = 0 of face P0P1P2 (opposite P3), off its
  // edges: that face is '0', P0 projects onto the outline's edge.
  const double eye3[4] = { -1, -0.5, 0, 1 };
  Expect(Unit, eye3, TetraClass::Class3, "-++0", __LINE__);
  // ... and from the other side of the tetrahedron: '+--0'.
  const double eye3b[4] = { 2, 1.5, 0, 1 };
  Expect(Unit, eye3b, TetraClass::Class3, "+--0", __LINE__);

  // 4 '+-00': the eye on the line of edge P0P3 (the z axis): both faces
  // through that edge (x = 0 and y = 0) are seen edge on.
  const double eye4[4] = { 0, 0, 3, 1 };
  Expect(Unit, eye4, TetraClass::Class4, "+00-", __LINE__);

  // Degenerate: a flat tetrahedron, and the eye on a vertex.
  const double flat[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0.3, 0.3, 0 } };
  PT_CHECK(pt::ClassifyTetrahedron(flat, eye1a).Class == TetraClass::Degenerate);
  const double eyeOnVertex[4] = { 1, 0, 0, 1 };
  PT_CHECK(pt::ClassifyTetrahedron(Unit, eyeOnVertex).Class == TetraClass::Degenerate);

  // Parallel projection: the eye is the direction towards the viewer.
  const double towardsPlusZ[4] = { 0.1, 0.2, 1, 0 };
  const pt::TetraClassification par = pt::ClassifyTetrahedron(Unit, towardsPlusZ);
  // Seen from +z: the slanted face (opposite P0) is in front, z = 0 behind,
  // x = 0 and y = 0 behind too (their outward normals point to -x, -y).
  PT_CHECK(par.Class == TetraClass::Class1b);
  const double alongX[4] = { 1, 0, 0, 0 };
  // Viewing along x: face y = 0 and z = 0 contain the view direction.
  const pt::TetraClassification parEdge = pt::ClassifyTetrahedron(Unit, alongX);
  PT_CHECK(parEdge.NumberOfZero == 2 && parEdge.Class == TetraClass::Class4);

  // The classification does not depend on vertex order (orientation).
  const double flipped[4][3] = { { 0, 0, 0 }, { 0, 1, 0 }, { 1, 0, 0 }, { 0, 0, 1 } };
  PT_CHECK(pt::ClassifyTetrahedron(flipped, eye1a).Class == TetraClass::Class1a);
  PT_CHECK(pt::ClassifyTetrahedron(flipped, eye1b).Class == TetraClass::Class1b);
  PT_CHECK(pt::ClassifyTetrahedron(flipped, eye4).Class == TetraClass::Class4);

  // The fast test of the '0' mark gives the direct test's answer.
  CheckMarksNearTheThreshold();
  PT_CHECK(pt::IsFlatTetrahedron(flat) && !pt::IsFlatTetrahedron(Unit));

  return pttest::Finish("TestTetraClassification");
}
