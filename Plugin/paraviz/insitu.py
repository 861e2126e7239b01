"""ParaViz in situ: what a Catalyst script run by ``paraviz-lammps`` needs to show the atoms.

The driver (InSitu/paraviz-lammps.cxx) hands Catalyst, on channel ``atoms``, each rank's own
LAMMPS atoms (point arrays id, type, radius, velocity; ghost copies of neighbouring atoms marked
in vtkGhostType) with the simulation's decomposition as ParaViz metadata, and the field data
``LAMMPSBox`` (xlo xhi ylo yhi zlo zhi), ``LAMMPSStep`` and ``LAMMPSNumberOfTypes``. The shipped
script InSitu/scripts/paraviz_atoms.py is these helpers in a few lines::

    from paraview.simple import *
    import paraviz.insitu as insitu
    atoms = TrivialProducer(registrationName="atoms")
    state = insitu.Frames(atoms)           # settings from the environment (see settings())
    def catalyst_execute(info):
        state.output(info.timestep)        # render once, write the PNG, log the statistics

The serial reference render of the tests (Testing/InSitu/render_reference.py) calls the same
``setup``/``render`` on atoms read from a LAMMPS dump, so the two images differ only by what the
compositing does.
"""

import os
import time

#: Environment variables the helpers read, with their defaults and meaning.
SETTINGS = {
    "PARAVIZ_IMAGES": ("images", "folder for the PNGs (made if missing; '' writes none)"),
    "PARAVIZ_IMAGE_SIZE": ("1024x768", "image size WxH in pixels"),
    "PARAVIZ_CAMERA": ("30,20,1", "azimuth,elevation (degrees) and zoom of the camera around "
                                  "the simulation box, looking at its centre, z up"),
    "PARAVIZ_COLOR_BY": ("type", "point array to colour by (type: one colour per LAMMPS type)"),
    "PARAVIZ_COMPOSITOR": ("ParaViz", "the ParaViz view's Compositor: ParaViz, ZBuffer, IceT"),
    "PARAVIZ_PNG_COMPRESSION": ("1", "zlib level of the PNGs, 0-9 (LAMMPS dump image uses 9)"),
    "PARAVIZ_FXAA": ("0", "1: ParaView's FXAA anti-aliasing (about 0.04 s a 1024x768 frame with "
                          "Mesa's llvmpipe; LAMMPS dump image has none)"),
    "PARAVIZ_STATS": ("", "CSV file of per-frame statistics (default IMAGES/frames.csv)"),
    "PARAVIZ_INSITU_IDS": ("", "folder: every rank writes its owned atom ids per step (tests)"),
}


def settings(env=None):
    """The settings, from `env` (default os.environ) with the SETTINGS defaults."""
    env = os.environ if env is None else env
    s = {key: env.get(key, default) for key, (default, _) in SETTINGS.items()}
    try:
        w, h = (int(v) for v in s["PARAVIZ_IMAGE_SIZE"].lower().split("x"))
        az, el, zoom = (float(v) for v in s["PARAVIZ_CAMERA"].split(","))
        level = int(s["PARAVIZ_PNG_COMPRESSION"])
    except ValueError as e:
        raise ValueError("ParaViz in situ: bad PARAVIZ_IMAGE_SIZE (%r), PARAVIZ_CAMERA (%r) or "
                         "PARAVIZ_PNG_COMPRESSION (%r): %s"
                         % (s["PARAVIZ_IMAGE_SIZE"], s["PARAVIZ_CAMERA"],
                            s["PARAVIZ_PNG_COMPRESSION"], e))
    if w < 1 or h < 1 or zoom <= 0 or not 0 <= level <= 9:
        raise ValueError("ParaViz in situ: image size, zoom or PNG compression out of range")
    return {"images": s["PARAVIZ_IMAGES"], "size": [w, h], "camera": (az, el, zoom),
            "color_by": s["PARAVIZ_COLOR_BY"] or None, "compositor": s["PARAVIZ_COMPOSITOR"],
            "compression": level, "stats": s["PARAVIZ_STATS"], "ids": s["PARAVIZ_INSITU_IDS"],
            "fxaa": s["PARAVIZ_FXAA"] == "1"}


def rank():
    """This process's rank (0 in a serial run)."""
    from paraview import servermanager
    return servermanager.vtkProcessModule.GetProcessModule().GetPartitionId()


