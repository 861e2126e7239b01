#include "vtkParaVizSphereMapper.h"

#include "vtkParaVizCoreAdapters.h"

#include "PixelSide.h"
#include "SphereCulling.h"

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkCamera.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkInformation.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLCamera.h>
#include <vtkOpenGLHelper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLSphereMapper.h>
#include <vtkOpenGLState.h>
#include <vtkOpenGLVertexBufferObject.h>
#include <vtkOpenGLVertexBufferObjectGroup.h>
#include <vtkPlaneCollection.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarsToColors.h>
#include <vtkShader.h>
#include <vtkShaderProgram.h>
#include <vtkUnsignedCharArray.h>
#include <vtk_glew.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace
{
/// Name of the float radius array the impostor mapper reads (added to the prepared polydata).
const char* const PreparedRadiusName = "ParaVizSphereRadius";

/// Occlusion culling (see vtkParaVizSphereMapper::DrawCulled): at most MaxCullRounds depth
/// reads; each round draws the nearest 1 / RoundFraction of the spheres left, at least
/// MinCullRound; the spheres are grouped about SpheresPerGroup a group for the first test.
const int MaxCullRounds = 10;
const std::size_t RoundFraction = 8;
const std::size_t MinCullRound = 2048;
const int SpheresPerGroup = 64;
/// Depth tolerance of the guess which spheres show (paraviz::SphereShows): the buffer holds the
/// GPU's float depth of the very hit the CPU recomputes in double.
const double ShowsTolerance = 1e-5;

/// Geometry shader: one camera-facing triangle per sphere whose incircle is the sphere's
/// silhouette in the plane through its center (perspective: radius r d / sqrt(d^2 - r^2) at
/// distance d, larger than r; VTK's own triangle uses r and cuts off the rims of near spheres).
/// Spheres that contain the eye are dropped (only their back faces would be visible).
const char* const ImpostorGS = R"(//VTK::System::Dec
//VTK::PrimID::Dec
//VTK::Color::Dec
layout(points) in;
layout(triangle_strip, max_vertices = 3) out;
uniform int cameraParallel;
uniform mat4 VCDCMatrix;
in float radiusVCVSOutput[];
out float radiusVCGSOutput;
out vec4 vertexVCGSOutput;
out vec3 centerVCGSOutput;
//VTK::Clip::Dec
//VTK::Picking::Dec
void main()
{
  int i = 0;
  vec4 center = gl_in[0].gl_Position;
  float r = radiusVCVSOutput[0];
  vec4 across = vec4(1.0, 0.0, 0.0, 0.0);
  vec4 up = vec4(0.0, 1.0, 0.0, 0.0);
  float grow = 1.0;
  if (cameraParallel == 0)
  {
    float d = length(center.xyz);
    if (d <= r)
    {
      return;
    }
    vec3 dir = -center.xyz / d;
    up = vec4(normalize(cross(dir, vec3(1.0, 0.0, 0.0))), 0.0);
    across = vec4(cross(up.xyz, dir), 0.0);
    grow = d / sqrt(max(d * d - r * r, 1.0e-6 * d * d));
  }
  // An equilateral triangle whose incircle has radius s: corners at 2s from the center. Every
  // output is written before each EmitVertex (GLSL leaves them undefined after it), the
  // per-sphere ones the same for the three corners.
  float s = grow * r;
  vec4 corner[3];
  corner[0] = center + s * (-1.7320508 * across - up);
  corner[1] = center + s * (1.7320508 * across - up);
  corner[2] = center + s * (2.0 * up);
  for (int k = 0; k < 3; ++k)
  {
    //VTK::PrimID::Impl
    //VTK::Clip::Impl
    //VTK::Color::Impl
    //VTK::Picking::Impl
    radiusVCGSOutput = r;
    centerVCGSOutput = center.xyz / center.w;
    vertexVCGSOutput = corner[k];
    gl_Position = VCDCMatrix * corner[k];
    EmitVertex();
  }
  EndPrimitive();
}
)";

/// Fragment declarations of the box clip.
const char* const ClipDeclarations = R"(uniform int paravizClip;
uniform vec3 paravizToLocal0;
uniform vec3 paravizToLocal1;
uniform vec3 paravizToLocal2;
uniform vec3 paravizToLocalT;
uniform vec3 paravizClipLo;
uniform vec3 paravizClipHi;
uniform vec4 paravizSide[6];
//VTK::Normal::Dec)";

/// Fragment: the ray-sphere hit, then the box clip on the first hit in model coordinates
/// relative to the local origin, then the depth (discarded outside [near, far]). The hit is taken
/// from the ray's closest approach to the center (w: center minus its projection on the ray), so
/// r^2 - |w|^2 errs by the rounding of the center's coordinates, not of their squares (what
/// b^2 - |c|^2 + r^2 would lose for far spheres; vtkOpenGLSphereMapper moves the eye to 3 radii
/// from the sphere instead), and the unit normal is (hit - center) / r without a normalize; a
/// software rasterizer shades every fragment, so every operation here counts. invertedDepth is
/// -1 in the back-face pass of translucent spheres (the far hit, the normal turned inward).
const char* const HitAndClip = R"(
  float sphereR = radiusVCVSOutput;
  vec3 sphereC = centerVCVSOutput;
  vec3 hitVC;
  if (cameraParallel != 0)
  {
    vec2 w = vertexVC.xy - sphereC.xy;
    float s2 = sphereR * sphereR - dot(w, w);
    if (s2 < 0.0)
    {
      discard;
    }
    hitVC = vec3(vertexVC.xy, sphereC.z + invertedDepth * sqrt(s2));
  }
  else
  {
    vec3 D = vertexVC.xyz * inversesqrt(dot(vertexVC.xyz, vertexVC.xyz));
    float b = dot(D, sphereC);
    vec3 w = sphereC - b * D;
    float s2 = sphereR * sphereR - dot(w, w);
    if (s2 < 0.0)
    {
      discard;
    }
    hitVC = (b - invertedDepth * sqrt(s2)) * D;
  }
  vec3 normalVCVSOutput = (hitVC - sphereC) / sphereR;
  vertexVC.xyz = hitVC;
  if (paravizClip != 0)
  {
    vec3 X = vec3(dot(paravizToLocal0, hitVC), dot(paravizToLocal1, hitVC),
      dot(paravizToLocal2, hitVC)) + paravizToLocalT;
    bvec3 below = lessThan(X, paravizClipLo);
    bvec3 above = greaterThanEqual(X, paravizClipHi);
    // A face seen edge-on is decided by the pixel alone (paraviz::PixelSideFaces).
    for (int a = 0; a < 3; ++a)
    {
      vec4 lo = paravizSide[2 * a];
      vec4 hi = paravizSide[2 * a + 1];
      below[a] = lo.w != 0.0 ? dot(lo.xy, gl_FragCoord.xy) + lo.z < 0.0 : below[a];
      above[a] = hi.w != 0.0 ? dot(hi.xy, gl_FragCoord.xy) + hi.z >= 0.0 : above[a];
    }
    if (any(below) || any(above))
    {
      discard;
    }
  }
  normalVCVSOutput *= invertedDepth;
  vec4 pos = VCDCMatrix * vertexVC;
  float zNDC = pos.z / pos.w;
  if (zNDC < -1.0 || zNDC > 1.0)
  {
    discard;
  }
  gl_FragDepth = 0.5 * zNDC + 0.5;
)";

