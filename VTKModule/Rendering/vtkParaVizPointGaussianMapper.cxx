#include "vtkParaVizPointGaussianMapper.h"

#include "vtkParaVizCoreAdapters.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLActor.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkVersion.h>

#include <algorithm>
#include <array>

vtkStandardNewMacro(vtkParaVizPointGaussianMapper);

namespace
{
/// The object factory that answers vtkPointGaussianMapper with vtkParaVizPointGaussianMapper.
class PointGaussianFactory : public vtkObjectFactory
{
public:
  static PointGaussianFactory* New()
  {
    auto* f = new PointGaussianFactory;
    f->InitializeObjectBase();
    return f;
  }
  vtkTypeMacro(PointGaussianFactory, vtkObjectFactory);
  const char* GetVTKSourceVersion() override { return VTK_SOURCE_VERSION; }
  const char* GetDescription() override { return "ParaViz: Point Gaussian bounds with splats"; }

protected:
  PointGaussianFactory()
  {
    this->RegisterOverride("vtkPointGaussianMapper", "vtkParaVizPointGaussianMapper",
                           "Point Gaussian mapper whose bounds include the splats", 1,
                           []() -> vtkObject* { return vtkParaVizPointGaussianMapper::New(); });
  }
};

/// Registers the override when the library loads.
struct RegisterAtLoad
{
  RegisterAtLoad() { vtkParaVizPointGaussianMapper::RegisterOverride(); }
} registerAtLoad;
} // namespace

//------------------------------------------------------------------------------
void vtkParaVizPointGaussianMapper::RegisterOverride()
{
  static bool registered = false;
  if (registered)
  {
    return;
  }
  registered = true;
  // The OpenGL2 module's override of the same class would win when registered first.
  vtkObjectFactory::SetAllEnableFlags(0, "vtkPointGaussianMapper", "vtkOpenGLPointGaussianMapper");
  vtkNew<PointGaussianFactory> factory;
  vtkObjectFactory::RegisterFactory(factory);
}

//------------------------------------------------------------------------------
/**
 * What draws far-off data: the internal mapper and actor and the local copy of the input.
 */
class vtkParaVizPointGaussianMapper::vtkInternals
{
public:
  vtkNew<vtkOpenGLPointGaussianMapper> Far; ///< not through the factory: VTK's own class
  vtkNew<vtkOpenGLActor> Actor;
  vtkNew<vtkMatrix4x4> LocalToWorld;
  /// The input with float(p - LocalOrigin) points (nullptr until the first far frame).
  vtkSmartPointer<vtkDataObject> Local;
  vtkDataObject* LocalSource = nullptr; ///< the input Local was made from (compared, not used)
  vtkMTimeType LocalSourceTime = 0;
  std::array<double, 3> LocalOrigin{ { 0, 0, 0 } };
  bool FarDrawn = false; ///< whether Far drew the last frame (it answers hardware selection)

  vtkDataObject* Localize(vtkDataObject* input, const std::array<double, 3>& origin);
  void CopySettings(vtkPointGaussianMapper* from);
  void CopyActor(vtkActor* from, const std::array<double, 3>& origin);
};

namespace
{
/// A shallow copy of a polydata with float(p - origin) points (nullptr for other data).
vtkSmartPointer<vtkPolyData> LocalPolyData(vtkDataObject* data, const std::array<double, 3>& o)
{
  auto* poly = vtkPolyData::SafeDownCast(data);
  if (!poly || !poly->GetPoints())
  {
    return nullptr;
  }
  auto local = vtkSmartPointer<vtkPolyData>::New();
  local->ShallowCopy(poly);
  local->SetPoints(paraviz::LocalPoints(poly->GetPoints(), o));
  return local;
}
} // namespace

/**
 * The input with its points relative to the origin: a polydata, or a composite dataset of the
 * same structure (same flat indices) whose polydata leaves are local copies. Remade only when
 * the input object, its modification time or the origin changes.
 */
vtkDataObject* vtkParaVizPointGaussianMapper::vtkInternals::Localize(
  vtkDataObject* input, const std::array<double, 3>& origin)
{
  if (this->Local && this->LocalSource == input && this->LocalSourceTime == input->GetMTime() &&
      this->LocalOrigin == origin)
  {
    return this->Local;
  }
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(input))
  {
    vtkSmartPointer<vtkCompositeDataSet> local;
    local.TakeReference(composite->NewInstance());
    local->CopyStructure(composite);
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      vtkSmartPointer<vtkPolyData> leaf = LocalPolyData(it->GetCurrentDataObject(), origin);
      local->SetDataSet(it, leaf ? leaf.GetPointer() : it->GetCurrentDataObject());
    }
    this->Local = local;
  }
  else
  {
    vtkSmartPointer<vtkPolyData> poly = LocalPolyData(input, origin);
    this->Local =
      poly ? vtkSmartPointer<vtkDataObject>(poly) : vtkSmartPointer<vtkDataObject>(input);
  }
  this->LocalSource = input;
  this->LocalSourceTime = input->GetMTime();
  this->LocalOrigin = origin;
  return this->Local;
}

