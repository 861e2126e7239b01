/**
 * @class   vtkParaVizImageCompositor
 * @brief   vtkSynchronizedRenderers that composites the ranks' sub-images with the ParaViz core.
 *
 * The ParaViz counterpart of ParaView's vtkIceTSynchronizedRenderers:
 * vtkParaVizSynchronizedRenderer (the view's vtkPVSynchronizedRenderer) owns one and makes it the
 * active parallel synchronizer; vtkParaVizRenderManager drives one directly (automatic event
 * handling off).
 *
 * Every frame each rank's rendering lands in the compositor's own sub-image (kept between
 * frames: RGBA only in ParaViz mode, RGBA plus the float depth buffer in ZBuffer mode). As a
 * synchronizer in ParaViz mode only the pixels its visible props can draw are read back
 * (paraviz::DrawnRectangle: the projection of their bounds grown by the splat radius, the
 * rest of the sub-image is cleared); a rank with nothing in view reads nothing back and, through
 * the culler the compositor puts on its renderer (CullsFrame()), draws nothing either. Then
 * Composite() hands it to paraviz::Composite() over a duplicate of the controller's MPI
 * communicator. As a synchronizer, the base class's capture writes straight into the sub-image
 * and the root's final image is where the base class (or the client-server synchronizer) reads
 * it: nothing is copied. After every frame the per-rank statistics are logged under
 * PARAVIEW_LOG_RENDERING_VERBOSITY (PARAVIZ_*_TIME lines, in the style of IceT's) and reduced
 * onto the root (GetLastFrameStatistics(), keys of paraviz::StatisticKeys()).
 *
 * The decomposition and the box of every rank are set by the owner with SetPartition(); they
 * change only when the data does.
 */
#ifndef vtkParaVizImageCompositor_h
#define vtkParaVizImageCompositor_h

#include "ParaVizRenderingModule.h" // for export macro
#include "vtkSynchronizedRenderers.h"

#ifndef __VTK_WRAP__
namespace paraviz
{
enum class CompositeMode;
class FrameRecord;
struct PixelRectangle;
struct SubImage;
struct Viewpoint;
namespace layout
{
struct Partition;
}
}
#endif

class PARAVIZRENDERING_EXPORT vtkParaVizImageCompositor : public vtkSynchronizedRenderers
{
public:
  static vtkParaVizImageCompositor* New();
  vtkTypeMacro(vtkParaVizImageCompositor, vtkSynchronizedRenderers);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Put a barrier between rendering and compositing so that the composite time does not include
   * waiting for slower ranks to finish rendering (the wait is reported separately). The ranks
   * that wait sleep (paraviz::SleepyRootBarrier) rather than spin, leaving their cores to the ranks
   * still rendering. On by default.
   */
  vtkSetMacro(BarrierBeforeCompositing, bool);
  vtkGetMacro(BarrierBeforeCompositing, bool);
  vtkBooleanMacro(BarrierBeforeCompositing, bool);
  ///@}

  ///@{
  /**
   * The exchange of the core (paraviz::CompositeExchange: 0 Tree, 1 Swap, 2 Auto, the default,
   * 3 Direct)
   * and its occlusion-aware sending (off by default), passed to paraviz::Composite every
   * frame. Must be the same on every rank. The exchange that ran is in the statistics.
   */
  void SetExchange(int exchange);
  vtkGetMacro(Exchange, int);
  vtkSetMacro(OcclusionMasks, bool);
  vtkGetMacro(OcclusionMasks, bool);
  vtkBooleanMacro(OcclusionMasks, bool);
  ///@}

  ///@{
  /**
   * Read back only the pixels the visible props can draw (on by default; ParaViz mode as a
   * synchronizer). Off reads the whole viewport every frame; the image is the same.
   */
  vtkSetMacro(ReadDrawnRectangleOnly, bool);
  vtkGetMacro(ReadDrawnRectangleOnly, bool);
  vtkBooleanMacro(ReadDrawnRectangleOnly, bool);
  ///@}

