# Run inside the ParaView GUI (paraview --dr --script=gui_xyz_script.py --exit): loads the
# plugin and runs test_xyz_reader_choice.check_reader_choice() against the client's own reader
# factory (the one File > Open asks). Writes $PARAVIZ_GUI_OUT/result.txt: the lines, one
# "FAIL: ..." per failure, then "status=OK" or "status=ERROR ...".
import os
import sys
import traceback

out = os.environ["PARAVIZ_GUI_OUT"]
lines = []
try:
    sys.path.insert(0, os.environ["PARAVIZ_PLUGIN_DIR"])
    sys.path.insert(0, os.environ["PARAVIZ_TESTING_DIR"])
    import paraviz
    import test_xyz_reader_choice
    paraviz.LoadParaViz()
    found, failures = test_xyz_reader_choice.check_reader_choice()
    lines += found + ["FAIL: " + f for f in failures] + ["status=OK"]
except Exception as e:  # noqa: BLE001 - reported to the runner
    lines += ["status=ERROR %s" % e, traceback.format_exc().replace("\n", " | ")]
with open(os.path.join(out, "result.txt"), "w") as f:
    f.write("\n".join(lines) + "\n")
