"""What a Dask worker runs for test_dask.py: one solve_batch per chunk (importable by the workers:
tests/python is on their PYTHONPATH)."""

import vereshchagin as vs


def solve_chunk(model, rows, policy, constraints, gravity, Q, QD, TAU):
    result = vs.HybridDynamics(model, rows, policy=policy).solve_batch(Q, QD, TAU, gravity, constraints, threads=1)
    return result.qdd, result.nu, result.tau_constraint, result.unmet, result.rank, result.status