  ///@{
  /**
   * Skip the rendering of a rank that the nearer ranks hide (on by default; ParaViz mode while
   * reading back drawn rectangles, a spatial partition, more than one rank). Every frame the
   * ranks gather their drawn rectangles (16 bytes each); a rank whose rectangle the rectangles of
   * the ranks before it in the visibility order hold is a candidate, and those ranks send it
   * their pixels of alpha 255 inside it after their capture (paraviz::HiddenBoxTest). A
   * candidate that the test hid last frame waits for them before drawing, and draws and reads
   * back nothing when they cover its whole rectangle: in visibility order such pixels decide
   * the final image there, so the image is the same (statistics: hidden, hidden_late,
   * hidden_wait_s, hidden_bytes, render_skipped). Off: every rank in view draws.
   */
  vtkSetMacro(SkipHiddenBoxes, bool);
  vtkGetMacro(SkipHiddenBoxes, bool);
  vtkBooleanMacro(SkipHiddenBoxes, bool);
  ///@}

  ///@{
  /**
   * Paste and antialias only the final image's non-empty pixels on the root (on by default).
   * The base class's paste clears the viewport, draws the whole image over it and runs FXAA (on
   * by default in ParaView) over the whole viewport; with llvmpipe the FXAA pass alone is about
   * 40 ms at 1024 x 768. Here the viewport is still cleared whole, but the image's quad is drawn
   * under a scissor box that holds every pixel of the final image that is not 0 (transparent
   * black), grown by 2 pixels, and the FXAA quad under one box per 16 rows holding the pixels
   * within 2 pixels of such a pixel: elsewhere the image adds nothing to the background, and
   * FXAA leaves every pixel whose 4 neighbours have its color unchanged (its contrast test), so
   * the picture is the same. FXAA still copies the whole viewport once, so the pixels inside see
   * the same neighbours at the same texture coordinates. Falls back to the whole paste when the
   * image is not the compositor's own of the viewport's size (tiles, magnified screenshots), during
   * selection, and keeps FXAA whole with a gradient or textured background or a zero
   * HardContrastThreshold. The statistics' pixels_pasted is the pasted box's pixel count.
   */
  vtkSetMacro(PasteNonEmptyRectangleOnly, bool);
  vtkGetMacro(PasteNonEmptyRectangleOnly, bool);
  vtkBooleanMacro(PasteNonEmptyRectangleOnly, bool);
  ///@}

#ifndef __VTK_WRAP__
  ///@{
  /// The compositing mode (ParaViz by default). Must be the same on every rank.
  void SetCompositeMode(paraviz::CompositeMode mode);
  paraviz::CompositeMode GetCompositeMode() const;
  ///@}

  /**
   * The decomposition and box of every rank (the same on every rank), as
   * paraviz::layout::Resolve() gives it. One that is not valid for the communicator composites
   * with the trivial partition (paraviz::layout::ForCompositing), which only ZBuffer mode can
   * order.
   */
  void SetPartition(const paraviz::layout::Partition& partition);

  /**
   * The sub-image that the next Composite() composites, resized to width x height (with a depth
   * buffer in ZBuffer mode) only when the size or mode changed. Write this rank's rendering into
   * its Color (and Depth): RGBA8, rows bottom to top, alpha 0 = empty.
   */
  paraviz::SubImage& PrepareSubImage(int width, int height);

  /**
   * PrepareSubImage()'s color pixels as a 4-component vtkUnsignedCharArray that does not own
   * them: what vtkRawImage::Capture and vtkRenderWindow::GetRGBACharPixelData read into.
   */
  vtkUnsignedCharArray* GetSubImagePixels();

  /**
   * The one compositing entry point. Collective over the controller: composites every rank's
   * PrepareSubImage() image as seen from `viewpoint` (the same on every rank; see
   * paraviz::ViewpointOf). On the root the sub-image then holds the final image (empty pixels
   * alpha 0). Records and logs the frame's statistics. Returns false on error (the same on
   * every rank).
   *
   * Translucent frames: when any rank's `scene` (default: the renderer this synchronizer
   * serves) drew translucent geometry (paraviz::DrawsTranslucentGeometry; one MPI_Allreduce of
   * an int decides it for all), the sub-images are premultiplied colour + alpha and are blended
   * front to back by "over" (paraviz::SubImage::Blend), which needs the visibility order: in
   * ZBuffer mode such frames are composited in ParaViz mode (one warning); without a spatial
   * decomposition they are composited by depth as before, nearest layer only (one warning).
   */
  bool Composite(const paraviz::Viewpoint& viewpoint, double renderSeconds,
                 vtkRenderer* scene = nullptr);
#endif