/**
 * The fragment shader without the per-light specular terms of VTK's light kit and positional
 * lights ("sf = sign(df)*pow(...)", "specular += (sf * lightColorN)"), for a material whose
 * specular is 0: their sum is multiplied by specularIntensity = 0, but the shader cannot know
 * that and a software rasterizer pays for every pow. The image is the same.
 */
std::string WithoutSpecularTerms(const std::string& fs)
{
  std::istringstream in(fs);
  std::string out, line;
  while (std::getline(in, line))
  {
    const bool term = line.find("sf = sign(df)*pow(") != std::string::npos ||
      line.find("specular += (sf * lightColor") != std::string::npos;
    if (!term)
    {
      out += line;
      out += '\n';
    }
  }
  return out;
}

/**
 * The per-sphere inputs of the fragment shader made flat (no interpolation: the geometry shader
 * gives all three corners the same radius, center and colour, so the values are the same; a
 * software rasterizer saves setting up and interpolating eight floats a fragment). Each pair of
 * declarations (geometry output, fragment input) is changed only when both are found, as the
 * qualifiers must match.
 */
void FlatPerSphereInputs(std::map<vtkShader::Type, vtkShader*>& shaders)
{
  std::string gs = shaders[vtkShader::Geometry]->GetSource();
  std::string fs = shaders[vtkShader::Fragment]->GetSource();
  const char* const pairs[][2] = {
    { "out float radiusVCGSOutput;", "in float radiusVCVSOutput;" },
    { "out vec3 centerVCGSOutput;", "in vec3 centerVCVSOutput;" },
    { "out vec4 vertexColorGSOutput;", "in vec4 vertexColorVSOutput;" },
  };
  for (const auto& pair : pairs)
  {
    const std::size_t g = gs.find(pair[0]), f = fs.find(pair[1]);
    if (g != std::string::npos && f != std::string::npos && (g == 0 || gs[g - 1] == '\n') &&
        (f == 0 || fs[f - 1] == '\n'))
    {
      gs.insert(g, "flat ");
      fs.insert(f, "flat ");
    }
  }
  shaders[vtkShader::Geometry]->SetSource(gs);
  shaders[vtkShader::Fragment]->SetSource(fs);
}

/// A plane offset as the shader compares it: float, infinities as +-FLT_MAX (every finite hit
/// is then inside an unbounded face). Monotonic, so the float planes keep the cuts' order.
float ClipPlane(double offset)
{
  const double big = std::numeric_limits<float>::max();
  return static_cast<float>(std::min(std::max(offset, -big), big));
}

/// Local coordinates (model minus origin) -> view coordinates: view x actor x T(origin), in
/// double, so the large translations cancel before anything is rounded to float.
void LocalToView(vtkCamera* camera, vtkActor* act, const std::array<double, 3>& origin,
                 vtkMatrix4x4* result)
{
  vtkNew<vtkMatrix4x4> localToWorld;
  paraviz::LocalToWorld(act, origin, localToWorld);
  vtkMatrix4x4::Multiply4x4(camera->GetModelViewTransformMatrix(), localToWorld, result);
}
} // namespace

/**
 * The polydata impostor mapper that vtkParaVizSphereMapper drives (one vtkPolyData input with a
 * float radius array): vtkOpenGLSphereMapper with the geometry shader above, the hit and clip
 * fragment code above and the clip uniforms.
 */
class vtkParaVizSphereImpostorMapper : public vtkOpenGLSphereMapper
{
public:
  static vtkParaVizSphereImpostorMapper* New();
  vtkTypeMacro(vtkParaVizSphereImpostorMapper, vtkOpenGLSphereMapper);

  bool Clip = false;
  double ClipRegion[6] = { 0, 0, 0, 0, 0, 0 };
  /// Model -> the clip region's coordinates: g = ToGrid (x - GridOrigin) (identity: model).
  double ToGrid[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  double GridOrigin[3] = { 0, 0, 0 };
  /// The model point that local (VBO) coordinate 0 stands for (see paraviz::LocalOriginOf).
  std::array<double, 3> LocalOrigin{ { 0, 0, 0 } };
  /// True when the current shader was built for a material without specular.
  bool BuiltWithoutSpecular = false;
  /// The spheres (point indices) the next Render draws; nullptr: all of them.
  const std::vector<std::uint32_t>* Subset = nullptr;

  void ReleaseGraphicsResources(vtkWindow* window) override
  {
    if (this->SubsetBuffer != 0 && window)
    {
      static_cast<vtkOpenGLRenderWindow*>(window)->MakeCurrent();
      glDeleteBuffers(1, &this->SubsetBuffer);
    }
    this->SubsetBuffer = 0;
    this->Superclass::ReleaseGraphicsResources(window);
  }

protected:
  vtkParaVizSphereImpostorMapper()
  {
    // The VBO holds local coordinates already; VTK's own shift would not reach the impostor
    // shaders (vtkOpenGLSphereMapper sets MCVCMatrix without it).
    this->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
  }

  void GetShaderTemplate(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren,
                         vtkActor* act) override
  {
    this->Superclass::GetShaderTemplate(shaders, ren, act);
    shaders[vtkShader::Geometry]->SetSource(ImpostorGS);
  }

  void ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren,
                           vtkActor* act) override
  {
    // Ours first: the superclass then finds its own tags only (Depth::Impl is gone).
    std::string fs = shaders[vtkShader::Fragment]->GetSource();
    vtkShaderProgram::Substitute(fs, "//VTK::Normal::Dec", ClipDeclarations);
    vtkShaderProgram::Substitute(fs, "//VTK::Depth::Impl", HitAndClip);
    shaders[vtkShader::Fragment]->SetSource(fs);
    this->Superclass::ReplaceShaderValues(shaders, ren, act);
    FlatPerSphereInputs(shaders);
    this->BuiltWithoutSpecular = act->GetProperty()->GetSpecular() == 0.0;
    if (this->BuiltWithoutSpecular)
    {
      shaders[vtkShader::Fragment]->SetSource(
        WithoutSpecularTerms(shaders[vtkShader::Fragment]->GetSource()));
    }
  }

