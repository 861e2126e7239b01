/**
 * @class   vtkParaVizRenderView
 * @brief   ParaView render view whose parallel compositing is done by the ParaViz core.
 *
 * A full vtkPVRenderView (everything a Render View does still works) with one more choice, the
 * compositor: one of the core's paraviz::CompositeMode values (Compositor.h) or, on top of them,
 * ParaView's IceT:
 * - ParaViz (0, the default): visibility-rank compositing of color-only sub-images (no depth buffer
 * is read back or sent). Needs the visible data to be spatially partitioned, one box per rank: the
 * boxes come from ParaViz's decomposition metadata (vtkParaVizMetadata.h) or, when that is absent,
 * are inferred from the ranks' local bounds. If neither gives a valid partition the view warns once
 * and composites with IceT instead (the image stays correct).
 * - ZBuffer (1): the paper's global Z-buffer tree (color + depth), from the core.
 * - ICET (2): ParaView's own IceT synchronizer (depth compositing).
 *
 * Its vtkParaVizSynchronizedRenderer holds both synchronizers, IceT and the
 * vtkParaVizImageCompositor, and attaches the one the compositor needs.
 *
 * In every mode the view turns off the representations' request for ordered compositing, so
 * ParaView never builds a k-d tree nor redistributes points between ranks (Point Gaussian
 * representations ask for it otherwise): points stay on the rank that owns them. This is exact
 * for opaque geometry (the spheres this view is made for); translucent geometry that needs
 * ordered compositing belongs in the stock Render View.
 *
 * After every render the last frame's statistics are available with GetLastFrameStatistics()
 * (the "LastFrameStatistics" information property). The view's server-manager proxy,
 * vtkSMParaVizRenderViewProxy, publishes them after every render (the FrameStatistics panel
 * text) and, on a client connected to a server, brings them from the render-server root.
 */
#ifndef vtkParaVizRenderView_h
#define vtkParaVizRenderView_h

#include "ParaVizRenderingModule.h" // for export macro
#include "vtkPVRenderView.h"

#include <string> // for std::string
#include <vector> // for std::vector

class vtkParaVizSynchronizedRenderer;
#ifndef __VTK_WRAP__
namespace paraviz
{
class FrameRecord;
}
#endif

class PARAVIZRENDERING_EXPORT vtkParaVizRenderView : public vtkPVRenderView
{
public:
  static vtkParaVizRenderView* New();
  vtkTypeMacro(vtkParaVizRenderView, vtkPVRenderView);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The compositor values: 0 .. paraviz::NumberOfCompositeModes - 1 are the core's
   * paraviz::CompositeMode values (ParaViz, ZBuffer), ICET is ParaView's own IceT on top.
   */
  enum
  {
    ICET = 2
  };

  /// "ParaViz", "ZBuffer" (paraviz::CompositeModeName) or "IceT"; "unknown" for other values.
  static const char* GetCompositorName(int compositor);

  ///@{
  /**
   * The compositor requested by the user (ParaViz by default). Set on every process.
   */
  void SetCompositor(int compositor);
  vtkGetMacro(Compositor, int);
  ///@}

  /**
   * The view always renders where the data is, whatever ParaView's Remote Render Threshold
   * (Settings > Render View) says: the value is stored as 0. Drawing "small" data on the client
   * would gather every atom there and composite nothing, which is not what a ParaViz view is
   * for (the stock default, 20 MB, is about 500,000 atoms).
   */
  void SetRemoteRenderingThreshold(double) override;

  ///@{
  /**
   * How the ParaViz and ZBuffer compositors exchange the partial images: 0 Tree, 1 Swap,
   * 2 Auto (the default), 3 Direct (paraviz::CompositeExchange), and occlusion-aware sending
   * for Tree and Swap (ParaViz mode, off by default). Passed to the core every frame; set on
   * every process.
   */
  void SetExchange(int exchange);
  vtkGetMacro(Exchange, int);
  void SetOcclusionMasks(bool masks);
  vtkGetMacro(OcclusionMasks, bool);
  ///@}

