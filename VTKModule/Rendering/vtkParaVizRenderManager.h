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
 * Modes: PARAVIZ (visibility rank, color only, the default) and ZBUFFER (color + depth).
 */
#ifndef vtkParaVizRenderManager_h
#define vtkParaVizRenderManager_h

#include "vtkParallelRenderManager.h"
#include "ParaVizRenderingModule.h" // for export macro

#include <string> // for std::string

class vtkDataObject;
class vtkFloatArray;
class vtkParaVizSynchronizedRenderers;

class PARAVIZRENDERING_EXPORT vtkParaVizRenderManager : public vtkParallelRenderManager
{
public:
  static vtkParaVizRenderManager* New();
  vtkTypeMacro(vtkParaVizRenderManager, vtkParallelRenderManager);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    PARAVIZ = 0,
    ZBUFFER = 1
  };

  ///@{
  /**
   * Compositing mode, PARAVIZ by default. Set the same value on every rank.
   */
  vtkSetClampMacro(Mode, int, PARAVIZ, ZBUFFER);
  vtkGetMacro(Mode, int);
  ///@}

  /**
   * Collective. Takes the decomposition from ParaViz's metadata on `data` (see
   * vtkParaVizMetadata.h) or, when absent, infers it from the ranks' bounds of `data`.
   * Returns 1 if every rank got a box; 0 otherwise (see GetPartitionStatus(); PARAVIZ mode then
   * reports an error at render time, ZBUFFER mode still works).
   */
  int SetDecompositionFromData(vtkDataObject* data);

  /**
   * Collective. Infers the decomposition from each rank's local bounds {xmin,xmax,...} (an
   * invalid box, xmin > xmax, means this rank holds no data). Returns 1 on success.
   */
  int SetDecompositionFromLocalBounds(const double bounds[6]);

  /// Where the boxes came from, or why there are none.
  const char* GetPartitionStatus() { return this->PartitionStatus.c_str(); }

  /// Last frame's statistics (complete on the root), "key=value" pairs.
  const char* GetLastFrameStatistics();

protected:
  vtkParaVizRenderManager();
  ~vtkParaVizRenderManager() override;

  void PreRenderProcessing() override;
  void PostRenderProcessing() override;

  int Mode = PARAVIZ;
  int SavedMultiSamples = 0;
  double RenderStart = 0;
  double SavedBackground[3] = { 0, 0, 0 };
  double SavedBackgroundAlpha = 0;
  bool BackgroundSaved = false;
  std::string PartitionStatus;
  vtkParaVizSynchronizedRenderers* Compositor;
  vtkFloatArray* DepthData;

private:
  vtkParaVizRenderManager(const vtkParaVizRenderManager&) = delete;
  void operator=(const vtkParaVizRenderManager&) = delete;

  int ApplyPiece(const void* piece);
};

#endif
