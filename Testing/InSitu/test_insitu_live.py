"""pvpython: Catalyst Live from the visualization side, headless. The GUI's Catalyst > Connect
made by hand: a LiveInsituLink proxy listening on a port (what servermanager.ConnectToCatalyst
builds, plus its Initialize), then paraviz-lammps on N ranks with PARAVIZ_LIVE=localhost:PORT and
the shipped script. Passes when the running simulation's pipeline (its source "atoms") appears in
the visualization side's in situ proxy manager, and the simulation still ends normally (status 0,
all its images written: Live must not stall it).

usage: pvpython test_insitu_live.py --np N --mpi "MPIEXEC FLAGS" --driver paraviz-lammps
                                    --plugin-dir DIR --work DIR
Prints "insitu live: PASSED" or "insitu live: FAILED". (Extracting the data to this side, as the
GUI does when a live source is shown, is not exercised: it needs the GUI's event loop.)
"""
import os
import socket
import subprocess
import sys
import time

from paraview import servermanager as sm
from paraview import simple  # noqa: F401  (its import connects the builtin session the link needs)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from insitu_testing import EXAMPLE as INPUT, SCRIPT, fresh, parser  # noqa: E402


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def main():
    a = parser().parse_args()
    fresh(a.work)
    port = free_port()
    link = sm.ConnectToCatalyst("localhost", port)
    link.InvokeCommand("Initialize")  # the GUI's connect does this; ConnectToCatalyst does not
    # pvpython runs as an MPI singleton: its Open MPI variables would make the child mpirun
    # take itself for a rank of this job.
    keep = ("OMPI_ALLOW_RUN_AS_ROOT", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM",
            "OMPI_MCA_rmaps_base_oversubscribe")
    env = {k: v for k, v in os.environ.items()
           if k in keep or not k.startswith(("OMPI_", "PMIX_", "ORTE_", "OPAL_"))}
    env.update(PARAVIZ_LIVE="localhost:%d" % port, PARAVIZ_IMAGES="images",
               PARAVIZ_IMAGE_SIZE="320x240", LP_NUM_THREADS="1", PYTHONPATH=a.plugin_dir)
    cmd = a.mpi.split() + ["-np", str(a.np), "-x", "DISPLAY", "-x", "PARAVIZ_LIVE",
                           "-x", "PARAVIZ_IMAGES",
                           "-x", "PARAVIZ_IMAGE_SIZE", "-x", "LP_NUM_THREADS", "-x", "PYTHONPATH",
                           a.driver, "-in", INPUT, "-catalyst", SCRIPT,
                           "-every", "20", "-var", "n", "8", "-var", "steps", "200",
                           "-var", "every", "20", "-log", "none", "-screen", "none"]
    print("insitu live: listening on port %d; %s" % (port, " ".join(cmd)), flush=True)
    sim = subprocess.Popen(cmd, cwd=a.work, env=env)
    nam = sm.vtkProcessModule.GetProcessModule().GetNetworkAccessManager()
    start, seen = time.time(), None
    while sim.poll() is None and time.time() - start < 240:
        nam.ProcessEvents(100)
        pxm = link.GetInsituProxyManager()
        if seen is None and pxm is not None and pxm.GetProxy("sources", "atoms") is not None:
            seen = time.time() - start
            print("insitu live: the simulation's 'atoms' appeared after %.1f s" % seen,
                  flush=True)
    if sim.poll() is None:
        sim.kill()
        print("insitu live: the simulation did not end within 240 s")
    rc = sim.wait()
    images = [f for f in os.listdir(os.path.join(a.work, "images"))
              if f.endswith(".png")] if os.path.isdir(os.path.join(a.work, "images")) else []
    ok = seen is not None and rc == 0 and len(images) == 11
    print("insitu live: simulation exit %d, %d of 11 images, atoms %s"
          % (rc, len(images), "seen" if seen is not None else "NOT seen"))
    print("insitu live: %s" % ("PASSED" if ok else "FAILED"), flush=True)
    # The link reports the simulation's disconnection as a socket error; the test is over.
    os._exit(0 if ok else 1)


if __name__ == "__main__":
    main()
