// paraviz-sprite-bench: small ray-cast spheres on Mesa's llvmpipe drawn two ways with the same
// fragment shader (issue 22, item 4: would single-pixel-sized spheres draw faster as points?):
//   triangles  GL_POINTS through a geometry shader that emits the camera-facing triangle whose
//              incircle is the sphere's silhouette cone at its centre (the ParaViz Spheres
//              mapper's impostor, shaders/vtkParaVizSphereImpostorGS.glsl), or
//   sprites    GL_POINTS with gl_PointSize the silhouette's width in pixels rounded up, plus one,
//              and no geometry shader.
// The fragment shader takes the ray from gl_FragCoord and the flat sphere alone, so both draw the
// same fragments where both cover the pixel. Prints, per sphere radius in pixels, the median of
// 5 frames of each (1024 x 768, N spheres at random in a 30-degree perspective view, 100 units
// away, one llvmpipe thread unless LP_NUM_THREADS says otherwise) and the pixels each covered.
//
// Usage: paraviz-sprite-bench [N (default 150000)] [radius in pixels ...] (default 0.5 1 2.5 6)
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace
{
const char* const TrianglesVS = R"(#version 330 core
layout(location = 0) in vec4 sphere; // xyz: centre in view coordinates, w: radius
out float radius;
void main() { gl_Position = vec4(sphere.xyz, 1.0); radius = sphere.w; })";

const char* const TrianglesGS = R"(#version 330 core
layout(points) in;
layout(triangle_strip, max_vertices = 3) out;
uniform mat4 P;
in float radius[];
flat out vec4 sph;
void main()
{
  vec4 c = gl_in[0].gl_Position;
  float r = radius[0];
  float d = length(c.xyz);
  vec3 dir = -c.xyz / d;
  vec3 up = normalize(cross(dir, vec3(1.0, 0.0, 0.0)));
  vec3 across = cross(up, dir);
  float s = r * d / sqrt(d * d - r * r);
  vec3 k[3] = vec3[3](s * (-1.7320508 * across - up), s * (1.7320508 * across - up), s * 2.0 * up);
  for (int i = 0; i < 3; ++i)
  {
    sph = vec4(c.xyz, r);
    gl_Position = P * (c + vec4(k[i], 0.0));
    EmitVertex();
  }
  EndPrimitive();
})";

const char* const SpritesVS = R"(#version 330 core
layout(location = 0) in vec4 sphere;
uniform mat4 P;
uniform vec2 viewport;
flat out vec4 sph;
void main()
{
  vec4 clip = P * vec4(sphere.xyz, 1.0);
  gl_Position = vec4(clip.xy / clip.w, 0.0, 1.0);
  float d = length(sphere.xyz);
  float s = sphere.w * d / sqrt(d * d - sphere.w * sphere.w); // the silhouette cone's radius
  gl_PointSize = ceil(2.0 * s / -sphere.z * P[1][1] * 0.5 * viewport.y) + 1.0;
  sph = sphere;
})";

const char* const FS = R"(#version 330 core
flat in vec4 sph;
uniform mat4 P;
uniform vec2 viewport;
out vec4 color;
void main()
{
  vec2 ndc = 2.0 * gl_FragCoord.xy / viewport - 1.0;
  vec3 D = normalize(vec3(ndc.x / P[0][0], ndc.y / P[1][1], -1.0));
  vec3 C = sph.xyz;
  float r = sph.w;
  float b = dot(D, C);
  vec3 w = C - b * D;
  float s2 = r * r - dot(w, w);
  if (s2 < 0.0)
    discard;
  vec3 H = (b - sqrt(s2)) * D;
  vec3 N = (H - C) / r;
  vec4 pos = P * vec4(H, 1.0);
  float z = pos.z / pos.w;
  if (z < -1.0 || z > 1.0)
    discard;
  gl_FragDepth = 0.5 * z + 0.5;
  float l = max(dot(N, -D), 0.0);
  color = vec4(vec3(0.2, 0.5, 0.8) * (0.3 + 0.7 * l), 1.0);
})";

/// Compiles and links the (stage, source) pairs; exits with the log on failure.
GLuint SpriteBenchProgram(const std::vector<std::pair<GLenum, const char*>>& stages)
{
  const GLuint program = glCreateProgram();
  char log[4096] = { 0 };
  GLint ok = 1;
  for (const auto& stage : stages)
  {
    const GLuint shader = glCreateShader(stage.first);
    glShaderSource(shader, 1, &stage.second, nullptr);
    glCompileShader(shader);
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    glGetShaderInfoLog(shader, sizeof(log) - 1, nullptr, log);
    if (!ok)
    {
      std::fprintf(stderr, "paraviz-sprite-bench: shader: %s\n", log);
      std::exit(2);
    }
    glAttachShader(program, shader);
  }
  glLinkProgram(program);
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok)
  {
    std::fprintf(stderr, "paraviz-sprite-bench: the program does not link\n");
    std::exit(2);
  }
  return program;
}
} // namespace

