#include "SphereRenderer.h"

#include "SphereInstances.h"

#include "SphereRendererShaders.h" // generated from shaders/*.glsl (CMakeLists.txt)

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
// osmesa.h includes GL/gl.h, which pulls in GL/glext.h with the prototypes of GL 3.3 (libOSMesa
// exports every entry point itself, so no loader is needed).
#include <GL/glext.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <sstream>

namespace paraviz
{
using render::Instance;
using render::MakeInstances;
using render::MakeViewFrame;
using render::Vec3;
using render::ViewFrame;

//------------------------------------------------------------------------------------------------
void Atoms::Clear()
{
  this->Positions.clear();
  this->Radii.clear();
  this->Colors.clear();
}

void Atoms::Reserve(std::size_t n)
{
  this->Positions.reserve(3 * n);
  this->Radii.reserve(n);
  this->Colors.reserve(3 * n);
}

void Atoms::Add(double x, double y, double z, float radius, unsigned char r, unsigned char g,
                unsigned char b)
{
  this->Positions.push_back(x);
  this->Positions.push_back(y);
  this->Positions.push_back(z);
  this->Radii.push_back(radius);
  this->Colors.push_back(r);
  this->Colors.push_back(g);
  this->Colors.push_back(b);
}

void Atoms::Append(const Atoms& other)
{
  this->Positions.insert(this->Positions.end(), other.Positions.begin(), other.Positions.end());
  this->Radii.insert(this->Radii.end(), other.Radii.begin(), other.Radii.end());
  this->Colors.insert(this->Colors.end(), other.Colors.begin(), other.Colors.end());
}

bool Atoms::IsConsistent() const
{
  return this->Positions.size() == 3 * this->Radii.size() &&
    this->Colors.size() == 3 * this->Radii.size();
}

std::array<double, 6> Atoms::GetSphereBounds() const
{
  const double inf = std::numeric_limits<double>::infinity();
  std::array<double, 6> b{ { inf, -inf, inf, -inf, inf, -inf } };
  const std::size_t n = std::min(this->Radii.size(), this->Positions.size() / 3);
  for (std::size_t i = 0; i < n; ++i)
  {
    const double r = this->Radii[i];
    for (int a = 0; a < 3; ++a)
    {
      const double x = this->Positions[3 * i + a];
      b[2 * a] = std::min(b[2 * a], x - r);
      b[2 * a + 1] = std::max(b[2 * a + 1], x + r);
    }
  }
  return b;
}

//------------------------------------------------------------------------------------------------
namespace
{

// Ray-sphere intersection in the sphere's own frame (eye-space axes, origin at the center C):
// q is the point where the pixel's ray crosses the plane at depth dr (perspective; dr = dc unless
// the center is in front of the near plane) or the view plane (parallel), relative to C. All
// quantities are of the order of the radius, so float is enough however far the eye is.

/// A plane offset as the shader compares it: float, infinities as +-FLT_MAX (every finite hit
/// is then inside an unbounded face). Monotonic, so the float planes keep the cuts' order.
float ClipPlane(double offset)
{
  const double big = std::numeric_limits<float>::max();
  return static_cast<float>(std::min(std::max(offset, -big), big));
}

} // namespace

//------------------------------------------------------------------------------------------------
struct SphereRenderer::Internals
{
  /// Clears the frame buffer and draws the instances (context current).
  void Draw(const Camera& camera, const ViewFrame& v);
  /// Reads the colors (and depths) into `image`; false (Error set) on a GL error.
  bool ReadBack(SubImage& image, bool withDepth);

