// ParaViz: the impostor mapper of ParaViz Spheres (see the header), its shaders and uniforms.
#include "vtkParaVizSphereImpostorMapper.h"

#include "vtkParaVizSphereClipDec.h"    // generated from shaders/*.glsl
#include "vtkParaVizSphereHitAndClip.h" // (VTKModule/Rendering/CMakeLists.txt)
#include "vtkParaVizSphereImpostorGS.h"

#include "DistinctValues.h"
#include "PixelSide.h"
#include "SphereCulling.h"
#include "vtkParaVizCoreAdapters.h"
#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkCamera.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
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
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtk_glew.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>
#include <vector>

namespace
{
/// Geometry shader: one camera-facing triangle per sphere whose incircle is the sphere's
/// silhouette in the plane through its center (perspective: radius r d / sqrt(d^2 - r^2) at
/// distance d, larger than r; VTK's own triangle uses r and cuts off the rims of near spheres).
/// Spheres that contain the eye are dropped (only their back faces would be visible).
// (shaders/vtkParaVizSphereImpostorGS.glsl, compiled in as vtkParaVizSphereImpostorGS)

/// Fragment declarations of the box clip.
// (shaders/vtkParaVizSphereClipDec.glsl, compiled in as vtkParaVizSphereClipDec)

/// Fragment: the ray-sphere hit, then the box clip on the first hit in model coordinates
/// relative to the local origin, then the depth (discarded outside [near, far]). The hit is taken
/// from the ray's closest approach to the center (w: center minus its projection on the ray), so
/// r^2 - |w|^2 errs by the rounding of the center's coordinates, not of their squares (what
/// b^2 - |c|^2 + r^2 would lose for far spheres; vtkOpenGLSphereMapper moves the eye to 3 radii
/// from the sphere instead), and the unit normal is (hit - center) / r without a normalize; a
/// software rasterizer shades every fragment, so every operation here counts. invertedDepth is
/// -1 in the back-face pass of translucent spheres (the far hit, the normal turned inward).
// (shaders/vtkParaVizSphereHitAndClip.glsl, compiled in as vtkParaVizSphereHitAndClip)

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
} // namespace

vtkStandardNewMacro(vtkParaVizSphereImpostorMapper);

//------------------------------------------------------------------------------
void vtkParaVizSphereImpostorMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->SubsetBuffer != 0 && window)
  {
    static_cast<vtkOpenGLRenderWindow*>(window)->MakeCurrent();
    glDeleteBuffers(1, &this->SubsetBuffer);
  }
  this->SubsetBuffer = 0;
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
vtkParaVizSphereImpostorMapper::vtkParaVizSphereImpostorMapper()
{
  // The VBO holds local coordinates already; VTK's own shift would not reach the impostor
  // shaders (vtkOpenGLSphereMapper sets MCVCMatrix without it).
  this->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
}

//------------------------------------------------------------------------------
void vtkParaVizSphereImpostorMapper::GetShaderTemplate(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  this->Superclass::GetShaderTemplate(shaders, ren, act);
  shaders[vtkShader::Geometry]->SetSource(vtkParaVizSphereImpostorGS);
}

//------------------------------------------------------------------------------
void vtkParaVizSphereImpostorMapper::ReplaceShaderValues(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  // Ours first: the superclass then finds its own tags only (Depth::Impl is gone).
  std::string fs = shaders[vtkShader::Fragment]->GetSource();
  vtkShaderProgram::Substitute(fs, "//VTK::Normal::Dec", vtkParaVizSphereClipDec);
  vtkShaderProgram::Substitute(fs, "//VTK::Depth::Impl", vtkParaVizSphereHitAndClip);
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

//------------------------------------------------------------------------------
bool vtkParaVizSphereImpostorMapper::GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO,
                                                             vtkRenderer* ren, vtkActor* act)
{
  return this->Superclass::GetNeedToRebuildShaders(cellBO, ren, act) ||
    this->BuiltWithoutSpecular != (act->GetProperty()->GetSpecular() == 0.0);
}

