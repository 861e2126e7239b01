#!/usr/bin/env python3
"""Generate a nanophase alumina-like MD system: crystalline grains of Al and O.

The system is a periodic box filled with grains (the paper's Fig. 6a: "nanophase ceramic
material consisting of crystalline alumina nano-particles, each distinguished by color"). Each
grain is a randomly rotated rock-salt lattice (Al-O distance 1.9 A) with one third of the cation
sites vacant, which gives the Al2O3 stoichiometry (Al:O = 2:3) at about the density of alumina
(~0.12 atoms/A^3). Grains are the Voronoi cells of jittered grid centres, shrunk by a small gap
so each particle stands apart. A few atoms are removed at random so the count is exact.

Output columns (LAMMPS dump custom): id type grain x y z vx vy vz
  type 1 = Al, type 2 = O; grain = 1..number of grains; units: Angstrom, Angstrom/fs.

Examples:
  # the committed samples (27 grains, ~12k atoms, 3 timesteps; and an extended XYZ frame)
  python3 Data/generate_alumina.py --samples
  # a large system for benchmarks (nothing large is committed)
  python3 Data/generate_alumina.py --atoms 16777216 --grains 512 --out /tmp/alumina-16M.lammpstrj
  # self-check (used by CTest)
  python3 Data/generate_alumina.py --check --out-dir /tmp/gen-check

Needs numpy (Debian: python3-numpy). Deterministic for a given --seed.
"""
import argparse
import math
import os
import sys
import time

try:
    import numpy as np
except ImportError:  # pragma: no cover
    sys.exit("generate_alumina.py needs numpy (apt-get install python3-numpy; "
             "use /usr/bin/python3 if another python3 comes first on PATH)")

AL_O = 1.9          # Al-O nearest-neighbour distance (A)
SITE_DENSITY = 1.0 / AL_O ** 3   # rock-salt sites per A^3
ATOM_DENSITY = SITE_DENSITY * (0.5 + 0.5 * 2.0 / 3.0)  # one third of cations vacant
GAP = 0.9           # A: atoms closer than this to a grain boundary (Voronoi face) are left out
JITTER = 0.2        # grain centre jitter, fraction of the grain spacing


def random_rotations(rng, n):
    """n uniformly random rotation matrices (from random unit quaternions)."""
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1)[:, None]
    w, x, y, z = q.T
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
        np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
        np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1),
    ], 1)


def grains_per_axis(grains):
    g = round(grains ** (1.0 / 3.0))
    if g ** 3 != grains:
        sys.exit("--grains must be a cube (8, 27, 64, 512, ...); got %d" % grains)
    return g