  OSMesaContext Context = nullptr;
  std::vector<unsigned char> DummyBuffer; // OSMesa's own (unused) window buffer
  int Width = 0;
  int Height = 0;
  GLuint Program = 0;
  GLuint PointVAO = 0; // attributes per vertex: one GL_POINTS vertex per atom
  GLuint QuadVAO = 0;  // attributes per instance: a 4-vertex triangle strip per atom
  GLuint VBO = 0;
  double MaxPointSize = 0;
  bool PointSprites = true;
  GLuint FBO = 0;
  GLuint ColorRB = 0;
  GLuint DepthRB = 0;
  /// The shaders' uniforms (SphereImpostor.{vert,frag}.glsl: uViewport, ...), their locations
  /// in Loc.
  enum Uniform
  {
    UViewport,      ///< vec2: the image size (both shaders)
    UPixel,         ///< perspective: tan per pixel; parallel: world units per pixel
    UParallel,      ///< 1: parallel projection
    UDepthA,        ///< perspective: far/(far-near); parallel: 1/(far-near)
    UPoints,        ///< 1: the vertex shader draws point sprites, 0: instanced quads
    UClip,          ///< 1: keep only first hits inside the owned region
    URight,         ///< the camera's axes, world components
    UUp,            ///< (camera up)
    UForward,       ///< (camera forward)
    UFocalDistance, ///< eye to focal point
    UClipLo,        ///< the owned region relative to the focal point, lo <= x < hi
    UClipHi,        ///< (its upper corner)
    NumberOfUniforms
  };
  GLint Loc[NumberOfUniforms] = {}; // set when the program links
  bool Clip = false;
  std::array<double, 6> ClipRegion{};
  std::vector<Instance> Points; // atoms drawn as point sprites (small, fully inside the image)
  std::vector<Instance> Quads;  // the others (big ones, or crossing the image border)
  std::size_t Drawn = 0;
  SphereRenderer::Timings LastTimings;
  std::string Error;
  std::string Info;

  bool MakeCurrent()
  {
    if (!OSMesaMakeCurrent(this->Context, this->DummyBuffer.data(), GL_UNSIGNED_BYTE, 4, 4))
    {
      this->Error = "OSMesaMakeCurrent failed";
      return false;
    }
    return true;
  }

  bool CheckGL(const char* where)
  {
    const GLenum e = glGetError();
    if (e != GL_NO_ERROR)
    {
      std::ostringstream msg;
      msg << "OpenGL error 0x" << std::hex << e << " in " << where;
      this->Error = msg.str();
      return false;
    }
    return true;
  }

  GLuint Compile(GLenum type, const char* source)
  {
    GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &source, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok)
    {
      char log[4096] = { 0 };
      glGetShaderInfoLog(s, sizeof(log) - 1, nullptr, log);
      this->Error = std::string("shader compilation failed: ") + log;
      glDeleteShader(s);
      return 0;
    }
    return s;
  }

  bool CreateContext()
  {
    const int attribs[] = { OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0 };
    this->Context = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!this->Context)
    {
      this->Error = "OSMesaCreateContextAttribs failed (no OpenGL 3.3 core profile from OSMesa)";
      return false;
    }
    this->DummyBuffer.assign(4 * 4 * 4, 0);
    if (!this->MakeCurrent())
    {
      return false;
    }
    const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    this->Info = std::string(version ? version : "?") + " | " + (renderer ? renderer : "?");

