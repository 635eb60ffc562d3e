//VTK::System::Dec
// The `exact` method's primitives come in clip coordinates, made per frame
// on the CPU (pt::ExactPass::MakeBatch, ptExactPass.cxx): a cell's covering
// polygon in front of the near plane, its back faces where it reaches
// across the near plane (OpenGL clips those in homogeneous coordinates).
// Each vertex carries its cell; the fragments need nothing else.
in vec4 clipPosition;
in int cellIndex; // an integer attribute: every cell id below 2^31
flat out int vCell;

void main()
{
  vCell = cellIndex;
  gl_Position = clipPosition;
}
