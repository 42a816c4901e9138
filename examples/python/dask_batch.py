"""Many states through Dask distributed: a LocalCluster on the loopback interface, 2 worker processes,
the states split into chunks, each chunk one solve_batch call on a worker. The model travels by
pickle (Model pickles its own description: no file is needed on the workers).

    PYTHONPATH=build/test/python /usr/bin/python3 examples/python/dask_batch.py [--states 100000] [--chunk 12500]

On a real cluster, replace LocalCluster by the scheduler's address: Client("tcp://scheduler:8786").
"""

import argparse
import pathlib
import time

import numpy as np
from distributed import Client, LocalCluster

import vereshchagin as vs

ROOT = pathlib.Path(__file__).resolve().parents[2]


def solve_chunk(model, constraints, Q, QD, TAU):
    """Runs on a worker: one solver per chunk (making it costs microseconds), one solve_batch."""
    rows = sum(c.rows for c in constraints)
    r = vs.HybridDynamics(model, rows, policy="ldlt").solve_batch(Q, QD, TAU, (0, 0, -9.81), constraints, threads=1)
    return r.qdd, r.nu, r.rank


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--states", type=int, default=100_000)
    parser.add_argument("--chunk", type=int, default=12_500)
    args = parser.parse_args()
    for name, value in (("--states", args.states), ("--chunk", args.chunk)):
        if value < 1:
            parser.error(f"{name} must be at least 1, got {value}")

    kuka = vs.Model.from_urdf(str(ROOT / "robots" / "kuka_lwr.urdf")).chain("link_0", "link_7")
    constraints = [vs.Constraint("link_7", "base_aligned", "spatial", np.eye(6))]  # hold link_7 still
    rng = np.random.default_rng(0)
    Q = rng.uniform(-2, 2, (args.states, 7))
    QD = rng.uniform(-1, 1, (args.states, 7))
    TAU = rng.uniform(-5, 5, (args.states, 7))

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster, Client(cluster) as client:
        model = client.scatter(kuka, broadcast=True)
        start = time.perf_counter()
        # The chunks are scattered (sent to the workers as data), not embedded in the task graph.
        parts = client.scatter([(Q[k:k + args.chunk], QD[k:k + args.chunk], TAU[k:k + args.chunk])
                                for k in range(0, args.states, args.chunk)])
        futures = [client.submit(lambda m, c, part: solve_chunk(m, c, *part), model, constraints, part, pure=False)
                   for part in parts]
        chunks = client.gather(futures)
        distributed_seconds = time.perf_counter() - start

    start = time.perf_counter()
    local = vs.HybridDynamics(kuka, 6, policy="ldlt").solve_batch(Q, QD, TAU, (0, 0, -9.81), constraints, threads=1)
    local_seconds = time.perf_counter() - start

    qdd = np.concatenate([c[0] for c in chunks])
    assert np.array_equal(qdd, local.qdd) and np.array_equal(np.concatenate([c[1] for c in chunks]), local.nu)
    ranks = np.concatenate([c[2] for c in chunks])
    print(f"{args.states} states in {len(chunks)} chunks: Dask {distributed_seconds:.3f} s, "
          f"one process {local_seconds:.3f} s; identical results; rank < 6 in {(ranks < 6).sum()} states")


if __name__ == "__main__":
    main()
