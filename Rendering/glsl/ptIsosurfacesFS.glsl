// Embedded isosurfaces (ptIsosurfaces.h, the paper's section 4) for the
// exact method. ExactPass::Begin substitutes this for //PT::Isosurfaces::Dec
// with PT_ISOSURFACES defined to the frame's number of isosurfaces, only
// when it has some (llvmpipe runs every branch: a volume without them
// compiles none of this).
//
// The scalar is linear along the fragment's segment, so main() walks it
// once per piece between the crossings, IsoNext giving each piece in turn
// (front to back) in place of the whole segment, and IsoComposite
// composites the surface that ends the piece: C += T a c, T *= 1 - a.
// A segment crosses v when (s0 >= v) != (s1 >= v). An end on a face the
// cell shares with another (bit k of the centroid texel's w: face k) within
// isoSnap of v is taken as on it, so that two cells computing their shared
// face's scalar each in its own rounding count the crossing once; an end
// on the mesh's boundary, a clipping plane or an opaque surface is not
// (no other cell would count a crossing it dropped).
uniform float isoValues[PT_ISOSURFACES]; // mapped as the scalars, increasing
uniform vec4 isoColors[PT_ISOSURFACES];  // premultiplied colour a c, opacity a
uniform float isoSnap;

struct IsoWalk
{
  float s0, s1, length; // the whole segment
  int index;            // the surface ending the current piece, -1 none
  int next;             // the next surface to cross
  int left;             // crossings left
  int step;             // +1 for a rising scalar, -1 falling
  float u;              // where the current piece starts, fraction of the segment
};

float IsoSnapped(float s, int face, int interior)
{
  if (face < 0 || ((interior >> face) & 1) == 0)
  {
    return s;
  }
  for (int i = 0; i < PT_ISOSURFACES; ++i)
  {
    s = abs(s - isoValues[i]) <= isoSnap ? isoValues[i] : s;
  }
  return s;
}

IsoWalk IsoBegin(int cell, float s0, float s1, float length)
{
  int interior = int(CellTexel(cell, 5).w);
  IsoWalk w;
  w.s0 = s0;
  w.s1 = s1;
  w.length = length;
  w.index = -1;
  w.u = 0.0;
  float a = IsoSnapped(s0, cellEntryFace, interior);
  float b = IsoSnapped(s1, cellExitFace, interior);
  float lo = min(a, b);
  float hi = max(a, b);
  // Crossed: lo < v <= hi, i.e. indices [first, last).
  int first = 0;
  int last = 0;
  for (int i = 0; i < PT_ISOSURFACES; ++i)
  {
    first += isoValues[i] <= lo ? 1 : 0;
    last += isoValues[i] <= hi ? 1 : 0;
  }
  w.left = lo < hi ? last - first : 0;
  w.step = b > a ? 1 : -1;
  w.next = b > a ? first : last - 1;
  return w;
}

// The next piece in sFront, sBack and length: false (the three left as
// they are) when the segment is done, or nothing behind T can show.
bool IsoNext(inout IsoWalk w, float T, inout float sFront, inout float sBack, inout float length)
{
  if (w.left < 0 || T < 1e-7)
  {
    return false;
  }
  float u1 = 1.0;
  sFront = w.index < 0 ? w.s0 : isoValues[w.index];
  sBack = w.s1;
  w.index = -1;
  if (w.left > 0)
  {
    w.index = w.next;
    sBack = isoValues[w.index];
    u1 = clamp((sBack - w.s0) / (w.s1 - w.s0), w.u, 1.0);
    w.next += w.step;
  }
  length = w.length * (u1 - w.u);
  w.u = u1;
  w.left -= 1;
  return true;
}

// The surface ending the piece just walked, over what is behind it.
void IsoComposite(IsoWalk w, inout vec3 C, inout float T)
{
  if (w.index >= 0)
  {
    vec4 c = isoColors[w.index];
    C += T * c.rgb;
    T *= 1.0 - c.a;
  }
}