  /// Also when the material's specular turns zero or non-zero (the shader then leaves the
  /// specular terms out or has them).
  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override
  {
    return this->Superclass::GetNeedToRebuildShaders(cellBO, ren, act) ||
      this->BuiltWithoutSpecular != (act->GetProperty()->GetSpecular() == 0.0);
  }

  void SetCameraShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override
  {
    this->Superclass::SetCameraShaderParameters(cellBO, ren, act);
    vtkNew<vtkMatrix4x4> localToView;
    LocalToView(ren->GetActiveCamera(), act, this->LocalOrigin, localToView);
    vtkShaderProgram* program = cellBO.Program;
    if (program->IsUniformUsed("MCVCMatrix"))
    {
      // OpenGL wants the transpose of VTK's row-major matrix (as vtkOpenGLCamera's).
      vtkNew<vtkMatrix4x4> transposed;
      vtkMatrix4x4::Transpose(localToView, transposed);
      program->SetUniformMatrix("MCVCMatrix", transposed);
    }
    this->SetClipUniforms(program, localToView);
    this->SetPixelSideUniforms(program, ren, act, localToView);
  }

  /**
   * The faces of the clip region a viewer sees edge-on, decided per pixel (paraviz::PixelSide):
   * the eye (model coordinates, in double) exactly on a face's plane, or a parallel projection
   * along it. paravizSide[f] = (A, B, C, 1) for such a face f, (0, 0, 0, 0) otherwise.
   */
  void SetPixelSideUniforms(vtkShaderProgram* program, vtkRenderer* ren, vtkActor* act,
                            vtkMatrix4x4* localToView)
  {
    float sides[6][4] = {};
    if (this->Clip)
    {
      vtkCamera* camera = ren->GetActiveCamera();
      vtkNew<vtkMatrix4x4> modelToWorld, worldToModel;
      act->GetMatrix(modelToWorld);
      vtkMatrix4x4::Invert(modelToWorld, worldToModel);
      paraviz::Viewpoint v;
      v.Parallel = camera->GetParallelProjection() != 0;
      const double* eye = camera->GetPosition();
      const double* dir = camera->GetDirectionOfProjection();
      const double e[4] = { eye[0], eye[1], eye[2], 1.0 }, d[4] = { dir[0], dir[1], dir[2], 0.0 };
      double em[4], dm[4];
      worldToModel->MultiplyPoint(e, em);
      worldToModel->MultiplyPoint(d, dm);
      for (int a = 0; a < 3; ++a)
      {
        v.Position[a] = act->GetIsIdentity() ? eye[a] : em[a] / em[3];
        v.Direction[a] = act->GetIsIdentity() ? dir[a] : dm[a];
      }
      // NDC (0,0), (1,0), (0,1) at depth 0 back to model coordinates.
      vtkNew<vtkMatrix4x4> localToClip, clipToLocal;
      vtkMatrix4x4::Multiply4x4(
        camera->GetProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1), localToView,
        localToClip);
      vtkMatrix4x4::Invert(localToClip, clipToLocal);
      std::array<std::array<double, 3>, 3> onScreen;
      const double ndc[3][4] = { { 0, 0, 0, 1 }, { 1, 0, 0, 1 }, { 0, 1, 0, 1 } };
      for (int k = 0; k < 3; ++k)
      {
        double q[4];
        clipToLocal->MultiplyPoint(ndc[k], q);
        for (int a = 0; a < 3; ++a)
        {
          onScreen[k][a] = q[a] / q[3] + this->LocalOrigin[a];
        }
      }
      // All of it in the clip region's coordinates.
      v.Position = this->GridPoint(v.Position.data());
      v.Direction = this->GridVector(v.Direction.data());
      for (auto& q : onScreen)
      {
        q = this->GridPoint(q.data());
      }
      int width = 0, height = 0, x = 0, y = 0;
      ren->GetTiledSizeAndOrigin(&width, &height, &x, &y);
      std::array<double, 6> region;
      std::copy(this->ClipRegion, this->ClipRegion + 6, region.begin());
      const std::array<paraviz::PixelSide, 6> faces = paraviz::PixelSideFaces(
        v, region, onScreen, { { double(x), double(y), double(width), double(height) } });
      for (int f = 0; f < 6; ++f)
      {
        if (faces[f].ByPixel)
        {
          sides[f][0] = static_cast<float>(faces[f].A);
          sides[f][1] = static_cast<float>(faces[f].B);
          sides[f][2] = static_cast<float>(faces[f].C);
          sides[f][3] = 1.0f;
        }
      }
    }
    program->SetUniform4fv("paravizSide", 6, sides);
  }

  /// A model vector / point in the clip region's coordinates.
  std::array<double, 3> GridVector(const double v[3]) const
  {
    std::array<double, 3> g{};
    for (int r = 0; r < 3; ++r)
    {
      g[r] = this->ToGrid[3 * r] * v[0] + this->ToGrid[3 * r + 1] * v[1] +
        this->ToGrid[3 * r + 2] * v[2];
    }
    return g;
  }
  std::array<double, 3> GridPoint(const double x[3]) const
  {
    const double d[3] = { x[0] - this->GridOrigin[0], x[1] - this->GridOrigin[1],
                          x[2] - this->GridOrigin[2] };
    return this->GridVector(d);
  }

  /**
   * The clip uniforms: view coordinates -> the region's coordinates relative to those of the
   * local origin (ToGrid times the inverse of localToView, computed in double and rounded
   * once; without a grid, local coordinates: model minus LocalOrigin), and the region's planes
   * as float(plane - the local origin's coordinate). Only the camera, the actor, the origin
   * (itself a function of the camera), the grid and the region enter, so every rank gets the
   * same floats.
   */
  void SetClipUniforms(vtkShaderProgram* program, vtkMatrix4x4* localToView)
  {
    program->SetUniformi("paravizClip", this->Clip ? 1 : 0);
    if (!this->Clip)
    {
      return;
    }
    vtkNew<vtkMatrix4x4> viewToLocal;
    vtkMatrix4x4::Invert(localToView, viewToLocal);
    const char* rows[3] = { "paravizToLocal0", "paravizToLocal1", "paravizToLocal2" };
    const double local[3] = { this->LocalOrigin[0], this->LocalOrigin[1], this->LocalOrigin[2] };
    const std::array<double, 3> reference = this->GridPoint(local);
    const double t[3] = { viewToLocal->GetElement(0, 3), viewToLocal->GetElement(1, 3),
                          viewToLocal->GetElement(2, 3) };
    const std::array<double, 3> shift = this->GridVector(t);
    float translation[3], lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
    {
      float row[3];
      for (int c = 0; c < 3; ++c)
      {
        const double column[3] = { viewToLocal->GetElement(0, c), viewToLocal->GetElement(1, c),
                                   viewToLocal->GetElement(2, c) };
        row[c] = static_cast<float>(this->GridVector(column)[a]);
      }
      program->SetUniform3f(rows[a], row);
      translation[a] = static_cast<float>(shift[a]);
      lo[a] = ClipPlane(this->ClipRegion[2 * a] - reference[a]);
      hi[a] = ClipPlane(this->ClipRegion[2 * a + 1] - reference[a]);
    }
    program->SetUniform3f("paravizToLocalT", translation);
    program->SetUniform3f("paravizClipLo", lo);
    program->SetUniform3f("paravizClipHi", hi);
  }

  /// All points (vtkOpenGLSphereMapper's glDrawArrays), or only Subset's, as indexed points.
  void RenderPieceDraw(vtkRenderer* ren, vtkActor* act) override
  {
    if (!this->Subset)
    {
      this->Superclass::RenderPieceDraw(ren, act);
      return;
    }
    if (this->Subset->empty() || this->VBOs->GetNumberOfTuples("vertexMC") == 0)
    {
      return;
    }
    this->UpdateShaders(this->Primitives[PrimitiveTris], ren, act);
    if (this->SubsetBuffer == 0)
    {
      glGenBuffers(1, &this->SubsetBuffer);
    }
    // Bound with the mapper's vertex array bound, then unbound again: the vertex array keeps
    // no element buffer for the plain draws.
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, this->SubsetBuffer);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, this->Subset->size() * sizeof(std::uint32_t),
                 this->Subset->data(), GL_STREAM_DRAW);
    glDrawElements(GL_POINTS, static_cast<GLsizei>(this->Subset->size()), GL_UNSIGNED_INT, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  }

