/**
 * @file ptAtomicCounter.h
 * @brief One GLSL atomic_uint's buffer: zeroed and bound before a drawing,
 * read back after it. What the order check counts (violations) and early
 * ray termination counts (skipped fragments) with; each at its own binding
 * point (the A-buffer's counters use binding 0). Raw OpenGL. Internal to
 * the mapper.
 */
#ifndef ptAtomicCounter_h
#define ptAtomicCounter_h

#include "vtk_glew.h"

namespace pt
{

class AtomicCounter
{
public:
  /// binding: the shader's layout(binding = ...) of its atomic_uint.
  explicit AtomicCounter(GLuint binding)
    : Binding(binding)
  {
  }
  AtomicCounter(const AtomicCounter&) = delete;
  AtomicCounter& operator=(const AtomicCounter&) = delete;

  /// The buffer made, if it is not yet (a caller checking OpenGL errors
  /// after its allocations calls this among them).
  void Allocate();
  /// Before a drawing: allocated, zeroed and bound at the binding point.
  void Begin();
  /// After it: the count (0 when never begun); unbound.
  GLuint Finish();
  void Release();

private:
  GLuint Binding;
  GLuint Buffer = 0;
};

} // namespace pt

#endif
