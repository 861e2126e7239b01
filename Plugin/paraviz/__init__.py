"""ParaViz helpers for pvpython / pvbatch / the ParaView Python shell.

Put the plugin directory (the one holding ParaViz.so, e.g.
<build>/lib/paraview-5.11/plugins/ParaViz) on PYTHONPATH, then::

    from paraview.simple import *
    import paraviz
    paraviz.LoadParaViz()                    # on the client and, if connected, the server
    view = paraviz.CreateParaVizRenderView(Compositor='ParaViz')
    ...
    Render(view)
    print(paraviz.GetFrameStatistics(view))  # {'compositor': 'ParaViz', 'messages': 3, ...}

The data helpers of ParaViz (readers, partitioning) are in paraviz.md.
"""

import os

#: Directory of this package's plugin (ParaViz.so lives next to the package).
PLUGIN_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
#: Path of the plugin library.
PLUGIN_PATH = os.path.join(PLUGIN_DIR, "ParaViz.so")

#: Values of the view's Compositor property, in value order: the core's paraviz::CompositeMode
#: names (paraviz::CompositeModeName, src/composite/Compositor.h), then the view's IceT.
COMPOSITORS = ("ParaViz", "ZBuffer", "IceT")

#: Values of the view's Exchange property, in value order (paraviz::CompositeExchange).
EXCHANGES = ("Tree", "Swap", "Auto", "Direct")

#: The keys of the statistics strings and how their values are written, in order: a mirror of
#: the core's table (paraviz::StatisticKeys(), src/FrameStats.cxx). The CTest test
#: paraviz_statistics_keys fails when the two differ.
STATISTICS_KEYS = (
    ("frame", "integer"),
    ("compositor", "name"),
    ("requested", "name"),
    ("rank", "integer"),
    ("ranks", "integer"),
    ("width", "integer"),
    ("height", "integer"),
    ("partition", "name"),
    ("render_s", "seconds"),
    ("wait_s", "seconds"),
    ("composite_s", "seconds"),
    ("exchange_s", "seconds"),
    ("merge_s", "seconds"),
    ("bytes_sent", "integer"),
    ("bytes_received", "integer"),
    ("messages", "integer"),
    ("pixels_merged", "integer"),
    ("visibility_rank", "integer"),
    ("order", "ranks"),
    ("exchange", "name"),
    ("mask_bytes", "integer"),
    ("masks_sent", "integer"),
    ("pixels_sent", "integer"),
    ("final_bytes_received", "integer"),
    ("span_s", "seconds"),
    ("capture_s", "seconds"),
    ("pixels_read", "integer"),
    ("culled", "integer"),
    ("rendered", "integer"),
    ("statistics_s", "seconds"),
    ("paste_s", "seconds"),
    ("frame_s", "seconds"),
    ("sync_s", "seconds"),
    ("display_s", "seconds"),
    ("view_render_s", "seconds"),
    ("pixels_pasted", "integer"),
    ("ghost_atoms", "integer"),
    ("ghost_exchange_s", "seconds"),
    ("layout", "name"),
    ("atoms", "integer"),
    ("atoms_max", "integer"),
    ("render_mean_s", "seconds"),
    ("blend", "integer"),
    ("spheres_drawn", "integer"),
    ("hidden", "integer"),
    ("hidden_late", "integer"),
    ("hidden_wait_s", "seconds"),
    ("hidden_bytes", "integer"),
    ("render_skipped", "integer"),
    ("input_error", "text"),
    ("reason", "text"),
)

_KEY_TYPES = dict(STATISTICS_KEYS)
_CONVERT = {
    "integer": int,
    "seconds": float,
    "name": str,
    "ranks": lambda value: [int(v) for v in value.split(",") if v != ""],
}


def LoadParaViz(path=None, ns=None):
    """Loads the ParaViz plugin where it is needed: locally and, when the active connection is
    a remote server, on the server too (LoadPlugin(..., remote=True)). Returns the path."""
    from paraview import simple, servermanager
    path = path or PLUGIN_PATH
    if not os.path.exists(path):
        raise RuntimeError("ParaViz plugin not found at %s" % path)
    simple.LoadPlugin(path, remote=False, ns=ns)
    conn = servermanager.ActiveConnection
    if conn is not None and conn.IsRemote():
        simple.LoadPlugin(path, remote=True, ns=ns)
    return path