private:
  GLuint SubsetBuffer = 0;

  vtkParaVizSphereImpostorMapper(const vtkParaVizSphereImpostorMapper&) = delete;
  void operator=(const vtkParaVizSphereImpostorMapper&) = delete;
};
vtkStandardNewMacro(vtkParaVizSphereImpostorMapper);

class vtkParaVizSphereMapper::vtkInternals
{
public:
  vtkNew<vtkParaVizSphereImpostorMapper> Impostors;
  vtkSmartPointer<vtkPolyData> Prepared; ///< nullptr: nothing to draw (or refused)
  vtkTimeStamp PreparedTime;
  double LargestRadius = 0.0;
  /// Of Prepared (GetBoundsSeenFrom): the centres' bounds, the largest radius of the ordinary
  /// spheres, and the outsized ones (x, y, z, r: radius over 1/8 of the centres' diagonal).
  std::array<double, 6> CentreBounds{ { 0, 0, 0, 0, 0, 0 } };
  double OrdinaryRadius = 0.0;
  std::vector<std::array<double, 4>> Outsized;
  bool Refused = false;
  /// Prepared with float points relative to LocalOrigin (nullptr while the origin is 0).
  vtkSmartPointer<vtkPolyData> Local;
  std::array<double, 3> LocalOrigin{ { 0, 0, 0 } };
  vtkTimeStamp LocalTime;

  /// Occlusion culling (see DrawCulled): the spheres the last render found not hidden, for the
  /// polydata LikelyFor at LikelyTime; the viewport's depth.
  std::vector<std::uint32_t> Likely;
  vtkPolyData* LikelyFor = nullptr;
  vtkMTimeType LikelyTime = 0;
  std::vector<float> Depth;
  paraviz::SphereGroups Groups; ///< of LikelyFor's spheres
  /// Spheres the last render drew and the spheres it had (statistics, tests).
  vtkIdType Drawn = 0;
  vtkIdType Spheres = 0;
  /// HasOpaqueGeometry's answer for the prepared polydata OpaqueFor, the lookup table's MTime
  /// OpaqueLUTTime, computed at OpaqueTime.
  bool Opaque = true;
  vtkPolyData* OpaqueFor = nullptr;
  vtkMTimeType OpaqueLUTTime = 0;
  vtkTimeStamp OpaqueTime;
  /// Set when reading the depth back failed once (culling is then left out for good).
  bool CullingFailed = false;
  /// Whether the last render culled; the window whose renderer was asked and its answer.
  bool Culled = false;
  vtkOpenGLRenderWindow* RendererOf = nullptr;
  bool SoftwareRenderer = false;

  vtkPolyData* Localize(const std::array<double, 3>& origin);
};

//------------------------------------------------------------------------------
/**
 * What the impostors draw for a local origin: Prepared itself for origin 0, else a shallow copy
 * whose points are float(p - origin), the difference taken in double (rebuilt when Prepared or
 * the origin changes). Input: Prepared (not null) and the origin; output: the polydata to draw.
 */
