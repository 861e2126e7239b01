/**
 * @class   vtkParaVizSynchronizedRenderer
 * @brief   vtkPVSynchronizedRenderer that can composite with ParaViz or with IceT.
 *
 * As ParaView's vtkPVSynchronizedRenderer owns a vtkIceTSynchronizedRenderers, this one owns
 * a vtkParaVizImageCompositor too. InitializeParaViz() lets ParaView create its own parallel
 * synchronizer (IceT, untouched) and, on the ranks of pvbatch / pvserver / the render server,
 * also creates the vtkParaVizImageCompositor with the same settings (controller, root,
 * write-back, fixed black background, automatic event handling, capture delegate of the
 * client-server synchronizer). SetUseParaViz() makes one of the two the active
 * ParallelSynchronizer: only the active one is attached to the renderer.
 */
#ifndef vtkParaVizSynchronizedRenderer_h
#define vtkParaVizSynchronizedRenderer_h

#include "ParaVizRenderingModule.h" // for export macro
#include "vtkPVSynchronizedRenderer.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

class vtkParaVizImageCompositor;
class vtkPVSession;

class PARAVIZRENDERING_EXPORT vtkParaVizSynchronizedRenderer : public vtkPVSynchronizedRenderer
{
public:
  static vtkParaVizSynchronizedRenderer* New();
  vtkTypeMacro(vtkParaVizSynchronizedRenderer, vtkPVSynchronizedRenderer);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Creates the synchronizers (see class description). Call once, before SetRenderer().
   */
  void InitializeParaViz(vtkPVSession* session);

  ///@{
  /**
   * Selects the active parallel synchronizer: ParaViz (true) or ParaView's own (false).
   */
  void SetUseParaViz(bool use);
  vtkGetMacro(UseParaViz, bool);
  ///@}

  /**
   * The ParaViz image compositor (nullptr on processes that do not composite, e.g. the client).
   */
  vtkParaVizImageCompositor* GetImageCompositor();

  /**
   * ParaView's own parallel synchronizer (IceT); nullptr when ParaView creates none (one rank).
   */
  vtkSynchronizedRenderers* GetDefaultSynchronizer();

protected:
  vtkParaVizSynchronizedRenderer();
  ~vtkParaVizSynchronizedRenderer() override;

  bool UseParaViz = false;
  vtkSmartPointer<vtkSynchronizedRenderers> DefaultSynchronizer;
  vtkSmartPointer<vtkParaVizImageCompositor> ImageCompositor;

private:
  vtkParaVizSynchronizedRenderer(const vtkParaVizSynchronizedRenderer&) = delete;
  void operator=(const vtkParaVizSynchronizedRenderer&) = delete;
};

#endif
