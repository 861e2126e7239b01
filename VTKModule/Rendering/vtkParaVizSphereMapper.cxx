#include "vtkParaVizSphereMapper.h"

#include "vtkParaVizCoreAdapters.h"
#include "vtkParaVizSphereImpostorMapper.h"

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
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtkPlaneCollection.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarsToColors.h>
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
/// 16,777,216 atoms, 4 ranks, an orbit of 3-degree steps (ShowsReach 6): median frame 0.56-0.57 s
/// at 10 rounds, 1/8, 64 a group; 0.54 at 14, 1/12, 64; 0.51 at 14, 1/12, 256; 0.49 at 20, 1/16,
/// 256 (spheres drawn 674,493 -> 620,305); fewer rounds are slower (4, 1/3: 1.26 s; 6, 1/4:
/// 1.01 s); the view from inside 0.77 s at 10, 1/8, 64 and at 20, 1/16, 256.
const int MaxCullRounds = 20;
const std::size_t RoundFraction = 16;
const std::size_t MinCullRound = 2048;
const int SpheresPerGroup = 256;
/// Depth tolerance of the guess which spheres show (paraviz::SphereShows): the buffer holds the
/// GPU's float depth of the very hit the CPU recomputes in double.
const double ShowsTolerance = 1e-5;
/// How far behind the image's spheres (in radii, see paraviz::SphereShows) a drawn sphere still
/// counts as showing for the next frame's first draw: small spheres leave gaps through which the
/// next, slightly turned camera sees the spheres just behind, and a first draw without them
/// leaves holes in the depth that keep every group behind from being found hidden. 16,777,216
/// atoms, 4 ranks, an orbit of 3-degree steps: median frame 0.73 s at 0, 0.67 at 2, 0.61 at 4,
/// 0.57 at 6, 0.59 at 8, 0.61 at 12 (spheres drawn 904,098 at 0, 674,493 at 6); the view from
/// inside 0.73 s at 0 and at 6.
const double ShowsReach = 6;
} // namespace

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
  /// When Render last drew.
  vtkTimeStamp RenderTime;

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
bool vtkParaVizSphereMapper::GetBoundsSeenFrom(const double eye[3], double bounds[6])
{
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
      continue; // the eye is inside: no first hit in front of it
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
  paraviz::LocalToView(camera, act, origin, localToView);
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
 * paraviz::SphereHidden finds hidden behind it are dropped (src/spheres/SphereCulling.h: no pixel
 * center of the rectangle around the silhouette whose ray meets the sphere, or the sphere's nearest
 * point strictly behind the depth at every one of them), and the nearest 1 / RoundFraction of
 * the rest (by nearest-point depth, at least MinCullRound) is drawn; the last round draws all
 * that is left. A sphere dropped would
 * have failed the depth test at every fragment, and later draws only bring the depth nearer, so
 * the image is the one of drawing them all (up to the order of exactly equal depths). At the
 * end the depth is read again and the drawn spheres that show in it or lie just behind what shows
 * (paraviz::SphereShows with ShowsReach) become the next render's Likely. llvmpipe shades every
 * fragment of a shader that writes gl_FragDepth, hidden or not, so in a dense system this removes
 * most of the work. Left out (returns false, nothing drawn) when OcclusionCulling does not want it
 * (CullingWanted), for a selection pass, a translucent actor, VTK clipping planes, multisampling,
 * no depth test or depth writes, a projection that is neither perspective nor parallel, or after a
 * depth read failed once. Input: the polydata the impostors draw (with the prepared radii) and
 * their local origin; output: true when the spheres were drawn.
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
    // New data (a time step) or a new local copy of it: the last frame's spheres stay the first
    // guess (a good one when a dump keeps its atom order from step to step, as the generator's
    // and LAMMPS' `dump_modify sort id` do; any guess gives the same image).
    I.Likely.erase(
      std::lower_bound(I.Likely.begin(), I.Likely.end(), static_cast<std::uint32_t>(n)),
      I.Likely.end());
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
    WithPoints(
      points,
      [&](const auto* p)
      { paraviz::KeepShowingSpheres(view, p, r, 0.0f, ShowsTolerance, ShowsReach, I.Likely); });
    paraviz::KeepShowingFootprints(view, ShowsTolerance, ShowsReach, rounds.Taken);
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
int vtkParaVizSphereMapper::GetNumberOfBufferBuilds() const
{
  return this->Internals->Impostors->BufferBuilds;
}

//------------------------------------------------------------------------------
int vtkParaVizSphereMapper::GetNumberOfColorMappings() const
{
  return this->Internals->Impostors->ColorMappings;
}

//------------------------------------------------------------------------------
int vtkParaVizSphereMapper::GetNumberOfDistinctValueMappings() const
{
  return this->Internals->Impostors->DistinctValueMappings;
}

//------------------------------------------------------------------------------
void vtkParaVizSphereMapper::SetColorsByDistinctValues(bool on)
{
  vtkParaVizSphereImpostorMapper* impostors = this->Internals->Impostors;
  if (impostors->ColorsByDistinctValues != on)
  {
    impostors->ColorsByDistinctValues = on;
    impostors->ColoringTime.Modified();
    impostors->Modified();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
bool vtkParaVizSphereMapper::GetColorsByDistinctValues() const
{
  return this->Internals->Impostors->ColorsByDistinctValues;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkParaVizSphereMapper::GetLastRenderTime() const
{
  return this->Internals->RenderTime.GetMTime();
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
  // planes as ParaView set them on this mapper, copied only when this mapper (or its table)
  // changed: the copy sets InterpolateScalarsBeforeMapping back to ParaView's 1 and the line
  // below to 0, and every such change makes the impostors rebuild their buffers and map all
  // the scalars again (through a categorical table, a vtkVariant comparison per annotation per
  // sphere), which at millions of spheres took more of a frame than drawing it.
  if (impostors->ColoringTime.GetMTime() < this->GetMTime())
  {
    impostors->vtkMapper::ShallowCopy(this);
    // One colour per sphere (per point): vtkOpenGLSphereMapper has no colour-texture path.
    impostors->SetInterpolateScalarsBeforeMapping(0);
    impostors->ColoringTime.Modified();
  }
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
  I.RenderTime.Modified();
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
  os << indent << "ColorsByDistinctValues: " << this->GetColorsByDistinctValues() << endl;
}
