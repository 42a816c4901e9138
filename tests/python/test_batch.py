"""solve_batch: equal to a loop of solve, the same with 1 and 2 threads (exactly), rank and status per
state, and without disturbing the solver's own last solve."""

import numpy as np
import pytest

import vereshchagin as vs
from conftest import GRAVITY, hold_still, random_states

POLICIES = ["svd", "ldlt", "rrqr"]


def loop_of_solve(solver, Q, QD, TAU, constraints):
    rows = [solver.solve(q, qd, tau, GRAVITY, constraints) for q, qd, tau in zip(Q, QD, TAU)]
    return rows


@pytest.mark.parametrize("policy", POLICIES)
def test_batch_equals_loop_and_threads_agree(kuka, policy):
    Q, QD, TAU = random_states(7, 500)
    Q[:40] *= 1e-9  # near the stretched pose: singular and near-singular states among regular ones
    constraints = [hold_still(rows=6)]
    solver = vs.HybridDynamics(kuka, 6, policy=policy)
    one = solver.solve_batch(Q, QD, TAU, GRAVITY, constraints, threads=1)
    two = solver.solve_batch(Q, QD, TAU, GRAVITY, constraints, threads=2)
    many = solver.solve_batch(Q, QD, TAU, GRAVITY, constraints, threads=7)
    loop = loop_of_solve(vs.HybridDynamics(kuka, 6, policy=policy), Q, QD, TAU, constraints)
    assert len(one) == 500 and one.qdd.shape == (500, 7) and one.nu.shape == (500, 6)
    for field in ("qdd", "tau_constraint", "nu", "unmet"):
        reference = np.array([getattr(r, field) for r in loop])
        for batch in (one, two, many):
            assert np.array_equal(getattr(batch, field), reference), field
    for batch in (one, two, many):
        assert batch.rank.tolist() == [r.rank for r in loop]
        assert batch.status.tolist() == [r.status for r in loop]
    assert set(one.status.tolist()) >= {"singular", "full_rank"}
    assert one.rank.min() == 3 and one.rank.max() == 6


def test_batch_zeros_for_none_and_tree(torso):
    Q, _, _ = random_states(9, 64, seed=11)
    constraints = [hold_still("left_tool0", rows=3), hold_still("right_tool0", rows=2)]
    solver = vs.HybridDynamics(torso, 5, policy="ldlt")
    batch = solver.solve_batch(Q, None, None, GRAVITY, constraints, threads=2)
    zeros = np.zeros_like(Q)
    explicit = solver.solve_batch(Q, zeros, zeros, GRAVITY, constraints, threads=1)
    assert np.array_equal(batch.qdd, explicit.qdd) and np.array_equal(batch.nu, explicit.nu)
    assert np.array_equal(batch.qdd[5], solver.solve(Q[5], None, None, GRAVITY, constraints).qdd)


def test_batch_without_constraints_is_aba(kuka):
    Q, QD, TAU = random_states(7, 50, seed=5)
    batch = vs.HybridDynamics(kuka, 0).solve_batch(Q, QD, TAU, GRAVITY, [], threads=2)
    assert batch.nu.shape == (50, 0) and batch.rank.tolist() == [0] * 50
    for k in (0, 17, 49):
        np.testing.assert_allclose(batch.qdd[k], kuka.aba(Q[k], QD[k], TAU[k], GRAVITY), rtol=1e-12, atol=1e-12)


def test_batch_leaves_the_last_solve_alone(kuka):
    solver = vs.HybridDynamics(kuka, 6)
    constraints = [hold_still()]
    solver.solve(np.zeros(7), np.zeros(7), np.zeros(7), GRAVITY, constraints)
    before = solver.singularity_report()
    Q, QD, TAU = random_states(7, 20)
    solver.solve_batch(Q, QD, TAU, GRAVITY, constraints, threads=2)
    assert solver.singularity_report() == before and before["rank"] == 3


def test_empty_batch(kuka):
    batch = vs.HybridDynamics(kuka, 6).solve_batch(np.zeros((0, 7)), None, None, GRAVITY, [hold_still()])
    assert batch.qdd.shape == (0, 7) and len(batch) == 0
