/**
 * @file ptTetraClassification.h
 * @brief Section 2.2: classify a tetrahedron by its projected profile.
 *
 * Face i of a tetrahedron is the face opposite vertex i. Each face is marked
 * from its plane equation F, built from its three vertices:
 *  - '0' when F(eye) is zero (the eye lies in the face's plane: the face is
 *    seen edge on);
 *  - '-' (points away, a back face) when F(eye) has the sign of F(P4), P4
 *    the opposite vertex: eye and tetrahedron are on the same side;
 *  - '+' (points toward the eye, a front face) otherwise.
 * Under parallel projection the eye is the point at infinity in the
 * direction towards the viewer: F(eye) becomes n . d.
 *
 * Counting '+', '-' and '0' gives the class (Figure 3 of the paper):
 *  - 1a '+++-' and 1b '---+': the projection is a triangle with the fourth
 *    vertex inside; 3 triangles.
 *  - 2 '++--': the projection is a quadrilateral; 4 triangles around the
 *    crossing of the front and back edges.
 *  - 3 '++-0' or '+--0': one vertex projects onto an edge of the triangular
 *    outline (a degenerate class 1 or 2); 2 triangles.
 *  - 4 '+-00': an edge points at the eye; 1 triangle.
 *  - degenerate: any other count (a flat tetrahedron, the eye on a vertex):
 *    no triangles, so no degenerate polygon is ever emitted.
 *
 * A face is '0' when |F(eye)| <= tolerance * |n| * |eye - q| (q on the face,
 * n its normal): the cosine between the face's plane and the eye ray is
 * below the tolerance. The default keeps only exact or near-exact cases.
 */
#ifndef ptTetraClassification_h
#define ptTetraClassification_h

#include "vtkPTRenderingModule.h" // For export macro

namespace pt
{

enum class TetraClass : unsigned char
{
  Class1a,
  Class1b,
  Class2,
  Class3,
  Class4,
  Degenerate
};

VTKPTRENDERING_EXPORT const char* TetraClassName(TetraClass c);

/// The three vertices of face i, the face opposite vertex i.
VTKPTRENDERING_EXPORT extern const int TetraFaceVertices[4][3];

struct TetraClassification
{
  TetraClass Class = TetraClass::Degenerate;
  /// Face i (opposite vertex i): +1 '+', -1 '-', 0 '0'.
  signed char Face[4] = { 0, 0, 0, 0 };
  int NumberOfPlus = 0;
  int NumberOfMinus = 0;
  int NumberOfZero = 0;
};

constexpr double DefaultClassificationTolerance = 1e-10;

/**
 * Classify tetrahedron p (four world points) against eye (homogeneous: a
 * point with w = 1, or with w = 0 the direction towards the viewer under
 * parallel projection).
 */
VTKPTRENDERING_EXPORT TetraClassification ClassifyTetrahedron(const double p[4][3],
  const double eye[4], double tolerance = DefaultClassificationTolerance);

/**
 * Whether ClassifyTetrahedron finds p flat (a face's plane holds the
 * opposite vertex, or a face has no area): then it marks no face and p has
 * no volume to project. The same arithmetic, without the eye: for callers
 * that need only this answer.
 */
VTKPTRENDERING_EXPORT bool IsFlatTetrahedron(const double p[4][3]);

} // namespace pt

#endif
