#include "SphereRenderer.h"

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

// One atom as the GPU sees it (one instance of a 4-vertex triangle strip). Window coordinates are
// pixels with (0,0) at the lower left corner of the image; "depth" is the distance along the view
// direction from the eye.
struct Instance
{
  float Rect[4];  // x0 y0 x1 y1: screen rectangle that covers the visible part of the sphere
  float Geo[4];   // pcx pcy dr qz: see the fragment shader
  float Depth[4]; // dc - near, dc, radius, dc - focal distance
  unsigned char Color[4];
};
static_assert(sizeof(Instance) == 52, "Instance must be tightly packed");

const char* VertexShaderSource = R"(#version 330 core
layout(location = 0) in vec4 aRect;
layout(location = 1) in vec4 aGeo;
layout(location = 2) in vec4 aDepth;
layout(location = 3) in vec4 aColor;
uniform vec2 uViewport;
uniform int uPoints;
flat out vec4 vGeo;
flat out vec4 vDepth;
flat out vec3 vColor;
void main()
{
  if (uPoints != 0)
  {
    // A square point sprite around the rectangle (one pixel larger against size rounding).
    vec2 center = 0.5 * (aRect.xy + aRect.zw);
    gl_Position = vec4(center / uViewport * 2.0 - 1.0, 0.0, 1.0);
    gl_PointSize = max(aRect.z - aRect.x, aRect.w - aRect.y) + 1.0;
  }
  else
  {
    // Instanced triangle strip: corner c of the rectangle.
    int c = gl_VertexID & 3;
    vec2 corner = vec2((c & 1) != 0 ? aRect.z : aRect.x, (c & 2) != 0 ? aRect.w : aRect.y);
    gl_Position = vec4(corner / uViewport * 2.0 - 1.0, 0.0, 1.0);
    gl_PointSize = 1.0;
  }
  vGeo = aGeo;
  vDepth = aDepth;
  vColor = aColor.rgb;
}
)";

// Ray-sphere intersection in the sphere's own frame (eye-space axes, origin at the center C):
// q is the point where the pixel's ray crosses the plane at depth dr (perspective; dr = dc unless
// the center is in front of the near plane) or the view plane (parallel), relative to C. All
// quantities are of the order of the radius, so float is enough however far the eye is.
const char* FragmentShaderSource = R"(#version 330 core
flat in vec4 vGeo;
flat in vec4 vDepth;
flat in vec3 vColor;
uniform vec2 uViewport;
uniform float uPixel;    // perspective: tan per pixel; parallel: world units per pixel
uniform int uParallel;
uniform float uDepthA;   // perspective: far/(far-near); parallel: 1/(far-near)
uniform int uClip;       // 1: keep only first hits inside the owned region (SetClipRegion)
uniform vec3 uRight;     // camera axes, world components
uniform vec3 uUp;
uniform vec3 uForward;
uniform float uFocalDistance;
uniform vec3 uClipLo;    // owned region relative to the focal point, lo <= x < hi
uniform vec3 uClipHi;
layout(location = 0) out vec4 fragColor;

// The pixel's ray as X(delta) = P + delta * Dw, world axes, relative to the focal point, delta =
// depth minus focal distance. P and Dw depend on the pixel and the uniforms only (the same for
// every sphere on every rank); delta is the hit's. True when the hit lies in the owned region.
bool InOwnedRegion(vec2 w, float delta)
{
  vec2 uv = (w - 0.5 * uViewport) * uPixel;
  vec3 lateral = uv.x * uRight + uv.y * uUp;
  vec3 P = uParallel != 0 ? lateral : uFocalDistance * lateral;
  vec3 Dw = uParallel != 0 ? uForward : lateral + uForward;
  vec3 X = P + delta * Dw;
  return all(greaterThanEqual(X, uClipLo)) && all(lessThan(X, uClipHi));
}
void main()
{
  vec2 w = gl_FragCoord.xy;
  vec3 D;
  vec3 q;
  if (uParallel != 0)
  {
    D = vec3(0.0, 0.0, -1.0);
    q = vec3(uPixel * (w - vGeo.xy), 0.0);
  }
  else
  {
    D = normalize(vec3((w - 0.5 * uViewport) * uPixel, -1.0));
    q = vec3(vGeo.z * uPixel * (w - vGeo.xy), vGeo.w);
  }
  float r = vDepth.z;
  float b = dot(q, D);
  float c = dot(q, q) - r * r;
  float disc = b * b - c;
  if (disc < 0.0)
  {
    discard;
  }
  float s = -b - sqrt(disc);
  vec3 H = q + s * D;
  float dn = vDepth.x - H.z; // distance of the hit beyond the near plane
  if (dn < 0.0)
  {
    discard;
  }
  float z;
  if (uParallel != 0)
  {
    z = dn * uDepthA;
  }
  else
  {
    z = uDepthA * dn / (vDepth.y - H.z);
  }
  if (z >= 1.0)
  {
    discard;
  }
  // The first hit alone decides: outside the region the sphere leaves this pixel to the others
  // (never its back hit, which the box owning the first hit hides).
  if (uClip != 0 && !InOwnedRegion(w, vDepth.w - H.z))
  {
    discard;
  }
  vec3 N = H / r;
  float ndl = max(dot(N, -D), 0.0);
  vec3 color = vColor * (0.25 + 0.75 * ndl) + vec3(0.35 * pow(ndl, 40.0));
  fragColor = vec4(clamp(color, 0.0, 1.0), 1.0);
  gl_FragDepth = z;
}
)";

