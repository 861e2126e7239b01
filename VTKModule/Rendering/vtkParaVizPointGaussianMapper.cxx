#include "vtkParaVizPointGaussianMapper.h"

#include "vtkParaVizCoreAdapters.h"

#include <vtkMath.h>
#include <vtkObjectFactory.h>
#include <vtkVersion.h>

#include <algorithm>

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
}