def field_value(source, name, count=1):
    """Field data `name` of `source`'s local output (the same on every rank), as a list."""
    data = source.GetClientSideObject().GetOutputDataObject(0)
    array = data.GetFieldData().GetArray(name) if data is not None else None
    if array is None:
        return None
    return [array.GetValue(i) for i in range(min(count, array.GetNumberOfValues()))]


def setup(source, size, compositor="ParaViz", color_by="type", ntypes=1, fxaa=False):
    """A ParaViz Render View of `size` showing `source` as ParaViz Spheres of point array
    ``radius``, FXAA only with `fxaa`; `color_by` ``type`` gives each of the types 1..ntypes its own colour (the same
    colours whatever types a step holds), another array the Turbo map, None white.
    Returns (view, display)."""
    from paraview import simple
    import paraviz
    from paraviz import md
    # paraview.simple.Render resets the camera at a process's first render, to the bounds of
    # what each process shows (ghost copies included in situ): the camera is place_camera's.
    simple._DisableFirstRenderCameraReset()
    view = paraviz.CreateParaVizRenderView(Compositor=compositor)
    view.ViewSize = list(size)
    view.OrientationAxesVisibility = 0
    view.Background = [0.1, 0.1, 0.15]
    view.UseFXAA = 1 if fxaa else 0
    display = simple.Show(source, view)
    display.SetRepresentationType("ParaViz Spheres")
    display.SphereRadiusArray = "radius"
    if color_by is None:
        display.ColorArrayName = ["POINTS", ""]
    elif color_by == "type":
        # One colour per type as a discretized map (a table lookup per atom): a categorical map
        # (annotations) finds each atom's colour through vtkVariant comparisons, which took a
        # third of an output step's colour mapping at 250,000 atoms a rank.
        simple.ColorBy(display, ("POINTS", "type"))
        lut = simple.GetColorTransferFunction("type")
        n = max(1, int(ntypes))
        lut.InterpretValuesAsCategories = 0
        lut.RGBPoints = [x for t, rgb in enumerate(md.distinct_colors(n), 1)
                         for edge in (t - 0.5, t + 0.5 - 1e-6) for x in (edge,) + tuple(rgb)]
        lut.Discretize = 1
        lut.NumberOfTableValues = n
        lut.AutomaticRescaleRangeMode = "Never"
        lut.RescaleTransferFunction(0.5, n + 0.5 - 1e-6)
    else:
        md.color_atoms(display, source, color_by)
    return view, display


def place_camera(view, box, azimuth=30.0, elevation=20.0, zoom=1.0):
    """Looks at the centre of `box` (xlo xhi ylo yhi zlo zhi) from the -y side, z up, turned by
    `azimuth` and `elevation` (degrees), the whole box in view, then zoomed by `zoom`."""
    camera = view.GetActiveCamera()
    centre = [0.5 * (box[2 * a] + box[2 * a + 1]) for a in range(3)]
    camera.SetFocalPoint(centre)
    camera.SetPosition(centre[0], centre[1] - 1.0, centre[2])
    camera.SetViewUp(0, 0, 1)
    view.ResetCamera(box, False)
    camera.Azimuth(azimuth)
    camera.Elevation(elevation)
    camera.OrthogonalizeViewUp()
    view.ResetCamera(box, False)
    camera.Zoom(zoom)


def render_png(view, path, compression=1):
    """Renders `view` once at its own size and writes the composited image to `path` (PNG,
    zlib level `compression`) from rank 0. Collective: every rank calls it."""
    from paraview import simple
    simple.Render(view)
    return write_last_image(view, path, compression)


def write_last_image(view, path, compression=1):
    """Writes the image of the last render (the root's window, the composited image) to
    `path` on rank 0 without rendering again; other ranks do nothing. Returns the seconds."""
    from paraview.vtk.vtkRenderingCore import vtkWindowToImageFilter
    from paraview.vtk.vtkIOImage import vtkPNGWriter
    start = time.time()
    if rank() != 0:
        return 0.0
    grab = vtkWindowToImageFilter()
    grab.SetInput(view.GetRenderWindow())
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.ShouldRerenderOff()
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetCompressionLevel(compression)
    writer.SetFileName(path)
    writer.SetInputData(grab.GetOutput())
    writer.Write()
    return time.time() - start