    GLuint vs = this->Compile(GL_VERTEX_SHADER, VertexShaderSource);
    if (!vs)
    {
      return false;
    }
    GLuint fs = this->Compile(GL_FRAGMENT_SHADER, FragmentShaderSource);
    if (!fs)
    {
      glDeleteShader(vs);
      return false;
    }
    this->Program = glCreateProgram();
    glAttachShader(this->Program, vs);
    glAttachShader(this->Program, fs);
    glLinkProgram(this->Program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(this->Program, GL_LINK_STATUS, &ok);
    if (!ok)
    {
      char log[4096] = { 0 };
      glGetProgramInfoLog(this->Program, sizeof(log) - 1, nullptr, log);
      this->Error = std::string("shader link failed: ") + log;
      return false;
    }
    static const char* const uniformNames[NumberOfUniforms] = {
      "uViewport", "uPixel", "uParallel", "uDepthA",        "uPoints", "uClip",
      "uRight",    "uUp",    "uForward",  "uFocalDistance", "uClipLo", "uClipHi"
    };
    for (int u = 0; u < NumberOfUniforms; ++u)
    {
      this->Loc[u] = glGetUniformLocation(this->Program, uniformNames[u]);
    }

    GLfloat sizes[2] = { 1, 1 };
    glGetFloatv(GL_POINT_SIZE_RANGE, sizes);
    this->MaxPointSize = std::min<double>(sizes[1], 255.0);
    glGenBuffers(1, &this->VBO);
    glGenVertexArrays(1, &this->PointVAO);
    glGenVertexArrays(1, &this->QuadVAO);
    this->SetAttributes(this->PointVAO, 0, 0);
    this->SetAttributes(this->QuadVAO, 0, 1);
    return this->CheckGL("context setup");
  }

  /// Points `vao`'s four attributes at the Instance records starting at record `first` of VBO.
  void SetAttributes(GLuint vao, std::size_t first, GLuint divisor)
  {
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, this->VBO);
    const GLsizei stride = sizeof(Instance);
    const std::size_t base = first * sizeof(Instance);
    auto at = [base](std::size_t offset) { return reinterpret_cast<const void*>(base + offset); };
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, stride, at(offsetof(Instance, Rect)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride, at(offsetof(Instance, Geo)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, at(offsetof(Instance, Depth)));
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, at(offsetof(Instance, Color)));
    for (GLuint a = 0; a < 4; ++a)
    {
      glVertexAttribDivisor(a, divisor);
    }
  }

  bool CreateFramebuffer(int width, int height)
  {
    if (this->FBO)
    {
      glDeleteFramebuffers(1, &this->FBO);
      glDeleteRenderbuffers(1, &this->ColorRB);
      glDeleteRenderbuffers(1, &this->DepthRB);
      this->FBO = this->ColorRB = this->DepthRB = 0;
    }
    glGenRenderbuffers(1, &this->ColorRB);
    glBindRenderbuffer(GL_RENDERBUFFER, this->ColorRB);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glGenRenderbuffers(1, &this->DepthRB);
    glBindRenderbuffer(GL_RENDERBUFFER, this->DepthRB);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
    glGenFramebuffers(1, &this->FBO);
    glBindFramebuffer(GL_FRAMEBUFFER, this->FBO);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, this->ColorRB);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, this->DepthRB);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
    {
      std::ostringstream msg;
      msg << "framebuffer incomplete (status 0x" << std::hex << status << ")";
      this->Error = msg.str();
      return false;
    }
    this->Width = width;
    this->Height = height;
    return this->CheckGL("framebuffer setup");
  }

  /// The clip uniforms: camera axes and focal distance (as float, the same on every rank for
  /// the same camera) and the region's planes relative to the focal point, rounded once from
  /// double (so two boxes sharing a cut get the same float plane, however far from the origin).
  void SetClipUniforms(const Camera& camera, const Vec3& R, const Vec3& U, const Vec3& F,
                       double focalDistance)
  {
    glUniform1i(this->Loc[UClip], this->Clip ? 1 : 0);
    glUniform3f(this->Loc[URight], static_cast<float>(R.X), static_cast<float>(R.Y),
                static_cast<float>(R.Z));
    glUniform3f(this->Loc[UUp], static_cast<float>(U.X), static_cast<float>(U.Y),
                static_cast<float>(U.Z));
    glUniform3f(this->Loc[UForward], static_cast<float>(F.X), static_cast<float>(F.Y),
                static_cast<float>(F.Z));
    glUniform1f(this->Loc[UFocalDistance], static_cast<float>(focalDistance));
    float lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = ClipPlane(this->ClipRegion[2 * a] - camera.FocalPoint[a]);
      hi[a] = ClipPlane(this->ClipRegion[2 * a + 1] - camera.FocalPoint[a]);
    }
    glUniform3fv(this->Loc[UClipLo], 1, lo);
    glUniform3fv(this->Loc[UClipHi], 1, hi);
  }

  void Destroy()
  {
    if (this->Context)
    {
      if (this->MakeCurrent())
      {
        if (this->FBO)
        {
          glDeleteFramebuffers(1, &this->FBO);
          glDeleteRenderbuffers(1, &this->ColorRB);
          glDeleteRenderbuffers(1, &this->DepthRB);
        }
        if (this->VBO)
        {
          glDeleteBuffers(1, &this->VBO);
        }
        if (this->PointVAO)
        {
          glDeleteVertexArrays(1, &this->PointVAO);
        }
        if (this->QuadVAO)
        {
          glDeleteVertexArrays(1, &this->QuadVAO);
        }
        if (this->Program)
        {
          glDeleteProgram(this->Program);
        }
      }
      OSMesaDestroyContext(this->Context);
    }
    this->Context = nullptr;
    this->FBO = this->ColorRB = this->DepthRB = this->VBO = 0;
    this->PointVAO = this->QuadVAO = this->Program = 0;
    this->Width = this->Height = 0;
  }
};

