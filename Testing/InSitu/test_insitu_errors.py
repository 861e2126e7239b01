#!/usr/bin/env python3
"""Bad input to paraviz-lammps at N ranks: each case must end (no hang: 120 s each) with a
non-zero status and its message on every rank.

usage: test_insitu_errors.py --np N --mpi "MPIEXEC FLAGS" --driver paraviz-lammps
                             --plugin-dir DIR --work DIR

Cases: -every 0; a missing input file; a missing Catalyst script; a LAMMPS error in the input
(an unknown pair style); a Catalyst script that does not parse; one that raises at step 50;
no DISPLAY. No case may leave the driver's rest-of-input file in TMPDIR. Prints "insitu errors: PASSED" or "insitu errors: FAILED".
"""
import os
import subprocess
import sys

from insitu_testing import INPUT, SCRIPT as GOOD_SCRIPT, fresh, parser


def main():
    a = parser().parse_args()
    fresh(a.work)
    w = lambda name: os.path.join(a.work, name)  # noqa: E731
    with open(w("bad_pair.in"), "w") as f:
        f.write(open(INPUT).read().replace("pair_style lj/cut 2.5", "pair_style nosuchstyle 2.5"))
    with open(w("syntax.py"), "w") as f:
        f.write("def catalyst_execute(info) oops\n")
    with open(w("raises.py"), "w") as f:
        f.write("from paraview.simple import *\n"
                "atoms = TrivialProducer(registrationName='atoms')\n"
                "def catalyst_execute(info):\n"
                "    if info.timestep >= 50:\n"
                "        raise RuntimeError('broken at step %d' % info.timestep)\n")
    tmp = w("tmp")  # the driver's rest-of-input files: none may be left behind
    os.makedirs(tmp)
    env = dict(os.environ, PARAVIZ_IMAGES="images", LP_NUM_THREADS="1",
               PYTHONPATH=a.plugin_dir, TMPDIR=tmp)
    no_display = dict(env)
    no_display.pop("DISPLAY", None)
    # (name, arguments, environment, expected status or None for any non-zero, text on every
    # rank, text once)
    cases = [
        ("every 0", ["-in", INPUT, "-catalyst", GOOD_SCRIPT, "-every", "0"], env, 2,
         "error: -every needs an integer >= 1", None),
        ("missing input", ["-in", w("nothere.in"), "-catalyst", GOOD_SCRIPT], env, 2,
         "error: cannot read the LAMMPS input file", None),
        ("missing script", ["-in", INPUT, "-catalyst", w("nothere.py")], env, 2,
         "error: cannot read the Catalyst script", None),
        ("LAMMPS error", ["-in", w("bad_pair.in"), "-catalyst", GOOD_SCRIPT, "-log", "none"],
         env, None, "error: LAMMPS ended the run", "ERROR: Unrecognized pair style"),
        ("script syntax", ["-in", INPUT, "-catalyst", w("syntax.py"), "-log", "none",
                           "-screen", "none"], env, 3,
         "error: the Catalyst script failed at step 0", "SyntaxError"),
        ("script raises", ["-in", INPUT, "-catalyst", w("raises.py"), "-every", "50", "-log",
                           "none", "-screen", "none"], env, 3,
         "error: the Catalyst script failed at step 50", "broken at step 50"),
        ("no DISPLAY", ["-in", INPUT, "-catalyst", GOOD_SCRIPT], no_display, 2,
         "error: DISPLAY is not set", None),
    ]
    failures = 0
    for name, args, case_env, status, every_rank, once in cases:
        cmd = a.mpi.split() + ["-np", str(a.np), "-x", "PYTHONPATH", "-x", "LP_NUM_THREADS",
                               "-x", "TMPDIR", a.driver] + args
        try:
            r = subprocess.run(cmd, cwd=a.work, env=case_env, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, timeout=120)
            out, rc = r.stdout.decode(errors="replace"), r.returncode
        except subprocess.TimeoutExpired:
            out, rc = "", None
        ranks = sum(1 for k in range(a.np)
                    if ("paraviz-lammps: rank %d: %s" % (k, every_rank)) in out)
        left = os.listdir(tmp)
        ok = rc is not None and rc != 0 and (status is None or rc == status) and \
            ranks == a.np and (once is None or once in out) and not left
        print("insitu errors: %-15s exit %s, message on %d of %d ranks%s%s: %s"
              % (name, "hung (killed after 120 s)" if rc is None else rc, ranks, a.np,
                 "" if once is None else ", %r %s" % (once, "shown" if once in out else
                                                     "missing"),
                 ", left in TMPDIR: %s" % " ".join(left) if left else "",
                 "ok" if ok else "WRONG"))
        if not ok:
            failures += 1
            print(out[-3000:])
    print("insitu errors: %s" % ("FAILED" if failures else "PASSED"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
