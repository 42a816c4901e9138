"""HybridDynamics(..., warm_start=True): Svd's warm start from Python (policy/svd.hpp).

Along a smooth trajectory a warm solver gives a cold one's results to rounding (not bit for bit: its
sweeps start elsewhere); after a jump beyond the warm start's reach, and after the setting is changed,
it gives them bit for bit; solve_batch stays cold; only policy 'svd' has a warm start.
"""

import pickle

import numpy as np
import pytest

import vereshchagin as vs
from conftest import GRAVITY, REGULAR_Q, hold_still


def trajectory(steps, dt=1e-3):
    """A smooth 1 kHz joint trajectory through the regular region (q, qd, tau per step)."""
    t = np.arange(steps)[:, None] * dt
    amplitude = np.array([0.5, 0.4, 0.6, 0.3, 0.7, 0.5, 0.8])
    omega = np.array([1.1, 0.7, 1.3, 0.9, 1.7, 1.2, 2.0])
    q = REGULAR_Q + amplitude * np.sin(omega * t)
    qd = amplitude * omega * np.cos(omega * t)
    tau = np.tile(np.linspace(-2.0, 2.0, 7), (steps, 1))
    return q, qd, tau


def fields(result):
    return np.concatenate([result.qdd, result.nu, result.tau_constraint, result.unmet])


def test_along_a_trajectory_warm_agrees_with_cold_to_rounding(kuka):
    hold = [hold_still(rows=6)]
    cold = vs.HybridDynamics(kuka, 6, policy="svd")
    warm = vs.HybridDynamics(kuka, 6, policy="svd", warm_start=True)
    assert warm.warm_start and not cold.warm_start
    Q, QD, TAU = trajectory(300)
    differing = 0
    for q, qd, tau in zip(Q, QD, TAU):
        a, b = cold.solve(q, qd, tau, GRAVITY, hold), warm.solve(q, qd, tau, GRAVITY, hold)
        assert (a.rank, a.status) == (b.rank, b.status) == (6, "full_rank")
        x, y = fields(a), fields(b)
        # The constraints ask for zero acceleration, so ν balances gravity and τ: |ν| is tens of
        # newtons; rounding of a 6 x 6 SVD with κ(L) ≈ 1e3 moves it by far less than 1e-9.
        np.testing.assert_allclose(y, x, rtol=0, atol=1e-9 * np.abs(x).max())
        differing += not np.array_equal(x, y)
    # The warm path ran: its rotations differ from the cold ones, so the last bits of some results do.
    assert differing > 0


def test_a_jump_beyond_the_reach_and_a_changed_setting_give_cold_results_bit_for_bit(kuka):
    hold = [hold_still(rows=6)]
    warm = vs.HybridDynamics(kuka, 6, policy="svd", warm_start=True)
    Q, QD, TAU = trajectory(20)
    for q, qd, tau in zip(Q, QD, TAU):
        warm.solve(q, qd, tau, GRAVITY, hold)
    far = np.array([-1.1, 0.3, 1.7, 1.4, -0.6, -1.5, 1.0])  # an unrelated pose: R̃ moves by far more than 0.1
    fresh = vs.HybridDynamics(kuka, 6, policy="svd")
    assert np.array_equal(fields(warm.solve(far, QD[0], TAU[0], GRAVITY, hold)),
                          fields(fresh.solve(far, QD[0], TAU[0], GRAVITY, hold)))
    # Setting the warm start (on or off) forgets the previous solve.
    for q, qd, tau in zip(Q, QD, TAU):
        warm.solve(q, qd, tau, GRAVITY, hold)
    warm.warm_start = True
    assert np.array_equal(fields(warm.solve(Q[5], QD[5], TAU[5], GRAVITY, hold)),
                          fields(vs.HybridDynamics(kuka, 6).solve(Q[5], QD[5], TAU[5], GRAVITY, hold)))
    warm.warm_start = False
    assert not warm.warm_start
    for q, qd, tau in zip(Q, QD, TAU):
        assert np.array_equal(fields(warm.solve(q, qd, tau, GRAVITY, hold)), fields(fresh.solve(q, qd, tau, GRAVITY, hold)))


def test_singular_calls_stay_exact(kuka):
    # Into the stretched pose: the rank falls to 3, and those calls are decomposed cold.
    hold = [hold_still(rows=6)]
    warm = vs.HybridDynamics(kuka, 6, warm_start=True)
    cold = vs.HybridDynamics(kuka, 6)
    for s in np.linspace(1.0, 0.0, 41):
        q = s * REGULAR_Q
        a, b = cold.solve(q, None, None, GRAVITY, hold), warm.solve(q, None, None, GRAVITY, hold)
        assert (a.rank, a.status) == (b.rank, b.status)
        if a.status == "singular":
            assert np.array_equal(fields(a), fields(b))
        assert cold.singularity_report()["lost_in_words"] == warm.singularity_report()["lost_in_words"]
    assert a.rank == 3


def test_solve_batch_stays_cold(kuka):
    hold = [hold_still(rows=6)]
    Q, QD, TAU = trajectory(100)
    warm = vs.HybridDynamics(kuka, 6, warm_start=True)
    cold = vs.HybridDynamics(kuka, 6)
    for threads in (1, 2):
        a = cold.solve_batch(Q, QD, TAU, GRAVITY, hold, threads=threads)
        b = warm.solve_batch(Q, QD, TAU, GRAVITY, hold, threads=threads)
        assert np.array_equal(a.qdd, b.qdd) and np.array_equal(a.nu, b.nu)


@pytest.mark.parametrize("policy", ["ldlt", "rrqr"])
def test_only_svd_has_a_warm_start(kuka, policy):
    with pytest.raises(ValueError, match=r"warm_start: only policy 'svd' starts warm \(this solver's policy is '"
                                         + policy + r"'\)"):
        vs.HybridDynamics(kuka, 6, policy=policy, warm_start=True)
    solver = vs.HybridDynamics(kuka, 6, policy=policy)
    with pytest.raises(ValueError, match="warm_start: only policy 'svd'"):
        solver.warm_start = True
    solver.warm_start = False  # off is what it is
    assert solver.warm_start is False
    with pytest.raises(TypeError):
        vs.HybridDynamics(kuka, 6, warm_start="yes")


def test_pickle_and_repr_keep_the_setting(kuka):
    warm = vs.HybridDynamics(kuka, 6, warm_start=True)
    assert "warm start" in repr(warm) and "warm start" not in repr(vs.HybridDynamics(kuka, 6))
    again = pickle.loads(pickle.dumps(warm))
    assert again.warm_start and again.policy == "svd"
    # A pickle of six fields (made before warm_start existed) still loads, cold.
    old = vs.HybridDynamics.__new__(vs.HybridDynamics)
    old.__setstate__((kuka, 6, "svd", 1e-11, 1e-6, False))
    assert old.warm_start is False and old.rows == 6
