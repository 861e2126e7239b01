"""Shared helpers of the ParaViz plugin tests (pvbatch / pvpython / paraview --script).

Test data: a Px x Py x Pz grid of boxes over [0,1]^3 (the core's FactorGrid(N)); box b holds
ATOMS_PER_BOX atoms drawn with seed 1000+b, kept RADIUS away from the box faces so that every
sphere lies inside its box: the visibility order of the boxes is then exact, and a ParaViz image
must equal a serial render up to rasterization noise. Each rank generates only its own box
(a Programmable Source reading UPDATE_PIECE_NUMBER), so nothing is distributed by ParaView.
"""
import os
import sys

ATOMS_PER_BOX = 80
RADIUS = 0.03

# The end of the Programmable Source scripts below: one vertex cell per point of `pts`, the
# points and the point arrays in `arrays` into the output.
POLYDATA_OUTPUT = r'''
verts = vtkCellArray()
for n in range(pts.GetNumberOfPoints()):
    verts.InsertNextCell(1)
    verts.InsertCellPoint(n)
out = self.GetOutput()
out.SetPoints(pts)
out.SetVerts(verts)
for array in arrays:
    out.GetPointData().AddArray(array)
'''

# Sent to the Programmable Source (runs on every rank). MODE is substituted.
SOURCE_SCRIPT = r'''
import numpy as np
from vtkmodules.vtkCommonCore import vtkPoints, vtkIntArray, vtkFloatArray
from vtkmodules.vtkCommonDataModel import vtkCellArray
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as sddp
MODE = "%(mode)s"
ATOMS = %(atoms)d
R = %(radius)r
NBOXES = %(nboxes)d
info = self.GetOutputInformation(0)
piece = info.Get(sddp.UPDATE_PIECE_NUMBER()) if info.Has(sddp.UPDATE_PIECE_NUMBER()) else 0
npieces = info.Get(sddp.UPDATE_NUMBER_OF_PIECES()) if info.Has(sddp.UPDATE_NUMBER_OF_PIECES()) else 1
dims = %(dims)r
def box_atoms(b):
    i, j, k = b %% dims[0], (b // dims[0]) %% dims[1], b // (dims[0] * dims[1])
    lo = np.array([i / dims[0], j / dims[1], k / dims[2]]) + R
    hi = np.array([(i + 1) / dims[0], (j + 1) / dims[1], (k + 1) / dims[2]]) - R
    rng = np.random.default_rng(1000 + b)
    return lo + (hi - lo) * rng.random((ATOMS, 3))
allpts = [box_atoms(b) for b in range(NBOXES)]
if MODE == "partitioned":
    mine = [(piece, allpts[piece])] if piece < NBOXES else []
elif MODE == "all_on_root":
    mine = list(enumerate(allpts)) if piece == 0 else []
elif MODE == "scattered":
    mine = [(b, p[(np.arange(len(p)) %% npieces) == piece]) for b, p in enumerate(allpts)]
else:
    raise RuntimeError("bad MODE " + MODE)
pts = vtkPoints()
ids = vtkIntArray(); ids.SetName("box")
owner = vtkIntArray(); owner.SetName("rank")
radius = vtkFloatArray(); radius.SetName("radius")
for b, p in mine:
    for n, x in enumerate(p):
        pts.InsertNextPoint(float(x[0]), float(x[1]), float(x[2]))
        ids.InsertNextValue(b)
        owner.InsertNextValue(piece)
        radius.InsertNextValue(R * (0.5 + 0.5 * ((7 * n + b) %% 5) / 4.0))
arrays = (ids, owner, radius)
''' + POLYDATA_OUTPUT


def pvbatch_bench_args(atoms, frames, size):
    """The command line of the pvbatch benchmarks (scripts/bench_*.py): --out DIR, --atoms,
    --frames, --size WxH with these defaults. Loads the plugin, makes DIR. Returns the arguments,
    the number of ranks, the width and the height."""
    import argparse
    from paraview import servermanager
    import paraviz
    p = argparse.ArgumentParser()
    p.add_argument("--out", required=True)
    p.add_argument("--atoms", type=int, default=atoms)
    p.add_argument("--frames", type=int, default=frames)
    p.add_argument("--size", default=size)
    a = p.parse_args()
    paraviz.LoadParaViz()
    ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
    width, height = (int(v) for v in a.size.split("x"))
    os.makedirs(a.out, exist_ok=True)
    return a, ranks, width, height


