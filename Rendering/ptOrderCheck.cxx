#include "ptOrderCheck.h"

#include "ptGLError.h"

#include "vtkShaderProgram.h"

// Shaders, embedded at build time from glsl/.
#include "ptOrderCheckFS.h"

#include <cstring>

namespace pt
{

thread_local const OrderCheck* OrderCheck::Active = nullptr;

//------------------------------------------------------------------------------
// The check compares each fragment with the fragments its pixel composited
// before it, so those must have run their check before it: in primitive
// order. Blending is ordered by OpenGL, image atomics are not, except:
//  - with GL_ARB_fragment_shader_interlock, whose pixel_interlock_ordered
//    critical section runs the overlapping fragments of a pixel one at a
//    time in primitive order;
//  - on Mesa's llvmpipe (read in Mesa's src/gallium/drivers/llvmpipe, the
//    bminor/mesa-mesa mirror: lp_rast.c at 2eb45daa9c86, lp_scene.h at
//    30455e071c66): setup bins every triangle into the command list of
//    each 64x64 tile it touches, appending at the list's tail in
//    submission order (lp_scene_bin_command, lp_scene.h);
//    in lp_rast.c each rasterizer thread takes whole bins
//    (rasterize_scene: lp_scene_bin_iter_next) and runs a bin's commands
//    one after the other (rasterize_bin -> tri_rasterize_bin), shading a
//    triangle's 4x4 blocks before the next command; scenes are rasterized
//    one at a time, all threads meeting at a barrier before and after each
//    (thread_function). So a pixel's fragments are shaded on one thread in
//    primitive order, across draws and flushes too.
// Any other context has no such guarantee and the mapper keeps the A-buffer.
OrderCheck::Guarantee OrderCheck::GetGuarantee()
{
  if (!GLEW_VERSION_4_3 || !(GLEW_VERSION_4_4 || GLEW_ARB_clear_texture))
  {
    return Guarantee::None;
  }
  if (GLEW_ARB_fragment_shader_interlock)
  {
    return Guarantee::Interlock;
  }
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  if (renderer && std::strstr(renderer, "llvmpipe"))
  {
    return Guarantee::Llvmpipe;
  }
  return Guarantee::None;
}

const char* OrderCheck::GetGuaranteeName(Guarantee guarantee)
{
  switch (guarantee)
  {
    case Guarantee::Interlock:
      return "fragment shader interlock";
    case Guarantee::Llvmpipe:
      return "llvmpipe";
    default:
      return "none";
  }
}

//------------------------------------------------------------------------------
bool OrderCheck::Begin(int width, int height, Guarantee guarantee, vtkObject* owner)
{
  this->Failed = false;
  if (guarantee == Guarantee::None || width <= 0 || height <= 0)
  {
    return false;
  }
  if (!this->Counter)
  {
    glGenBuffers(1, &this->Counter);
    glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, this->Counter);
    glBufferData(GL_ATOMIC_COUNTER_BUFFER, sizeof(GLuint), nullptr, GL_DYNAMIC_READ);
    glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, 0);
  }
  if (this->Size[0] != width || this->Size[1] != height)
  {
    if (this->Images[0])
    {
      glDeleteTextures(2, this->Images);
    }
    glGenTextures(2, this->Images);
    for (GLuint image : this->Images)
    {
      glBindTexture(GL_TEXTURE_2D, image);
      glTexStorage2D(GL_TEXTURE_2D, 1, GL_R32UI, width, height);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    this->Size[0] = width;
    this->Size[1] = height;
  }
  // A failed allocation (ptGLError.h): no check this frame, and the frame
  // fails (TakeFailure); the next Begin allocates again.
  if (!CheckGLErrors(owner, "allocating the order check's counter and images",
        2 * sizeof(GLuint) * static_cast<std::size_t>(width) * height))
  {
    this->ReleaseGraphicsResources();
    this->Failed = true;
    return false;
  }
  // No fragment yet: above every depth's bits; no opacity out of order.
  const GLuint empty = 0xFFFFFFFFu;
  glClearTexImage(this->Images[0], 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &empty);
  const GLuint none = 0;
  glClearTexImage(this->Images[1], 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &none);
  const GLuint zero = 0;
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, this->Counter);
  glBufferSubData(GL_ATOMIC_COUNTER_BUFFER, 0, sizeof(zero), &zero);
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, 0);
  // Binding points 1 and 2: the A-buffer's counters use atomic binding 0
  // and its resolve image unit 0.
  glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, 1, this->Counter);
  glBindImageTexture(1, this->Images[0], 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  glBindImageTexture(2, this->Images[1], 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_ATOMIC_COUNTER_BARRIER_BIT);
  this->Kind = guarantee;
  Active = this;
  return true;
}

std::uint32_t OrderCheck::Finish()
{
  if (Active == this)
  {
    Active = nullptr;
  }
  if (!this->Counter)
  {
    return 0;
  }
  glMemoryBarrier(GL_ATOMIC_COUNTER_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  GLuint violations = 0;
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, this->Counter);
  glGetBufferSubData(GL_ATOMIC_COUNTER_BUFFER, 0, sizeof(violations), &violations);
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, 0);
  glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, 1, 0);
  glBindImageTexture(1, 0, 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  glBindImageTexture(2, 0, 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  return violations;
}

//------------------------------------------------------------------------------
// GLSL 4.30 for image atomics and binding qualifiers; the interlock
// extension where it gives the order.
void OrderCheck::BindOutput(std::string& vertex, std::string& fragment) const
{
  const bool interlock = this->Kind == Guarantee::Interlock;
  vtkShaderProgram::Substitute(vertex, "//VTK::System::Dec", "#version 430 core");
  vtkShaderProgram::Substitute(fragment, "//VTK::System::Dec",
    interlock ? "#version 430 core\n#extension GL_ARB_fragment_shader_interlock : require\n"
                "#define PT_INTERLOCK 1"
              : "#version 430 core");
  vtkShaderProgram::Substitute(fragment, "//PT::Output::Dec", ptOrderCheckFS);
}

void OrderCheck::ReleaseGraphicsResources()
{
  if (Active == this)
  {
    Active = nullptr;
  }
  if (this->Images[0])
  {
    glDeleteTextures(2, this->Images);
    this->Images[0] = this->Images[1] = 0;
  }
  if (this->Counter)
  {
    glDeleteBuffers(1, &this->Counter);
    this->Counter = 0;
  }
  this->Size[0] = this->Size[1] = 0;
}

} // namespace pt
