/**
 * @file ptMesh.h
 * @brief The mesh ptrender renders: read (a file, or the built-in scene),
 * its scalars chosen, then tetrahedralized; each stage reported.
 *
 * These are the first two stages of a run. Reading fails with status 2 for
 * what the user gave (the reader's own error, an unknown array, a component
 * that does not exist) and 1 for the built-in scene; tetrahedralizing with 2
 * when there are no 3-D cells and 1 for a VTK error.
 */
#ifndef ptMesh_h
#define ptMesh_h

#include "ptInput.h" // For ScalarChoice

#include "vtkSmartPointer.h"

#include <ostream>
#include <string>

class vtkDataSet;
class vtkPTTetrahedralize;
class vtkUnstructuredGrid;

namespace ptrender
{
class Diagnostics;
struct Options;

struct Mesh
{
  vtkSmartPointer<vtkDataSet> Data; ///< as read
  bool BuiltIn = false;             ///< the built-in scene (no --input)
  std::string Where;                ///< the file name or "built-in scene", to begin messages
  ScalarChoice Scalars;             ///< the array to render (in Data)
  std::string ScalarLabel;          ///< "'name'" or "(unnamed)"
  double Range[2] = { 0, 1 };       ///< of the component rendered (of component 0 for magnitude)
  /// Its output, the tetrahedra, feeds the mapper (null before Tetrahedralize).
  vtkSmartPointer<vtkPTTetrahedralize> Tetrahedralizer;

  vtkUnstructuredGrid* Tetrahedra() const;
};

/// Reads --input (or makes the built-in scene) and chooses --scalar / --component; reports "read".
Mesh ReadMesh(const Options& options, Diagnostics& diagnostics, std::ostream& report);

/// Splits the mesh into tetrahedra (vtkPTTetrahedralize, with a progress bar); reports it.
void Tetrahedralize(Mesh& mesh, Diagnostics& diagnostics, std::ostream& report);

} // namespace ptrender

#endif
