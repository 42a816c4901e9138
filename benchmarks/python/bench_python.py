"""Performance of the Python module (figures in docs/python.md). Not a test: prints a table.

1. Overhead of one solve from Python against the same compute() in a C++ loop (KUKA LWR chain
   link_0 -> link_7, m = 6, policy ldlt): vereshchagin._benchmark.cpp_solve_loop times that loop
   in C++ with the same solver type, inputs and constraints.
2. solve_batch throughput, 1 and 2 threads, against a plain C++ loop over the same states
   (_benchmark.cpp_batch_loop: compute, q̈ copied out).
3. Dask: a LocalCluster (2 worker processes, 127.0.0.1) against solve_batch in one process, over
   batch sizes; the crossover is the smallest batch at which the cluster is faster.

Every figure is the best of several interleaved repetitions: the machine may be shared, so compare
ratios within one run.

    PYTHONPATH=build/test/python /usr/bin/python3 benchmarks/python/bench_python.py [--no-dask]
"""

import argparse
import os
import pathlib
import time
import warnings

import numpy as np

import vereshchagin as vs

ROOT = pathlib.Path(__file__).resolve().parents[2]
GRAVITY = (0.0, 0.0, -9.81)


def setup(policy="ldlt"):
    kuka = vs.Model.from_urdf(str(ROOT / "robots" / "kuka_lwr.urdf")).chain("link_0", "link_7")
    constraints = [vs.Constraint("link_7", "base_aligned", "spatial", np.eye(6))]
    return kuka, constraints, vs.HybridDynamics(kuka, 6, policy=policy)


def states(count, seed=0):
    rng = np.random.default_rng(seed)
    return rng.uniform(-2, 2, (count, 7)), rng.uniform(-1, 1, (count, 7)), rng.uniform(-5, 5, (count, 7))


def overhead(repeats=15, calls=20000):
    _, constraints, solver = setup()
    q = np.array([0.4, 0.9, 0.3, -1.2, 0.5, 0.8, 0.2])
    qd, tau = 0.1 * q, 0.5 * q
    py, cpp = [], []
    for _ in range(repeats):  # interleaved, so that both see the same load
        start = time.perf_counter()
        for _ in range(calls):
            solver.solve(q, qd, tau, GRAVITY, constraints)
        py.append((time.perf_counter() - start) / calls)
        cpp.append(vs._benchmark.cpp_solve_loop(solver, q, qd, tau, GRAVITY, constraints, calls))
    diffs = sorted(a - b for a, b in zip(py, cpp))
    print(f"1. one solve (KUKA, m = 6, ldlt): Python {min(py) * 1e6:.2f} us, C++ {min(cpp) * 1e6:.2f} us; "
          f"overhead {(min(py) - min(cpp)) * 1e6:.2f} us (best), {diffs[len(diffs) // 2] * 1e6:.2f} us (median)")


def batch(count=20000, repeats=7):
    _, constraints, solver = setup()
    Q, QD, TAU = states(count)
    best = {"cpp": 1e9, 1: 1e9, 2: 1e9}
    for _ in range(repeats):
        best["cpp"] = min(best["cpp"], vs._benchmark.cpp_batch_loop(solver, Q, QD, TAU, GRAVITY, constraints))
        for threads in (1, 2):
            start = time.perf_counter()
            solver.solve_batch(Q, QD, TAU, GRAVITY, constraints, threads=threads)
            best[threads] = min(best[threads], time.perf_counter() - start)
    per = {k: v / count * 1e6 for k, v in best.items()}
    print(f"2. solve_batch, {count} states: C++ loop {per['cpp']:.2f} us/state; 1 thread {per[1]:.2f} us/state "
          f"({per[1] / per['cpp']:.2f}x the C++ loop); 2 threads {per[2]:.2f} us/state "
          f"(speed-up {best[1] / best[2]:.2f}x over 1 thread); {count / best[2]:.0f} states/s")
    return best[1] / count