struct Vec3
{
  double X, Y, Z;
};
Vec3 Sub(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
double Dot(const Vec3& a, const Vec3& b)
{
  return a.X * b.X + a.Y * b.Y + a.Z * b.Z;
}
Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a.Y * b.Z - a.Z * b.Y, a.Z * b.X - a.X * b.Z, a.X * b.Y - a.Y * b.X };
}
bool Normalize(Vec3& v)
{
  const double n = std::sqrt(Dot(v, v));
  if (!(n > 0) || !std::isfinite(n))
  {
    return false;
  }
  v = { v.X / n, v.Y / n, v.Z / n };
  return true;
}

/// Range of x/d over the disk of center (ex, dc) and radius r in the (x, d) plane, cut to d >= n.
/// False when that part of the disk is empty.
bool PerspectiveRange(double ex, double dc, double r, double n, double& lo, double& hi)
{
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  bool any = false;
  auto take = [&](double x, double d)
  {
    const double g = x / d;
    lo = std::min(lo, g);
    hi = std::max(hi, g);
    any = true;
  };
  // Critical points of x/d on the circle: ex cos(t) + dc sin(t) = -r.
  const double rho = std::hypot(ex, dc);
  if (rho > r)
  {
    const double phi = std::atan2(dc, ex);
    const double alpha = std::acos(-r / rho);
    for (double t : { phi + alpha, phi - alpha })
    {
      const double d = dc + r * std::sin(t);
      if (d >= n)
      {
        take(ex + r * std::cos(t), d);
      }
    }
  }
  // End points of the chord cut by the near plane.
  const double dz = n - dc;
  if (std::abs(dz) <= r)
  {
    const double h = std::sqrt(std::max(r * r - dz * dz, 0.0));
    take(ex - h, n);
    take(ex + h, n);
  }
  return any;
}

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
  GLint LocViewport = -1;
  GLint LocPixel = -1;
  GLint LocParallel = -1;
  GLint LocDepthA = -1;
  GLint LocPoints = -1;
  GLint LocClip = -1;
  GLint LocRight = -1;
  GLint LocUp = -1;
  GLint LocForward = -1;
  GLint LocFocalDistance = -1;
  GLint LocClipLo = -1;
  GLint LocClipHi = -1;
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
    this->LocViewport = glGetUniformLocation(this->Program, "uViewport");
    this->LocPixel = glGetUniformLocation(this->Program, "uPixel");
    this->LocParallel = glGetUniformLocation(this->Program, "uParallel");
    this->LocDepthA = glGetUniformLocation(this->Program, "uDepthA");
    this->LocPoints = glGetUniformLocation(this->Program, "uPoints");
    this->LocClip = glGetUniformLocation(this->Program, "uClip");
    this->LocRight = glGetUniformLocation(this->Program, "uRight");
    this->LocUp = glGetUniformLocation(this->Program, "uUp");
    this->LocForward = glGetUniformLocation(this->Program, "uForward");
    this->LocFocalDistance = glGetUniformLocation(this->Program, "uFocalDistance");
    this->LocClipLo = glGetUniformLocation(this->Program, "uClipLo");
    this->LocClipHi = glGetUniformLocation(this->Program, "uClipHi");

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
    glUniform1i(this->LocClip, this->Clip ? 1 : 0);
    glUniform3f(this->LocRight, static_cast<float>(R.X), static_cast<float>(R.Y),
                static_cast<float>(R.Z));
    glUniform3f(this->LocUp, static_cast<float>(U.X), static_cast<float>(U.Y),
                static_cast<float>(U.Z));
    glUniform3f(this->LocForward, static_cast<float>(F.X), static_cast<float>(F.Y),
                static_cast<float>(F.Z));
    glUniform1f(this->LocFocalDistance, static_cast<float>(focalDistance));
    float lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = ClipPlane(this->ClipRegion[2 * a] - camera.FocalPoint[a]);
      hi[a] = ClipPlane(this->ClipRegion[2 * a + 1] - camera.FocalPoint[a]);
    }
    glUniform3fv(this->LocClipLo, 1, lo);
    glUniform3fv(this->LocClipHi, 1, hi);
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

  // Camera frame, VTK conventions: F towards the focal point, U the orthogonalised view up,
  // R = F x U; eye space is (R, U, -F).
  Vec3 F = Sub(camera.FocalPoint, camera.Position);
  const double focalDistance = std::sqrt(Dot(F, F));
  Vec3 U{ camera.ViewUp[0], camera.ViewUp[1], camera.ViewUp[2] };
  const double nearD = camera.ClippingRange[0];
  const double farD = camera.ClippingRange[1];
  bool valid = Normalize(F);
  if (valid)
  {
    const double k = Dot(U, F);
    U = { U.X - k * F.X, U.Y - k * F.Y, U.Z - k * F.Z };
    valid = Normalize(U);
  }
  if (!valid)
  {
    I.Error = "invalid camera: focal point equals position, or view up parallel to the view";
    return false;
  }
  if (!(farD > nearD) || !std::isfinite(farD) || !std::isfinite(nearD) ||
      (!camera.Parallel && !(nearD > 0)))
  {
    I.Error = "invalid camera clipping range (need 0 < near < far; near may be <= 0 only for "
              "a parallel projection)";
    return false;
  }
  if (camera.Parallel ? !(camera.ParallelScale > 0 && std::isfinite(camera.ParallelScale))
                      : !(camera.ViewAngle > 0 && camera.ViewAngle < 180))
  {
    I.Error = "invalid camera: need 0 < ViewAngle < 180 (perspective) or ParallelScale > 0";
    return false;
  }
  const Vec3 R = Cross(F, U);

  const int W = I.Width;
  const int H = I.Height;
  const double halfW = 0.5 * W;
  const double halfH = 0.5 * H;
  // Perspective: tangent of the angle per pixel; parallel: world units per pixel (square pixels).
  const double pixel = camera.Parallel
    ? 2.0 * camera.ParallelScale / H
    : 2.0 * std::tan(0.5 * camera.ViewAngle * 3.14159265358979323846 / 180.0) / H;
  const double eyeToNear = focalDistance - nearD; // focal point's depth minus near, in double

  const std::size_t n = atoms.Size();
  I.Points.clear();
  I.Quads.clear();
  I.Points.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const Vec3 p{ atoms.Positions[3 * i] - camera.FocalPoint[0],
                  atoms.Positions[3 * i + 1] - camera.FocalPoint[1],
                  atoms.Positions[3 * i + 2] - camera.FocalPoint[2] };
    const double r = atoms.Radii[i];
    if (!(r > 0) || !std::isfinite(r) || !std::isfinite(p.X + p.Y + p.Z))
    {
      continue; // nothing to draw; deterministic
    }
    const double ex = Dot(R, p);
    const double ey = Dot(U, p);
    const double dfz = Dot(F, p);          // depth relative to the focal point
    const double dc = focalDistance + dfz; // depth of the center
    const double dcn = eyeToNear + dfz;    // depth of the center beyond the near plane
    if (dcn + r < 0 || dc - r > farD)
    {
      continue;
    }
    double x0, x1, y0, y1, pcx, pcy, dr, qz;
    if (camera.Parallel)
    {
      pcx = halfW + ex / pixel;
      pcy = halfH + ey / pixel;
      const double rp = r / pixel;
      x0 = pcx - rp;
      x1 = pcx + rp;
      y0 = pcy - rp;
      y1 = pcy + rp;
      dr = 1;
      qz = 0;
    }
    else
    {
      double glo, ghi, hlo, hhi;
      if (!PerspectiveRange(ex, dc, r, nearD, glo, ghi) ||
          !PerspectiveRange(ey, dc, r, nearD, hlo, hhi))
      {
        continue;
      }
      x0 = halfW + glo / pixel;
      x1 = halfW + ghi / pixel;
      y0 = halfH + hlo / pixel;
      y1 = halfH + hhi / pixel;
      dr = std::max(dc, nearD);
      qz = dc - dr;
      pcx = halfW + ex / (dr * pixel);
      pcy = halfH + ey / (dr * pixel);
    }
    // One pixel of slack (the fragment shader decides coverage), then clip to the image.
    x0 -= 1;
    y0 -= 1;
    x1 += 1;
    y1 += 1;
    if (x1 < 0 || y1 < 0 || x0 > W || y0 > H)
    {
      continue;
    }
    // A point sprite is cheaper for llvmpipe than two triangles, but points are clipped by their
    // center and limited in size: only small rectangles wholly inside the image become points.
    // Which group an atom joins depends on that atom and the camera only, so a serial render and
    // a per-box render still draw the atoms of a box in the same relative order.
    const bool point = I.PointSprites && x0 >= 0 && y0 >= 0 && x1 <= W && y1 <= H &&
      std::max(x1 - x0, y1 - y0) + 1 <= I.MaxPointSize;
    x0 = std::max(x0, -1.0);
    y0 = std::max(y0, -1.0);
    x1 = std::min(x1, W + 1.0);
    y1 = std::min(y1, H + 1.0);

    std::vector<Instance>& group = point ? I.Points : I.Quads;
    group.emplace_back();
    Instance& inst = group.back();
    inst.Rect[0] = static_cast<float>(x0);
    inst.Rect[1] = static_cast<float>(y0);
    inst.Rect[2] = static_cast<float>(x1);
    inst.Rect[3] = static_cast<float>(y1);
    inst.Geo[0] = static_cast<float>(pcx);
    inst.Geo[1] = static_cast<float>(pcy);
    inst.Geo[2] = static_cast<float>(dr);
    inst.Geo[3] = static_cast<float>(qz);
    inst.Depth[0] = static_cast<float>(dcn);
    inst.Depth[1] = static_cast<float>(dc);
    inst.Depth[2] = static_cast<float>(r);
    inst.Depth[3] = static_cast<float>(dfz);
    inst.Color[0] = atoms.Colors[3 * i];
    inst.Color[1] = atoms.Colors[3 * i + 1];
    inst.Color[2] = atoms.Colors[3 * i + 2];
    inst.Color[3] = 255;
  }
  const std::size_t points = I.Points.size(), quads = I.Quads.size();
  I.Drawn = points + quads;
  const Clock::time_point t1 = Clock::now();

  if (!I.MakeCurrent())
  {
    return false;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, I.FBO);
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
  if (I.Drawn > 0)
  {
    glUseProgram(I.Program);
    glUniform2f(I.LocViewport, static_cast<float>(W), static_cast<float>(H));
    glUniform1f(I.LocPixel, static_cast<float>(pixel));
    glUniform1i(I.LocParallel, camera.Parallel ? 1 : 0);
    glUniform1f(I.LocDepthA,
                static_cast<float>(camera.Parallel ? 1.0 / (farD - nearD) : farD / (farD - nearD)));
    I.SetClipUniforms(camera, R, U, F, focalDistance);
    glBindBuffer(GL_ARRAY_BUFFER, I.VBO);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(I.Drawn * sizeof(Instance)), nullptr,
                 GL_STREAM_DRAW);
    if (points > 0)
    {
      glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(points * sizeof(Instance)),
                      I.Points.data());
    }
    if (quads > 0)
    {
      glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(points * sizeof(Instance)),
                      static_cast<GLsizeiptr>(quads * sizeof(Instance)), I.Quads.data());
    }
    // Points first, then quads; each group in atom order.
    if (points > 0)
    {
      glEnable(GL_PROGRAM_POINT_SIZE);
      glUniform1i(I.LocPoints, 1);
      glBindVertexArray(I.PointVAO);
      glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(points));
    }
    if (quads > 0)
    {
      glUniform1i(I.LocPoints, 0);
      I.SetAttributes(I.QuadVAO, points, 1);
      glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(quads));
    }
  }
  glFinish();
  const Clock::time_point t2 = Clock::now();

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
  if (!I.CheckGL("Render"))
  {
    return false;
  }
  image.ComputeSpan();
  const Clock::time_point t3 = Clock::now();
  I.LastTimings.PrepareSeconds = std::chrono::duration<double>(t1 - t0).count();
  I.LastTimings.DrawSeconds = std::chrono::duration<double>(t2 - t1).count();
  I.LastTimings.ReadSeconds = std::chrono::duration<double>(t3 - t2).count();
  return true;
}

} // namespace paraviz
