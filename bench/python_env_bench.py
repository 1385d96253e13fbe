"""Env steps per second of the default HeaveCompensationEnv (docs/python.md), one env
against the vectorised form (heavesim.step_many, the GIL released, on worker threads),
and what reset() and one step() cost. Goal (issue 35): >= 20,000 env steps per second
on 2 cores for the default env. Run from the repository root:

    PYTHONPATH=build/python /usr/bin/python3 bench/python_env_bench.py

Each figure is the median of --repeats timings in one process; the policy is a fixed
action (no learning), so the numbers are the simulator's and the env's own. "cpu" is the
process's CPU time over the wall time of the timed loops: below 1 per thread asked for,
other processes had the cores (on a shared machine the figures are then a floor).
"""

import argparse
import statistics
import time

import numpy as np

from heavesim.envs import HeaveCompensationEnv, HeaveCompensationVectorEnv


def median_time(fn, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--steps", type=int, default=1000, help="env steps per timing (per env)")
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--envs", type=int, nargs="+", default=[2, 4, 8])
    p.add_argument("--threads", type=int, default=2)
    args = p.parse_args()
    # episodes long enough that no timing meets an episode's end
    episode_s = (args.steps + 10) * 0.01

    env = HeaveCompensationEnv(episode_s=episode_s)
    reset_s = median_time(lambda: env.reset(seed=1), args.repeats)
    action = np.zeros(1)

    cpu = {"cpu": 0.0, "wall": 0.0}

    def timed_loop(loop):
        t0, c0 = time.perf_counter(), time.process_time()
        loop()
        wall = time.perf_counter() - t0
        cpu["cpu"] += time.process_time() - c0
        cpu["wall"] += wall
        return wall

    def share():
        ratio = cpu["cpu"] / cpu["wall"]
        cpu.update(cpu=0.0, wall=0.0)
        return f"cpu {ratio:.2f}"

    def one_env():
        env.reset(seed=1)
        return timed_loop(lambda: [env.step(action) for _ in range(args.steps)])

    one = statistics.median(one_env() for _ in range(args.repeats))
    print(f"reset(): {reset_s * 1e3:.1f} ms (a new Model for the new sea, its passive pre-run, a Data)")
    print(f"1 env, step(): {one / args.steps * 1e3:.3f} ms, {args.steps / one:,.0f} env steps/s, {share()}")

    for n in args.envs:
        vec = HeaveCompensationVectorEnv(num_envs=n, threads=args.threads, episode_s=episode_s)
        actions = np.zeros((n, 1))

        def batch():
            vec.reset(seed=1)
            return timed_loop(lambda: [vec.step(actions) for _ in range(args.steps)])

        t = statistics.median(batch() for _ in range(args.repeats))
        print(f"{n} envs, {args.threads} threads, step(): {t / args.steps * 1e3:.3f} ms per batch, "
              f"{n * args.steps / t:,.0f} env steps/s, {share()}")


if __name__ == "__main__":
    main()