def build(atoms, grains, seed, fill=0.97, log=None):
    """Returns (box length L, positions (n,3), types (n,), grain ids (n,)) with exactly `atoms`."""
    rng = np.random.default_rng(seed)
    g = grains_per_axis(grains)
    # Box so that the expected count is a little above the target; trimmed afterwards. The
    # gap leaves about ((s - 2 GAP) / s)^3 of each grain (spacing s) filled.
    L = (atoms / (ATOM_DENSITY * fill)) ** (1.0 / 3.0)
    for _ in range(3):
        s = L / g
        kept = max(0.2, (s - 2.2 * GAP) / s) ** 3
        L = (atoms / (ATOM_DENSITY * fill * kept)) ** (1.0 / 3.0)
    for attempt in range(4):
        s = L / g
        idx = np.array([(i, j, k) for k in range(g) for j in range(g) for i in range(g)])
        centers = (idx + 0.5 + rng.uniform(-JITTER, JITTER, size=(grains, 3))) * s
        rot = random_rotations(rng, grains)
        # Candidate lattice sites: a sphere that covers any Voronoi cell of the jittered grid.
        reach = s * (0.5 + JITTER) * math.sqrt(3.0) + AL_O
        n = int(math.ceil(reach / AL_O))
        r = np.arange(-n, n + 1)
        ijk = np.stack(np.meshgrid(r, r, r, indexing="ij"), -1).reshape(-1, 3)
        local = ijk * AL_O
        keep = (local ** 2).sum(1) <= reach * reach
        ijk, local = ijk[keep], local[keep]
        cation = (ijk.sum(1) % 2) == 0
        # Neighbouring grains (periodic), to find each site's nearest and second centre.
        offsets = np.array([(a, b, c) for a in (-1, 0, 1) for b in (-1, 0, 1) for c in (-1, 0, 1)])
        pos_parts, type_parts, grain_parts = [], [], []
        for gi in range(grains):
            p = centers[gi] + local @ rot[gi].T
            others = []
            for off in offsets:
                if not off.any():
                    continue
                nb = (idx[gi] + off) % g
                nj = nb[0] + g * (nb[1] + g * nb[2])
                # periodic image of the neighbour centre next to this grain
                c = centers[nj] + ((idx[gi] + off) - nb) * s
                others.append(c)
            others = np.array(others)
            d_own = np.sqrt(((p - centers[gi]) ** 2).sum(1))
            d_other = np.full(len(p), np.inf)
            for c in others:
                d_other = np.minimum(d_other, np.sqrt(((p - c) ** 2).sum(1)))
            # Points on the Voronoi face are equidistant; (d_other - d_own) / 2 ~ distance to it
            # for near-perpendicular faces. Keep sites well inside this grain's cell.
            inside = (d_other - d_own) > 2.0 * GAP
            # Cation vacancies: drop one third of the cation sites at random.
            vacancy = cation & (rng.random(len(p)) < 1.0 / 3.0)
            sel = inside & ~vacancy
            pos_parts.append(np.mod(p[sel], L))
            type_parts.append(np.where(cation[sel], 1, 2).astype(np.int32))
            grain_parts.append(np.full(int(sel.sum()), gi + 1, dtype=np.int32))
        pos = np.concatenate(pos_parts)
        types = np.concatenate(type_parts)
        grain = np.concatenate(grain_parts)
        if len(pos) >= atoms:
            break
        if log:
            log("  %d sites < %d wanted, enlarging the box" % (len(pos), atoms))
        L *= (atoms / len(pos)) ** (1.0 / 3.0) * 1.01
    else:
        sys.exit("could not generate enough atoms")
    # Exact count: remove random atoms (keeping the Al:O ratio close to 2:3).
    if len(pos) > atoms:
        keep = np.sort(rng.choice(len(pos), size=atoms, replace=False))
        pos, types, grain = pos[keep], types[keep], grain[keep]
    return L, pos, types, grain


def write_lammps(path, L, pos, types, grain, steps, seed, dt_steps=1000, append=False):
    """Writes `steps` timesteps; each adds a thermal displacement (0.05 A) and velocities."""
    rng = np.random.default_rng(seed + 1)
    n = len(pos)
    ids = np.arange(1, n + 1)
    with open(path, "a" if append else "w") as f:
        for s in range(steps):
            disp = rng.normal(scale=0.05, size=pos.shape) if s > 0 else np.zeros_like(pos)
            p = np.mod(pos + disp, L)
            v = rng.normal(scale=0.01, size=pos.shape)
            f.write("ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ATOMS\n%d\n" % (s * dt_steps, n))
            f.write("ITEM: BOX BOUNDS pp pp pp\n")
            for _ in range(3):
                f.write("0.0 %.6f\n" % L)
            f.write("ITEM: ATOMS id type grain x y z vx vy vz\n")
            chunk = 1 << 18
            for b in range(0, n, chunk):
                e = min(n, b + chunk)
                table = np.column_stack([ids[b:e], types[b:e], grain[b:e], p[b:e], v[b:e]])
                np.savetxt(f, table, fmt="%d %d %d %.3f %.3f %.3f %.4f %.4f %.4f")


def write_extxyz(path, L, pos, types, grain):
    n = len(pos)
    with open(path, "w") as f:
        f.write("%d\n" % n)
        f.write('Lattice="%.6f 0.0 0.0 0.0 %.6f 0.0 0.0 0.0 %.6f" '
                'Properties=species:S:1:pos:R:3:grain:I:1:id:I:1 Time=0.0 pbc="T T T"\n'
                % (L, L, L))
        species = np.where(types == 1, "Al", "O")
        for b in range(0, n, 1 << 18):
            e = min(n, b + (1 << 18))
            lines = ["%s %.3f %.3f %.3f %d %d" % (species[i], pos[i, 0], pos[i, 1], pos[i, 2],
                                                  grain[i], i + 1) for i in range(b, e)]
            f.write("\n".join(lines) + "\n")


