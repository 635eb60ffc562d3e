#include "ptAtomicCounter.h"

namespace pt
{

void AtomicCounter::Allocate()
{
  if (!this->Buffer)
  {
    glGenBuffers(1, &this->Buffer);
    glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, this->Buffer);
    glBufferData(GL_ATOMIC_COUNTER_BUFFER, sizeof(GLuint), nullptr, GL_DYNAMIC_READ);
    glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, 0);
  }
}

void AtomicCounter::Begin()
{
  this->Allocate();
  const GLuint zero = 0;
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, this->Buffer);
  glBufferSubData(GL_ATOMIC_COUNTER_BUFFER, 0, sizeof(zero), &zero);
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, 0);
  glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, this->Binding, this->Buffer);
  glMemoryBarrier(GL_ATOMIC_COUNTER_BARRIER_BIT);
}

GLuint AtomicCounter::Finish()
{
  if (!this->Buffer)
  {
    return 0;
  }
  glMemoryBarrier(GL_ATOMIC_COUNTER_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  GLuint count = 0;
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, this->Buffer);
  glGetBufferSubData(GL_ATOMIC_COUNTER_BUFFER, 0, sizeof(count), &count);
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, 0);
  glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, this->Binding, 0);
  return count;
}

void AtomicCounter::Release()
{
  if (this->Buffer)
  {
    glDeleteBuffers(1, &this->Buffer);
    this->Buffer = 0;
  }
}

} // namespace pt
