//VTK::System::Dec
// Section 2.6: projected-tetrahedra triangles arrive in view coordinates
// (NDC, computed on the CPU in section 2.3), with colour C and opacity alpha
// per vertex. Gouraud shading in screen space, as the paper's hardware did:
// noperspective.
in vec3 ndcPosition;
in vec4 colorAlpha;
// The order check only (ptOrderCheck.h): the cell's front and back depth at
// the vertex, as values linear in screen space (1/depth under perspective,
// depth under parallel projection). On each of a cell's triangles the front
// and the back faces are planar, so interpolating them is exact.
in vec2 frontBack;
noperspective out vec4 vColorAlpha;
noperspective out vec2 vFrontBack;

void main()
{
  vColorAlpha = colorAlpha;
  vFrontBack = frontBack;
  gl_Position = vec4(ndcPosition, 1.0);
}