/// The Point Gaussian and vtkMapper settings of `from` (colouring, scale, opacity, splat shader,
/// clipping planes), set only where they differ so that Far's helpers are not rebuilt.
void vtkParaVizPointGaussianMapper::vtkInternals::CopySettings(vtkPointGaussianMapper* from)
{
  vtkOpenGLPointGaussianMapper* to = this->Far;
  to->vtkMapper::ShallowCopy(from);
  to->SetScaleFunction(from->GetScaleFunction());
  to->SetScaleTableSize(from->GetScaleTableSize());
  to->SetScaleArray(from->GetScaleArray());
  to->SetScaleArrayComponent(from->GetScaleArrayComponent());
  to->SetScaleFactor(from->GetScaleFactor());
  to->SetEmissive(from->GetEmissive());
  to->SetScalarOpacityFunction(from->GetScalarOpacityFunction());
  to->SetOpacityTableSize(from->GetOpacityTableSize());
  to->SetOpacityArray(from->GetOpacityArray());
  to->SetOpacityArrayComponent(from->GetOpacityArrayComponent());
  to->SetSplatShaderCode(from->GetSplatShaderCode());
  to->SetTriangleScale(from->GetTriangleScale());
  to->SetStatic(from->GetStatic());
}

/// The user's actor's appearance on the internal actor, whose matrix is actor x T(origin).
void vtkParaVizPointGaussianMapper::vtkInternals::CopyActor(vtkActor* from,
                                                            const std::array<double, 3>& origin)
{
  vtkActor* to = this->Actor;
  to->SetProperty(from->GetProperty());
  to->SetBackfaceProperty(from->GetBackfaceProperty());
  to->SetTexture(from->GetTexture());
  to->SetShaderProperty(from->GetShaderProperty());
  to->SetPropertyKeys(from->GetPropertyKeys());
  to->SetForceOpaque(from->GetForceOpaque());
  to->SetForceTranslucent(from->GetForceTranslucent());
  to->SetIsRenderingTranslucentPolygonalGeometry(from->IsRenderingTranslucentPolygonalGeometry());
  vtkNew<vtkMatrix4x4> localToWorld;
  paraviz::LocalToWorld(from, origin, localToWorld);
  bool same = to->GetUserMatrix() == this->LocalToWorld.GetPointer();
  for (int e = 0; same && e < 16; ++e)
  {
    same = localToWorld->GetData()[e] == this->LocalToWorld->GetData()[e];
  }
  if (!same) // a new matrix modifies the actor, which rebuilds the helpers' shaders
  {
    this->LocalToWorld->DeepCopy(localToWorld);
    to->SetUserMatrix(this->LocalToWorld);
  }
}

//------------------------------------------------------------------------------
vtkParaVizPointGaussianMapper::vtkParaVizPointGaussianMapper()
  : Internals(new vtkInternals())
{
}

//------------------------------------------------------------------------------
vtkParaVizPointGaussianMapper::~vtkParaVizPointGaussianMapper()
{
  delete this->Internals;
}

//------------------------------------------------------------------------------
void vtkParaVizPointGaussianMapper::Render(vtkRenderer* ren, vtkActor* act)
{
  vtkInternals& I = *this->Internals;
  const std::array<double, 3> origin = paraviz::LocalOriginOf(ren->GetActiveCamera(), act, this);
  if (origin == std::array<double, 3>{ { 0, 0, 0 } })
  {
    I.FarDrawn = false;
    this->Superclass::Render(ren, act);
    return;
  }
  // The superclass's checks and input update, then Far draws the local copy.
  if (ren->GetRenderWindow()->CheckAbortStatus() || !this->GetInputAlgorithm())
  {
    return;
  }
  if (!this->Static)
  {
    this->InvokeEvent(vtkCommand::StartEvent, nullptr);
    this->GetInputAlgorithm()->Update();
    this->InvokeEvent(vtkCommand::EndEvent, nullptr);
  }
  vtkDataObject* input = this->GetInputDataObject(0, 0);
  if (!input)
  {
    vtkErrorMacro(<< "No input!");
    return;
  }
  vtkDataObject* local = I.Localize(input, origin);
  I.CopySettings(this);
  if (I.Far->GetInputDataObject(0, 0) != local)
  {
    I.Far->SetInputDataObject(local);
  }
  I.CopyActor(act, origin);
  I.FarDrawn = true;
  I.Far->Render(ren, I.Actor);
}

//------------------------------------------------------------------------------
void vtkParaVizPointGaussianMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internals->Far->ReleaseGraphicsResources(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
void vtkParaVizPointGaussianMapper::ProcessSelectorPixelBuffers(
  vtkHardwareSelector* sel, std::vector<unsigned int>& pixeloffsets, vtkProp* prop)
{
  if (this->Internals->FarDrawn)
  {
    this->Internals->Far->ProcessSelectorPixelBuffers(sel, pixeloffsets, prop);
    return;
  }
  this->Superclass::ProcessSelectorPixelBuffers(sel, pixeloffsets, prop);
}

//------------------------------------------------------------------------------
double* vtkParaVizPointGaussianMapper::GetBounds()
{
  const double* points = this->Superclass::GetBounds();
  std::copy(points, points + 6, this->SplatBounds);
  if (vtkMath::AreBoundsInitialized(this->SplatBounds))
  {
    const double reach = paraviz::PointGaussianReach(this);
    for (int a = 0; a < 3; ++a)
    {
      this->SplatBounds[2 * a] -= reach;
      this->SplatBounds[2 * a + 1] += reach;
    }
  }
  return this->SplatBounds;
}

//------------------------------------------------------------------------------
void vtkParaVizPointGaussianMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SplatBounds: " << this->SplatBounds[0] << " " << this->SplatBounds[1] << " "
     << this->SplatBounds[2] << " " << this->SplatBounds[3] << " " << this->SplatBounds[4] << " "
     << this->SplatBounds[5] << "\n";
  const vtkInternals& I = *this->Internals;
  os << indent << "LocalOrigin: " << I.LocalOrigin[0] << " " << I.LocalOrigin[1] << " "
     << I.LocalOrigin[2] << (I.FarDrawn ? " (last frame drawn with it)" : " (not in use)") << "\n";
}