def CreateParaVizRenderView(**params):
    """Creates a 'ParaViz Render View' (paraview.simple.CreateView('ParaVizRenderView'))."""
    from paraview import simple
    return simple.CreateView("ParaVizRenderView", **params)


def FactorGrid(p):
    """The grid of boxes ParaViz makes for `p` ranks (paraviz::FactorGrid, src/Decomposition.cxx):
    the prime factors of p, largest first, each multiplying the currently smallest axis (ties to
    x, then y, then z). [Px, Py, Pz], e.g. FactorGrid(12) == [3, 2, 2]. The CTest test
    paraviz_statistics_keys checks it against the core's for 1 to 100 ranks."""
    factors, n, d = [], int(p), 2
    while d * d <= n:
        while n % d == 0:
            factors.append(d)
            n //= d
        d += 1
    if n > 1:
        factors.append(n)
    dims = [1, 1, 1]
    for q in sorted(factors, reverse=True):
        axis = dims.index(sorted(dims)[0])  # not min(): pvbatch's min can be numpy's or MPI's
        dims[axis] *= q
    return dims


def ParseStatistics(text):
    """Parses the view's LastFrameStatistics string ("key=value key=value ...") into a dict, by
    the types of STATISTICS_KEYS: integers and seconds become int/float, 'order' a list of ranks
    (front to back); the text keys ('input_error', a reader's error; 'reason', a fallback
    explanation) come last, each running up to the next text key, and may contain spaces.
    Unknown keys stay strings."""
    result = {}
    if not text:
        return result
    text = " " + text
    starts = sorted((text.find(" %s=" % key), key) for key, kind in STATISTICS_KEYS
                    if kind == "text" and " %s=" % key in text)
    for (at, key), (end, _) in zip(starts, starts[1:] + [(len(text), None)]):
        result[key] = text[at + len(key) + 2:end]
    for item in text[:starts[0][0] if starts else len(text)].split():
        if "=" not in item:
            continue
        key, value = item.split("=", 1)
        convert = _CONVERT.get(_KEY_TYPES.get(key))
        result[key] = convert(value) if convert else value
    return result


def _info(view, name):
    proxy = view.SMProxy if hasattr(view, "SMProxy") else view
    proxy.UpdatePropertyInformation()
    prop = proxy.GetProperty(name)
    if prop is None:
        raise RuntimeError("%s is not a ParaViz Render View (no %s property)" % (view, name))
    return prop.GetElement(0)


def GetFrameStatisticsString(view):
    """The raw LastFrameStatistics string of a ParaViz Render View (after a render)."""
    return _info(view, "LastFrameStatistics")


def GetFrameStatistics(view):
    """Last frame's statistics of a ParaViz Render View as a dict: compositor, ranks, width,
    height, partition, render_s, composite_s, exchange_s, merge_s (maxima over ranks, seconds),
    bytes_sent, bytes_received, messages, pixels_merged (totals over ranks), order (ranks front
    to back), exchange ('tree' or 'swap'), mask_bytes, masks_sent, pixels_sent (totals),
    the breakdown of the frame (span_s, capture_s: maxima; statistics_s, paste_s, frame_s,
    sync_s, display_s, view_render_s: the root's), pixels_read, culled and rendered (totals),
    layout (the boxes: '2x2x1', '2x2x1-cell' for a tilted cell, 'bisection'), atoms (drawn,
    ghosts not counted: total), atoms_max (the busiest rank's) and render_mean_s (render_s
    averaged over the ranks), spheres_drawn (ParaViz Spheres drawn after occlusion culling,
    ghost copies included: total), hidden (ranks whose pixels the nearer ranks covered, which
    drew nothing), hidden_late (ranks that waited for that test and then drew), hidden_wait_s
    (the longest such wait), hidden_bytes (coverage sent for the test) and render_skipped
    (culled + hidden).
    In client-server mode they come from the render-server root."""
    return ParseStatistics(GetFrameStatisticsString(view))


def GetPartitionStatus(view):
    """Where the boxes came from ('metadata 2x2x1', 'bounds 2x1x1') or why there are none
    ('invalid: ...'), as known by this process (pvbatch root)."""
    return _info(view, "PartitionStatus")