vtkPolyData* vtkParaVizSphereMapper::vtkInternals::Localize(const std::array<double, 3>& origin)
{
  if (origin == std::array<double, 3>{ { 0, 0, 0 } })
  {
    this->Local = nullptr;
    this->LocalOrigin = origin;
    return this->Prepared;
  }
  if (this->Local && this->LocalOrigin == origin && this->LocalTime > this->PreparedTime)
  {
    return this->Local;
  }
  this->Local = vtkSmartPointer<vtkPolyData>::New();
  this->Local->ShallowCopy(this->Prepared);
  this->Local->SetPoints(paraviz::LocalPoints(this->Prepared->GetPoints(), origin));
  this->LocalOrigin = origin;
  this->LocalTime.Modified();
  return this->Local;
}

vtkStandardNewMacro(vtkParaVizSphereMapper);

//------------------------------------------------------------------------------
vtkParaVizSphereMapper::vtkParaVizSphereMapper()
  : Internals(new vtkInternals())
{
}

//------------------------------------------------------------------------------
vtkParaVizSphereMapper::~vtkParaVizSphereMapper()
{
  this->SetRadiusArrayName(nullptr);
  delete this->Internals;
}

//------------------------------------------------------------------------------
int vtkParaVizSphereMapper::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  return 1;
}

//------------------------------------------------------------------------------
bool vtkParaVizSphereMapper::SetClipRegion(const double region[6])
{
  for (int i = 0; i < 6; ++i)
  {
    if (std::isnan(region[i]))
    {
      vtkErrorMacro("SetClipRegion: NaN bound; clip region unchanged.");
      return false;
    }
  }
  if (!this->Clip || !std::equal(region, region + 6, this->ClipRegion))
  {
    std::copy(region, region + 6, this->ClipRegion);
    this->Clip = true;
    this->Modified();
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkParaVizSphereMapper::RemoveClipRegion()
{
  if (this->Clip)
  {
    this->Clip = false;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkParaVizSphereMapper::SetClipGrid(const double toGrid[9], const double origin[3])
{
  if (!this->ClipGrid || !std::equal(toGrid, toGrid + 9, this->ClipToGrid) ||
      !std::equal(origin, origin + 3, this->ClipGridOrigin))
  {
    std::copy(toGrid, toGrid + 9, this->ClipToGrid);
    std::copy(origin, origin + 3, this->ClipGridOrigin);
    this->ClipGrid = true;
    this->Modified();
  }
}

void vtkParaVizSphereMapper::RemoveClipGrid()
{
  if (this->ClipGrid)
  {
    const double identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    std::copy(identity, identity + 9, this->ClipToGrid);
    std::fill(this->ClipGridOrigin, this->ClipGridOrigin + 3, 0.0);
    this->ClipGrid = false;
    this->Modified();
  }
}

bool vtkParaVizSphereMapper::GetClipRegion(double region[6]) const
{
  std::copy(this->ClipRegion, this->ClipRegion + 6, region);
  return this->Clip;
}

namespace
{
/// The polydata leaves of `data` merged into one (the leaf itself when there is one).
vtkSmartPointer<vtkPolyData> MergeLeaves(vtkDataObject* data)
{
  if (auto* pd = vtkPolyData::SafeDownCast(data))
  {
    return pd;
  }
  auto* cd = vtkCompositeDataSet::SafeDownCast(data);
  if (!cd)
  {
    return nullptr;
  }
  vtkNew<vtkAppendPolyData> append;
  vtkPolyData* single = nullptr;
  int leaves = 0;
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(cd->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    auto* pd = vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
    if (pd && pd->GetNumberOfPoints() > 0)
    {
      single = pd;
      append->AddInputData(pd);
      ++leaves;
    }
  }
  if (leaves <= 1)
  {
    return single;
  }
  append->Update();
  return append->GetOutput();
}

/// Whether `r` (as the GPU gets it: a float) is a radius a sphere can have.
bool GoodRadius(double r)
{
  const float f = static_cast<float>(r);
  return std::isfinite(f) && f > 0;
}

/// Number of radii that are not finite and positive.
vtkIdType CountBadFloatRadii(vtkFloatArray* radii)
{
  vtkIdType bad = 0;
  for (vtkIdType i = 0, n = radii->GetNumberOfValues(); i < n; ++i)
  {
    bad += GoodRadius(radii->GetValue(i)) ? 0 : 1;
  }
  return bad;
}
} // namespace

//------------------------------------------------------------------------------
vtkIdType vtkParaVizSphereMapper::CountBadRadii(vtkDataObject* data, vtkIdType& total)
{
  total = 0;
  vtkIdType bad = 0;
  const auto count = [&](vtkDataSet* ds)
  {
    const vtkIdType n = ds ? ds->GetNumberOfPoints() : 0;
    vtkDataArray* source =
      this->RadiusArrayName && n ? ds->GetPointData()->GetArray(this->RadiusArrayName) : nullptr;
    vtkUnsignedCharArray* ghosts = n ? ds->GetPointGhostArray() : nullptr;
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (ghosts && (ghosts->GetValue(i) & vtkDataSetAttributes::DUPLICATEPOINT))
      {
        continue; // another rank's atom: counted there
      }
      ++total;
      bad += GoodRadius(source ? source->GetComponent(i, 0) : this->Radius) ? 0 : 1;
    }
  };
  paraviz::ForEachDataSet(data, count);
  return bad;
}

//------------------------------------------------------------------------------
vtkPolyData* vtkParaVizSphereMapper::Prepare()
{
  vtkInternals& I = *this->Internals;
  vtkDataObject* input =
    this->GetNumberOfInputConnections(0) ? this->GetInputDataObject(0, 0) : nullptr;
  if (input && I.PreparedTime > input->GetMTime() && I.PreparedTime > this->GetMTime())
  {
    return I.Prepared;
  }
  I.PreparedTime.Modified();
  I.Prepared = nullptr;
  I.LargestRadius = 0.0;
  I.Refused = this->RefuseAll;
  if (I.Refused)
  {
    return nullptr;
  }
  vtkSmartPointer<vtkPolyData> merged = MergeLeaves(input);
  if (!merged || merged->GetNumberOfPoints() == 0)
  {
    return nullptr;
  }
  const vtkIdType n = merged->GetNumberOfPoints();
  vtkDataArray* source =
    this->RadiusArrayName ? merged->GetPointData()->GetArray(this->RadiusArrayName) : nullptr;
  vtkNew<vtkFloatArray> radii;
  radii->SetName(PreparedRadiusName);
  radii->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    radii->SetValue(i, static_cast<float>(source ? source->GetComponent(i, 0) : this->Radius));
  }
  const vtkIdType bad = CountBadFloatRadii(radii);
  if (bad > 0 && !this->ReportBadRadii)
  {
    I.Refused = true; // the caller decides and reports over all ranks
    return nullptr;
  }
  if (bad > 0)
  {
    I.Refused = true;
    std::ostringstream what;
    if (source)
    {
      what << bad << " of " << n << " radii in point array '" << this->RadiusArrayName << "'";
    }
    else
    {
      what << "the constant radius " << this->Radius << " (" << n << " spheres)";
    }
    vtkErrorMacro("ParaViz Spheres: "
                  << what.str()
                  << " are zero, negative, NaN or infinite; nothing is drawn. Fix "
                     "the radii or choose another radius array or constant.");
    return nullptr;
  }
  vtkNew<vtkPolyData> prepared;
  prepared->ShallowCopy(merged);
  prepared->GetPointData()->AddArray(radii);
  I.LargestRadius = radii->GetRange(0)[1];
  I.Prepared = prepared;
  I.Outsized.clear();
  I.OrdinaryRadius = 0.0;
  prepared->GetPoints()->GetBounds(I.CentreBounds.data());
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = I.CentreBounds[2 * a];
    hi[a] = I.CentreBounds[2 * a + 1];
  }
  const double outsized = std::sqrt(vtkMath::Distance2BetweenPoints(lo, hi)) / 8;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double r = radii->GetValue(i);
    if (r > outsized)
    {
      double c[3];
      prepared->GetPoint(i, c);
      I.Outsized.push_back({ { c[0], c[1], c[2], r } });
    }
    else
    {
      I.OrdinaryRadius = std::max(I.OrdinaryRadius, r);
    }
  }
  return I.Prepared;
}

