/**
 * @file ptReferenceMethod.h
 * @brief ptrender's Method through vtkPTReferenceRenderer (--method reference).
 *
 * The exact CPU ray caster renders the same scene as the mapper would: the
 * same tetrahedra carrying exactly the values the mapper interpolates (the
 * component or the magnitude, cell data averaged to the points first), the
 * View's property, opacity model, background (the grid of
 * --background-grid as an opaque layer) and camera. It needs no display.
 * Every frame, the first included, shows a progress bar; the first frame's
 * time includes preparing the mesh.
 */
#ifndef ptReferenceMethod_h
#define ptReferenceMethod_h

#include "ptMethod.h"

#include <memory>

namespace ptrender
{
struct Mesh;

/// The reference for `mesh` as `view` shows it; its VTK errors go to `diagnostics`.
std::unique_ptr<Method> NewReferenceMethod(
  const Options& options, const Mesh& mesh, View& view, Diagnostics& diagnostics);
} // namespace ptrender

#endif
