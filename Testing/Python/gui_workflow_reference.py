# pvbatch side of test_gui_workflow.py (mpirun -np 3 pvbatch this OUT.png): the same file,
# reader property, view, representation, colouring, camera and image size as the GUI script,
# saved by pvbatch. Prints the frame's statistics line.
import os
import sys

sys.path.insert(0, os.environ["PARAVIZ_TESTING_DIR"])
from paraview import simple  # noqa: E402
import gui_testing as G  # noqa: E402

G.load_plugin(simple, os.path.join(os.environ["PARAVIZ_PLUGIN_DIR"], "ParaViz.so"))
reader = G.open_alumina(simple)
view = simple.CreateView("ParaVizRenderView")
# pvbatch has no window: its view gets the screenshot's size, as the GUI's Save Screenshot
# renders at the size asked for (a smaller view would render the image in tiles).
view.ViewSize = list(G.IMAGE_SIZE)
G.style_and_save(simple, reader, view, sys.argv[1])
print("pvbatch frame_statistics=%s" % " ".join(view.FrameStatistics.split("\n")))