//------------------------------------------------------------------------------
double vtkParaVizSphereMapper::GetLargestRadius()
{
  this->Prepare();
  return this->Internals->LargestRadius;
}

//------------------------------------------------------------------------------
bool vtkParaVizSphereMapper::GetRadiiRefused()
{
  this->Prepare();
  return this->Internals->Refused;
}

//------------------------------------------------------------------------------
double* vtkParaVizSphereMapper::GetBounds()
{
  vtkMath::UninitializeBounds(this->Bounds);
  vtkPolyData* prepared = this->Prepare();
  if (!prepared)
  {
    return this->Bounds;
  }
  prepared->GetPoints()->GetBounds(this->Bounds);
  const double r = this->Internals->LargestRadius;
  for (int a = 0; a < 3; ++a)
  {
    this->Bounds[2 * a] -= r;
    this->Bounds[2 * a + 1] += r;
  }
  return this->Bounds;
}

//------------------------------------------------------------------------------
bool vtkParaVizSphereMapper::GetBoundsSeenFrom(const double eye[3], double bounds[6],
                                               vtkIdType& leftOut)
{
  leftOut = 0;
  vtkMath::UninitializeBounds(bounds);
  if (!this->Prepare())
  {
    return false;
  }
  const vtkInternals& I = *this->Internals;
  for (int a = 0; a < 3; ++a)
  {
    bounds[2 * a] = I.CentreBounds[2 * a] - I.OrdinaryRadius;
    bounds[2 * a + 1] = I.CentreBounds[2 * a + 1] + I.OrdinaryRadius;
  }
  for (const std::array<double, 4>& s : I.Outsized)
  {
    if (vtkMath::Distance2BetweenPoints(eye, s.data()) <= s[3] * s[3])
    {
      ++leftOut; // the eye is inside: no first hit in front of it
      continue;
    }
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] = std::min(bounds[2 * a], s[a] - s[3]);
      bounds[2 * a + 1] = std::max(bounds[2 * a + 1], s[a] + s[3]);
    }
  }
  return true;
}

namespace
{
/// The cull view of a draw: the impostors' own matrices in double (local -> view as
/// SetCameraShaderParameters sets MCVCMatrix, view -> clip as vtkOpenGLCamera gives the
/// shaders' VCDCMatrix). False without an OpenGL camera.
bool MakeCullView(vtkRenderer* ren, vtkActor* act, const std::array<double, 3>& origin,
                  paraviz::SphereCullView& view)
{
  auto* camera = vtkOpenGLCamera::SafeDownCast(ren->GetActiveCamera());
  if (!camera)
  {
    return false;
  }
  vtkMatrix4x4* wcvc = nullptr;
  vtkMatrix4x4* vcdc = nullptr;
  vtkMatrix4x4* wcdc = nullptr;
  vtkMatrix3x3* normals = nullptr;
  camera->GetKeyMatrices(ren, wcvc, normals, vcdc, wcdc);
  vtkNew<vtkMatrix4x4> localToView;
  LocalToView(camera, act, origin, localToView);
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      view.LocalToView[4 * i + j] = localToView->GetElement(i, j);
      view.ViewToClip[4 * i + j] = vcdc->GetElement(j, i); // OpenGL's transpose back
    }
  }
  view.Parallel = camera->GetParallelProjection() != 0;
  return true;
}

/// The depth of the viewport (x, y, width, height) of the framebuffer being drawn into, as
/// window depths in [0, 1], row 0 at the bottom. False (and depth unchanged) on a GL error.
bool ReadDepth(vtkOpenGLState* state, int x, int y, int width, int height,
               std::vector<float>& depth)
{
  depth.resize(static_cast<std::size_t>(width) * height);
  unsigned int drawFramebuffer = 0, drawBuffer = 0;
  state->GetCurrentDrawFramebufferState(drawFramebuffer, drawBuffer);
  state->PushReadFramebufferBinding();
  state->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, drawFramebuffer);
  for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i)
  {
    // errors left by earlier calls are not this read's
  }
  // Through the state cache: a raw glPixelStorei would leave VTK believing its own alignment
  // (1) still holds, and VTK's later RGB reads of rows that are not a multiple of 4 bytes (a
  // screenshot of a window 310 pixels wide) would then overrun their buffers.
  state->vtkglPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(x, y, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  const bool ok = glGetError() == GL_NO_ERROR;
  state->PopReadFramebufferBinding();
  return ok;
}

