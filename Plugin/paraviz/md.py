"""ParaViz helpers for molecular-dynamics data in pvbatch / pvpython.

Every atom is drawn as a sphere whose radius comes from its atom type through a documented,
overridable table, colored by type or by any point array. By default the spheres are the plugin's
"ParaViz Spheres" representation (ray-cast, true depth: touching atoms intersect as spheres);
``show_atoms(..., representation="Point Gaussian")`` draws ParaView's flat Point Gaussian
"Sphere" splats instead::

    from paraview.simple import *
    import paraviz, paraviz.md as md
    paraviz.LoadParaViz(ns=globals())
    atoms = md.open_atoms('Data/alumina.lammpstrj')     # ParaViz LAMMPS / XYZ readers
    view = paraviz.CreateParaVizRenderView()
    display, pipeline = md.show_atoms(atoms, view, color_by='grain', types={1: 'Al', 2: 'O'})
    Render(view)

Radius of an atom (world units, Angstrom for the samples), first rule that applies:

1. ``radii`` keyed by the value of the type array (``{1: 0.6, 2: 1.4}``) is used as is (a type
   without an entry falls to the rules below; on the Calculator path only through ``types``).
2. With an ``atomic_number`` array (XYZ reader) or an ``element`` column (LAMMPS reader, atomic
   numbers), or with ``types`` mapping type values to element symbols (``{1: 'Al', 2: 'O'}``):
   ``ELEMENT_RADII[symbol]``, where entries of ``radii`` keyed by symbol (``{'O': 1.2}``) override
   the table.
3. Otherwise ``DEFAULT_RADIUS`` for every atom.

Every radius is multiplied by ``scale``.

On a ParaViz reader (``ParaVizLAMMPSReader``, ``AtomXYZReader``) the reader computes the radii
itself: ``show_atoms`` sets its ``TypeElements`` (from ``types``), ``TypeRadii`` (from ``radii``)
and ``RadiusScale`` (from ``scale``) properties, and the spheres take the reader's point array
``radius``; the reader's metadata already has the largest radius as ghost width, so nothing is
added to the pipeline. The reader applies the rules per atom, with one addition: a ``radius``
column of the file is used (times ``scale``) for the atoms that no type entry covers
(docs/data.md, "Atom radii").

On any other source the radii are written to a point array ``radius`` by a Calculator, the
spheres take their radius from that array (ParaViz Spheres: SphereRadiusArray; Point Gaussian:
ScaleByArray, no transfer function), and a ParaViz Partition filter after it records the largest
radius as the decomposition's ghost width (for data that is already partitioned it moves
nothing).

``ELEMENT_RADII`` holds the same numbers as the readers' C++ table (src/io/Elements.cxx; the
test paraviz_element_radii compares them).
"""

from __future__ import print_function

#: Sphere radii by element symbol (Angstrom), H to U: single-bond covalent radii of Cordero et
#: al., "Covalent radii revisited", Dalton Trans. 2008, 2832-2838 (C sp3; Mn, Fe, Co low spin).
#: Al + O = 1.87, close to the Al-O bond (1.9) of the alumina samples, so neighbouring spheres
#: touch. The ParaViz readers use the same table (src/io/AtomText.cxx; a test compares the two).
#: Override with show_atoms(..., radii={'O': 1.4}).
ELEMENT_RADII = {
    "H": 0.31, "He": 0.28, "Li": 1.28, "Be": 0.96, "B": 0.84, "C": 0.76, "N": 0.71, "O": 0.66,
    "F": 0.57, "Ne": 0.58, "Na": 1.66, "Mg": 1.41, "Al": 1.21, "Si": 1.11, "P": 1.07, "S": 1.05,
    "Cl": 1.02, "Ar": 1.06, "K": 2.03, "Ca": 1.76, "Sc": 1.70, "Ti": 1.60, "V": 1.53, "Cr": 1.39,
    "Mn": 1.39, "Fe": 1.32, "Co": 1.26, "Ni": 1.24, "Cu": 1.32, "Zn": 1.22, "Ga": 1.22, "Ge": 1.20,
    "As": 1.19, "Se": 1.20, "Br": 1.20, "Kr": 1.16, "Rb": 2.20, "Sr": 1.95, "Y": 1.90, "Zr": 1.75,
    "Nb": 1.64, "Mo": 1.54, "Tc": 1.47, "Ru": 1.46, "Rh": 1.42, "Pd": 1.39, "Ag": 1.45, "Cd": 1.44,
    "In": 1.42, "Sn": 1.39, "Sb": 1.39, "Te": 1.38, "I": 1.39, "Xe": 1.40, "Cs": 2.44, "Ba": 2.15,
    "La": 2.07, "Ce": 2.04, "Pr": 2.03, "Nd": 2.01, "Pm": 1.99, "Sm": 1.98, "Eu": 1.98, "Gd": 1.96,
    "Tb": 1.94, "Dy": 1.92, "Ho": 1.92, "Er": 1.89, "Tm": 1.90, "Yb": 1.87, "Lu": 1.87, "Hf": 1.75,
    "Ta": 1.70, "W": 1.62, "Re": 1.51, "Os": 1.44, "Ir": 1.41, "Pt": 1.36, "Au": 1.36, "Hg": 1.32,
    "Tl": 1.45, "Pb": 1.46, "Bi": 1.48, "Po": 1.40, "At": 1.50, "Rn": 1.50, "Fr": 2.60, "Ra": 2.21,
    "Ac": 2.15, "Th": 2.06, "Pa": 2.00, "U": 1.96,
}