def dask(per_state_one_thread, sizes=(2_000, 10_000, 50_000, 200_000, 400_000), repeats=3):
    from distributed import Client, LocalCluster

    # Shipping the chunks with the tasks is the cost being measured: no advice to scatter them.
    warnings.filterwarnings("ignore", message="Large object")

    kuka, constraints, solver = setup()

    def chunk(m, c, q, qd, tau):
        return vs.HybridDynamics(m, 6, policy="ldlt").solve_batch(q, qd, tau, GRAVITY, c, threads=1).qdd

    start = time.perf_counter()
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None,
                      silence_logs=40) as cluster, Client(cluster) as client:
        print(f"3. Dask LocalCluster (2 processes) started in {time.perf_counter() - start:.2f} s (not counted below)")
        model = client.scatter(kuka, broadcast=True)
        crossover = None
        for n in sizes:
            Q, QD, TAU = states(n, seed=n)
            parts = 2  # one chunk per worker
            t_dask, t_one, t_two = 1e9, 1e9, 1e9
            for _ in range(repeats):
                start = time.perf_counter()
                futures = [client.submit(chunk, model, constraints, Q[k::parts], QD[k::parts], TAU[k::parts], pure=False)
                           for k in range(parts)]
                client.gather(futures)
                t_dask = min(t_dask, time.perf_counter() - start)
                start = time.perf_counter()
                solver.solve_batch(Q, QD, TAU, GRAVITY, constraints, threads=1)
                t_one = min(t_one, time.perf_counter() - start)
                start = time.perf_counter()
                solver.solve_batch(Q, QD, TAU, GRAVITY, constraints, threads=2)
                t_two = min(t_two, time.perf_counter() - start)
            if crossover is None and t_dask < t_one:
                crossover = n
            print(f"   {n:>7} states: Dask {n / t_dask:>9.0f} states/s ({t_dask * 1e3:7.1f} ms), solve_batch 1 thread "
                  f"{n / t_one:>9.0f}/s, 2 threads {n / t_two:>9.0f}/s")
        print(f"   crossover (Dask faster than one solve_batch thread): "
              f"{'none up to ' + str(sizes[-1]) if crossover is None else str(crossover) + ' states'}")

        # Sampling on the workers: each task draws its own states from a seed and returns a summary
        # (ranks and the largest |nu|), so only a few bytes travel: the scaled-out sampling workload.
        def sampled(m, c, seed, n):
            q, qd, tau = states(n, seed)
            r = vs.HybridDynamics(m, 6, policy="ldlt").solve_batch(q, qd, tau, GRAVITY, c, threads=1)
            return np.bincount(r.rank, minlength=7), float(np.abs(r.nu).max())

        print("   states sampled on the workers, only a summary returned:")
        crossover = None
        for n in sizes:
            t_dask, t_one = 1e9, 1e9
            for _ in range(repeats):
                start = time.perf_counter()
                client.gather([client.submit(sampled, model, constraints, k, n // 2, pure=False) for k in range(2)])
                t_dask = min(t_dask, time.perf_counter() - start)
                start = time.perf_counter()
                sampled(kuka, constraints, 0, n)
                t_one = min(t_one, time.perf_counter() - start)
            if crossover is None and t_dask < t_one:
                crossover = n
            print(f"   {n:>7} states: Dask {n / t_dask:>9.0f} states/s ({t_dask * 1e3:7.1f} ms), one process "
                  f"{n / t_one:>9.0f}/s ({t_one / t_dask:.2f}x)")
        print(f"   crossover: {'none up to ' + str(sizes[-1]) if crossover is None else str(crossover) + ' states'}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--no-dask", action="store_true")
    args = parser.parse_args()
    print(f"vereshchagin {vs.__version__}, {os.cpu_count()} cores, load average {os.getloadavg()[0]:.1f}")
    overhead()
    per_state = batch()
    if not args.no_dask:
        dask(per_state)


if __name__ == "__main__":
    main()
