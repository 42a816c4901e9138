"""Scaling out with Dask distributed: a LocalCluster on the loopback interface, 2 worker processes,
100,000 states in chunks of one solve_batch each; the result equals the single-process result exactly.

Bounded in time: faulthandler ends the process with a traceback after TIME_LIMIT seconds (ctest's
TIMEOUT is the outer bound), every wait has a timeout, and the cluster is closed in `finally`.
"""

import faulthandler
import time

import numpy as np
import pytest

import vereshchagin as vs
from conftest import GRAVITY, hold_still, random_states

distributed = pytest.importorskip("distributed")

TIME_LIMIT = 150
STATES, CHUNK = 100_000, 12_500


def test_local_cluster_equals_one_process(kuka):
    faulthandler.dump_traceback_later(TIME_LIMIT, exit=True)
    try:
        run(kuka)
    finally:
        faulthandler.cancel_dump_traceback_later()


def run(kuka):
    import dask_chunks  # noqa: the workers import it too

    Q, QD, TAU = random_states(7, STATES, seed=2024)
    Q[:500] *= 1e-9  # some singular states
    constraints = [hold_still(rows=6)]
    single = vs.HybridDynamics(kuka, 6, policy="svd").solve_batch(Q, QD, TAU, GRAVITY, constraints, threads=1)

    start = time.monotonic()
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                       dashboard_address=None, silence_logs=40)
    try:
        with distributed.Client(cluster, timeout="30s") as client:
            assert all(addr.startswith("tcp://127.0.0.1:") for addr in client.scheduler_info()["workers"])
            assert len(client.scheduler_info()["workers"]) == 2
            model = client.scatter(kuka, broadcast=True)  # pickled once per worker
            futures = [client.submit(dask_chunks.solve_chunk, model, 6, "svd", constraints, GRAVITY,
                                     Q[k:k + CHUNK], QD[k:k + CHUNK], TAU[k:k + CHUNK], pure=False)
                       for k in range(0, STATES, CHUNK)]
            chunks = client.gather(futures, errors="raise", direct=False)
            workers_used = {w for w in client.who_has(futures).values() for w in w}
    finally:
        cluster.close(timeout=30)
    elapsed = time.monotonic() - start

    assert len(chunks) == STATES // CHUNK and len(workers_used) == 2  # both workers took part
    fields = ["qdd", "nu", "tau_constraint", "unmet", "rank", "status"]
    for i, field in enumerate(fields):
        assert np.array_equal(np.concatenate([c[i] for c in chunks]), getattr(single, field)), field
    assert (single.status == "singular").sum() >= 500
    print(f"\ncluster start, 100,000 states, stop: {elapsed:.1f} s")