  ///@{
  /**
   * Skip the rendering of ranks that the nearer ranks hide this frame (ParaViz compositor; on
   * by default; the same image, see vtkParaVizImageCompositor::SetSkipHiddenBoxes). Set on
   * every process.
   */
  void SetSkipHiddenBoxes(bool skip);
  vtkGetMacro(SkipHiddenBoxes, bool);
  ///@}

  ///@{
  /**
   * Paste the final image and run FXAA only inside its non-empty rectangle on the root (on by
   * default; the same picture, see vtkParaVizImageCompositor::SetPasteNonEmptyRectangleOnly).
   * Off pastes and antialiases the whole viewport as ParaView's synchronizers do.
   */
  void SetPasteNonEmptyRectangleOnly(bool paste);
  vtkGetMacro(PasteNonEmptyRectangleOnly, bool);
  ///@}

  ///@{
  /**
   * Exact translucency (on by default): depth peeling runs until no layer is left
   * (ExactPeels passes at most, more than any scene needs; the loop ends by itself when a
   * pass finds nothing), whatever MaximumNumberOfPeels says; translucent sub-images are then
   * exact for their boxes and their blend in visibility order equals a one-rank render. Off:
   * MaximumNumberOfPeels applies (the layers left over are blended unsorted).
   */
  void SetExactTranslucency(bool exact);
  vtkGetMacro(ExactTranslucency, bool);
  /// The Render View's property; stored, applied unless ExactTranslucency is on.
  void SetMaximumNumberOfPeels(int peels) override;
  static constexpr int ExactPeels = 1 << 16;
  ///@}

  /**
   * The compositor really used for the next frame: ICET when ParaViz was requested but the data
   * is not spatially partitioned one box per rank (see GetPartitionStatus()).
   */
  int GetEffectiveCompositor();

  /**
   * Where the boxes came from at the last update ("metadata", "bounds") or why there is no valid
   * partition ("invalid: ..."). Meaningful on the ranks that render (pvbatch root, pvserver
   * root, and on the client in client-server mode through GetLastFrameStatistics()).
   */
  const char* GetPartitionStatus();

  /**
   * Last frame's statistics, "key=value" pairs separated by spaces: frame, compositor, ranks,
   * width, height, partition, render_s, composite_s, exchange_s, merge_s (maxima over ranks),
   * bytes_sent, bytes_received, messages, pixels_merged (totals over ranks), order (ranks front
   * to back), exchange and mask_bytes, and the breakdown of the frame (capture_s, span_s,
   * statistics_s, paste_s, frame_s, sync_s, display_s, view_render_s; see docs/plugin.md).
   * "compositor=IceT" (no numbers) when IceT composited the last frame. On a client connected
   * to a server, the render-server root's record that the view proxy brought after the last
   * render (vtkSMParaVizRenderViewProxy); elsewhere GetLocalFrameStatistics().
   */
  const char* GetLastFrameStatistics();

  /**
   * The statistics this process holds (no communication): GetLocalFrameRecord() as text.
   */
  const char* GetLocalFrameStatistics();

#ifndef __VTK_WRAP__
  /**
   * The last frame's record on this process: the compositor's (the reduced numbers on the
   * root), with the compositor that was asked for when another one ran and the input error of
   * the last Update; the IceT path's own record when IceT composited.
   */
  paraviz::FrameRecord GetLocalFrameRecord();
  /// The record of the process that composited the last frame when that is not this one (the
  /// view proxy sets it on a client connected to a server): GetLastFrameStatistics() writes it.
  void SetRemoteFrameRecord(const paraviz::FrameRecord& record);
#endif

  ///@{
  /**
   * Overridden to finish the frame (FinishFrame(): the ranks wait asleep for the root, which
   * adds sync_s, display_s and view_render_s to the statistics). The view proxy
   * (vtkSMParaVizRenderViewProxy) publishes the frame's record after every render.
   */
  void StillRender() override;
  void InteractiveRender() override;
  ///@}

