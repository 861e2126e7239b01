"""One vocabulary: the core's statistics keys and compositor names (printed by the
paraviz_vocabulary program) against the Python package's mirror of them
(Plugin/paraviz/__init__.py: STATISTICS_KEYS, COMPOSITORS, ParseStatistics), the core's grid of
boxes for 1 to 100 ranks against paraviz.FactorGrid, and the view's Compositor enumeration
(Plugin/ParaVizViews.xml). Fails when a key or a name is added, renamed,
retyped or reordered on one side only.

    python3 test_vocabulary.py <paraviz_vocabulary> <Plugin dir>
"""
import os
import subprocess
import sys
import xml.etree.ElementTree as ET


def main(printer, plugin_dir):
    sys.path.insert(0, plugin_dir)
    import paraviz  # the package's top level needs no ParaView

    lines = subprocess.run([printer], check=True, stdout=subprocess.PIPE,
                           universal_newlines=True).stdout.splitlines()
    core_keys = [tuple(l.split()[1:3]) for l in lines if l.startswith("statistic ")]
    core_modes = [l.split()[1] for l in lines if l.startswith("compositor ")]
    sample = [l[len("sample "):] for l in lines if l.startswith("sample ")][0]
    problems = []

    grids = [[int(v) for v in l.split()[1:5]] for l in lines if l.startswith("grid ")]
    for p, *dims in grids:
        if paraviz.FactorGrid(p) != dims:
            problems.append("paraviz.FactorGrid(%d) = %s, the core's is %s" % (
                p, paraviz.FactorGrid(p), dims))
    if len(grids) != 100:
        problems.append("the core printed %d grids, expected 100" % len(grids))

    python_keys = list(paraviz.STATISTICS_KEYS)
    if core_keys != python_keys:
        only_core = [k for k in core_keys if k not in python_keys]
        only_python = [k for k in python_keys if k not in core_keys]
        problems.append("statistics keys differ: core only %s, Python only %s%s" % (
            only_core, only_python, "" if only_core or only_python else " (order)"))

    types = {"integer": int, "seconds": float, "name": str, "ranks": list, "text": str}
    parsed = paraviz.ParseStatistics(sample)
    for key, kind in core_keys:
        if key not in parsed:
            problems.append("ParseStatistics lost %r of %r" % (key, sample))
        elif not isinstance(parsed[key], types[kind]):
            problems.append("ParseStatistics made %r a %s, the core writes %s" % (
                key, type(parsed[key]).__name__, kind))
    for key, kind in core_keys:
        if kind == "text" and parsed.get(key) != "free text, with spaces":
            problems.append("ParseStatistics read %s=%r" % (key, parsed.get(key)))

    view_modes = core_modes + ["IceT"]
    if list(paraviz.COMPOSITORS) != view_modes:
        problems.append("paraviz.COMPOSITORS %s, the core and the view have %s" % (
            list(paraviz.COMPOSITORS), view_modes))
    views = ET.parse(os.path.join(plugin_dir, "ParaVizViews.xml"))
    for prop in ("Compositor", "EffectiveCompositor"):
        node = views.find(".//IntVectorProperty[@name='%s']/EnumerationDomain" % prop)
        entries = [(int(e.get("value")), e.get("text")) for e in node.findall("Entry")]
        if entries != list(enumerate(view_modes)):
            problems.append("ParaVizViews.xml %s entries %s, expected %s" % (
                prop, entries, list(enumerate(view_modes))))

    for p in problems:
        print("vocabulary: " + p)
    print("vocabulary: %s (%d statistics keys, %d compositors)" % (
        "FAILED" if problems else "PASSED", len(core_keys), len(view_modes)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
