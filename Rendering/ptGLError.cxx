#include "ptGLError.h"

#include "vtkObject.h"
#include "vtkSetGet.h"
#include "vtk_glew.h"

#include <sstream>
#include <string>

namespace pt
{
namespace
{
// OpenGL keeps at most one flag per kind of error; 16 reads drain any driver.
constexpr int MaxFlags = 16;
}

const char* GLErrorName(unsigned int code)
{
  switch (code)
  {
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY (out of memory)";
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM (invalid enum)";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE (invalid value)";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION (invalid operation)";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION (invalid framebuffer operation)";
    case GL_STACK_OVERFLOW:
      return "GL_STACK_OVERFLOW (stack overflow)";
    case GL_STACK_UNDERFLOW:
      return "GL_STACK_UNDERFLOW (stack underflow)";
    default:
      return "an unknown OpenGL error";
  }
}

bool CheckGLErrors(vtkObject* owner, const char* what, std::size_t bytes)
{
  GLenum code = glGetError();
  if (code == GL_NO_ERROR)
  {
    return true;
  }
  std::string names;
  for (int i = 0; i < MaxFlags && code != GL_NO_ERROR; ++i, code = glGetError())
  {
    names += (names.empty() ? "" : ", ");
    names += GLErrorName(code);
  }
  std::ostringstream size;
  if (bytes > 0)
  {
    size << " (" << static_cast<double>(bytes) / (1024.0 * 1024.0) << " MiB)";
  }
  vtkErrorWithObjectMacro(owner, "OpenGL error " << names << " " << what << size.str()
                                                 << ": the frame is not drawn.");
  return false;
}

void ClearGLErrors()
{
  for (int i = 0; i < MaxFlags && glGetError() != GL_NO_ERROR; ++i)
  {
  }
}

} // namespace pt