//------------------------------------------------------------------------------------------------
SphereRenderer::SphereRenderer()
  : Impl(new Internals)
{
}

SphereRenderer::~SphereRenderer()
{
  this->Impl->Destroy();
}

const std::string& SphereRenderer::GetError() const
{
  return this->Impl->Error;
}

const std::string& SphereRenderer::GetGLInfo() const
{
  return this->Impl->Info;
}

std::size_t SphereRenderer::GetNumberOfDrawnAtoms() const
{
  return this->Impl->Drawn;
}

void SphereRenderer::SetPointSprites(bool on)
{
  this->Impl->PointSprites = on;
}

bool SphereRenderer::GetPointSprites() const
{
  return this->Impl->PointSprites;
}

bool SphereRenderer::SetClipRegion(const std::array<double, 6>& region)
{
  for (int a = 0; a < 3; ++a)
  {
    if (std::isnan(region[2 * a]) || std::isnan(region[2 * a + 1]))
    {
      this->Impl->Error = "SetClipRegion: NaN bound";
      return false;
    }
  }
  this->Impl->Clip = true;
  this->Impl->ClipRegion = region;
  return true;
}

void SphereRenderer::RemoveClipRegion()
{
  this->Impl->Clip = false;
}

bool SphereRenderer::GetClipRegion(std::array<double, 6>& region) const
{
  region = this->Impl->ClipRegion;
  return this->Impl->Clip;
}

const SphereRenderer::Timings& SphereRenderer::GetLastTimings() const
{
  return this->Impl->LastTimings;
}

bool SphereRenderer::Initialize(int width, int height)
{
  Internals& I = *this->Impl;
  I.Error.clear();
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
  {
    std::ostringstream msg;
    msg << "invalid image size " << width << "x" << height << " (1..16384 per side)";
    I.Error = msg.str();
    return false;
  }
  if (!I.Context)
  {
    if (!I.CreateContext())
    {
      I.Destroy();
      return false;
    }
  }
  else if (!I.MakeCurrent())
  {
    return false;
  }
  if (I.FBO && I.Width == width && I.Height == height)
  {
    return true;
  }
  return I.CreateFramebuffer(width, height);
}