def write_owned_ids(source, folder, step):
    """Every rank writes the ids of its owned atoms (ghost copies left out) to
    FOLDER/ids-STEP-RANK.txt, one per line: the tests check none is lost or doubled."""
    from paraview.vtk.util.numpy_support import vtk_to_numpy
    import numpy
    data = source.GetClientSideObject().GetOutputDataObject(0)
    ids = vtk_to_numpy(data.GetPointData().GetArray("id"))
    ghosts = data.GetPointData().GetArray("vtkGhostType")
    if ghosts is not None:
        ids = ids[vtk_to_numpy(ghosts) == 0]
    os.makedirs(folder, exist_ok=True)
    numpy.savetxt(os.path.join(folder, "ids-%d-%d.txt" % (step, rank())), ids, fmt="%d")


class Frames(object):
    """The output of every Catalyst call: on the first call the view (settings()), the camera
    from LAMMPSBox; then per call one render at the image size, IMAGES/atoms_STEP.png from
    rank 0 and a line of frame statistics (IMAGES/frames.csv: output_s the whole call on rank 0,
    update_s the representations taking the new atoms, png_s the capture and PNG, then the
    view's statistics of the frame, paraviz.STATISTICS_KEYS)."""

    def __init__(self, source, env=None):
        self.source = source
        self.settings = settings(env)
        self.view = None
        self.stats_file = None
        self.shown = None

    def _start(self):
        s = self.settings
        ntypes = field_value(self.source, "LAMMPSNumberOfTypes") or [1]
        # The view shows a second producer that takes each step's atoms at the VTK level: when
        # Catalyst marks its channel's producer modified, the server manager updates the domains
        # of every property that depends on it, which gathers the data information (bounds and
        # the range of every array): 0.18 s an output at 256,000 atoms a rank, for nothing the
        # view needs. paraviz-lammps's channel stays the pipeline's source for anything else.
        from paraview import simple
        self.shown = simple.TrivialProducer(registrationName="atoms (ParaViz view)")
        self.shown.GetClientSideObject().SetOutput(self._atoms())
        self.view, self.display = setup(self.shown, s["size"], s["compositor"], s["color_by"],
                                        int(ntypes[0]), s["fxaa"])
        box = field_value(self.source, "LAMMPSBox", 6)
        if box is None:
            raise RuntimeError("ParaViz in situ: channel 'atoms' has no LAMMPSBox field data "
                               "(run this script with paraviz-lammps)")
        place_camera(self.view, box, *s["camera"])
        if s["images"]:
            os.makedirs(s["images"], exist_ok=True)

    def _atoms(self):
        return self.source.GetClientSideObject().GetOutputDataObject(0)

    def _update(self):
        """The view's representation takes this step's atoms (VTK level; see _start)."""
        self.shown.GetClientSideObject().SetOutput(self._atoms())
        representation = self.display.GetClientSideObject()
        representation.MarkModified()
        representation.Update()
        self.view.GetClientSideObject().Update()

    def _log(self, step, write_s, frame_s, update_s):
        import paraviz
        if rank() != 0:
            return
        path = self.settings["stats"] or (os.path.join(self.settings["images"], "frames.csv")
                                          if self.settings["images"] else "")
        if not path:
            return
        stats = paraviz.GetFrameStatistics(self.view)
        keys = ("compositor", "partition", "layout", "ranks", "render_s", "render_mean_s",
                "composite_s", "bytes_sent", "messages", "ghost_atoms", "atoms", "atoms_max",
                "sync_s", "capture_s", "paste_s", "display_s", "view_render_s", "culled",
                "rendered")
        new = self.stats_file is None
        if new:
            self.stats_file = open(path, "w")
            self.stats_file.write("step,output_s,update_s,png_s," + ",".join(keys) + "\n")
        self.stats_file.write("%d,%.6f,%.6f,%.6f,%s\n"
                              % (step, frame_s, update_s, write_s,
                                 ",".join(str(stats.get(k, "")) for k in keys)))
        self.stats_file.flush()

    def output(self, step):
        """Renders and writes step `step` (collective)."""
        first = self.view is None
        if first:
            self._start()
        s = self.settings
        if s["ids"]:
            write_owned_ids(self.source, s["ids"], step)
        start = time.time()
        if not first:
            self._update()
        update_s = time.time() - start
        self.view.StillRender()
        write_s = 0.0
        if s["images"]:
            write_s = write_last_image(self.view, os.path.join(s["images"], "atoms_%06d.png"
                                                               % step), s["compression"])
        self._log(step, write_s, time.time() - start, update_s)
