/**
 * @class   vtkParaVizRenderManager
 * @brief   vtkParallelRenderManager that composites with the ParaViz core.
 *
 * For MPI programs that use VTK without ParaView (e.g. in-situ visualization inside a
 * simulation): every rank renders its own box of particles, the root receives the composited
 * image. Use it like vtkCompositeRenderManager (SetRenderWindow, SetController,
 * InitializePieces, root renders, satellites StartServices()), and tell it the decomposition
 * once the data is known, with SetDecompositionFromData() or SetDecompositionFromLocalBounds()
 * (collective). The render window needs alpha bit planes (SetAlphaBitPlanes(1)): empty pixels
 * are those with alpha 0.
 *
 * The compositing itself is a vtkParaVizImageCompositor's: after rendering, every rank reads
 * its frame straight into the compositor's sub-image and the root writes the final image back
 * with the background restored. Modes: paraviz::CompositeMode (Compositor.h), ParaViz
 * (visibility rank, color only, the default) or ZBuffer (color + depth).
 */
#ifndef vtkParaVizRenderManager_h
#define vtkParaVizRenderManager_h

#include "ParaVizRenderingModule.h" // for export macro
#include "vtkParallelRenderManager.h"

#include <string> // for std::string

class vtkDataObject;
class vtkParaVizImageCompositor;

#ifndef __VTK_WRAP__
namespace paraviz
{
enum class CompositeMode;
namespace layout
{
struct LocalPiece;
}
}
#endif

class PARAVIZRENDERING_EXPORT vtkParaVizRenderManager : public vtkParallelRenderManager
{
public:
  static vtkParaVizRenderManager* New();
  vtkTypeMacro(vtkParaVizRenderManager, vtkParallelRenderManager);
  void PrintSelf(ostream& os, vtkIndent indent) override;

#ifndef __VTK_WRAP__
  ///@{
  /**
   * Compositing mode, paraviz::CompositeMode::ParaViz by default. Set the same value on every
   * rank.
   */
  void SetCompositeMode(paraviz::CompositeMode mode);
  paraviz::CompositeMode GetCompositeMode();
  ///@}
#endif

  /**
   * Collective. Takes the decomposition from ParaViz's metadata on `data` (see
   * vtkParaVizMetadata.h) or, when absent, infers it from the ranks' bounds of `data`.
   * Returns 1 if every rank got a box; 0 otherwise (see GetPartitionStatus(); ParaViz mode then
   * reports an error at render time, ZBuffer mode still works).
   */
  int SetDecompositionFromData(vtkDataObject* data);

  /**
   * Collective. Infers the decomposition from each rank's local bounds {xmin,xmax,...} (an
   * invalid box, xmin > xmax, means this rank holds no data). Returns 1 on success.
   */
  int SetDecompositionFromLocalBounds(const double bounds[6]);

  /// Where the boxes came from, or why there are none.
  const char* GetPartitionStatus()
  {
    return this->PartitionStatus.c_str();
  }

  /// Last frame's statistics (complete on the root), "key=value" pairs.
  const char* GetLastFrameStatistics();

protected:
  vtkParaVizRenderManager();
  ~vtkParaVizRenderManager() override;

  void PreRenderProcessing() override;
  void PostRenderProcessing() override;

  int SavedMultiSamples = 0;
  double RenderStart = 0;
  double SavedBackground[3] = { 0, 0, 0 };
  double SavedBackgroundAlpha = 0;
  bool BackgroundSaved = false;
  std::string PartitionStatus;
  vtkParaVizImageCompositor* ImageCompositor;

private:
  vtkParaVizRenderManager(const vtkParaVizRenderManager&) = delete;
  void operator=(const vtkParaVizRenderManager&) = delete;

#ifndef __VTK_WRAP__
  /// Collective: the partition of every rank from this rank's piece (layout::Resolve).
  int ResolvePartition(const paraviz::layout::LocalPiece& piece);
#endif
  /// Every rank: the frame into the compositor's sub-image. The root: the final image back.
  bool CompositeFrame();
};

#endif
