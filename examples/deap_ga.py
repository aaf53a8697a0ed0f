#!/usr/bin/python3
"""Evolve growth-network genomes with DEAP's genetic algorithm instead of evovox's AFP.

DEAP (Debian: python3-deap) does selection, crossover and mutation on plain lists of the 245
weights; evovox grows each genome into a robot and scores a whole generation at once with
evaluate_many, on every thread, the GIL released. docs/python.md explains the API.

    examples/deap_ga.py --population 20 --generations 10

Runs from any folder once the module is installed (scripts/run.sh or scripts/test.sh); from a build
alone: PYTHONPATH=build/python examples/deap_ga.py. The shebang is /usr/bin/python3, the
interpreter the module is built for and whose numpy and DEAP scripts/setup.sh installs.
"""
import argparse
import random

import numpy as np
from deap import base, creator, tools

import evovox


def arguments():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--population", type=int, default=20)
    p.add_argument("--generations", type=int, default=10)
    p.add_argument("--duration", type=float, default=2.0, help="simulated seconds per evaluation")
    p.add_argument("--env", default="ground", choices=["ground", "water"])
    p.add_argument("--threads", type=int, default=0, help="0: every hardware thread")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--out", help="write the best robot here (a robot file, as evovox develop -o)")
    return p.parse_args()


def toolbox_for(args):
    creator.create("FitnessMax", base.Fitness, weights=(1.0,))
    creator.create("Individual", list, fitness=creator.FitnessMax)
    tb = base.Toolbox()
    # Each first genome grows a valid body (docs/model.md §4.5): the seed's, as evovox develop --seed.
    tb.register("individual", lambda seed: creator.Individual(evovox.random_genome(seed).weights))
    tb.register("mate", tools.cxBlend, alpha=0.3)
    tb.register("mutate", tools.mutGaussian, mu=0.0, sigma=0.2, indpb=0.05)
    tb.register("select", tools.selTournament, tournsize=3)
    return tb


def robot_of(individual):
    # Crossover and mutation leave [-1, 1]; a Genome refuses weights outside it.
    return evovox.develop(evovox.Genome(np.clip(individual, -1.0, 1.0)))


def score(individuals, args):
    robots = [robot_of(ind) for ind in individuals]
    results = evovox.evaluate_many(robots, env=args.env, threads=args.threads, duration=args.duration)
    for ind, r in zip(individuals, results):
        ind.fitness.values = (0.0 if r.diverged else r.fitness,)  # a diverged run has no fitness


def main():
    args = arguments()
    random.seed(args.seed)
    tb = toolbox_for(args)
    population = [tb.individual(args.seed * 1000 + i) for i in range(args.population)]
    score(population, args)
    for gen in range(1, args.generations + 1):
        offspring = [tb.clone(ind) for ind in tb.select(population, len(population))]
        for a, b in zip(offspring[::2], offspring[1::2]):
            if random.random() < 0.5:
                tb.mate(a, b)
                del a.fitness.values, b.fitness.values
        for ind in offspring:
            if random.random() < 0.3:
                tb.mutate(ind)
                del ind.fitness.values
        score([ind for ind in offspring if not ind.fitness.valid], args)
        population = offspring
        best = tools.selBest(population, 1)[0]
        print(f"generation {gen}: best fitness {best.fitness.values[0]:.4f}, "
              f"mean {np.mean([ind.fitness.values[0] for ind in population]):.4f}")
    best = tools.selBest(population, 1)[0]
    if args.out:
        robot_of(best).write(args.out)
        print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
