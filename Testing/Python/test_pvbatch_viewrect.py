"""pvbatch test of what the ParaViz Render View leaves out of a frame, and of its exchange.

Run:  mpirun -np 4 pvbatch --disable-xdisplay-test test_pvbatch_viewrect.py
(with PARAVIZ_PLUGIN_DIR set and an X display; see Testing/Python/CMakeLists.txt).

Spheres partitioned one box per rank (2x2x1 boxes at 4 ranks), ParaViz compositor, against a
serial render of the same atoms (all on rank 0, IceT), with the parity test's threshold:
- "onebox": a narrow camera that sees only box 0: the other ranks' boxes are outside the view
  frustum, so they read nothing back (statistics culled = N - 1) and draw nothing either (the
  renderer's frustum culler drops their props before any draw call: rendered = 1), and the
  image is exact;
- "far": a camera far away, the data a small part of the image: every rank reads back only
  its projected rectangle (pixels_read well under N x width x height), every rank draws
  (rendered = N), the image is exact; spheres_drawn is 0 (Point Gaussian, not ParaViz Spheres);
- Exchange = Swap with OcclusionMasks on (and Auto): the image is exact and the statistics say
  which exchange ran and how many mask bytes travelled;
- "paste": with FXAA on, the far camera's image pasted only in its non-empty rectangle and
  antialiased in 16-row boxes (PasteNonEmptyRectangleOnly, the default; pixels_pasted well
  under the view's pixels) is bit for bit the image of the whole paste (the property off:
  pixels_pasted = all of them), and so is the near camera's.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paraviz_testing as T  # noqa: E402

T.setup_paths()
from paraview import servermanager  # noqa: E402
from paraview import simple  # noqa: E402
import paraviz  # noqa: E402

THRESHOLD = 0.005  # as test_pvbatch_parity.py: ties between equally deep splats only

paraviz.LoadParaViz()
N = servermanager.ActiveConnection.GetNumberOfDataPartitions()
failures = []
if N != 4:
    failures.append("run on 4 ranks (2x2x1 boxes), not %d" % N)

ref_view = paraviz.CreateParaVizRenderView(Compositor="IceT")
view = paraviz.CreateParaVizRenderView(Compositor="ParaViz")
for v, mode in ((ref_view, "all_on_root"), (view, "partitioned")):
    T.style_view(v)
    T.show_spheres(T.make_source(mode, N), v, nboxes=N)
    simple.Render(v)

# (name, position, focal point, view up, parallel projection); view angle below.
ONEBOX = ("onebox", (0.2, 0.2, 1.3), (0.2, 0.2, 0.5), (0, 1, 0), 0)
FAR = ("far", (2.5, 2.0, 8.0), (0.5, 0.5, 0.5), (0, 1, 0), 0)
ANGLES = {"onebox": 15, "far": 40}
PIXELS = 240 * 200


def frame(cam, label, fg_min):
    for v in (ref_view, view):
        T.set_camera(v, cam)
        v.CameraViewAngle = ANGLES.get(cam[0], 40)
    frac, fg = T.compare(T.capture(view), T.capture(ref_view))
    stats = paraviz.GetFrameStatistics(view)
    print("np=%d %-14s differing=%.5f foreground_px=%d stats=%s"
          % (N, label, frac, fg, paraviz.GetFrameStatisticsString(view)))
    if frac > THRESHOLD:
        failures.append("%s: %.4f of the pixels differ (threshold %.4f)" % (label, frac, THRESHOLD))
    if fg < fg_min:
        failures.append("%s: image nearly empty (%d foreground pixels)" % (label, fg))
    if stats.get("compositor") != "ParaViz" or stats.get("ranks") != N:
        failures.append("%s: not composited by ParaViz over %d ranks: %s" % (label, N, stats))
    return stats


stats = frame(ONEBOX, "onebox", 500)
if stats.get("culled") != N - 1:
    failures.append("onebox: %s ranks culled, expected %d" % (stats.get("culled"), N - 1))
if not 0 < stats.get("pixels_read", 0) <= PIXELS:
    failures.append("onebox: %s pixels read, expected one rank's at most" % stats.get("pixels_read"))
if stats.get("rendered") != 1:
    failures.append("onebox: %s ranks drew a prop, expected 1 (the culled ones draw nothing)"
                    % stats.get("rendered"))

stats = frame(FAR, "far", 100)
if stats.get("culled") != 0:
    failures.append("far: %s ranks culled, expected none" % stats.get("culled"))
if stats.get("rendered") != N:
    failures.append("far: %s ranks drew a prop, expected %d" % (stats.get("rendered"), N))
if stats.get("spheres_drawn") != 0:
    failures.append("far: spheres_drawn=%s with Point Gaussian, expected 0 (ParaViz Spheres only)"
                    % stats.get("spheres_drawn"))
if not 0 < stats.get("pixels_read", 0) < 0.25 * N * PIXELS:
    failures.append("far: %s pixels read of %d: not the projected rectangles"
                    % (stats.get("pixels_read"), N * PIXELS))

view.Exchange = "Swap"
view.OcclusionMasks = 1
stats = frame(T.CAMERAS[0], "swap+masks", 500)
if stats.get("exchange") != "swap":
    failures.append("Exchange=Swap: the statistics say %r ran" % stats.get("exchange"))
if not stats.get("mask_bytes", 0) > 0 or not stats.get("masks_sent", 0) > 0:
    failures.append("OcclusionMasks on: no mask sent (%s)" % stats)
for key in ("capture_s", "span_s", "statistics_s", "paste_s", "frame_s", "sync_s", "display_s",
            "view_render_s"):
    if key not in stats:
        failures.append("statistics lack %s: %s" % (key, stats))

view.OcclusionMasks = 0
view.Exchange = "Auto"
stats = frame(T.CAMERAS[0], "auto", 500)
# ParaViz mode at 4 ranks: Auto's rule (paraviz::ChooseExchange) picks the direct exchange,
# whose coverage scan sends masks whatever OcclusionMasks says.
if stats.get("exchange") != "direct" or not stats.get("mask_bytes", 0) > 0:
    failures.append("Exchange=Auto at 4 ranks: expected direct with its masks: %s" % stats)

# The paste of the non-empty rectangle against the whole paste, FXAA on: the same pixels.
view.UseFXAA = 1
for cam, label in ((FAR, "far"), (T.CAMERAS[0], "near")):
    T.set_camera(view, cam)
    view.CameraViewAngle = ANGLES.get(cam[0], 40)
    images, pasted = {}, {}
    for on in (1, 0):
        view.PasteNonEmptyRectangleOnly = on
        images[on] = T.capture(view)
        pasted[on] = paraviz.GetFrameStatistics(view).get("pixels_pasted")
    same = int((images[0] != images[1]).any(axis=2).sum())
    print("np=%d paste %-5s pixels_pasted=%s (whole: %s) differing_px=%d"
          % (N, label, pasted[1], pasted[0], same))
    if same:
        failures.append("paste %s: %d pixels differ between the rectangle's paste and the whole "
                        "paste" % (label, same))
    if pasted[0] != PIXELS:
        failures.append("paste %s, property off: pixels_pasted %s, expected %d"
                        % (label, pasted[0], PIXELS))
    if not 0 < (pasted[1] or 0) < (0.25 if label == "far" else 1.0) * PIXELS:
        failures.append("paste %s: pixels_pasted %s of %d: not the non-empty rectangle"
                        % (label, pasted[1], PIXELS))
    if label == "near":
        # FXAA really ran in both (the comparison is not between two unfiltered images).
        view.UseFXAA = 0
        plain = T.capture(view)
        view.UseFXAA = 1
        if not (plain != images[1]).any():
            failures.append("paste near: FXAA changed nothing; the check compares nothing")
view.PasteNonEmptyRectangleOnly = 1

if failures:
    print("viewrect test FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("viewrect test passed")