def check(out_dir):
    """Self-check: exact count, stoichiometry, grains, box, and readable headers."""
    os.makedirs(out_dir, exist_ok=True)
    failures = []
    for atoms, grains in ((2000, 8), (5000, 27)):
        L, pos, types, grain = build(atoms, grains, seed=7)
        if len(pos) != atoms:
            failures.append("count %d != %d" % (len(pos), atoms))
        al, o = int((types == 1).sum()), int((types == 2).sum())
        ratio = al / float(o)
        if abs(ratio - 2.0 / 3.0) > 0.05:
            failures.append("Al:O = %d:%d (%.3f), expected about 2:3" % (al, o, ratio))
        if set(np.unique(grain)) != set(range(1, grains + 1)):
            failures.append("not every grain 1..%d has atoms" % grains)
        if pos.min() < 0 or pos.max() >= L:
            failures.append("atoms outside the box [0, %g)" % L)
        path = os.path.join(out_dir, "check_%d.lammpstrj" % atoms)
        write_lammps(path, L, pos, types, grain, steps=2, seed=7)
        with open(path) as f:
            lines = f.read().splitlines()
        expected = 2 * (9 + atoms)
        if len(lines) != expected:
            failures.append("%s has %d lines, expected %d" % (path, len(lines), expected))
        if lines[8] != "ITEM: ATOMS id type grain x y z vx vy vz" or len(lines[9].split()) != 9:
            failures.append("%s: unexpected ATOMS header or line" % path)
        xyz = os.path.join(out_dir, "check_%d.extxyz" % atoms)
        write_extxyz(xyz, L, pos, types, grain)
        with open(xyz) as f:
            head = [next(f) for _ in range(3)]
        if int(head[0]) != atoms or "Properties=species:S:1:pos:R:3" not in head[1] or \
                len(head[2].split()) != 6:
            failures.append("%s: unexpected header" % xyz)
    for f_ in failures:
        print("generator check: FAIL", f_)
    print("generator check: %s" % ("passed" if not failures else "FAILED"))
    return 0 if not failures else 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n", 1)[1])
    ap.add_argument("--atoms", type=int, default=12000, help="exact number of atoms")
    ap.add_argument("--grains", type=int, default=27, help="number of grains (a cube: 8, 27, ...)")
    ap.add_argument("--timesteps", type=int, default=1, help="timesteps in the dump")
    ap.add_argument("--seed", type=int, default=2009)
    ap.add_argument("--out", help="LAMMPS dump to write (.lammpstrj)")
    ap.add_argument("--xyz", help="also write this extended XYZ file (first timestep)")
    ap.add_argument("--samples", action="store_true",
                    help="regenerate the committed samples next to this script")
    ap.add_argument("--check", action="store_true", help="self-check (for CTest)")
    ap.add_argument("--out-dir", default=".", help="where --check writes its files")
    a = ap.parse_args()
    if a.check:
        return check(a.out_dir)
    here = os.path.dirname(os.path.abspath(__file__))
    if a.samples:
        a.atoms, a.grains, a.timesteps = 12000, 27, 3
        a.out = os.path.join(here, "alumina.lammpstrj")
        a.xyz = os.path.join(here, "alumina.extxyz")
    if not a.out and not a.xyz:
        ap.error("give --out (and/or --xyz), or --samples, or --check")
    t0 = time.time()
    log = lambda m: print(m, file=sys.stderr)
    L, pos, types, grain = build(a.atoms, a.grains, a.seed, log=log)
    log("built %d atoms (%d Al, %d O) in %d grains, box %.3f A, %.1f s"
        % (len(pos), (types == 1).sum(), (types == 2).sum(), a.grains, L, time.time() - t0))
    if a.out:
        write_lammps(a.out, L, pos, types, grain, a.timesteps, a.seed)
        log("wrote %s (%d timesteps), %.1f s" % (a.out, a.timesteps, time.time() - t0))
    if a.xyz:
        write_extxyz(a.xyz, L, pos, types, grain)
        log("wrote %s, %.1f s" % (a.xyz, time.time() - t0))
    return 0


if __name__ == "__main__":
    sys.exit(main())
