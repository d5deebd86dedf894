#!/usr/bin/python3
"""make-synthetic-result.py: a result file in the driver's layout holding a
branched, tortuous bi-wing fracture (a stand-in for a conglomerate run while
the driver does not exist, and a test of the picture scripts).

usage: make-synthetic-result.py OUT.h5 [--seed S] [--size 2.0] [--element 0.01] [--frames 5]

The specimen is size x size m with a square grid of quads (gravel disks shaded
by centroid); the fracture is a set of random walks of element-size steps from
the wellbore at the origin, mostly along x (the sigma_H direction), with
branches; each step is one cohesive element whose damage is 1 from the frame
its walk has reached it.  The opening decays along each branch."""
import argparse
import math
import random

import h5py
import numpy as np


def walks(rng, element, reach):
    """Segments (x0, y0, x1, y1, arrival in [0, 1], opening) of the fracture."""
    segments = []
    queue = [(0.083 * d, 0.0, 0.0 if d > 0 else math.pi, 0.0, reach * rng.uniform(0.7, 1.0), 1.0) for d in (1, -1)]
    while queue:
        x, y, heading, start, length, opening = queue.pop()
        steps = int(length / element)
        direction = heading
        for k in range(steps):
            # wander, but return towards the main direction (the stress field)
            direction += rng.gauss(0, 0.35) - 0.15 * math.sin(direction - heading)
            nx, ny = x + element * math.cos(direction), y + element * math.sin(direction)
            arrival = start + (1 - start) * k / max(steps, 1)
            segments.append((x, y, nx, ny, arrival, opening * (1 - 0.8 * k / steps)))
            if rng.random() < 0.03 and length > 8 * element:
                side = rng.choice((-1, 1))
                queue.append((nx, ny, direction + side * rng.uniform(0.5, 1.2), arrival,
                              length * rng.uniform(0.15, 0.4) * (1 - k / steps), opening * 0.5))
            x, y = nx, ny
    return segments


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("out")
    parser.add_argument("--seed", type=int, default=3)
    parser.add_argument("--size", type=float, default=2.0)
    parser.add_argument("--element", type=float, default=0.01)
    parser.add_argument("--frames", type=int, default=5)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    half, n = args.size / 2, int(round(args.size / 0.02))
    # bulk grid (coarser than the fracture: it is only shaded)
    xs = np.linspace(-half, half, n + 1)
    gx, gy = np.meshgrid(xs, xs)
    grid = np.column_stack([gx.ravel(), gy.ravel()])
    quads = np.array([[j * (n + 1) + i, j * (n + 1) + i + 1, (j + 1) * (n + 1) + i + 1, (j + 1) * (n + 1) + i]
                      for j in range(n) for i in range(n)])
    centres = grid[quads].mean(axis=1)
    disks = [(rng.uniform(-half, half), rng.uniform(-half, half), rng.uniform(0.02, 0.1)) for _ in range(int(60 * args.size ** 2))]
    gravel = np.zeros(len(quads), dtype=bool)
    for cx, cy, r in disks:
        gravel |= np.hypot(centres[:, 0] - cx, centres[:, 1] - cy) < r
    segments = [s for s in walks(rng, args.element, 0.8 * half) if max(abs(v) for v in s[:4]) < half]
    # cohesive elements: free nodes per segment (faces 1-2 and 4-3 coincide, 5-6 middle)
    seg = np.array(segments)
    m = len(seg)
    base = len(grid)
    ends = np.concatenate([seg[:, 0:2], seg[:, 2:4]])
    nodes = np.concatenate([grid, ends, ends])
    a = base + np.arange(m)
    b = base + m + np.arange(m)
    cohesive = np.column_stack([a, b, b, a, a + 2 * m, b + 2 * m])
    with h5py.File(args.out, "w") as f:
        f["mesh/nodes"] = nodes
        f["mesh/node_ids"] = np.arange(1, len(nodes) + 1)
        f["mesh/bulk"] = quads
        f["mesh/bulk_ids"] = np.arange(1, len(quads) + 1)
        f["mesh/bulk_elset"] = np.where(gravel, 0, 1)
        f["mesh/cohesive"] = cohesive
        f["mesh/cohesive_ids"] = np.arange(len(quads) + 1, len(quads) + m + 1)
        f["mesh/cohesive_elset"] = np.full(m, 2)
        f.create_dataset("mesh/elset_names", data=np.array([b"GRAVEL", b"MATRIX", b"COH_MATRIX"]))
        f["mesh"].attrs["wellbore"] = np.array([0.0, 0.0])
        times = np.linspace(0.2, 1.0, args.frames)
        for k, t in enumerate(times):
            g = f.create_group("frames/%06d" % k)
            g.attrs["time"], g.attrs["step"], g.attrs["increment"] = t, 2, k
            reached = seg[:, 4] <= t
            g["SDEG"] = np.where(reached, 1.0, 0.0)
            g["OPENING"] = np.where(reached, 1e-4 * seg[:, 5], 0.0)
            u = np.zeros_like(nodes)
            normal = np.column_stack([-(seg[:, 3] - seg[:, 1]), seg[:, 2] - seg[:, 0]]) / args.element
            # the top face (nodes 3, 4 = b, a) moves by the opening along the normal; the
            # bottom face shares those nodes here, so only the deformed picture shows it
            u[a] += 0.5 * normal * (1e-4 * seg[:, 5] * reached)[:, None]
            u[b] += 0.5 * normal * (1e-4 * seg[:, 5] * reached)[:, None]
            g["U"] = u
            pf = np.full(len(nodes), np.nan)
            pf[base + 2 * m:] = np.tile(np.where(reached, 3e7, np.nan), 2)
            g["PF"] = pf
            g["POR"] = np.where(np.arange(len(nodes)) < base, 6.5e7, np.nan)
        h = f.create_group("history")
        t = np.linspace(0, 1, 50)
        h["time"] = t
        # a breakdown: a linear rise to 90 MPa at sample 15, then a decay to 70 MPa
        rise = t[15]
        h["injection_pressure"] = np.where(t <= rise, 5e7 + 4e7 * t / rise,
                                           7e7 + 2e7 * np.exp(-5 * (t - rise)))
        h["injected_volume"] = 1e-3 * t
        h["fracture_volume"] = 0.7e-3 * t
        h["leakoff_volume"] = 0.25e-3 * t
        h["newton_iterations"] = np.full(50, 4)
        h["cutbacks"] = np.zeros(50)
        h["wall_seconds"] = 0.1 * np.arange(50)
    print("%s: %d fractured elements, %d quads" % (args.out, m, len(quads)))


if __name__ == "__main__":
    main()
