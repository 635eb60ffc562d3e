/**
 * @file ptGLError.h
 * @brief OpenGL errors as the mapper's errors: one check, used after every
 * allocation, upload and drawing of the mapper's passes.
 *
 * OpenGL reports a failed allocation (GL_OUT_OF_MEMORY: glBufferData of an
 * A-buffer larger than the driver can give, a texture buffer for the cells
 * of a large mesh) only through its error flags; the call itself returns
 * nothing, and the buffer is left without storage, so a frame drawn with it
 * is wrong. VTK's own calls read and clear those flags as they go (its
 * build here reports them as warnings), so the check must come right after
 * the call that allocates, not once after the frame. CheckGLErrors reads
 * every flag set since the last check; when any was, it reports one error
 * on `owner` (vtkErrorWithObjectMacro: an ErrorEvent, which ptrender turns
 * into its one error line and exit status 1) naming what was being done,
 * and returns false: the caller stops the frame, and the mapper composites
 * none of it (vtkPTVolumeMapper::GetLastRenderFailed). Reading the flags
 * does not wait for the GPU on the drivers the project runs on, and the
 * checks come a few times a frame (once per batch of 262,144 cells at most).
 */
#ifndef ptGLError_h
#define ptGLError_h

#include <cstddef>

class vtkObject;

namespace pt
{

/**
 * False, with one error on owner, when OpenGL has an error flag set:
 * "OpenGL error GL_OUT_OF_MEMORY (out of memory) <what>[ (N MiB)]: the
 * frame is not drawn." bytes, when not 0, is the size being allocated.
 */
bool CheckGLErrors(vtkObject* owner, const char* what, std::size_t bytes = 0);

/// Clears the flags (those another renderer's calls left), so that the next check names ours.
void ClearGLErrors();

/// "GL_OUT_OF_MEMORY (out of memory)", ... for an OpenGL error code.
const char* GLErrorName(unsigned int code);

} // namespace pt

#endif