/// f(p) with p the float or double values of `points` (false: other types, f not called).
template <class F>
bool WithPoints(vtkDataArray* points, F&& f)
{
  if (auto* a = vtkFloatArray::SafeDownCast(points))
  {
    f(a->GetPointer(0));
    return true;
  }
  if (auto* a = vtkDoubleArray::SafeDownCast(points))
  {
    f(a->GetPointer(0));
    return true;
  }
  return false;
}
} // namespace

//------------------------------------------------------------------------------
/**
 * Occlusion culling (the two-phase scheme of GPU occlusion culling, with the test on the CPU):
 * first the spheres that the previous render found not hidden (Likely) are drawn; then, in up to
 * MaxCullRounds rounds, the viewport's depth is read back, the spheres not drawn yet that
 * paraviz::SphereHidden finds hidden behind it are dropped (src/SphereCulling.h: no pixel center
 * of the rectangle around the silhouette whose ray meets the sphere, or the sphere's nearest
 * point strictly behind the depth at every one of them), and the nearest 1 / RoundFraction of
 * the rest (by nearest-point depth, at least MinCullRound) is drawn; the last round draws all
 * that is left. A sphere dropped would
 * have failed the depth test at every fragment, and later draws only bring the depth nearer, so
 * the image is the one of drawing them all (up to the order of exactly equal depths). At the
 * end the depth is read again and the drawn spheres that show in it (paraviz::SphereShows) become
 * the next render's Likely. llvmpipe shades every fragment of a shader that writes gl_FragDepth,
 * hidden or not, so in a dense system this removes most of the work. Left out (returns false,
 * nothing drawn) when OcclusionCulling does not want it (CullingWanted), for a selection pass, a
 * translucent actor, VTK clipping planes, multisampling, no depth test or depth writes, a
 * projection that is neither perspective nor parallel, or after a depth read failed once. Input:
 * the polydata the impostors draw (with the prepared radii) and their local origin; output: true
 * when the spheres were drawn.
 */
bool vtkParaVizSphereMapper::DrawCulled(vtkRenderer* ren, vtkActor* act, vtkPolyData* drawn,
                                        const std::array<double, 3>& origin)
{
  vtkInternals& I = *this->Internals;
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  const bool planes = this->ClippingPlanes && this->ClippingPlanes->GetNumberOfItems() > 0;
  auto* radii = vtkFloatArray::SafeDownCast(drawn->GetPointData()->GetArray(PreparedRadiusName));
  const vtkIdType n = drawn->GetNumberOfPoints();
  I.Culled = false;
  if (!window || !this->CullingWanted(window) || I.CullingFailed || !radii || ren->GetSelector() ||
      planes || act->IsRenderingTranslucentPolygonalGeometry() ||
      act->GetProperty()->GetOpacity() < 1.0 || n > static_cast<vtkIdType>(UINT32_MAX))
  {
    return false;
  }
  vtkOpenGLState* state = window->GetState();
  unsigned char depthMask = 0;
  state->vtkglGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask);
  int sampleBuffers = 0;
  state->vtkglGetIntegerv(GL_SAMPLE_BUFFERS, &sampleBuffers);
  int width = 0, height = 0, x = 0, y = 0;
  ren->GetTiledSizeAndOrigin(&width, &height, &x, &y);
  paraviz::SphereCullView view;
  if (!state->GetEnumState(GL_DEPTH_TEST) || !depthMask || sampleBuffers > 0 || width <= 0 ||
      height <= 0 || !MakeCullView(ren, act, origin, view))
  {
    return false;
  }
  view.Width = width;
  view.Height = height;
  if (!paraviz::PrepareSphereCullView(view))
  {
    return false;
  }
  vtkDataArray* points = drawn->GetPoints()->GetData();
  const float* r = radii->GetPointer(0);
  if (I.LikelyFor != drawn || I.LikelyTime != drawn->GetMTime())
  {
    I.Likely.clear();
    if (!WithPoints(points,
                    [&](const auto* p)
                    { paraviz::BuildSphereGroups(p, r, 0.0f, n, SpheresPerGroup, I.Groups); }))
    {
      return false; // neither float nor double points
    }
    I.LikelyFor = drawn;
    I.LikelyTime = drawn->GetMTime();
  }
  I.Depth.resize(static_cast<std::size_t>(width) * height); // ReadDepth keeps this size
  view.Depth = I.Depth.data();
  vtkParaVizSphereImpostorMapper* impostors = I.Impostors;
  // (1) The spheres that showed last time.
  impostors->Subset = &I.Likely;
  impostors->Render(ren, act);
  std::vector<std::uint32_t> drawnNow = I.Likely;
  // (2) The others, front to back in rounds, each culled against the depth of all drawn before.
  std::vector<char> skip(n, 0);
  for (std::uint32_t i : I.Likely)
  {
    skip[i] = 1;
  }
  paraviz::SphereCullRounds rounds;
  paraviz::CullRoundRule rule;
  rule.MaxRounds = MaxCullRounds;
  rule.Fraction = RoundFraction;
  rule.MinRound = MinCullRound;
  std::vector<std::uint32_t> round;
  for (bool more = true; more;)
  {
    if (ReadDepth(state, x, y, width, height, I.Depth))
    {
      WithPoints(points,
                 [&](const auto* p) {
                   more =
                     paraviz::NextCullRound(view, I.Groups, p, r, 0.0f, skip, rule, rounds, round);
                 });
    }
    else
    {
      I.CullingFailed = true;
      vtkWarningMacro("ParaViz Spheres: reading the depth buffer back failed; occlusion culling "
                      "is left out from now on.");
      round.clear();
      paraviz::RemainingCullSpheres(I.Groups, skip, rounds, round);
      more = false;
    }
    impostors->Subset = &round;
    impostors->Render(ren, act);
    drawnNow.insert(drawnNow.end(), round.begin(), round.end());
  }
  impostors->Subset = nullptr;
  I.Drawn = static_cast<vtkIdType>(drawnNow.size());
  I.Spheres = n;
  I.Culled = true;
  // The next render's first spheres: those drawn now that show in the finished depth (the
  // rounds' spheres by the footprints they were culled with).
  if (!I.CullingFailed && ReadDepth(state, x, y, width, height, I.Depth))
  {
    WithPoints(points,
               [&](const auto* p)
               { paraviz::KeepShowingSpheres(view, p, r, 0.0f, ShowsTolerance, I.Likely); });
    paraviz::KeepShowingFootprints(view, ShowsTolerance, rounds.Taken);
    drawnNow = I.Likely;
    for (const paraviz::SphereFootprint& fp : rounds.Taken)
    {
      drawnNow.push_back(fp.Index);
    }
  }
  std::sort(drawnNow.begin(), drawnNow.end());
  I.Likely.swap(drawnNow);
  return true;
}

