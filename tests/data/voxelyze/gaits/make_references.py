#!/usr/bin/env python3
"""Makes the reference trajectories of tests/data/voxelyze/gaits/ with Voxelyze itself.

  python3 make_references.py VX_RUN [SCENE.vxa ...]

VX_RUN is the side-by-side harness's program (vx_run, built against jonhiller/Voxelyze; it is not
part of evovox). Each scene runs at its own DtFrac (the reference) and at twelve perturbed DtFrac:
x(1 +- 1e-6), x(1 +- 1e-5), x(1 +- 1e-4), x(1 +- 1e-3), rounding-level changes, and x(1 +- 1%),
x(1 +- 2%), small changes of step. NAME.csv gets, per sample and body, the reference centre of mass
and `spread`, the largest deviation of any perturbed run from it on that axis: Voxelyze's own
sensitivity, from which the tests derive their tolerance. In a chaotic scene (the pusher) a small
ensemble underestimates it; twelve runs give a stable estimate.
Samples are matched by row (the first step at or after each multiple of the sampling interval).
"""
import csv
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
EVERY = {"pusher_box.vxa": 0.05}  # s between samples; default 0.01
PERTURB = [1 + e for d in (1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 2e-2) for e in (d, -d)]


def dt_frac(scene):
    text = open(scene).read()
    return float(re.search(r"<DtFrac>([^<]+)</DtFrac>", text).group(1))


def run(vx_run, scene, frac, every):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "com.csv")
        subprocess.run([vx_run, scene, "--dt-frac", repr(frac), "--record", out,
                        "--record-every", repr(every), "--quiet"], check=True, stdout=subprocess.DEVNULL)
        with open(out) as f:
            return [[float(v) for v in row] for row in list(csv.reader(f))[1:]]


def make(vx_run, scene):
    every, frac = EVERY.get(os.path.basename(scene), 0.01), dt_frac(scene)
    ref = run(vx_run, scene, frac, every)
    spread = [[0.0, 0.0, 0.0] for _ in ref]
    for p in PERTURB:
        other = run(vx_run, scene, frac * p, every)
        for k in range(min(len(ref), len(other))):
            for a in range(3):
                spread[k][a] = max(spread[k][a], abs(other[k][2 + a] - ref[k][2 + a]))
    name = os.path.splitext(scene)[0] + ".csv"
    with open(name, "w") as f:
        f.write("t,body,com_x,com_y,com_z,spread_x,spread_y,spread_z\n")
        for r, s in zip(ref, spread):
            f.write("%.10g,%d,%.10e,%.10e,%.10e,%.4e,%.4e,%.4e\n" % (r[0], int(r[1]), r[2], r[3], r[4], *s))
    print(name, len(ref), "rows")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    scenes = sys.argv[2:] or sorted(os.path.join(HERE, f) for f in os.listdir(HERE) if f.endswith(".vxa"))
    for s in scenes:
        make(sys.argv[1], s)
