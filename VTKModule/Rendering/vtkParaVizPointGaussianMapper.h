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
 * uses it in every view of a process that loaded the plugin: near the origin it draws exactly as
 * before, only its bounds (IceT's image bounds, the clipping range) hold the whole splats.
 *
 * Far from the origin: VTK's Point Gaussian helpers upload float(p) and set the model-view
 * matrix from the camera, so a system at 1e6 A moved 11.5% of the pixels (ulp 0.06 A), at 1e9
 * 45%. Render() draws with the camera-derived local origin O of vtkParaVizSphereMapper
 * (paraviz::LocalOriginOf, src/spheres/LocalOrigin.h: the same O for both, on every rank): when O
 * is not 0 an internal vtkOpenGLPointGaussianMapper with this mapper's settings draws a copy of the
 * input whose points are float(p - O) (the difference in double; the same structure, point data
 * and cells, so colouring, scale and opacity arrays and selection ids are unchanged), remade
 * only when O or the input changes, through an internal actor that shares the user's actor's
 * property, textures, shader property and render-pass keys and whose matrix is actor x T(O):
 * VTK's helper multiplies a non-identity actor matrix with the camera's in double, so the large
 * translations cancel before anything is rounded to float. The user's actor is not touched.
 * With O = 0 (data near the origin, or VTK clipping planes on the mapper) it is the
 * superclass's own Render().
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

  /// Draws with the local origin (see the class description).
  void Render(vtkRenderer* ren, vtkActor* act) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;
  /// Hardware selection: answered by whichever mapper drew the last frame.
  void ProcessSelectorPixelBuffers(vtkHardwareSelector* sel,
                                   std::vector<unsigned int>& pixeloffsets, vtkProp* prop) override;

protected:
  vtkParaVizPointGaussianMapper();
  ~vtkParaVizPointGaussianMapper() override;

private:
  vtkParaVizPointGaussianMapper(const vtkParaVizPointGaussianMapper&) = delete;
  void operator=(const vtkParaVizPointGaussianMapper&) = delete;

  double SplatBounds[6] = { 1, -1, 1, -1, 1, -1 };

  class vtkInternals;
  vtkInternals* Internals;
};

#endif
