# ParaViz in situ: the Catalyst (V2) script for paraviz-lammps. Every output step it renders the
# running simulation's atoms in a ParaViz Render View (ParaViz Spheres by the radius array,
# coloured by LAMMPS type) once at the image size and writes images/atoms_STEP.png, plus a line
# of frame statistics to images/frames.csv. Set it up with environment variables (docs/insitu.md):
#   PARAVIZ_IMAGES=images  PARAVIZ_IMAGE_SIZE=1024x768  PARAVIZ_CAMERA=azimuth,elevation,zoom
#   PARAVIZ_COLOR_BY=type  PARAVIZ_COMPOSITOR=ParaViz  PARAVIZ_PNG_COMPRESSION=1
# Copy it to change the pipeline: anything paraview.simple offers works on `atoms`.
from paraview.simple import *
from paraview import catalyst
import os
import paraviz.insitu as insitu

options = catalyst.Options()
# Catalyst Live: with PARAVIZ_LIVE=host:port the GUI (Catalyst > Connect, that port) shows the
# running simulation; load the ParaViz plugin in the GUI first.
if os.environ.get("PARAVIZ_LIVE"):
    options.EnableCatalystLive = 1
    options.CatalystLiveURL = os.environ["PARAVIZ_LIVE"]

# The channel paraviz-lammps fills (its data arrives at the first catalyst_execute).
atoms = TrivialProducer(registrationName="atoms")
frames = insitu.Frames(atoms)


def catalyst_execute(info):
    frames.output(info.timestep)