def setup_paths():
    """Makes `import paraviz` work from the build tree (PARAVIZ_PLUGIN_DIR)."""
    d = os.environ.get("PARAVIZ_PLUGIN_DIR")
    if d and d not in sys.path:
        sys.path.insert(0, d)


def make_source(mode, nboxes):
    from paraview import simple
    src = simple.ProgrammableSource(OutputDataSetType="vtkPolyData")
    import paraviz
    src.Script = SOURCE_SCRIPT % {"mode": mode, "atoms": ATOMS_PER_BOX, "radius": RADIUS,
                                  "nboxes": nboxes, "dims": paraviz.FactorGrid(nboxes)}
    return src


SERIAL_ATOMS_SCRIPT = r'''
import numpy as np
from vtkmodules.vtkCommonCore import vtkPoints, vtkIntArray, VTK_DOUBLE
from vtkmodules.vtkCommonDataModel import vtkCellArray
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as sddp
info = self.GetOutputInformation(0)
piece = info.Get(sddp.UPDATE_PIECE_NUMBER()) if info.Has(sddp.UPDATE_PIECE_NUMBER()) else 0
a = np.load(%(path)r)
a = (a if %(step)r is None else a[%(step)r]) if piece == 0 else np.zeros((0, 4))
pts = vtkPoints()
pts.SetDataType(VTK_DOUBLE)
t = vtkIntArray(); t.SetName("type")
for row in a:
    pts.InsertNextPoint(float(row[0]), float(row[1]), float(row[2]))
    t.InsertNextValue(int(row[3]))
arrays = (t,)
''' + POLYDATA_OUTPUT


def serial_atoms_source(npy_path, step=None):
    """The serial reference: a Programmable Source that puts every atom of `npy_path` (rows x, y,
    z, type; with `step`, the step-th of a stack of such tables) on piece 0 (double points, an
    int `type` array, one vertex per atom) and nothing on the other pieces."""
    from paraview import simple
    src = simple.ProgrammableSource(OutputDataSetType="vtkPolyData")
    src.Script = SERIAL_ATOMS_SCRIPT % {"path": npy_path, "step": step}
    return src


def show_spheres(src, view, representation="Point Gaussian", nboxes=8):
    from paraview import simple
    rep = simple.Show(src, view)
    rep.SetRepresentationType(representation.replace(" radius array", ""))
    if representation == "Point Gaussian":
        rep.ShaderPreset = "Sphere"
        rep.GaussianRadius = RADIUS
    elif representation == "Point Gaussian radius array":
        # One radius per point (array "radius", between RADIUS/2 and RADIUS).
        rep.SetRepresentationType("Point Gaussian")
        rep.ShaderPreset = "Sphere"
        rep.GaussianRadius = 1.0
        rep.ScaleByArray = 1
        rep.SetScaleArray = ["POINTS", "radius"]
        rep.UseScaleFunction = 0
    else:  # 3D Glyphs of spheres
        rep.GlyphType = "Sphere"
        rep.GlyphType.Radius = RADIUS
        rep.GlyphType.ThetaResolution = 12
        rep.GlyphType.PhiResolution = 12
        rep.ScaleFactor = 1.0
        rep.SetScaleArray = [None, ""]
        for name, value in (("ScaleByArray", 0), ("Orient", 0), ("OrientationMode", "No orientation array")):
            try:
                setattr(rep, name, value)
            except (AttributeError, ValueError):
                pass
    simple.ColorBy(rep, ("POINTS", "box"))
    lut = simple.GetColorTransferFunction("box")
    lut.ApplyPreset("Jet", True)
    lut.RescaleTransferFunction(0.0, float(max(nboxes - 1, 1)))
    lut.AutomaticRescaleRangeMode = "Never"
    rep.SetScalarBarVisibility(view, False)
    return rep


def style_view(view, size=(240, 200)):
    view.ViewSize = list(size)
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.15, 0.15, 0.2]


# Cameras: (name, position, focal point, view up, parallel projection).
CAMERAS = [
    ("outside", (2.2, 1.7, 2.6), (0.5, 0.5, 0.5), (0, 1, 0), 0),
    ("inside", (0.3, 0.45, 0.4), (0.9, 0.6, 0.7), (0, 0, 1), 0),
    ("cutplane", (0.5, 0.5, 2.5), (0.5, 0.5, 0.5), (0, 1, 0), 0),
    ("parallel", (-1.5, 2.0, 1.2), (0.5, 0.5, 0.5), (0, 0, 1), 1),
]