//------------------------------------------------------------------------------
void vtkParaVizSphereImpostorMapper::SetCameraShaderParameters(vtkOpenGLHelper& cellBO,
                                                               vtkRenderer* ren, vtkActor* act)
{
  this->Superclass::SetCameraShaderParameters(cellBO, ren, act);
  vtkNew<vtkMatrix4x4> localToView;
  paraviz::LocalToView(ren->GetActiveCamera(), act, this->LocalOrigin, localToView);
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

//------------------------------------------------------------------------------
void vtkParaVizSphereImpostorMapper::SetPixelSideUniforms(vtkShaderProgram* program,
                                                          vtkRenderer* ren, vtkActor* act,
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

//------------------------------------------------------------------------------
std::array<double, 3> vtkParaVizSphereImpostorMapper::GridVector(const double v[3]) const
{
  std::array<double, 3> g{};
  for (int r = 0; r < 3; ++r)
  {
    g[r] =
      this->ToGrid[3 * r] * v[0] + this->ToGrid[3 * r + 1] * v[1] + this->ToGrid[3 * r + 2] * v[2];
  }
  return g;
}

//------------------------------------------------------------------------------
std::array<double, 3> vtkParaVizSphereImpostorMapper::GridPoint(const double x[3]) const
{
  const double d[3] = { x[0] - this->GridOrigin[0], x[1] - this->GridOrigin[1],
                        x[2] - this->GridOrigin[2] };
  return this->GridVector(d);
}

//------------------------------------------------------------------------------
void vtkParaVizSphereImpostorMapper::SetClipUniforms(vtkShaderProgram* program,
                                                     vtkMatrix4x4* localToView)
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

//------------------------------------------------------------------------------
vtkUnsignedCharArray* vtkParaVizSphereImpostorMapper::MapScalars(vtkDataSet* input, double alpha,
                                                                 int& cellFlag)
{
  int flag = 0;
  vtkAbstractArray* scalars = input && this->ScalarVisibility
    ? vtkAbstractMapper::GetAbstractScalars(input, this->ScalarMode, this->ArrayAccessMode,
                                            this->ArrayId, this->ArrayName, flag)
    : nullptr;
  const vtkMTimeType table = this->LookupTable ? this->LookupTable->GetMTime() : 0;
  if (this->Colors && scalars && scalars == this->MappedScalars &&
      scalars->GetMTime() == this->MappedScalarsTime && alpha == this->MappedAlpha &&
      this->ColoringTime.GetMTime() == this->MappedColoringTime && table == this->MappedTableTime)
  {
    cellFlag = this->MappedCellFlag;
    return this->Colors;
  }
  ++this->ColorMappings;
  vtkUnsignedCharArray* colors = this->ColorsByDistinctValues && scalars
    ? this->MapDistinctValues(input, scalars, alpha)
    : nullptr;
  if (colors)
  {
    ++this->DistinctValueMappings;
    cellFlag = flag;
  }
  else
  {
    colors = this->Superclass::MapScalars(input, alpha, cellFlag);
  }
  this->MappedScalars = colors ? scalars : nullptr;
  this->MappedScalarsTime = scalars ? scalars->GetMTime() : 0;
  this->MappedColoringTime = this->ColoringTime.GetMTime();
  // After the mapping: vtkMapper sets the table's alpha for it and back (a modification when
  // alpha differs from the table's), and may take the array's own table.
  this->MappedTableTime = this->LookupTable ? this->LookupTable->GetMTime() : 0;
  this->MappedAlpha = alpha;
  this->MappedCellFlag = cellFlag;
  return colors;
}

//------------------------------------------------------------------------------
namespace
{
/// The integer types whose values DenseDistinctValues takes (not bits, not floating point).
bool IsIntegerType(int type)
{
  switch (type)
  {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
    case VTK_UNSIGNED_CHAR:
    case VTK_SHORT:
    case VTK_UNSIGNED_SHORT:
    case VTK_INT:
    case VTK_UNSIGNED_INT:
    case VTK_LONG:
    case VTK_UNSIGNED_LONG:
    case VTK_LONG_LONG:
    case VTK_UNSIGNED_LONG_LONG:
    case VTK_ID_TYPE:
      return true;
    default:
      return false;
  }
}

/**
 * The colours of values[0, n) through `table` via their distinct values, or nullptr when the
 * values span 2^20 integers or more, or more than a quarter of them are distinct (then mapping
 * them all costs no more). `small` receives the distinct values (an array of the scalars' type).
 */
template <typename T>
vtkSmartPointer<vtkUnsignedCharArray> MapThroughDistinct(const T* values, vtkIdType n,
                                                         vtkScalarsToColors* table, int colorMode,
                                                         int component, vtkDataArray* small)
{
  T lo{};
  std::vector<T> distinct;
  std::vector<std::int32_t> slot;
  const size_t count = static_cast<size_t>(n);
  if (!paraviz::DenseDistinctValues(values, count, size_t(1) << 20, std::max<size_t>(1, count / 4),
                                    lo, distinct, slot))
  {
    return nullptr;
  }
  small->SetNumberOfTuples(static_cast<vtkIdType>(distinct.size()));
  std::copy(distinct.begin(), distinct.end(), static_cast<T*>(small->GetVoidPointer(0)));
  vtkSmartPointer<vtkUnsignedCharArray> few;
  few.TakeReference(table->MapScalars(small, colorMode, component));
  if (!few || few->GetNumberOfTuples() != small->GetNumberOfTuples())
  {
    return nullptr;
  }
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  const int c = few->GetNumberOfComponents();
  colors->SetNumberOfComponents(c);
  colors->SetNumberOfTuples(n);
  paraviz::ScatterColors(values, count, lo, slot, few->GetPointer(0), c, colors->GetPointer(0));
  return colors;
}
} // namespace

//------------------------------------------------------------------------------
vtkUnsignedCharArray* vtkParaVizSphereImpostorMapper::MapDistinctValues(vtkDataSet* input,
                                                                        vtkAbstractArray* scalars,
                                                                        double alpha)
{
  vtkDataArray* values = vtkDataArray::SafeDownCast(scalars);
  if (!input || !values || values->GetNumberOfComponents() != 1 ||
      values->GetNumberOfTuples() == 0 || !IsIntegerType(values->GetDataType()) ||
      !values->HasStandardMemoryLayout() || this->CanUseTextureMapForColoring(input))
  {
    return nullptr;
  }
  // The table as vtkMapper::MapScalars chooses and prepares it.
  this->ArrayComponent = 0;
  if (values->GetLookupTable())
  {
    this->SetLookupTable(values->GetLookupTable());
  }
  else
  {
    if (!this->LookupTable)
    {
      this->CreateDefaultLookupTable();
    }
    this->LookupTable->Build();
  }
  if (!this->UseLookupTableScalarRange)
  {
    this->LookupTable->SetRange(this->ScalarRange);
  }
  vtkScalarsToColors* table = this->LookupTable;
  const double tableAlpha = table->GetAlpha();
  table->SetAlpha(alpha);
  vtkSmartPointer<vtkDataArray> small;
  small.TakeReference(vtkDataArray::CreateDataArray(values->GetDataType()));
  small->SetName(values->GetName());
  vtkSmartPointer<vtkUnsignedCharArray> colors;
  switch (values->GetDataType())
  {
    vtkTemplateMacro(if constexpr (std::is_integral<VTK_TT>::value) {
      colors = MapThroughDistinct(static_cast<const VTK_TT*>(values->GetVoidPointer(0)),
                                  values->GetNumberOfTuples(), table, this->ColorMode,
                                  this->ArrayComponent, small);
    });
  }
  table->SetAlpha(tableAlpha);
  if (!colors)
  {
    return nullptr;
  }
  // Vertex colours: no texture coordinates or colour texture (vtkMapper keeps one or the other).
  if (this->ColorCoordinates)
  {
    this->ColorCoordinates->UnRegister(this);
    this->ColorCoordinates = nullptr;
  }
  if (this->ColorTextureMap)
  {
    this->ColorTextureMap->UnRegister(this);
    this->ColorTextureMap = nullptr;
  }
  if (this->Colors)
  {
    this->Colors->UnRegister(this);
  }
  this->Colors = colors;
  this->Colors->Register(this);
  return this->Colors;
}

//------------------------------------------------------------------------------
void vtkParaVizSphereImpostorMapper::BuildBufferObjects(vtkRenderer* ren, vtkActor* act)
{
  ++this->BufferBuilds;
  this->Superclass::BuildBufferObjects(ren, act);
}

//------------------------------------------------------------------------------
void vtkParaVizSphereImpostorMapper::CreateVBO(vtkPolyData* poly, vtkIdType numPts,
                                               unsigned char* colors, int colorComponents,
                                               vtkIdType nc, float* sizes, vtkIdType ns,
                                               vtkRenderer* ren)
{
  vtkDataArray* radii =
    this->ScaleArray ? poly->GetPointData()->GetArray(this->ScaleArray) : nullptr;
  vtkUnsignedCharArray* rgba = this->Colors;
  const bool asTheyAre = nc == numPts && ns == numPts && colorComponents == 4 && radii &&
    radii->GetDataType() == VTK_FLOAT && radii->GetNumberOfComponents() == 1 &&
    radii->GetNumberOfTuples() == numPts && radii->GetVoidPointer(0) == sizes && rgba &&
    rgba->GetNumberOfComponents() == 4 && rgba->GetNumberOfTuples() == numPts &&
    rgba->GetPointer(0) == colors;
  if (!asTheyAre)
  {
    this->Superclass::CreateVBO(poly, numPts, colors, colorComponents, nc, sizes, ns, ren);
    return;
  }
  this->VBOs->CacheDataArray("vertexMC", poly->GetPoints()->GetData(), ren, VTK_FLOAT);
  this->VBOs->CacheDataArray("radiusMC", radii, ren, VTK_FLOAT);
  this->VBOs->CacheDataArray("scalarColor", rgba, ren, VTK_UNSIGNED_CHAR);
  this->VBOs->BuildAllVBOs(ren);
}

//------------------------------------------------------------------------------
void vtkParaVizSphereImpostorMapper::RenderPieceDraw(vtkRenderer* ren, vtkActor* act)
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
