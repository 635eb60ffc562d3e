// The pixel ray's segment through one tetrahedron, shared by the fragment
// shaders that draw the exact method's primitives (pt::ExactPass): the
// exact method's (ptExactFS.glsl) and the intensity modes'
// (ptIntensityFS.glsl). ExactPass::Begin substitutes it for //PT::CellRay::Dec.
//
// The fragment's ray comes from its pixel centre alone (not from where the
// primitive drawn lies), so any primitive covering the pixel serves: the
// ray enters the cell at the last plane it crosses inwards (or at the near
// clipping plane) and leaves it at the first plane it crosses outwards (or
// at the far clipping plane, or at the opaque surface drawn before). The
// scalar is linear along the segment.

// PT_CELL_TEXELS texels per cell: 4 planes, gradient, centroid, and with
// PT_SMOOTH_GRADIENT (9) the smoothed gradient's affine map about the
// centroid, one texel per component (ptPointGradients.h); cellsPerChunk
// cells a buffer (one buffer holds at most the driver's limit of texels).
uniform samplerBuffer tetData0;
uniform samplerBuffer tetData1;
uniform samplerBuffer tetData2;
uniform samplerBuffer tetData3;
uniform int cellsPerChunk;
uniform sampler2D sceneDepth;      // opaque geometry's depth, window sized
uniform mat4 clipToWorld;
// Everything about the camera relative to the mesh centre (ptExactPass.cxx):
uniform mat3 pixelOrigin;          // (NDC x, y, 1) -> where the pixel's ray crosses the
                                   // plane through the mesh centre normal to viewDirection
uniform mat3 pixelDirection;       // (NDC x, y, 1) -> the ray's direction (perspective)
uniform vec4 viewport;             // x, y, width, height of the renderer
uniform vec3 viewDirection;        // direction of projection, unit
uniform int parallelProjection;
uniform float nearOffset;          // the clipping planes' distances along viewDirection
uniform float farOffset;           // from the mesh centre's plane (negative: in front)

// Texel k (0 to PT_CELL_TEXELS - 1) of a cell. PT_CELL_CHUNKS, the number of buffers in
// use, is defined by ExactPass::Begin: with one (every mesh below the
// driver's limit) a single fetch, as llvmpipe runs every branch of the
// chain below for every fragment.
vec4 CellTexel(int cell, int k)
{
#if PT_CELL_CHUNKS == 1
  return texelFetch(tetData0, PT_CELL_TEXELS * cell + k);
#else
  int chunk = cell / cellsPerChunk;
  int texel = PT_CELL_TEXELS * (cell - chunk * cellsPerChunk) + k;
  if (chunk == 0)
  {
    return texelFetch(tetData0, texel);
  }
  if (chunk == 1)
  {
    return texelFetch(tetData1, texel);
  }
  if (chunk == 2)
  {
    return texelFetch(tetData2, texel);
  }
  return texelFetch(tetData3, texel);
#endif
}

#ifdef PT_SMOOTH_GRADIENT
// The midpoint of CellSegment's segment, relative to the cell's centroid:
// where the smoothed gradient lights the segment (ptPointGradients.h).
vec3 cellMidpoint = vec3(0.0);
#endif

#ifdef PT_ISOSURFACES
// The faces CellSegment's segment enters and leaves by (k: the face
// opposite vertex k), -1 where a clipping plane or an opaque surface ends it.
int cellEntryFace = -1;
int cellExitFace = -1;
#endif

// The segment of this fragment's pixel ray in `cell`: its scalars at the
// front and the back (the GPU's mapped scalars), its world length, and the
// depths of its ends along viewDirection from the mesh centre's plane (the
// A-buffer sorts a pixel's segments by the back's: cells do not overlap;
// the order check takes both); false when the ray misses the cell or the
// segment is empty.
bool CellSegment(int cell, out float sFront, out float sBack, out float segmentLength,
  out float entryDepth, out float exitDepth)
{
  vec2 ndcXY = 2.0 * gl_FragCoord.xy / viewport.zw - 1.0;
  vec3 dir = (parallelProjection != 0) ? viewDirection
                                        : normalize(pixelDirection * vec3(ndcXY, 1.0));
  vec3 origin = pixelOrigin * vec3(ndcXY, 1.0);
  // Relative to the cell's centroid c, distances along the ray from the
  // ray's point o nearest c: small numbers that keep thin cells' digits.
  vec3 c = CellTexel(cell, 5).xyz;
  vec3 q = origin - c;
  vec3 o = q - dot(q, dir) * dir; // o - c

  // Inside the cell every plane's signed distance is negative. Branch
  // free (llvmpipe runs both sides of a branch): t is not used where nd is 0.
  float tEnter = -3.0e38;
  float tExit = 3.0e38;
  bool outside = false;
  for (int k = 0; k < 4; ++k)
  {
    vec4 plane = CellTexel(cell, k);
    float nd = dot(plane.xyz, dir);
    float dist = dot(plane.xyz, o) + plane.w;
    float t = -dist / nd;
#ifdef PT_ISOSURFACES
    cellExitFace = (nd > 0.0 && t < tExit) ? k : cellExitFace;
    cellEntryFace = (nd < 0.0 && t > tEnter) ? k : cellEntryFace;
#endif
    tExit = (nd > 0.0) ? min(tExit, t) : tExit;
    tEnter = (nd < 0.0) ? max(tEnter, t) : tEnter;
    outside = outside || (nd == 0.0 && dist > 0.0); // parallel to a face, outside it
  }
  // Nothing outside the clipping range is seen.
  vec3 oFromCenter = c + o;
  float depthRate = dot(viewDirection, dir); // > 0: depth gained per unit along the ray
#ifdef PT_ISOSURFACES
  cellEntryFace = (nearOffset - dot(viewDirection, oFromCenter)) / depthRate > tEnter ? -1 : cellEntryFace;
  cellExitFace = (farOffset - dot(viewDirection, oFromCenter)) / depthRate < tExit ? -1 : cellExitFace;
#endif
  tEnter = max(tEnter, (nearOffset - dot(viewDirection, oFromCenter)) / depthRate);
  tExit = min(tExit, (farOffset - dot(viewDirection, oFromCenter)) / depthRate);
#ifdef PT_SCENE_DEPTH
  // An opaque surface ends the segment (only compiled in where the scene
  // has opaque geometry: FrameState::OpaqueScene).
  float opaque = texelFetch(sceneDepth, ivec2(gl_FragCoord.xy), 0).r;
  if (opaque < 1.0)
  {
    vec4 w = clipToWorld * vec4(ndcXY, 2.0 * opaque - 1.0, 1.0);
#ifdef PT_ISOSURFACES
    cellExitFace = dot((w.xyz / w.w - c) - o, dir) < tExit ? -1 : cellExitFace;
#endif
    tExit = min(tExit, dot((w.xyz / w.w - c) - o, dir));
  }
#endif
  if (outside || tEnter >= tExit)
  {
    return false;
  }
  vec4 gradient = CellTexel(cell, 4);
#ifdef PT_SMOOTH_GRADIENT
  cellMidpoint = o + 0.5 * (tEnter + tExit) * dir;
#endif
  sFront = dot(gradient.xyz, o + tEnter * dir) + gradient.w;
  sBack = dot(gradient.xyz, o + tExit * dir) + gradient.w;
  segmentLength = tExit - tEnter;
  entryDepth = dot(viewDirection, oFromCenter + tEnter * dir);
  exitDepth = dot(viewDirection, oFromCenter + tExit * dir);
  return true;
}