int main(int argc, char** argv)
{
  const int n = argc > 1 ? std::atoi(argv[1]) : 150000;
  std::vector<float> radii;
  for (int i = 2; i < argc; ++i)
  {
    radii.push_back(static_cast<float>(std::atof(argv[i])));
  }
  if (radii.empty())
  {
    radii = { 0.5f, 1.0f, 2.5f, 6.0f };
  }
  const int W = 1024, H = 768;
  const int attribs[] = { OSMESA_FORMAT,
                          OSMESA_RGBA,
                          OSMESA_DEPTH_BITS,
                          24,
                          OSMESA_PROFILE,
                          OSMESA_CORE_PROFILE,
                          OSMESA_CONTEXT_MAJOR_VERSION,
                          3,
                          OSMESA_CONTEXT_MINOR_VERSION,
                          3,
                          0 };
  OSMesaContext context = OSMesaCreateContextAttribs(attribs, nullptr);
  std::vector<unsigned char> pixels(static_cast<size_t>(W) * H * 4);
  if (!context || !OSMesaMakeCurrent(context, pixels.data(), GL_UNSIGNED_BYTE, W, H))
  {
    std::fprintf(stderr, "no OSMesa 3.3 core context\n");
    return 2;
  }
  const GLuint triangles = SpriteBenchProgram({ { GL_VERTEX_SHADER, TrianglesVS },
                                                { GL_GEOMETRY_SHADER, TrianglesGS },
                                                { GL_FRAGMENT_SHADER, FS } });
  const GLuint sprites =
    SpriteBenchProgram({ { GL_VERTEX_SHADER, SpritesVS }, { GL_FRAGMENT_SHADER, FS } });
  const float f = 1.0f / std::tan(15.0f * 3.14159265f / 180.0f), zn = 1.0f, zf = 1000.0f;
  const float P[16] = {
    f * H / W, 0, 0, 0, 0, f, 0, 0, 0, 0, (zf + zn) / (zn - zf), -1, 0, 0, 2 * zf * zn / (zn - zf),
    0
  };
  GLuint vao = 0, vbo = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 16, nullptr);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_PROGRAM_POINT_SIZE);
  glViewport(0, 0, W, H);
  std::printf("| radius (px) | spheres | triangles (s) | sprites (s) | sprites / triangles | "
              "pixels covered: triangles, sprites |\n|---|---|---|---|---|---|\n");
  for (float rpx : radii)
  {
    std::mt19937 random(1);
    std::uniform_real_distribution<float> u(-1, 1);
    const float z = -100;
    const float r = rpx * -z / (f * 0.5f * H);
    std::vector<float> data;
    for (int i = 0; i < n; ++i)
    {
      const float x = u(random) * -z / f * W / H * 0.95f, y = u(random) * -z / f * 0.95f;
      data.insert(data.end(), { x, y, z + 5 * u(random), r });
    }
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(),
                 GL_STATIC_DRAW);
    double seconds[2];
    long covered[2];
    for (int mode = 0; mode < 2; ++mode)
    {
      const GLuint program = mode ? sprites : triangles;
      glUseProgram(program);
      glUniformMatrix4fv(glGetUniformLocation(program, "P"), 1, GL_FALSE, P);
      glUniform2f(glGetUniformLocation(program, "viewport"), W, H);
      std::vector<double> t;
      for (int k = 0; k < 6; ++k)
      {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glFinish();
        const auto t0 = std::chrono::steady_clock::now();
        glDrawArrays(GL_POINTS, 0, n);
        glFinish();
        if (k > 0) // the first frame compiles the shader variants
        {
          t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
      }
      std::sort(t.begin(), t.end());
      seconds[mode] = t[t.size() / 2];
      covered[mode] = 0;
      for (size_t i = 0; i < pixels.size(); i += 4)
      {
        covered[mode] += pixels[i + 3] != 0 ? 1 : 0;
      }
    }
    std::printf("| %.1f | %d | %.4f | %.4f | %.3f | %ld, %ld |\n", rpx, n, seconds[0], seconds[1],
                seconds[1] / seconds[0], covered[0], covered[1]);
  }
  OSMesaDestroyContext(context);
  return 0;
}
