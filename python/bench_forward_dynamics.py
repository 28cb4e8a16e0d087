#!/usr/bin/env python3
"""Benchmark: furuta_paper.forward_dynamics on a batch of states (one call, the loop in C++)
against a NumPy-vectorized hand-written formula of the same dynamics. Prints the times and
their ratio (not a timed test: the machine is shared). Exits 1 if the two disagree.

    PYTHONPATH=build/python python3 python/bench_forward_dynamics.py [--states 100000] [--repeats 7]
"""
import argparse
import sys
import time

import numpy as np

import furuta_paper as fp


def hand_written(q, dq, u, p):
    """M ddq = b for the paper's model, eq. (35), solved in closed form for all states at once."""
    s, c = np.sin(q[:, 1]), np.cos(q[:, 1])
    a = p.m1 * p.l1 * p.l1
    m00 = p.I0 + p.m1 * p.L0 * p.L0 + a * s * s
    m01 = p.m1 * p.L0 * p.l1 * c
    m11 = p.I1 + a
    w0, w1 = dq[:, 0], dq[:, 1]
    b0 = u[:, 0] - 2 * a * s * c * w0 * w1 + p.m1 * p.L0 * p.l1 * s * w1 * w1
    b1 = a * s * c * w0 * w0 + p.m1 * p.g * p.l1 * s
    det = m00 * m11 - m01 * m01
    return np.stack([(m11 * b0 - m01 * b1) / det, (m00 * b1 - m01 * b0) / det], axis=1)


def best_time(f, repeats):
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--states", type=int, default=100_000)
    ap.add_argument("--repeats", type=int, default=7)
    args = ap.parse_args()
    rng = np.random.default_rng(0)
    n = args.states
    q, dq, u = rng.uniform(-3, 3, (n, 2)), rng.uniform(-3, 3, (n, 2)), rng.uniform(-1, 1, (n, 1))
    p = fp.Params()
    ours, ref = fp.forward_dynamics(q, dq, u, p), hand_written(q, dq, u, p)
    # Same formula, different operation order: agreement to 1e-12 relative to the scale of ddq.
    err = np.max(np.abs(ours - ref)) / np.max(np.abs(ref))
    t_module = best_time(lambda: fp.forward_dynamics(q, dq, u, p), args.repeats)
    t_numpy = best_time(lambda: hand_written(q, dq, u, p), args.repeats)
    t_loop = best_time(lambda: [fp.forward_dynamics(q[k], dq[k], u[k], p) for k in range(min(n, 2000))], 3) * n / min(n, 2000)
    print(f"forward_dynamics of {n} states (best of {args.repeats}):")
    print(f"  module, one batched call      {t_module * 1e3:9.2f} ms  {t_module / n * 1e9:7.1f} ns/state")
    print(f"  NumPy hand-written formula    {t_numpy * 1e3:9.2f} ms  {t_numpy / n * 1e9:7.1f} ns/state")
    print(f"  module, one call per state    {t_loop * 1e3:9.2f} ms  {t_loop / n * 1e9:7.1f} ns/state (extrapolated from 2000)")
    print(f"  ratio NumPy / batched module  {t_numpy / t_module:9.2f}")
    print(f"  largest difference            {err:9.1e} (relative to max |ddq|)")
    return 0 if err < 1e-12 else 1


if __name__ == "__main__":
    sys.exit(main())