  /**
   * Overridden to find where the boxes come from (collective, only when the data changes) and
   * to turn off the request for ordered compositing (k-d tree redistribution).
   */
  void Update() override;

protected:
  vtkParaVizRenderView();
  ~vtkParaVizRenderView() override;

  /**
   * Hardware selection (vtkPVRenderView::Select renders with MakingSelection set, then the
   * selector's passes, whose colours are ids): with several ranks the passes are composited by
   * the core's ZBuffer compositor whatever the Compositor, as ids need the nearest fragment per
   * pixel, and inside this view ParaView's own IceT path returned empty selections (0 points
   * found with 2 ranks, where ZBuffer found them). The next render that makes no selection puts
   * the chosen compositor back.
   */
  void Render(bool interactive, bool skip_rendering) override;

  /**
   * At the start of every render of the renderer, after the synchronizers brought the root's
   * camera to every rank: the bounds of what the visible props draw now, over all ranks in a
   * distributed render (one MPI_Allreduce of 6 numbers a frame), ParaViz spheres that contain
   * the eye left out (they show nothing: no first hit in front of the eye; for a perspective
   * camera, vtkParaVizSphereMapper::GetBoundsSeenFrom). When the view's clipping range would cut
   * what they hold, the range is reset to them; otherwise the view's range stands. ParaView's
   * range comes from bounds gathered at the last Update, which include the props' bounds of the
   * frame before (the mappers get the new data later): one radius of 1e8 kept the near plane
   * (far / 1000) past every atom in every later frame, even after the radius was fixed, and a
   * sphere around the eye puts it there too.
   */
  void ClipToVisibleSpheres();

  void UpdatePartition();
  /// The input data of every visible representation, as this rank holds it.
  std::vector<vtkDataObject*> GetVisibleInputs();
  /// After a render call that began at `start` (MPI_Wtime), on every process: the compositor's
  /// end-of-frame wait and view timings (vtkParaVizImageCompositor::FinishViewFrame).
  void FinishFrame(double start);
  /**
   * The compositor that runs, decided here only. A translucent scene (TranslucentScene) is
   * composited by the ParaViz compositor, which blends in visibility order, whatever was asked
   * for (IceT here composites by depth without moving data, which cannot blend; ZBuffer
   * neither; warned once), on unpartitioned data too (its layers then blend in rank order; the
   * compositor warns). Otherwise the IceT fallback: ICET when ParaViz is asked for but the data
   * is not spatially partitioned one box per rank (warned once), else the requested compositor.
   */
  int ChooseCompositor();
  /// TranslucentScene from the renderer's visible props (collective; at Update()).
  void UpdateTranslucency();
  void ApplyCompositor();

  bool SelectionCompositing = false; ///< the ZBuffer compositor is on for a selection
  bool InteractiveRendering = false; ///< the render in progress is an interactive one
  int Compositor = 0;                ///< paraviz::CompositeMode::ParaViz
  int Exchange;                      ///< a paraviz::CompositeExchange (Auto: the constructor)
  bool OcclusionMasks = false;
  bool SkipHiddenBoxes = true;
  bool PasteNonEmptyRectangleOnly = true;
  bool ExactTranslucency = true;
  int MaximumNumberOfPeels = 4; ///< as the user set it
  int EffectiveCompositor = 0;
  bool RequestedOrderedCompositing = false;
  bool PartitionKnown = false;
  bool WarnedFallback = false;
  bool TranslucentScene = false; ///< some rank's visible props draw translucent geometry
  bool WarnedTranslucent = false;
  std::string PartitionStatus;
  std::string Statistics;
  /// this->SynchronizedRenderers as the ParaViz subclass it is.
  vtkParaVizSynchronizedRenderer* ParaVizSynchronizedRenderer = nullptr;

private:
  vtkParaVizRenderView(const vtkParaVizRenderView&) = delete;
  void operator=(const vtkParaVizRenderView&) = delete;

  class vtkInternals;
  vtkInternals* Internals;
};

#endif
