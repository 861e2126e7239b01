#!/usr/bin/env python3
"""Runs a command with its own Xvfb server (ParaView 5.11 on Debian renders through GLX only).

usage: xvfb_run.py [--] command args...

Starts `Xvfb :N -noreset -listen tcp -screen 0 1280x1024x24` on a free display number (-noreset:
Xvfb otherwise resets when its last client disconnects and drops connections meanwhile, which
hits commands that start several X clients one after another), waits until it accepts
connections, runs the command with DISPLAY=localhost:N (a TCP display fails less often
than the Unix socket on these machines), stops Xvfb and returns the command's exit status.
"""
import os
import socket
import subprocess
import sys
import time


def free_display():
    start = 100 + (os.getpid() % 400)
    for n in list(range(start, 600)) + list(range(100, start)):
        if os.path.exists("/tmp/.X%d-lock" % n):
            continue
        with socket.socket() as s:
            if s.connect_ex(("127.0.0.1", 6000 + n)) != 0:
                return n
    raise RuntimeError("no free X display number")


def main(argv):
    if argv and argv[0] == "--":
        argv = argv[1:]
    if not argv:
        print(__doc__)
        return 2
    for attempt in range(3):
        n = free_display()
        xvfb = subprocess.Popen(["Xvfb", ":%d" % n, "-noreset", "-listen", "tcp", "-nolisten",
                                 "unix", "-screen", "0", "1280x1024x24"],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        ok = False
        for _ in range(100):
            if xvfb.poll() is not None:
                break
            with socket.socket() as s:
                if s.connect_ex(("127.0.0.1", 6000 + n)) == 0:
                    ok = True
                    break
            time.sleep(0.05)
        if ok:
            break
        xvfb.kill()
        xvfb.wait()
    else:
        print("xvfb_run.py: could not start Xvfb", file=sys.stderr)
        return 3
    env = dict(os.environ)
    env["DISPLAY"] = "localhost:%d" % n
    try:
        rc = subprocess.call(argv, env=env)
    finally:
        xvfb.terminate()
        try:
            xvfb.wait(timeout=10)
        except subprocess.TimeoutExpired:
            xvfb.kill()
    return rc


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
