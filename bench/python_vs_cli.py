#!/usr/bin/env python3
"""What an evaluation costs from Python against the program (docs/python.md, "Speed").

Both run the same robot file in the same environment: `evovox evaluate ROBOT --env ENV --json` as a
child process, and evovox.evaluate(evovox.Robot.read(ROBOT), env=ENV) in this one, interleaved for
--rounds rounds, everything pinned to one core. The figures are medians of CPU time: the child's
whole process, and this process's around the Python call (reading the file included in both).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_vs_cli.py build/evovox ROBOT.json
"""
import argparse
import os
import resource
import statistics
import subprocess
import time

import evovox


def cli_seconds(binary, robot, env, duration):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([binary, "evaluate", robot, "--env", env, "--duration", str(duration), "--json"],
                   check=True, stdout=subprocess.DEVNULL)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def python_seconds(robot, env, duration):
    start = time.process_time()
    evovox.evaluate(evovox.Robot.read(robot), env=env, duration=duration)
    return time.process_time() - start


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("binary")
    p.add_argument("robot")
    p.add_argument("--env", default="ground")
    p.add_argument("--duration", type=float, default=10.0)
    p.add_argument("--rounds", type=int, default=5)
    p.add_argument("--core", type=int, default=0)
    a = p.parse_args()
    os.sched_setaffinity(0, {a.core})  # the child inherits it
    cli, py = [], []
    for _ in range(a.rounds):
        cli.append(cli_seconds(a.binary, a.robot, a.env, a.duration))
        py.append(python_seconds(a.robot, a.env, a.duration))
    c, q = statistics.median(cli), statistics.median(py)
    print(f"cli    median {c:.3f} s  ({', '.join(f'{x:.3f}' for x in cli)})")
    print(f"python median {q:.3f} s  ({', '.join(f'{x:.3f}' for x in py)})")
    print(f"python / cli  {q / c:.4f}")


if __name__ == "__main__":
    main()
