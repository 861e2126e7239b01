"""pvbatch parity test of the ParaViz Render View.

Run:  mpirun -np N pvbatch --disable-xdisplay-test test_pvbatch_parity.py [--out DIR]
(with PARAVIZ_PLUGIN_DIR set and an X display; see Testing/Python/CMakeLists.txt).

Renders spheres partitioned one box per rank (Point Gaussian) with the ParaViz, ZBuffer and IceT
compositors and compares each image with a serial render of the same atoms (all of them on rank
0, IceT; the other ranks are empty) for four cameras: outside the data, inside it, on a cut plane,
parallel projection. Then Point Gaussian with a radius per point, 3D sphere glyphs (ParaViz, IceT; reference: stock Render
View) and with scattered atoms partitioned by the ParaViz partition filter (boxes from the
decomposition metadata). Thresholds below. The spheres lie inside their boxes, so the visibility
order is exact and the only expected differences are ties between equally deep fragments.
Also asserts that remote rendering really happened and, for N > 1, that the statistics report
the requested compositor over all ranks with messages > 0 (compositing ran), the partition
source, a full rank order, and that ParaViz sent about half the bytes of ZBuffer (no depth).
(With one rank ParaView enables no parallel rendering: no compositor runs, no statistics.)
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paraviz_testing as T  # noqa: E402

T.setup_paths()
from paraview import servermanager  # noqa: E402
from paraview import simple  # noqa: E402
import paraviz  # noqa: E402

# ParaViz / ZBuffer: the spheres lie inside their boxes, so the only expected differences are
# ties between equally deep fragments (Point Gaussian impostors have one depth per splat).
THRESHOLD = 0.005
# IceT compares those flat splat depths per pixel across ranks, while one rank resolves them in
# draw order: more tie noise where splats of different ranks overlap (measured 0.5% at 4 ranks,
# 1.3% at 7 ranks on the cut-plane camera). 3D Glyphs (true depth) use THRESHOLD for IceT too.
THRESHOLD_ICET = 0.02

parser = argparse.ArgumentParser()
parser.add_argument("--out", default=None, help="directory for the images")
parser.add_argument("--quick", action="store_true", help="one camera only")
args = parser.parse_args()

paraviz.LoadParaViz()
N = servermanager.ActiveConnection.GetNumberOfDataPartitions()
print("ranks:", N)
failures = []

ref_src = T.make_source("all_on_root", N)
part_src = T.make_source("partitioned", N)

# The serial render: all atoms on rank 0, IceT (the other ranks are empty). Not the stock Render
# View: it asks for a k-d tree redistribution for Point Gaussian, which loses data on this
# ParaView build (vtkXMLDataParser errors).
ref_view = paraviz.CreateParaVizRenderView(Compositor="IceT")
T.style_view(ref_view)
T.show_spheres(ref_src, ref_view, nboxes=N)

views = {}
for name in paraviz.COMPOSITORS:
    v = paraviz.CreateParaVizRenderView(Compositor=name)
    T.style_view(v)
    T.show_spheres(part_src, v, nboxes=N)
    views[name] = v

# First render of each view (paraview.simple resets the camera on a view's first render).
for v in [ref_view] + list(views.values()):
    simple.Render(v)

cameras = T.CAMERAS[:1] if args.quick else T.CAMERAS
for cam in cameras:
    for v in [ref_view] + list(views.values()):
        T.set_camera(v, cam)
    ref = T.capture(ref_view)
    if args.out:
        T.save_png(ref, os.path.join(args.out, "np%d_%s_reference.png" % (N, cam[0])))
    sent = {}
    for name, v in views.items():
        img = T.capture(v)
        frac, fg = T.compare(img, ref)
        stats = paraviz.GetFrameStatistics(v)
        sent[name] = stats.get("bytes_sent", 0)
        remote = v.GetClientSideObject().GetRemoteRenderingAvailable()
        print("np=%d camera=%-8s compositor=%-7s differing=%.5f foreground_px=%d remote=%d "
              "stats=%s" % (N, cam[0], name, frac, fg, remote, paraviz.GetFrameStatisticsString(v)))
        if args.out:
            T.save_png(img, os.path.join(args.out, "np%d_%s_%s.png" % (N, cam[0], name)))
        if not remote:
            failures.append("%s/%s: remote rendering not available" % (cam[0], name))
        if fg < 500:
            failures.append("%s/%s: image nearly empty (%d foreground pixels)" % (cam[0], name, fg))
        limit = THRESHOLD_ICET if name == "IceT" else THRESHOLD
        if frac > limit:
            failures.append("%s/%s: %.4f of the pixels differ (threshold %.4f)"
                            % (cam[0], name, frac, limit))
        # With one rank ParaView does not enable parallel rendering at all (nothing to
        # composite): no compositor runs, so there are no statistics to check.
        if name in ("ParaViz", "ZBuffer") and N > 1:
            if stats.get("compositor") != name:
                failures.append("%s/%s: last frame composited by %s" % (cam[0], name, stats))
            elif stats.get("ranks") != N:
                failures.append("%s/%s: stats cover %s ranks" % (cam[0], name, stats.get("ranks")))
            elif N > 1 and stats.get("messages", 0) <= 0:
                failures.append("%s/%s: no messages: nothing was composited" % (cam[0], name))
            elif name == "ParaViz" and not stats.get("partition") == "bounds":
                failures.append("%s/%s: partition %s" % (cam[0], name, stats.get("partition")))
            elif name == "ParaViz" and sorted(stats.get("order", [])) != list(range(N)):
                failures.append("%s/%s: bad rank order %s" % (cam[0], name, stats.get("order")))

    # ParaViz sends color only (4 bytes a pixel), ZBuffer color + float depth (8 bytes a pixel)
    # over the same reduction tree; the exchanged spans differ a little between the two orders
    # (measured ratios 1.73 to 2.0), so require ZBuffer to send at least 1.5 times as much.
    if N > 1 and not sent["ZBuffer"] > 1.5 * sent["ParaViz"] > 0:
        failures.append("%s: bytes sent ParaViz %d, ZBuffer %d: depth not left out?"
                        % (cam[0], sent["ParaViz"], sent["ZBuffer"]))

# Switching a live view: the IceT view (rendered with IceT above) back to ParaViz.
if N > 1:
    v = views["IceT"]
    v.Compositor = "ParaViz"
    T.set_camera(v, T.CAMERAS[0])
    T.set_camera(ref_view, T.CAMERAS[0])
    frac, fg = T.compare(T.capture(v), T.capture(ref_view))
    stats = paraviz.GetFrameStatistics(v)
    print("np=%d switched IceT->ParaViz differing=%.5f stats=%s"
          % (N, frac, paraviz.GetFrameStatisticsString(v)))
    if frac > THRESHOLD or stats.get("compositor") != "ParaViz" or stats.get("messages", 0) <= 0:
        failures.append("switch IceT->ParaViz: %.4f differ, stats %s" % (frac, stats))

# Point Gaussian with one radius per point (array "radius"), outside camera.
radius_ref = paraviz.CreateParaVizRenderView(Compositor="IceT")
radius_view = paraviz.CreateParaVizRenderView(Compositor="ParaViz")
for v, src in ((radius_ref, ref_src), (radius_view, part_src)):
    T.style_view(v)
    T.show_spheres(src, v, "Point Gaussian radius array", nboxes=N)
    simple.Render(v)
    T.set_camera(v, T.CAMERAS[0])
frac, fg = T.compare(T.capture(radius_view), T.capture(radius_ref))
stats = paraviz.GetFrameStatistics(radius_view)
print("np=%d radius-array compositor=ParaViz differing=%.5f foreground_px=%d stats=%s"
      % (N, frac, fg, paraviz.GetFrameStatisticsString(radius_view)))
if frac > THRESHOLD or fg < 300:
    failures.append("radius array: %.4f differ, %d foreground" % (frac, fg))
if N > 1 and stats.get("compositor") != "ParaViz":
    failures.append("radius array: composited by %s" % stats.get("compositor"))

# Decomposition metadata: scattered atoms (every rank holds atoms of every box) partitioned by
# ParaViz's partition filter, which attaches the metadata: the view must take the boxes from it.
if N > 1:
    part = simple.ParaVizPartition(Input=T.make_source("scattered", N))
    part.DomainBounds = [0, 1, 0, 1, 0, 1]
    meta_view = paraviz.CreateParaVizRenderView(Compositor="ParaViz")
    T.style_view(meta_view)
    T.show_spheres(part, meta_view, nboxes=N)
    simple.Render(meta_view)
    for cam in (T.CAMERAS[0], T.CAMERAS[2]):
        T.set_camera(meta_view, cam)
        T.set_camera(ref_view, cam)
        ref = T.capture(ref_view)
        img = T.capture(meta_view)
        frac, fg = T.compare(img, ref)
        stats = paraviz.GetFrameStatistics(meta_view)
        print("np=%d metadata camera=%s differing=%.5f foreground_px=%d status=%r stats=%s"
              % (N, cam[0], frac, fg, paraviz.GetPartitionStatus(meta_view),
                 paraviz.GetFrameStatisticsString(meta_view)))
        if frac > THRESHOLD or fg < 500:
            failures.append("metadata/%s: %.4f differ, %d foreground" % (cam[0], frac, fg))
        if stats.get("compositor") != "ParaViz" or stats.get("partition") != "metadata":
            failures.append("metadata/%s: stats %s" % (cam[0], stats))

# 3D Glyphs (sphere) once, outside camera; the reference here is the stock Render View (opaque
# glyphs need no ordered compositing).
glyph_ref_view = simple.CreateView("RenderView")
T.style_view(glyph_ref_view)
T.show_spheres(ref_src, glyph_ref_view, "3D Glyphs", nboxes=N)
simple.Render(glyph_ref_view)
T.set_camera(glyph_ref_view, T.CAMERAS[0])
ref = T.capture(glyph_ref_view)
for name in ("ParaViz", "IceT"):
    glyph_view = paraviz.CreateParaVizRenderView(Compositor=name)
    T.style_view(glyph_view)
    T.show_spheres(part_src, glyph_view, "3D Glyphs", nboxes=N)
    simple.Render(glyph_view)
    T.set_camera(glyph_view, T.CAMERAS[0])
    img = T.capture(glyph_view)
    frac, fg = T.compare(img, ref)
    stats = paraviz.GetFrameStatistics(glyph_view)
    print("np=%d glyphs compositor=%s differing=%.5f foreground_px=%d stats=%s"
          % (N, name, frac, fg, paraviz.GetFrameStatisticsString(glyph_view)))
    if args.out:
        T.save_png(img, os.path.join(args.out, "np%d_glyphs_%s.png" % (N, name)))
    if frac > THRESHOLD or fg < 500:
        failures.append("glyphs/%s: %.4f differ, %d foreground pixels" % (name, frac, fg))
    if N > 1 and stats.get("compositor") != name:
        failures.append("glyphs/%s: composited by %s" % (name, stats.get("compositor")))

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("OK")
