#include "ptOrderCheck.h"

#include "ptEarlyRayTermination.h"
#include "ptGLError.h"

#include "vtkShaderProgram.h"

// Shaders, embedded at build time from glsl/.
#include "ptOrderCheckFS.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <sstream>
#include <vector>

namespace pt
{

thread_local const OrderCheck* OrderCheck::Active = nullptr;

//------------------------------------------------------------------------------
// The check compares each fragment with the fragments its pixel composited
// before it, so those must have run their check before it: in primitive
// order. Blending is ordered by OpenGL, and so is framebuffer fetch
// (GL_EXT_shader_framebuffer_fetch: a fragment reads the values the
// fragments before it in primitive order left); image atomics are not,
// except:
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
  if (GLEW_EXT_shader_framebuffer_fetch)
  {
    return Guarantee::FramebufferFetch;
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
    case Guarantee::FramebufferFetch:
      return "framebuffer fetch";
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
  this->Violations.Allocate();
  const bool fetch = guarantee == Guarantee::FramebufferFetch;
  if (this->Size[0] != width || this->Size[1] != height || (fetch != (this->FetchTexture != 0)))
  {
    this->ReleaseStorage();
    if (fetch)
    {
      glGenTextures(1, &this->FetchTexture);
      glBindTexture(GL_TEXTURE_2D, this->FetchTexture);
      glTexStorage2D(GL_TEXTURE_2D, 1, GL_RG32F, width, height);
    }
    else
    {
      glGenTextures(2, this->Images);
      for (GLuint image : this->Images)
      {
        glBindTexture(GL_TEXTURE_2D, image);
        glTexStorage2D(GL_TEXTURE_2D, 1, GL_R32UI, width, height);
      }
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    this->Size[0] = width;
    this->Size[1] = height;
  }
  // A failed allocation (ptGLError.h): no check this frame, and the frame
  // fails (TakeFailure); the next Begin allocates again.
  if (!CheckGLErrors(owner, "allocating the order check's counter and per-pixel values",
        8 * static_cast<std::size_t>(width) * height))
  {
    this->ReleaseGraphicsResources();
    this->Failed = true;
    return false;
  }
  this->Violations.Begin();
  if (fetch)
  {
    // The second draw buffer of the bound target, written as it is read
    // (no blending): no fragment yet, nothing out of order.
    glFramebufferTexture2D(
      GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, this->FetchTexture, 0);
    const GLenum buffers[2] = { GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1 };
    glDrawBuffers(2, buffers);
    const GLfloat empty[4] = { std::numeric_limits<float>::infinity(), 0.0f, 0.0f, 0.0f };
    glClearBufferfv(GL_COLOR, 1, empty);
    this->BlendWasOn = glIsEnabledi(GL_BLEND, 1) == GL_TRUE;
    glDisablei(GL_BLEND, 1);
  }
  else
  {
    // No fragment yet: above every depth's bits; no opacity out of order.
    const GLuint empty = 0xFFFFFFFFu, zero = 0;
    glClearTexImage(this->Images[0], 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &empty);
    glClearTexImage(this->Images[1], 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
    // Image units 1 and 2: the A-buffer's resolve uses unit 0.
    glBindImageTexture(1, this->Images[0], 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
    glBindImageTexture(2, this->Images[1], 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  }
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
  const GLuint violations = this->Violations.Finish();
  if (this->Kind == Guarantee::FramebufferFetch)
  {
    const GLenum buffer = GL_COLOR_ATTACHMENT0;
    glDrawBuffers(1, &buffer);
    glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, 0, 0);
    if (this->BlendWasOn)
    {
      glEnablei(GL_BLEND, 1);
    }
  }
  else
  {
    glBindImageTexture(1, 0, 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
    glBindImageTexture(2, 0, 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  }
  return violations;
}

//------------------------------------------------------------------------------
void OrderCheck::GetViolationRegion(int region[4]) const
{
  const int width = this->Size[0], height = this->Size[1];
  const std::size_t pixels = static_cast<std::size_t>(width) * height;
  // Per pixel: is its opacity out of order past the threshold?
  std::vector<unsigned char> violated(pixels, 0);
  if (this->FetchTexture)
  {
    std::vector<float> values(2 * pixels);
    glBindTexture(GL_TEXTURE_2D, this->FetchTexture);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RG, GL_FLOAT, values.data());
    for (std::size_t i = 0; i < pixels; ++i)
    {
      violated[i] = values[2 * i + 1] >= static_cast<float>(ViolationOpacity);
    }
  }
  else if (this->Images[1])
  {
    glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
    std::vector<GLuint> values(pixels);
    glBindTexture(GL_TEXTURE_2D, this->Images[1]);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, values.data());
    const GLuint threshold = static_cast<GLuint>(ViolationOpacity * 16777216.0);
    for (std::size_t i = 0; i < pixels; ++i)
    {
      violated[i] = values[i] >= threshold;
    }
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  int lo[2] = { width, height }, hi[2] = { -1, -1 };
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      if (violated[static_cast<std::size_t>(y) * width + x])
      {
        lo[0] = std::min(lo[0], x);
        lo[1] = std::min(lo[1], y);
        hi[0] = std::max(hi[0], x);
        hi[1] = std::max(hi[1], y);
      }
    }
  }
  region[0] = hi[0] < 0 ? 0 : lo[0];
  region[1] = hi[0] < 0 ? 0 : lo[1];
  region[2] = hi[0] < 0 ? 0 : hi[0] - lo[0] + 1;
  region[3] = hi[0] < 0 ? 0 : hi[1] - lo[1] + 1;
}

//------------------------------------------------------------------------------
// GLSL 4.30 for image atomics and binding qualifiers; the interlock
// extension where it gives the order.
void OrderCheck::BindOutput(std::string& vertex, std::string& fragment, bool frontToBack) const
{
  vtkShaderProgram::Substitute(vertex, "//VTK::System::Dec", "#version 430 core");
  std::string header = "#version 430 core";
  std::string output = ptOrderCheckFS;
  if (this->Kind == Guarantee::FramebufferFetch)
  {
    header = "#version 430 core\n#extension GL_EXT_shader_framebuffer_fetch : require\n"
             "#define PT_FRAMEBUFFER_FETCH 1";
  }
  else if (this->Kind == Guarantee::Interlock)
  {
    header = "#version 430 core\n#extension GL_ARB_fragment_shader_interlock : require\n"
             "#define PT_INTERLOCK 1";
  }
  if (frontToBack)
  {
    header += EarlyRayTermination::GetDefines() + "\n#define PT_ORDER_CHECK 1";
    output = EarlyRayTermination::GetDeclarations() + ("\n" + output);
  }
  std::ostringstream threshold;
  threshold.precision(9);
  threshold << "\n#define PT_VIOLATION_OPACITY " << std::fixed << ViolationOpacity;
  vtkShaderProgram::Substitute(fragment, "//VTK::System::Dec", header + threshold.str());
  vtkShaderProgram::Substitute(fragment, "//PT::Output::Dec", output);
}

void OrderCheck::ReleaseGraphicsResources()
{
  if (Active == this)
  {
    Active = nullptr;
  }
  this->ReleaseStorage();
  this->Violations.Release();
}

void OrderCheck::ReleaseStorage()
{
  if (this->Images[0])
  {
    glDeleteTextures(2, this->Images);
    this->Images[0] = this->Images[1] = 0;
  }
  if (this->FetchTexture)
  {
    glDeleteTextures(1, &this->FetchTexture);
    this->FetchTexture = 0;
  }
  this->Size[0] = this->Size[1] = 0;
}

} // namespace pt
