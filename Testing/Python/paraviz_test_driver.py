#!/usr/bin/env python3
"""Runs one ParaViz plugin test under its own Xvfb and checks its output.

usage: paraviz_test_driver.py [--expect-count TEXT N]... [--expect TEXT]... [--timeout S]
                              -- command args...

The command's output is echoed. The test passes when the command exits with 0, every --expect
TEXT occurs in the output and every --expect-count TEXT occurs exactly N times.
"""
import argparse
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import xvfb_run  # noqa: E402


def main():
    argv = sys.argv[1:]
    if "--" not in argv:
        print(__doc__)
        return 2
    split = argv.index("--")
    p = argparse.ArgumentParser()
    p.add_argument("--expect", action="append", default=[])
    p.add_argument("--expect-count", nargs=2, action="append", default=[])
    p.add_argument("--timeout", type=float, default=600)
    opts = p.parse_args(argv[:split])
    command = argv[split + 1:]
    log = os.path.join(os.environ.get("TMPDIR", "/tmp"), "paraviz_test_%d.log" % os.getpid())
    wrapper = [sys.executable, os.path.abspath(xvfb_run.__file__), "--"] + command
    with open(log, "w") as out:
        try:
            rc = subprocess.call(wrapper, stdout=out, stderr=subprocess.STDOUT,
                                 timeout=opts.timeout)
        except subprocess.TimeoutExpired:
            rc = 124
    with open(log, errors="replace") as f:
        text = f.read()
    os.remove(log)
    sys.stdout.write(text)
    ok = rc == 0
    if rc != 0:
        print("driver: command exited with %d" % rc)
    for t in opts.expect:
        if t not in text:
            print("driver: expected output %r not found" % t)
            ok = False
    for t, n in opts.expect_count:
        c = text.count(t)
        if c != int(n):
            print("driver: %r occurs %d times, expected %s" % (t, c, n))
            ok = False
    print("driver: %s" % ("PASSED" if ok else "FAILED"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