def set_camera(view, cam, angle=40, parallel_scale=0.9):
    """Puts camera `cam` (name, position, focal point, view up, parallel: as in CAMERAS) on the
    view, with this view angle (perspective) or parallel scale (parallel projection)."""
    _, pos, fp, up, parallel = cam
    view.CameraPosition = list(pos)
    view.CameraFocalPoint = list(fp)
    view.CameraViewUp = list(up)
    view.CameraViewAngle = angle
    view.CameraParallelProjection = parallel
    view.CameraParallelScale = parallel_scale


def capture_pair(view, ref_view, cam):
    """Both views under camera `cam` (set_camera), captured: (image, reference image, the
    fraction of differing pixels and the image's foreground pixels, as compare() gives them)."""
    for v in (ref_view, view):
        set_camera(v, cam)
    ref = capture(ref_view)
    img = capture(view)
    frac, fg = compare(img, ref)
    return img, ref, frac, fg


def color_by_type(rep, view):
    """Colours `rep` by its point array `type` (1 to 3) with the Jet preset over 0-3, fixed (no
    automatic rescale), no scalar bar: the same colours in every view of a comparison."""
    from paraview import simple
    simple.ColorBy(rep, ("POINTS", "type"))
    lut = simple.GetColorTransferFunction("type")
    lut.ApplyPreset("Jet", True)
    lut.RescaleTransferFunction(0.0, 3.0)
    lut.AutomaticRescaleRangeMode = "Never"
    rep.SetScalarBarVisibility(view, False)
    return rep


def test_setup():
    """The start of a pvbatch plugin test: --out DIR (optional, for the images), the plugin
    loaded, the number of ranks printed. Returns the arguments and the number of ranks."""
    import argparse
    from paraview import servermanager
    import paraviz
    parser = argparse.ArgumentParser()
    parser.add_argument("--out", default=None, help="directory for the images")
    args = parser.parse_args()
    paraviz.LoadParaViz()
    ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
    print("ranks:", ranks)
    return args, ranks


def report(failures, passed):
    """The end of a test: prints the failures and exits 1, or prints `passed`."""
    if failures:
        print("FAILED:\n  " + "\n  ".join(failures))
        sys.exit(1)
    print(passed)


def dump_fixture(prefix, write_dump):
    """A temporary directory (named after `prefix`) holding a LAMMPS dump and its atoms as a
    numpy table, written by write_dump(dump_path, npy_path), which returns the number of atoms.
    Returns the directory, the two paths and that number."""
    import tempfile
    tmp = tempfile.mkdtemp(prefix=prefix)
    dump = os.path.join(tmp, "atoms.dump")
    npy = os.path.join(tmp, "atoms.npy")
    return tmp, dump, npy, write_dump(dump, npy)


def capture(view, size=None):
    """Renders the view (SaveScreenshot renders) and returns its image as a uint8 numpy array (h, w, 3) on the process
    that drives the view (pvbatch root / the client)."""
    import tempfile
    from paraview import simple
    fd, path = tempfile.mkstemp(suffix=".png", prefix="paraviz_")
    os.close(fd)
    try:
        simple.SaveScreenshot(path, view, ImageResolution=list(size or view.ViewSize),
                              TransparentBackground=0)
        return read_png(path)
    finally:
        os.remove(path)


def read_png(path):
    """The RGB pixels of a PNG file as a uint8 numpy array (h, w, 3)."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    arr = vtk_to_numpy(img.GetPointData().GetScalars())
    return arr.reshape(h, w, -1)[:, :, :3].copy()


def compare(a, b, tol=24):
    """Fraction of pixels whose largest channel difference exceeds tol, and the count of pixels
    that are not background in a (so that empty images cannot pass)."""
    import numpy as np
    if a.shape != b.shape:
        return 1.0, 0
    d = np.abs(a.astype(int) - b.astype(int)).max(axis=2)
    bg = np.array([int(0.15 * 255 + 0.5), int(0.15 * 255 + 0.5), int(0.2 * 255 + 0.5)])
    fg = (np.abs(a.astype(int) - bg).max(axis=2) > 8).sum()
    return float((d > tol).mean()), int(fg)


def save_png(arr, path):
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.util.numpy_support import numpy_to_vtk
    h, w, c = arr.shape
    img = vtkImageData()
    img.SetDimensions(w, h, 1)
    img.GetPointData().SetScalars(numpy_to_vtk(arr.reshape(-1, c), deep=1))
    wr = vtkPNGWriter()
    wr.SetFileName(path)
    wr.SetInputData(img)
    wr.Write()