//------------------------------------------------------------------------------
bool vtkParaVizSphereMapper::CullingWanted(vtkOpenGLRenderWindow* window)
{
  if (this->OcclusionCulling != CullingAuto)
  {
    return this->OcclusionCulling == CullingOn;
  }
  vtkInternals& I = *this->Internals;
  if (I.RendererOf != window)
  {
    // Mesa's software rasterizers: llvmpipe, softpipe, swr ("SWR", "OpenSWR").
    const char* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const std::string renderer = name ? name : "";
    I.SoftwareRenderer = renderer.find("llvmpipe") != std::string::npos ||
      renderer.find("softpipe") != std::string::npos || renderer.find("SWR") != std::string::npos;
    I.RendererOf = window;
  }
  return I.SoftwareRenderer;
}

//------------------------------------------------------------------------------
bool vtkParaVizSphereMapper::GetLastRenderCulled() const
{
  return this->Internals->Culled;
}

//------------------------------------------------------------------------------
vtkIdType vtkParaVizSphereMapper::GetNumberOfDrawnSpheres() const
{
  return this->Internals->Drawn;
}

//------------------------------------------------------------------------------
vtkIdType vtkParaVizSphereMapper::GetNumberOfSpheres() const
{
  return this->Internals->Spheres;
}

//------------------------------------------------------------------------------
void vtkParaVizSphereMapper::Render(vtkRenderer* ren, vtkActor* act)
{
  vtkPolyData* prepared = this->Prepare();
  if (!prepared)
  {
    return;
  }
  vtkInternals& I = *this->Internals;
  vtkParaVizSphereImpostorMapper* impostors = I.Impostors;
  // 0 with VTK clipping planes: they apply to the VBO's coordinates in model space.
  const std::array<double, 3> origin = paraviz::LocalOriginOf(ren->GetActiveCamera(), act, this);
  vtkPolyData* drawn = I.Localize(origin);
  // Colouring (lookup table, scalar visibility, colour array, scalar mode, ...) and clipping
  // planes as ParaView set them on this mapper.
  impostors->vtkMapper::ShallowCopy(this);
  // One colour per sphere (per point): vtkOpenGLSphereMapper has no colour-texture path.
  impostors->SetInterpolateScalarsBeforeMapping(0);
  if (impostors->GetInputDataObject(0, 0) != drawn)
  {
    impostors->SetInputDataObject(drawn);
  }
  impostors->SetScaleArray(PreparedRadiusName);
  // Uniforms only (set at every draw): no shader or buffer rebuild when the region changes.
  impostors->Clip = this->Clip;
  std::copy(this->ClipRegion, this->ClipRegion + 6, impostors->ClipRegion);
  std::copy(this->ClipToGrid, this->ClipToGrid + 9, impostors->ToGrid);
  std::copy(this->ClipGridOrigin, this->ClipGridOrigin + 3, impostors->GridOrigin);
  impostors->LocalOrigin = origin;
  if (!this->DrawCulled(ren, act, drawn, origin))
  {
    impostors->Render(ren, act);
    I.Drawn = I.Spheres = drawn->GetNumberOfPoints();
  }
}

//------------------------------------------------------------------------------
bool vtkParaVizSphereMapper::HasOpaqueGeometry()
{
  // Asked several times a frame (every render pass): the answer is kept until the data, the
  // mapper or its lookup table change (a table's IsOpaque may visit every scalar).
  vtkInternals& I = *this->Internals;
  vtkPolyData* prepared = this->ScalarVisibility ? this->Prepare() : nullptr;
  const vtkMTimeType lut = this->LookupTable ? this->LookupTable->GetMTime() : 0;
  if (I.OpaqueFor == prepared && I.OpaqueTime > this->GetMTime() && I.OpaqueLUTTime == lut &&
      (!prepared || I.OpaqueTime > prepared->GetMTime()))
  {
    return I.Opaque;
  }
  I.OpaqueFor = prepared;
  I.OpaqueLUTTime = lut;
  I.OpaqueTime.Modified();
  I.Opaque = this->ColorsAreOpaque(prepared);
  return I.Opaque;
}

//------------------------------------------------------------------------------
bool vtkParaVizSphereMapper::ColorsAreOpaque(vtkPolyData* prepared)
{
  int cellFlag = 0;
  vtkAbstractArray* scalars = prepared
    ? vtkAbstractMapper::GetAbstractScalars(prepared, this->ScalarMode, this->ArrayAccessMode,
                                            this->ArrayId, this->ArrayName, cellFlag)
    : nullptr;
  if (!scalars)
  {
    return true;
  }
  auto* colors = vtkUnsignedCharArray::SafeDownCast(scalars);
  const int components = scalars->GetNumberOfComponents();
  if (colors && this->ColorMode != VTK_COLOR_MODE_MAP_SCALARS &&
      (components == 4 || components == 2))
  {
    // Direct colours: opaque when every alpha is 255.
    double range[2];
    colors->GetRange(range, components - 1);
    return range[0] >= 255.0;
  }
  return this->GetLookupTable()->IsOpaque(scalars, this->ColorMode, this->ArrayComponent) != 0;
}

//------------------------------------------------------------------------------
bool vtkParaVizSphereMapper::HasTranslucentPolygonalGeometry()
{
  return !this->HasOpaqueGeometry();
}

//------------------------------------------------------------------------------
void vtkParaVizSphereMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internals->Impostors->ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
void vtkParaVizSphereMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RadiusArrayName: " << (this->RadiusArrayName ? this->RadiusArrayName : "(none)")
     << endl;
  os << indent << "Radius: " << this->Radius << endl;
  os << indent << "Clip: " << this->Clip << endl;
  os << indent << "ClipGrid: " << this->ClipGrid << endl;
  os << indent << "OcclusionCulling: " << this->OcclusionCulling << endl;
}
