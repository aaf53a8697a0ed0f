#!/usr/bin/python3
"""Record an evaluation and plot it with matplotlib: the top view of the robot's and the box's
paths, and how far each has moved over time. Writes a PNG (Agg: no display needed).

    examples/plot_trajectory.py --seed 1 --out trajectory.png

Runs from any folder once the module is installed (scripts/run.sh or scripts/test.sh); from a build
alone: PYTHONPATH=build/python examples/plot_trajectory.py. The shebang is /usr/bin/python3, the
interpreter the module is built for and whose numpy and matplotlib scripts/setup.sh installs.
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 (after the backend)
import numpy as np  # noqa: E402

import evovox  # noqa: E402


def arguments():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seed", type=int, default=1, help="grow the robot of evovox develop --seed N")
    p.add_argument("--robot", help="or read this robot file")
    p.add_argument("--env", default="ground", choices=["ground", "water"])
    p.add_argument("--duration", type=float, default=10.0)
    p.add_argument("--out", default="trajectory.png")
    return p.parse_args()


def main():
    args = arguments()
    robot = evovox.Robot.read(args.robot) if args.robot else evovox.develop(evovox.random_genome(args.seed))
    result = evovox.evaluate(robot, env=args.env, duration=args.duration, record=True)
    traj = result.trajectory
    cells = traj["positions"] / robot.voxel_size  # voxel lengths, task frame
    parts = {"robot": traj["part"] == -1, "box": traj["part"] == 0}
    fig, (top, moved) = plt.subplots(1, 2, figsize=(10, 4))
    for name, rows in parts.items():
        centre = cells[:, rows, :].mean(axis=1)  # the voxels' mean position per frame
        line, = top.plot(centre[:, 0], centre[:, 1], label=name)
        top.plot(*centre[0, :2], "o", color=line.get_color())  # where it started
        moved.plot(traj["t"], np.linalg.norm(centre - centre[0], axis=1), label=name)
    top.set(xlabel="x (voxels)", ylabel="y (voxels)", title=f"top view, {args.env}")
    top.set_aspect("equal", adjustable="datalim")
    moved.set(xlabel="t (s)", ylabel="distance moved (voxels)", title=f"fitness {result.fitness:.4f}")
    top.legend()
    moved.legend()
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print(f"wrote {args.out} ({len(traj['t'])} frames, {robot.body_hash})")


if __name__ == "__main__":
    main()
