#include "ptABuffer.h"

#include "ptEarlyRayTermination.h"
#include "ptGLError.h"
#include "ptOrderCheck.h"

#include "vtkObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

// Shaders, embedded at build time from glsl/.
#include "ptABufferDec.h"
#include "ptABufferFS.h"
#include "ptABufferResolveCS.h"

#include <algorithm>
#include <string>

namespace pt
{

//------------------------------------------------------------------------------
vtkShaderProgram* ABuffer::ReadyProgram(
  vtkOpenGLRenderWindow* renWin, const char* vertex, const char* fragment, bool abuffer)
{
  std::string vs = vertex;
  std::string fs = fragment;
  if (abuffer)
  {
    vtkShaderProgram::Substitute(vs, "//VTK::System::Dec", "#version 430 core");
    vtkShaderProgram::Substitute(fs, "//VTK::System::Dec", "#version 430 core");
    vtkShaderProgram::Substitute(fs, "//PT::Output::Dec", ptABufferFS);
    vtkShaderProgram::Substitute(fs, "//PT::ABuffer::Dec", ptABufferDec);
  }
  else if (const OrderCheck* check = OrderCheck::GetActive())
  {
    // Blend, and check the order (ptOrderCheck.h); front to back where
    // early ray termination is on (ptEarlyRayTermination.h).
    check->BindOutput(vs, fs, EarlyRayTermination::GetActive() != nullptr);
  }
  else if (const EarlyRayTermination* termination = EarlyRayTermination::GetActive())
  {
    termination->BindOutput(vs, fs);
  }
  else
  {
    vtkShaderProgram::Substitute(fs, "//PT::Output::Dec",
      "//VTK::Output::Dec\n#define PT_OUTPUT(c, key, entry, exit, depthError) gl_FragData[0] = c");
  }
  return renWin->GetShaderCache()->ReadyShaderProgram(vs.c_str(), fs.c_str(), "");
}

//------------------------------------------------------------------------------
// An overflow is remembered with what decides the fragment count but the
// view: the fragments follow the camera (a zoom out can make them fit), so
// the A-buffer is tried again every RetryInterval-th frame.
bool ABuffer::ShouldTry(std::uint64_t mesh, std::uint64_t colors, int width, int height, int budgetMiB)
{
  Overflow& o = this->LastOverflow;
  if (!o.Valid || o.Mesh != mesh || o.Colors != colors || o.Size[0] != width || o.Size[1] != height ||
    o.Budget != budgetMiB)
  {
    o.Valid = false;
    return true;
  }
  if (++o.FramesSince >= RetryInterval)
  {
    o.FramesSince = 0;
    return true;
  }
  return false;
}

void ABuffer::NoteOverflow(std::uint64_t mesh, std::uint64_t colors, int width, int height, int budgetMiB)
{
  Overflow& o = this->LastOverflow;
  o.Valid = true;
  o.Mesh = mesh;
  o.Colors = colors;
  o.Size[0] = width;
  o.Size[1] = height;
  o.Budget = budgetMiB;
  o.FramesSince = 0;
}

void ABuffer::ForgetOverflow()
{
  this->LastOverflow.Valid = false;
}

std::size_t ABuffer::BudgetNodes(int budgetMiB)
{
  return static_cast<std::size_t>(budgetMiB) * 1024 * 1024 / NodeBytes;
}

//------------------------------------------------------------------------------
// The order-independent mode, first pass: empty lists, zero counters. Each
// allocation is checked as it is made (ptGLError.h): a failed one leaves the
// buffer without storage, and the frame drawn into it would be wrong.
bool ABuffer::Begin(int width, int height, int budgetMiB, std::size_t lastFragments,
  vtkObject* owner, const int region[4])
{
  const int whole[4] = { 0, 0, width, height };
  std::copy(region ? region : whole, (region ? region : whole) + 4, this->Region);
  if (!this->Heads)
  {
    GLuint buffers[3];
    glGenBuffers(3, buffers);
    this->Heads = buffers[0];
    this->Counters = buffers[1];
    this->Nodes = buffers[2];
  }
  const std::size_t budgetNodes = BudgetNodes(budgetMiB);
  if (this->Size[0] != width || this->Size[1] != height)
  {
    const std::size_t headBytes = sizeof(GLuint) * static_cast<std::size_t>(width) * height;
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Heads);
    glBufferData(
      GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(headBytes), nullptr, GL_DYNAMIC_DRAW);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Counters);
    glBufferData(GL_SHADER_STORAGE_BUFFER, 3 * sizeof(GLuint), nullptr, GL_DYNAMIC_DRAW);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    if (!CheckGLErrors(owner, "allocating the A-buffer's list heads", headBytes))
    {
      this->ForgetStorage();
      return false;
    }
    this->Size[0] = width;
    this->Size[1] = height;
  }
  // Start at 8 fragments a pixel; grown from the last frame's count.
  std::size_t wanted = std::max<std::size_t>(this->Capacity,
    std::min<std::size_t>(budgetNodes, static_cast<std::size_t>(8) * width * height));
  if (lastFragments > wanted)
  {
    wanted = std::min<std::size_t>(budgetNodes, 2 * lastFragments);
  }
  if (wanted != this->Capacity)
  {
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Nodes);
    glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(wanted * NodeBytes), nullptr,
      GL_DYNAMIC_DRAW);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    if (!CheckGLErrors(owner, "allocating the A-buffer's fragment storage", wanted * NodeBytes))
    {
      this->ForgetStorage();
      return false;
    }
    this->Capacity = wanted;
  }
  const GLuint empty = 0xFFFFFFFFu;
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Heads);
  glClearBufferData(GL_SHADER_STORAGE_BUFFER, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &empty);
  const GLuint zero[3] = { 0, 0, 0 };
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Counters);
  glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(zero), zero);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, this->Heads);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, this->Counters);
  glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, 0, this->Counters);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, this->Nodes);
  return true;
}

