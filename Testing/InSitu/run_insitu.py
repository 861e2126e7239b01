#!/usr/bin/env python3
"""One in situ test: paraviz-lammps on N ranks, then check_insitu.py in pvbatch on one rank.

usage: run_insitu.py --np N --mpi "MPIEXEC FLAGS" --driver paraviz-lammps --pvbatch PVBATCH
                     --work DIR --plugin-dir DIR [--fallback] [--lmp LMP] [--var NAME VALUE]...

Runs Testing/InSitu/in.insitu through paraviz-lammps with the shipped Catalyst script
(InSitu/scripts/paraviz_atoms.py) in a fresh DIR, then checks every output against LAMMPS's own
dump of the same steps (check_insitu.py). Prints "insitu: PASSED" or "insitu: FAILED".
"""
import os
import subprocess
import sys

from insitu_testing import HERE, INPUT, SCRIPT, fresh, parser

RADIUS = "1:0.5,2:0.35"
SIZE = "480x360"
CAMERA = "30,25,1.1"


def main():
    p = parser()
    p.add_argument("--pvbatch", required=True)
    p.add_argument("--var", nargs=2, action="append", default=[])
    p.add_argument("--fallback", action="store_true")
    p.add_argument("--layout", help="the layout statistic every frame must show (e.g. bisection)")
    p.add_argument("--camera", default=CAMERA, help="azimuth,elevation,zoom (PARAVIZ_CAMERA)")
    p.add_argument("--lmp", help="LAMMPS's own lmp: run the same input with it too; its dump "
                                 "must equal paraviz-lammps's byte for byte (the fix adds no "
                                 "force, the driver changes nothing in the simulation)")
    a = p.parse_args()
    fresh(a.work)
    env = dict(os.environ, PARAVIZ_IMAGES="images", PARAVIZ_INSITU_IDS="ids",
               PARAVIZ_IMAGE_SIZE=SIZE, PARAVIZ_CAMERA=a.camera, LP_NUM_THREADS="1",
               PYTHONPATH=os.pathsep.join(filter(None, [a.plugin_dir,
                                                        os.environ.get("PYTHONPATH")])))
    mpi = a.mpi.split() + ["-np", str(a.np), "-x", "LP_NUM_THREADS", "-x", "PYTHONPATH"]
    run = mpi + [a.driver, "-in", INPUT, "-catalyst", SCRIPT, "-every", "50", "-radius", RADIUS, "-log", "none",
                 "-screen", "none"]
    for name, value in a.var:
        run += ["-var", name, value]
    print("run_insitu: " + " ".join(run), flush=True)
    rc = subprocess.call(run, cwd=a.work, env=env)
    if rc != 0:
        print("run_insitu: paraviz-lammps exited with %d" % rc)
        print("insitu: FAILED")
        return 1
    if a.lmp:
        same = a.mpi.split() + ["-np", str(a.np), a.lmp, "-in", INPUT, "-log", "none",
                                "-screen", "none", "-var", "dumpfile", "lmp.atoms"]
        for name, value in a.var:
            same += ["-var", name, value]
        print("run_insitu: " + " ".join(same), flush=True)
        rc = subprocess.call(same, cwd=a.work, env=env)
        with open(os.path.join(a.work, "dump.atoms"), "rb") as x, \
                open(os.path.join(a.work, "lmp.atoms"), "rb") as y:
            identical = rc == 0 and x.read() == y.read()
        print("run_insitu: the trajectory %s LAMMPS's own lmp run of the same input"
              % ("equals" if identical else "DIFFERS from"), flush=True)
        if not identical:
            print("insitu: FAILED")
            return 1
    check = [a.pvbatch, "--disable-xdisplay-test", os.path.join(HERE, "check_insitu.py"),
             "--dump", "dump.atoms", "--images", "images", "--ids", "ids", "--ranks", str(a.np),
             "--ntypes", "2", "--radius", RADIUS, "--size", SIZE, "--camera", a.camera] + \
        (["--fallback"] if a.fallback else []) + (["--layout", a.layout] if a.layout else [])
    rc = subprocess.call(check, cwd=a.work, env=env)
    print("insitu: %s" % ("PASSED" if rc == 0 else "FAILED"))
    return 0 if rc == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
