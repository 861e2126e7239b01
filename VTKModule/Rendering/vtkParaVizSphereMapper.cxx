#include "vtkParaVizSphereMapper.h"

#include "vtkParaVizCoreAdapters.h"

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkCamera.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkInformation.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLHelper.h>
#include <vtkOpenGLSphereMapper.h>
#include <vtkOpenGLVertexBufferObject.h>
#include <vtkPlaneCollection.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkShader.h>
#include <vtkShaderProgram.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

namespace
{
/// Name of the float radius array the impostor mapper reads (added to the prepared polydata).
const char* const PreparedRadiusName = "ParaVizSphereRadius";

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
  radiusVCGSOutput = r;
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
  //VTK::PrimID::Impl
  //VTK::Clip::Impl
  //VTK::Color::Impl
  centerVCGSOutput = center.xyz / center.w;
  //VTK::Picking::Impl
  // An equilateral triangle whose incircle has radius s: corners at 2s from the center.
  float s = grow * r;
  vertexVCGSOutput = center + s * (-1.7320508 * across - up);
  gl_Position = VCDCMatrix * vertexVCGSOutput;
  EmitVertex();
  vertexVCGSOutput = center + s * (1.7320508 * across - up);
  gl_Position = VCDCMatrix * vertexVCGSOutput;
  EmitVertex();
  vertexVCGSOutput = center + s * (2.0 * up);
  gl_Position = VCDCMatrix * vertexVCGSOutput;
  EmitVertex();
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
//VTK::Normal::Dec)";

/// Fragment: the ray-sphere hit (as vtkOpenGLSphereMapper computes it: eye moved to 3 radii
/// from the sphere against float noise, unit sphere), then the box clip on the first hit in
/// model coordinates relative to the local origin, then the depth (discarded outside
/// [near, far]). invertedDepth is -1 in the back-face pass of translucent spheres.
const char* const HitAndClip = R"(
  vec3 EyePos;
  vec3 EyeDir;
  if (cameraParallel != 0)
  {
    EyePos = vec3(vertexVC.x, vertexVC.y, vertexVC.z + 3.0 * radiusVCVSOutput);
    EyeDir = vec3(0.0, 0.0, -1.0);
  }
  else
  {
    EyeDir = normalize(vertexVC.xyz);
    EyePos = vec3(0.0, 0.0, 0.0);
    if (length(vertexVC.xyz) > 3.0 * radiusVCVSOutput)
    {
      EyePos = vertexVC.xyz - 3.0 * radiusVCVSOutput * EyeDir;
    }
  }
  vec3 q = (EyePos - centerVCVSOutput) / radiusVCVSOutput;
  float b = dot(q, EyeDir);
  float disc = b * b - (dot(q, q) - 1.0);
  if (disc < 0.0)
  {
    discard;
  }
  float t = -b - invertedDepth * sqrt(disc);
  vec3 normalVCVSOutput = normalize(q + t * EyeDir);
  vertexVC.xyz = normalVCVSOutput * radiusVCVSOutput + centerVCVSOutput;
  if (paravizClip != 0)
  {
    vec3 h = vertexVC.xyz;
    vec3 X = vec3(dot(paravizToLocal0, h), dot(paravizToLocal1, h), dot(paravizToLocal2, h)) +
      paravizToLocalT;
    if (any(lessThan(X, paravizClipLo)) || any(greaterThanEqual(X, paravizClipHi)))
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
  /// The model point that local (VBO) coordinate 0 stands for (see paraviz::LocalOriginOf).
  std::array<double, 3> LocalOrigin{ { 0, 0, 0 } };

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
  }

  /**
   * The clip uniforms: view coordinates -> local coordinates (model minus LocalOrigin), the
   * inverse of localToView computed in double and rounded once, and the region's planes as
   * float(plane - LocalOrigin). Only the camera, the actor, the origin (itself a function of
   * the camera) and the region enter, so every rank gets the same floats.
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
    float translation[3], lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
    {
      float row[3];
      for (int c = 0; c < 3; ++c)
      {
        row[c] = static_cast<float>(viewToLocal->GetElement(a, c));
      }
      program->SetUniform3f(rows[a], row);
      translation[a] = static_cast<float>(viewToLocal->GetElement(a, 3));
      lo[a] = ClipPlane(this->ClipRegion[2 * a] - this->LocalOrigin[a]);
      hi[a] = ClipPlane(this->ClipRegion[2 * a + 1] - this->LocalOrigin[a]);
    }
    program->SetUniform3f("paravizToLocalT", translation);
    program->SetUniform3f("paravizClipLo", lo);
    program->SetUniform3f("paravizClipHi", hi);
  }

private:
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
  bool Refused = false;
  /// Prepared with float points relative to LocalOrigin (nullptr while the origin is 0).
  vtkSmartPointer<vtkPolyData> Local;
  std::array<double, 3> LocalOrigin{ { 0, 0, 0 } };
  vtkTimeStamp LocalTime;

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

/// Number of radii that are not finite and positive.
vtkIdType CountBadRadii(vtkFloatArray* radii)
{
  vtkIdType bad = 0;
  for (vtkIdType i = 0, n = radii->GetNumberOfValues(); i < n; ++i)
  {
    const float r = radii->GetValue(i);
    bad += (std::isfinite(r) && r > 0) ? 0 : 1;
  }
  return bad;
}
} // namespace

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
  I.Refused = false;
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
  const vtkIdType bad = CountBadRadii(radii);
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
    vtkErrorMacro("ParaViz Spheres: " << what.str()
                                      << " are zero, negative or NaN; nothing is drawn. Fix the "
                                         "radii or choose another radius array or constant.");
    return nullptr;
  }
  vtkNew<vtkPolyData> prepared;
  prepared->ShallowCopy(merged);
  prepared->GetPointData()->AddArray(radii);
  I.LargestRadius = radii->GetRange(0)[1];
  I.Prepared = prepared;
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
  impostors->LocalOrigin = origin;
  impostors->Render(ren, act);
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
}