//------------------------------------------------------------------------------------------------
void SphereRenderer::Internals::Draw(const Camera& camera, const ViewFrame& v)
{
  const int W = this->Width;
  const int H = this->Height;
  const double nearD = v.Near;
  const double farD = v.Far;
  const double pixel = v.Pixel;
  const std::size_t points = this->Points.size(), quads = this->Quads.size();
  glBindFramebuffer(GL_FRAMEBUFFER, this->FBO);
  glViewport(0, 0, W, H);
  glDisable(GL_BLEND);
  glDisable(GL_MULTISAMPLE);
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glClearColor(0, 0, 0, 0);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (this->Drawn > 0)
  {
    glUseProgram(this->Program);
    glUniform2f(this->Loc[UViewport], static_cast<float>(W), static_cast<float>(H));
    glUniform1f(this->Loc[UPixel], static_cast<float>(pixel));
    glUniform1i(this->Loc[UParallel], camera.Parallel ? 1 : 0);
    glUniform1f(this->Loc[UDepthA],
                static_cast<float>(camera.Parallel ? 1.0 / (farD - nearD) : farD / (farD - nearD)));
    this->SetClipUniforms(camera, v.R, v.U, v.F, v.FocalDistance);
    glBindBuffer(GL_ARRAY_BUFFER, this->VBO);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(this->Drawn * sizeof(Instance)), nullptr,
                 GL_STREAM_DRAW);
    if (points > 0)
    {
      glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(points * sizeof(Instance)),
                      this->Points.data());
    }
    if (quads > 0)
    {
      glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(points * sizeof(Instance)),
                      static_cast<GLsizeiptr>(quads * sizeof(Instance)), this->Quads.data());
    }
    // Points first, then quads; each group in atom order.
    if (points > 0)
    {
      glEnable(GL_PROGRAM_POINT_SIZE);
      glUniform1i(this->Loc[UPoints], 1);
      glBindVertexArray(this->PointVAO);
      glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(points));
    }
    if (quads > 0)
    {
      glUniform1i(this->Loc[UPoints], 0);
      this->SetAttributes(this->QuadVAO, points, 1);
      glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(quads));
    }
  }
  glFinish();
}

//------------------------------------------------------------------------------------------------
bool SphereRenderer::Internals::ReadBack(SubImage& image, bool withDepth)
{
  const int W = this->Width;
  const int H = this->Height;
  if (image.Width != W || image.Height != H || image.HasDepth() != withDepth ||
      image.Color.size() != static_cast<std::size_t>(W) * H)
  {
    image.Resize(W, H, withDepth);
  }
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, image.Color.data());
  if (withDepth)
  {
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_FLOAT, image.Depth.data());
  }
  if (!this->CheckGL("Render"))
  {
    return false;
  }
  image.ComputeSpan();
  return true;
}

//------------------------------------------------------------------------------------------------
bool SphereRenderer::Render(const Camera& camera, const Atoms& atoms, SubImage& image,
                            bool withDepth)
{
  Internals& I = *this->Impl;
  I.Error.clear();
  I.Drawn = 0;
  I.LastTimings = Timings();
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  if (!I.Context || !I.FBO)
  {
    I.Error = "SphereRenderer::Render called before a successful Initialize";
    return false;
  }
  if (!atoms.IsConsistent())
  {
    I.Error = "inconsistent Atoms arrays (need 3n positions, n radii, 3n color bytes)";
    return false;
  }
  ViewFrame v;
  if (!MakeViewFrame(camera, I.Width, I.Height, v, I.Error))
  {
    return false;
  }
  MakeInstances(camera, v, atoms, I.PointSprites ? I.MaxPointSize : 0, I.Points, I.Quads);
  I.Drawn = I.Points.size() + I.Quads.size();
  const Clock::time_point t1 = Clock::now();
  if (!I.MakeCurrent())
  {
    return false;
  }
  I.Draw(camera, v);
  const Clock::time_point t2 = Clock::now();
  if (!I.ReadBack(image, withDepth))
  {
    return false;
  }
  const Clock::time_point t3 = Clock::now();
  I.LastTimings.PrepareSeconds = std::chrono::duration<double>(t1 - t0).count();
  I.LastTimings.DrawSeconds = std::chrono::duration<double>(t2 - t1).count();
  I.LastTimings.ReadSeconds = std::chrono::duration<double>(t3 - t2).count();
  return true;
}

} // namespace paraviz
