"""Fallback test: data that is not spatially partitioned (every rank holds atoms from every box)
in a ParaViz Render View with the ParaViz compositor. The view must warn once (the driver counts
the warning), composite with IceT instead (statistics say compositor=IceT, partition invalid),
and the image must equal a serial render of the same atoms (all on rank 0) within 1% of the
pixels (IceT depth ties of flat Point Gaussian splats, see test_pvbatch_parity.py).
Several renders and a data change (Update) must not repeat the warning. Then translucent
(opacity 0.5): the view blends the ranks' layers in rank order (one warning, counted) and the
image holds the reference's foreground (IceT showed a blank image).
With --autoload the plugin is not loaded by the script: it must come from PV_PLUGIN_PATH.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paraviz_testing as T  # noqa: E402

T.setup_paths()
from paraview import servermanager  # noqa: E402
from paraview import simple  # noqa: E402
import paraviz  # noqa: E402

if "--autoload" in sys.argv:
    # The plugin must already be there, loaded by ParaView from PV_PLUGIN_PATH on every rank.
    pxm = servermanager.ProxyManager()
    if pxm.SMProxyManager.GetPrototypeProxy("views", "ParaVizRenderView") is None:
        print("FAILED: ParaVizRenderView not available: PV_PLUGIN_PATH did not load the plugin")
        sys.exit(1)
    print("plugin loaded from PV_PLUGIN_PATH")
else:
    paraviz.LoadParaViz()
N = servermanager.ActiveConnection.GetNumberOfDataPartitions()
failures = []

ref_view = paraviz.CreateParaVizRenderView(Compositor="IceT")
T.style_view(ref_view)
T.show_spheres(T.make_source("all_on_root", N), ref_view, nboxes=N)
view = paraviz.CreateParaVizRenderView(Compositor="ParaViz")
T.style_view(view)
src = T.make_source("scattered", N)
T.show_spheres(src, view, nboxes=N)
for v in (ref_view, view):
    simple.Render(v)

for cam in T.CAMERAS[:2]:
    img, ref, frac, fg = T.capture_pair(view, ref_view, cam)
    stats = paraviz.GetFrameStatistics(view)
    status = paraviz.GetPartitionStatus(view)
    print("np=%d camera=%s differing=%.5f foreground_px=%d partition=%r stats=%s"
          % (N, cam[0], frac, fg, status, paraviz.GetFrameStatisticsString(view)))
    if frac > 0.01 or fg < 500:
        failures.append("%s: %.4f of the pixels differ, %d foreground" % (cam[0], frac, fg))
    if stats.get("compositor") != "IceT" or stats.get("partition") != "invalid":
        failures.append("%s: expected the IceT fallback, stats %s" % (cam[0], stats))
    if not status.startswith("invalid"):
        failures.append("%s: partition status %r" % (cam[0], status))

# A data change re-runs the view's Update (and the partition check): no second warning.
src.Script = src.Script.replace("ATOMS = %d" % T.ATOMS_PER_BOX, "ATOMS = %d" % (T.ATOMS_PER_BOX - 10))
simple.Render(view)
if paraviz.GetFrameStatistics(view).get("compositor") != "IceT":
    failures.append("after update: not IceT")

# Translucent: no compositor can order unpartitioned layers without moving the data, so the
# view blends them in rank order (one warning, counted by the driver) instead of IceT's blank
# image: the image must hold the reference's foreground (every layer is there). The atoms of
# the reference again first.
src.Script = src.Script.replace("ATOMS = %d" % (T.ATOMS_PER_BOX - 10), "ATOMS = %d" % T.ATOMS_PER_BOX)
for v in (ref_view, view):
    simple.GetDisplayProperties(src if v is view else ref_view.Representations[0].Input,
                                view=v).Opacity = 0.5
for cam in T.CAMERAS[:2]:
    img, ref, frac, fg = T.capture_pair(view, ref_view, cam)
    ref_fg = T.compare(ref, ref)[1]
    stats = paraviz.GetFrameStatistics(view)
    print("np=%d translucent camera=%s differing=%.5f foreground_px=%d reference_px=%d stats=%s"
          % (N, cam[0], frac, fg, ref_fg, paraviz.GetFrameStatisticsString(view)))
    if fg < 0.9 * ref_fg or ref_fg < 500:
        failures.append("translucent %s: %d foreground pixels, the reference %d" % (
            cam[0], fg, ref_fg))
    if stats.get("compositor") != "ParaViz" or stats.get("blend") != 1:
        failures.append("translucent %s: expected the ParaViz compositor blending, stats %s"
                        % (cam[0], stats))

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("OK")
