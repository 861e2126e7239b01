/**
 * @class   vtkParaVizPointGaussianMapper
 * @brief   VTK's OpenGL Point Gaussian mapper whose bounds include the splats.
 *
 * vtkOpenGLPointGaussianMapper reports the bounds of its points only, while it draws a splat of
 * world radius up to ScaleFactor x (largest scale) x TriangleScale around each point. IceT limits
 * every rank's image to the projected bounds of its props (vtkRenderer::ComputeVisiblePropBounds),
 * so the splats at the edge of a rank's data were cut off in IceT mode (3 of 75 pixels of a
 * splat drawn). GetBounds() here adds that reach (paraviz::PointGaussianReach) on every side.
 *
 * RegisterOverride() (called once when the ParaViz Rendering library loads) makes
 * vtkPointGaussianMapper::New() return this class, so ParaView's Point Gaussian representation
 * uses it in every view of a process that loaded the plugin: it draws exactly as before, only
 * its bounds (IceT's image bounds, the clipping range) hold the whole splats.
 */
#ifndef vtkParaVizPointGaussianMapper_h
#define vtkParaVizPointGaussianMapper_h

#include "ParaVizRenderingModule.h" // for export macro
#include "vtkOpenGLPointGaussianMapper.h"

class PARAVIZRENDERING_EXPORT vtkParaVizPointGaussianMapper : public vtkOpenGLPointGaussianMapper
{
public:
  static vtkParaVizPointGaussianMapper* New();
  vtkTypeMacro(vtkParaVizPointGaussianMapper, vtkOpenGLPointGaussianMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Bounds of the points grown by the splat reach.
  double* GetBounds() override;
  void GetBounds(double bounds[6]) override { this->vtkAbstractMapper3D::GetBounds(bounds); }

  /// Makes vtkPointGaussianMapper::New() create this class (idempotent).
  static void RegisterOverride();

protected:
  vtkParaVizPointGaussianMapper() = default;
  ~vtkParaVizPointGaussianMapper() override = default;

private:
  vtkParaVizPointGaussianMapper(const vtkParaVizPointGaussianMapper&) = delete;
  void operator=(const vtkParaVizPointGaussianMapper&) = delete;

  double SplatBounds[6] = { 1, -1, 1, -1, 1, -1 };
};

#endif
