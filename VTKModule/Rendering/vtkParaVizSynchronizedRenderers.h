/**
 * @class   vtkParaVizSynchronizedRenderers
 * @brief   vtkSynchronizedRenderers that composites with the ParaViz core.
 *
 * Every rank captures its rendered sub-image (RGBA only in ParaViz mode; RGBA plus the float
 * depth buffer in ZBuffer mode) and hands it to paraviz::Composite() over a duplicate of the
 * controller's MPI communicator. The root receives the final image in `Image` (marked valid),
 * which the base class pushes to the screen or the client-server synchronizer sends to the
 * client. After every frame the per-rank statistics are logged under
 * PARAVIEW_LOG_RENDERING_VERBOSITY (PARAVIZ_*_TIME lines, in the style of IceT's) and reduced
 * onto the root (GetLastFrameStatistics()).
 *
 * The decomposition and the box of every rank are set by the owner (vtkParaVizRenderView or
 * vtkParaVizRenderManager) with SetLayout(); they change only when the data does.
 */
#ifndef vtkParaVizSynchronizedRenderers_h
#define vtkParaVizSynchronizedRenderers_h

#include "ParaVizRenderingModule.h" // for export macro
#include "vtkSynchronizedRenderers.h"

#include <string> // for std::string

namespace paraviz
{
namespace layout
{
struct Result;
}
}

class PARAVIZRENDERING_EXPORT vtkParaVizSynchronizedRenderers : public vtkSynchronizedRenderers
{
public:
  static vtkParaVizSynchronizedRenderers* New();
  vtkTypeMacro(vtkParaVizSynchronizedRenderers, vtkSynchronizedRenderers);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    PARAVIZ = 0, ///< color only, ordered by visibility rank
    ZBUFFER = 1  ///< color + depth, nearer wins
  };

  ///@{
  /**
   * The compositing mode (PARAVIZ by default). Must be the same on every rank.
   */
  vtkSetClampMacro(Mode, int, PARAVIZ, ZBUFFER);
  vtkGetMacro(Mode, int);
  ///@}

  ///@{
  /**
   * Put a barrier between rendering and compositing so that the composite time does not include
   * waiting for slower ranks to finish rendering (the wait is reported separately). On by
   * default.
   */
  vtkSetMacro(BarrierBeforeCompositing, bool);
  vtkGetMacro(BarrierBeforeCompositing, bool);
  vtkBooleanMacro(BarrierBeforeCompositing, bool);
  ///@}

#ifndef __VTK_WRAP__
  /// The decomposition and box of every rank (same on every rank).
  void SetLayout(const paraviz::layout::Result& layout);
#endif

  /// Whether a layout has been set.
  bool HasLayout() const;

  /**
   * Last frame's statistics as "key=value" pairs separated by spaces, complete on the root of
   * the composite (the other ranks only know their own numbers). Empty before the first frame.
   */
  const char* GetLastFrameStatistics();

  /// This rank's own numbers for the last frame, same format.
  const char* GetLastLocalFrameStatistics();

  /// Number of frames composited so far.
  vtkGetMacro(FrameCount, int);

  /**
   * Composites the image currently in the frame buffer (used by MasterEndRender /
   * SlaveEndRender and by vtkParaVizRenderManager). Collective over the controller.
   * `color` holds width*height RGBA8 pixels (rows bottom to top) and is replaced by the final
   * image on the root; `depth` (ZBuffer mode only) one float per pixel. Returns false on error
   * (same on every rank).
   */
  bool CompositeBuffers(
    unsigned char* color, const float* depth, int width, int height, double renderSeconds);

protected:
  vtkParaVizSynchronizedRenderers();
  ~vtkParaVizSynchronizedRenderers() override;

  void HandleStartRender() override;
  void MasterEndRender() override;
  void SlaveEndRender() override;

  void CompositeFrame();

  int Mode = PARAVIZ;
  bool BarrierBeforeCompositing = true;
  int FrameCount = 0;
  double RenderStart = 0;

private:
  vtkParaVizSynchronizedRenderers(const vtkParaVizSynchronizedRenderers&) = delete;
  void operator=(const vtkParaVizSynchronizedRenderers&) = delete;

  class vtkInternals;
  vtkInternals* Internals;
};

#endif