#: Radius for atoms whose element is unknown (world units).
DEFAULT_RADIUS = 1.0

#: Element symbols by atomic number (1-based), for arrays holding atomic numbers.
ELEMENTS = ("H He Li Be B C N O F Ne Na Mg Al Si P S Cl Ar K Ca Sc Ti V Cr Mn Fe Co Ni Cu Zn Ga "
            "Ge As Se Br Kr Rb Sr Y Zr Nb Mo Tc Ru Rh Pd Ag Cd In Sn Sb Te I Xe Cs Ba La Ce Pr "
            "Nd Pm Sm Eu Gd Tb Dy Ho Er Tm Yb Lu Hf Ta W Re Os Ir Pt Au Hg Tl Pb Bi Po At Rn Fr "
            "Ra Ac Th Pa U").split()

#: Arrays colored as categories (one distinct color per value) by default.
CATEGORICAL_ARRAYS = ("type", "grain", "element", "atomic_number", "mol", "proc", "procp1")


def _simple():
    from paraview import simple
    return simple


def _factory(name):
    """The paraview.simple-style function for proxy `name` (ParaVizPartition, ...), wherever
    LoadPlugin put it (paraview.simple, or the main script's namespace with ns=globals()).
    None when the plugin is not loaded."""
    import sys
    simple = _simple()
    for namespace in (simple.__dict__, getattr(sys.modules.get("__main__"), "__dict__", {})):
        if callable(namespace.get(name)):
            return namespace[name]
    if hasattr(simple, "_add_functions"):
        simple._add_functions(simple.__dict__)
        if callable(simple.__dict__.get(name)):
            return simple.__dict__[name]
    return None


def _point_arrays(source):
    return list(source.PointData.keys())


def _int_range(source, name):
    lo, hi = source.PointData[name].GetRange(0)
    return int(round(lo)), int(round(hi))


def element_radius(symbol, radii=None):
    """Radius of an element symbol: `radii` (keyed by symbol) first, then ELEMENT_RADII."""
    if radii and symbol in radii:
        return float(radii[symbol])
    return float(ELEMENT_RADII.get(symbol, DEFAULT_RADIUS))


def radius_table(source, radii=None, types=None):
    """(array name, {value: radius}) for `source`, by the rules of this module's docstring.
    The array is None when every atom gets DEFAULT_RADIUS (then the table is {None: r})."""
    source.UpdatePipeline()
    arrays = _point_arrays(source)
    radii = dict(radii or {})
    by_value = {k: float(v) for k, v in radii.items() if not isinstance(k, str)}
    by_symbol = {k: v for k, v in radii.items() if isinstance(k, str)}
    if by_value and "type" in arrays:
        # Per type, as the ParaViz readers do: a type without an entry still gets its element.
        lo, hi = _int_range(source, "type")
        symbols = dict(types or {})
        table = {t: element_radius(symbols[t], by_symbol) if t in symbols else DEFAULT_RADIUS
                 for t in range(lo, hi + 1) if hi - lo < 4096}
        table.update(by_value)
        return "type", table
    for name in ("atomic_number", "element"):
        if name in arrays:
            lo, hi = _int_range(source, name)
            table = {}
            for z in range(max(lo, 0), hi + 1):
                symbol = ELEMENTS[z - 1] if 1 <= z <= len(ELEMENTS) else None
                table[z] = element_radius(symbol, by_symbol) if symbol else DEFAULT_RADIUS
            return name, table
    if types and "type" in arrays:
        return "type", {int(t): element_radius(s, by_symbol) for t, s in types.items()}
    return None, {None: DEFAULT_RADIUS}


