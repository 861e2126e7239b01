"""Shared by the in situ test scripts (run_insitu.py, test_insitu_errors.py, test_insitu_live.py):
the command line every one of them takes, and a fresh work folder."""
import argparse
import os
import shutil

HERE = os.path.dirname(os.path.abspath(__file__))
#: The shipped Catalyst script and example input.
SCRIPT = os.path.abspath(os.path.join(HERE, "..", "..", "InSitu", "scripts", "paraviz_atoms.py"))
EXAMPLE = os.path.abspath(os.path.join(HERE, "..", "..", "InSitu", "examples", "in.melt"))
#: The test system (Testing/InSitu/in.insitu).
INPUT = os.path.join(HERE, "in.insitu")


def parser():
    """--np N --mpi "MPIEXEC FLAGS" --driver paraviz-lammps --plugin-dir DIR --work DIR."""
    p = argparse.ArgumentParser()
    p.add_argument("--np", type=int, required=True)
    p.add_argument("--mpi", required=True)
    p.add_argument("--driver", required=True)
    p.add_argument("--plugin-dir", required=True)
    p.add_argument("--work", required=True)
    return p


def fresh(folder):
    """Empties `folder` (made if missing)."""
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
