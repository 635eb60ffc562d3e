/**
 * @file ptMapperMethod.h
 * @brief ptrender's Method through vtkPTVolumeMapper in the View's offscreen window.
 *
 * The first frame shows a progress bar for the MPVO sort's face adjacency
 * (most of a large mesh's first frame) and, with --raw, captures the
 * mapper's float image of the volume, composited over the background here;
 * the frames after it are timed without that readback. The PNG is the 8-bit
 * window. Needs an X display when VTK renders through X (vtkXOpenGLRenderWindow
 * would abort without one): Error(1, ...) at construction.
 */
#ifndef ptMapperMethod_h
#define ptMapperMethod_h

#include "ptMethod.h"

#include <memory>

namespace ptrender
{
/// The mapper of `view`; its VTK errors go to `diagnostics`.
std::unique_ptr<Method> NewMapperMethod(
  const Options& options, View& view, Diagnostics& diagnostics);
} // namespace ptrender

#endif