def radius_expression(array, table, scale=1.0):
    """Calculator expression giving each atom its radius (table values times scale)."""
    if array is None:
        return "%.6g" % (table[None] * scale)
    terms = ["(%s==%d)*%.6g" % (array, int(v), r * scale) for v, r in sorted(table.items())]
    # Atoms whose value is not in the table get DEFAULT_RADIUS.
    known = "+".join("(%s==%d)" % (array, int(v)) for v in sorted(table))
    terms.append("(1-(%s))*%.6g" % (known, DEFAULT_RADIUS * scale))
    return "+".join(terms)


def distinct_colors(n):
    """n RGB triples, neighbours far apart in hue (golden-ratio steps), for categorical maps."""
    import colorsys
    colors = []
    for i in range(n):
        h = (0.13 + 0.618033988749895 * i) % 1.0
        s = 0.65 + 0.3 * ((i // 3) % 2)
        v = 0.95 - 0.25 * ((i // 2) % 2)
        colors.append(colorsys.hsv_to_rgb(h, s, v))
    return colors


def color_atoms(display, source, color_by="type", categorical=None, preset="Turbo"):
    """Colors `display` by point array `color_by`: integer-like arrays (CATEGORICAL_ARRAYS, or
    categorical=True) get one distinct color per value, others the `preset` color map."""
    simple = _simple()
    if color_by is None:
        # Solid color. Not ColorBy(display, None): in 5.11 it looks up the display's current
        # association, "NONE" when nothing was colored yet, and raises "invalid association
        # string 'NONE'" (a dump with only x y z columns).
        display.ColorArrayName = ["POINTS", ""]
        return None
    if color_by not in _point_arrays(source):
        raise ValueError("no point array %r to color by (have %s)"
                         % (color_by, ", ".join(_point_arrays(source))))
    simple.ColorBy(display, ("POINTS", color_by))
    lut = simple.GetColorTransferFunction(color_by)
    if categorical is None:
        categorical = color_by in CATEGORICAL_ARRAYS
    if categorical:
        lo, hi = _int_range(source, color_by)
        values = list(range(lo, hi + 1))
        if len(values) > 4096:
            raise ValueError("%r spans %d values: too many categories" % (color_by, len(values)))
        lut.InterpretValuesAsCategories = 1
        lut.Annotations = [x for v in values for x in (str(v), str(v))]
        lut.IndexedColors = [c for rgb in distinct_colors(len(values)) for c in rgb]
    else:
        lut.InterpretValuesAsCategories = 0
        lut.ApplyPreset(preset, True)
        display.RescaleTransferFunctionToDataRange(True, False)
    return lut


#: The XML names of the ParaViz readers, which give every atom its radius themselves: the XYZ
#: reader is AtomXYZReader (so that the reader factory tries it first for *.xyz); its old name
#: ParaVizXYZReader is still defined for state files.
PARAVIZ_READERS = ("ParaVizLAMMPSReader", "AtomXYZReader", "ParaVizXYZReader")


def is_paraviz_reader(source):
    """Whether `source` is a ParaViz reader proxy (it computes the point array ``radius``)."""
    get_name = getattr(source, "GetXMLName", None)
    return callable(get_name) and get_name() in PARAVIZ_READERS


def reader_radius_properties(radii=None, types=None, scale=1.0):
    """The ParaViz reader properties for show_atoms' `radii`, `types` and `scale`:
    {"TypeElements": "1:Al 2:O", "TypeRadii": "1:0.6 O:1.4", "RadiusScale": 2.0}."""
    elements = " ".join("%d:%s" % (int(t), s) for t, s in sorted((types or {}).items()))
    overrides = sorted((radii or {}).items(),
                       key=lambda kv: (str(kv[0]), 0) if isinstance(kv[0], str) else ("", kv[0]))
    pairs = " ".join("%s:%r" % (k if isinstance(k, str) else int(k), float(r))
                     for k, r in overrides)
    return {"TypeElements": elements, "TypeRadii": pairs, "RadiusScale": float(scale)}


def set_reader_radii(reader, radii=None, types=None, scale=1.0):
    """Sets a ParaViz reader's TypeElements, TypeRadii and RadiusScale from show_atoms'
    arguments (see reader_radius_properties)."""
    for name, value in reader_radius_properties(radii, types, scale).items():
        setattr(reader, name, value)


def _radius_calculator(source, radii, types, scale, partition):
    """The Calculator (and ParaViz Partition) that give a non-reader source its radius array."""
    simple = _simple()
    array, table = radius_table(source, radii, types)
    calc = simple.Calculator(Input=source)
    calc.AttributeType = "Point Data"
    calc.ResultArrayName = "radius"
    calc.Function = radius_expression(array, table, scale)
    if not partition:
        return calc
    factory = _factory("ParaVizPartition")
    if factory is None:
        raise RuntimeError("ParaVizPartition is not loaded: call paraviz.LoadParaViz() first "
                           "(or pass partition=False)")
    return factory(Input=calc)


#: Representations show_atoms can draw atoms with.
REPRESENTATIONS = ("ParaViz Spheres", "Point Gaussian")


def show_atoms(source, view=None, color_by="type", radii=None, types=None, scale=1.0,
               categorical=None, partition=True, representation="ParaViz Spheres"):
    """Shows `source` (atoms as points) as spheres in `view` (default: the active view).

    color_by: point array to color by ('type', 'grain', 'vx', ...; None for a solid color).
    radii: overrides, keyed by type value ({1: 0.6}) or element symbol ({'O': 1.4}).
    types: type value -> element symbol ({1: 'Al', 2: 'O'}) for LAMMPS types.
    scale: multiplies every radius. categorical: force/disable one color per value.
    partition: put a ParaViz Partition after the radius Calculator (records the largest
    radius as ghost width; moves nothing when the input is already partitioned). Not used for
    a ParaViz reader, which computes the radii and the ghost width itself.
    representation: "ParaViz Spheres" (default: ray-cast spheres, true depth) or
    "Point Gaussian" (ParaView's flat Sphere splats).

    Returns (display, last pipeline proxy): the reader itself for a ParaViz reader (whose
    TypeElements, TypeRadii and RadiusScale it sets), else the Calculator or the Partition."""
    if representation not in REPRESENTATIONS:
        raise ValueError("representation %r: use one of %s"
                         % (representation, ", ".join(REPRESENTATIONS)))
    simple = _simple()
    view = view or simple.GetActiveViewOrCreate("RenderView")
    if is_paraviz_reader(source):
        set_reader_radii(source, radii, types, scale)
        source.UpdatePipeline()
        last = source
    else:
        last = _radius_calculator(source, radii, types, scale, partition)
    display = simple.Show(last, view)
    display.SetRepresentationType(representation)
    if representation == "Point Gaussian":
        display.ShaderPreset = "Sphere"
        display.GaussianRadius = 1.0
        display.ScaleByArray = 1
        display.SetScaleArray = ["POINTS", "radius"]
        display.UseScaleFunction = 0
    else:
        display.SphereRadiusArray = "radius"
    color_atoms(display, last, color_by, categorical)
    return display, last


def count_atoms(source):
    """(owned, ghosts) of source's output over all ranks: the ParaViz readers and the partition
    filter also deliver ghost copies of the neighbours' atoms (vtkGhostType != 0), which
    ParaView's data information counts too; owned counts every atom once. Fetches the output to
    the client: for tests, demos and moderate sizes."""
    from paraview import servermanager
    data = servermanager.Fetch(source)
    n = data.GetNumberOfPoints()
    flags = data.GetPointData().GetArray("vtkGhostType")
    ghosts = 0 if flags is None else len([i for i in range(n) if flags.GetValue(i) != 0])
    return n - ghosts, ghosts


def open_atoms(path):
    """Opens a LAMMPS dump (*.lammpstrj, *.dump, *.lammps) or XYZ (*.xyz, *.extxyz) file with
    the ParaViz readers (already partitioned, one box per rank). paraview.simple's
    ParaVizXYZReader() (named after the label) makes the AtomXYZReader proxy."""
    lower = path.lower()
    if lower.endswith((".xyz", ".extxyz")):
        factory = _factory("ParaVizXYZReader")
    else:
        factory = _factory("ParaVizLAMMPSReader")
    if factory is None:
        raise RuntimeError("the ParaViz readers are not loaded: call paraviz.LoadParaViz() first")
    return factory(FileName=path)