  /**
   * Called by the view on every rank when its render call (StillRender, InteractiveRender)
   * returned, `viewStart` and `renderEnd` being MPI_Wtime at its start and at the end of the
   * superclass's render. When a frame was composited since the last call (the same on every
   * rank): the other ranks sleep until the root releases them (paraviz::SleepyRelease; they
   * would otherwise spin in ParaView's next receive on the cores the root still needs to paste
   * and display; the root does not wait), then the root appends sync_s, display_s and view_render_s
   * to the statistics. Collective over the controller in that case; does nothing otherwise.
   */
  void FinishViewFrame(double viewStart, double renderEnd);

  /**
   * Last frame's record, complete on the root of the composite (the other ranks only know
   * their own numbers, GetLastLocalFrameStatistics()). Empty before the first frame.
   */
#ifndef __VTK_WRAP__
  const paraviz::FrameRecord& GetLastFrameRecord() const;
#endif
  /// GetLastFrameRecord() as "key=value" pairs separated by spaces (FrameRecord::str()).
  const char* GetLastFrameStatistics();

  /// This rank's own numbers for the last frame, same format.
  const char* GetLastLocalFrameStatistics();

  /**
   * Whether `renderer` (this compositor's) draws nothing this frame: while the compositor reads
   * back drawn rectangles (ParaViz mode, ReadDrawnRectangleOnly, parallel rendering on, no
   * selection), when the visible props' drawn rectangle (paraviz::DrawnRectangle) is empty, as
   * for a rank whose box is outside the view frustum, and when the hidden-box test
   * (SetSkipHiddenBoxes()) hid it before it drew. The compositor puts a culler on its
   * renderer (SetRenderer()) that then takes every prop off the frame's draw list.
   */
  bool CullsFrame(vtkRenderer* renderer);

  /// Overridden to put the culler of CullsFrame() on the renderer (and take it off the old one).
  void SetRenderer(vtkRenderer* renderer) override;

  /// Number of frames composited so far.
  vtkGetMacro(FrameCount, int);

protected:
  vtkParaVizImageCompositor();
  ~vtkParaVizImageCompositor() override;

  void HandleStartRender() override;
  /// Times the paste of the final image on the root (statistics paste_s and frame_s).
  void HandleEndRender() override;
  void MasterEndRender() override;
  /// The root's paste (see SetPasteNonEmptyRectangleOnly()).
  void PushImageToScreen() override;
  void SlaveEndRender() override;

  /// As a synchronizer: captures the frame into the sub-image and composites it.
  void CompositeFrame();
  /// Whether the frame's capture reads only the drawn rectangle (the conditions of CullsFrame()
  /// but parallel rendering).
  bool ReadsDrawnRectangle();
  /// Captures the rendered frame into the sub-image (see the class description).
  bool CaptureFrame();
  /// Reads the drawn rectangle of the frame into the sub-image and clears the rest of it.
  void CaptureDrawnRectangle(int x0, int y0);
  /// Reads the rectangle r of the viewport at (x0, y0) of the window into the sub-image.
  void ReadRectangle(const paraviz::PixelRectangle& r, int x0, int y0);
#ifndef __VTK_WRAP__
  /// The frame's mode and the sub-image's Blend (collective; see Composite()).
  paraviz::CompositeMode ChooseFrameMode(vtkRenderer* scene);
#endif

  bool BarrierBeforeCompositing = true;
  int Exchange; ///< a paraviz::CompositeExchange (Auto: the constructor)
  bool OcclusionMasks = false;
  bool ReadDrawnRectangleOnly = true;
  bool SkipHiddenBoxes = true;
  bool PasteNonEmptyRectangleOnly = true;
  int FrameCount = 0;
  double RenderStart = 0;

private:
  vtkParaVizImageCompositor(const vtkParaVizImageCompositor&) = delete;
  void operator=(const vtkParaVizImageCompositor&) = delete;

  class vtkInternals;
  vtkInternals* Internals;
};

#endif