void ABuffer::SetUniforms(vtkShaderProgram* program) const
{
  program->SetUniformi("abufferWidth", this->Size[0]);
  glUniform1ui(program->FindUniform("abufferCapacity"), static_cast<GLuint>(this->Capacity));
}

//------------------------------------------------------------------------------
// The order-independent mode, second pass: sort and composite every pixel's
// list into the float colour buffer; a frame whose fragments did not fit is
// flagged so that it is drawn again in cell order.
ABuffer::Outcome ABuffer::Resolve(
  vtkOpenGLRenderWindow* renWin, vtkTextureObject* color, int budgetMiB, vtkObject* owner)
{
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_ATOMIC_COUNTER_BARRIER_BIT);
  GLuint counters[3] = { 0, 0, 0 };
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Counters);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(counters), counters);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  this->Fragments = counters[0];
  if (counters[1] > 0 || counters[0] > this->Capacity)
  {
    if (this->Capacity >= BudgetNodes(budgetMiB))
    {
      vtkWarningWithObjectMacro(owner,
        "The A-buffer needs " << counters[0] << " fragments ("
                              << (counters[0] * static_cast<double>(NodeBytes) / (1024 * 1024))
                              << " MiB), over the budget of " << budgetMiB
                              << " MiB: this frame is drawn in cell order.");
      return Outcome::FallBack;
    }
    return Outcome::Grow; // Begin grows the storage from GetFragments()
  }
  if (!this->BuildResolveProgram(owner))
  {
    return Outcome::Failed;
  }
  const int* region = this->Region;
  renWin->GetShaderCache()->ReleaseCurrentShader();
  glUseProgram(this->ResolveProgram);
  glUniform1i(glGetUniformLocation(this->ResolveProgram, "abufferWidth"), this->Size[0]);
  glUniform4i(glGetUniformLocation(this->ResolveProgram, "region"), region[0], region[1],
    region[0] + region[2], region[1] + region[3]);
  glBindImageTexture(0, color->GetHandle(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
  glDispatchCompute((region[2] + 7) / 8, (region[3] + 7) / 8, 1);
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
    GL_FRAMEBUFFER_BARRIER_BIT);
  glBindImageTexture(0, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
  glUseProgram(0);
  if (!CheckGLErrors(owner, "resolving the A-buffer"))
  {
    return Outcome::Failed;
  }
  // A pixel with more fragments than the resolve can sort would lose its
  // farthest ones: draw the frame in cell order instead.
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Counters);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(counters), counters);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  if (counters[2] > 0)
  {
    vtkWarningWithObjectMacro(owner, << counters[2]
                                     << " pixels have more fragments than the A-buffer resolve "
                                     << "sorts: this frame is drawn in cell order.");
    return Outcome::FallBack;
  }
  return Outcome::Resolved;
}

// VTK 9.2's shader classes have no compute stage: compiled here, once.
bool ABuffer::BuildResolveProgram(vtkObject* owner)
{
  if (this->ResolveProgram)
  {
    return true;
  }
  GLuint shader = glCreateShader(GL_COMPUTE_SHADER);
  std::string resolveSource = ptABufferResolveCS;
  vtkShaderProgram::Substitute(resolveSource, "//PT::ABuffer::Dec", ptABufferDec);
  const char* source = resolveSource.c_str();
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint compiled = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
  GLuint program = glCreateProgram();
  glAttachShader(program, shader);
  glLinkProgram(program);
  GLint linked = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  glDeleteShader(shader);
  if (!compiled || !linked)
  {
    char log[2048] = "";
    glGetProgramInfoLog(program, sizeof(log), nullptr, log);
    glDeleteProgram(program);
    vtkErrorWithObjectMacro(owner, "Could not build the A-buffer resolve shader: " << log);
    return false;
  }
  this->ResolveProgram = program;
  return true;
}

// After a failed allocation: no storage is assumed, so the next Begin
// allocates again (the buffer names stay).
void ABuffer::ForgetStorage()
{
  this->Capacity = 0;
  this->Size[0] = this->Size[1] = 0;
}

void ABuffer::ReleaseGraphicsResources()
{
  if (this->Heads)
  {
    GLuint buffers[3] = { this->Heads, this->Counters, this->Nodes };
    glDeleteBuffers(3, buffers);
    this->Heads = this->Counters = this->Nodes = 0;
    this->Capacity = 0;
    this->Size[0] = this->Size[1] = 0;
  }
  if (this->ResolveProgram)
  {
    glDeleteProgram(this->ResolveProgram);
    this->ResolveProgram = 0;
  }
}

} // namespace pt
