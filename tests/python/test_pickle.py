"""Model, Constraint, Wrench and HybridDynamics survive pickling (what multiprocessing and Dask do),
and the unpickled objects give bit-identical results."""

import multiprocessing
import pickle

import numpy as np

import vereshchagin as vs
from conftest import GRAVITY, REGULAR_Q, hold_still, robot


def test_model_round_trip(kuka):
    copy = pickle.loads(pickle.dumps(kuka))
    assert repr(copy) == repr(kuka) and copy.link_names == kuka.link_names and copy.source == kuka.source
    rng = np.random.default_rng(1)
    q, qd, tau = rng.uniform(-1, 1, (3, 7))
    assert np.array_equal(copy.crba(q), kuka.crba(q))
    assert np.array_equal(copy.fk(q), kuka.fk(q))
    constraints = [hold_still(rows=6), vs.Constraint("link_4", "link", "classical", [0, 0, 0, 1, 0, 0], [0.5])]
    a = vs.HybridDynamics(kuka, 7, policy="rrqr").solve(q, qd, tau, GRAVITY, constraints)
    b = vs.HybridDynamics(copy, 7, policy="rrqr").solve(q, qd, tau, GRAVITY, constraints)
    for field in ("qdd", "nu", "tau_constraint", "unmet", "constraint_wrenches", "link_accelerations"):
        assert np.array_equal(getattr(a, field), getattr(b, field)), field
    # A chain remembers what it was cut from: the same message for a link of the full robot.
    try:
        vs.HybridDynamics(copy, 1).solve(q, qd, tau, GRAVITY, [hold_still("tool0", rows=1)])
    except KeyError as e:
        assert "link 'tool0' is not part of the chain 'link_0' -> 'link_7'" in e.args[0]
    else:
        raise AssertionError("tool0 is not part of the chain")


def test_nonphysical_model_round_trip():
    kdl = vs.Model.from_urdf(robot("kuka_lwr_kdl.urdf"), allow_nonphysical_inertia=True, rotor_inertia={"joint_a1": 3.19})
    copy = pickle.loads(pickle.dumps(kdl, protocol=pickle.HIGHEST_PROTOCOL))
    assert np.array_equal(copy.crba(REGULAR_Q), kdl.crba(REGULAR_Q))


def test_constraint_wrench_and_solver_round_trip(kuka):
    c = vs.Constraint("link_7", "base_aligned", "classical", np.eye(6)[:, :3], [0.1, -0.2, 0.3])
    c2 = pickle.loads(pickle.dumps(c))
    assert (c2.link, c2.frame, c2.kind, c2.rows) == ("link_7", "base_aligned", "classical", 3)
    assert np.array_equal(c2.directions, c.directions) and np.array_equal(c2.acceleration_energy, c.acceleration_energy)
    w2 = pickle.loads(pickle.dumps(vs.Wrench(7, "link", [1, 2, 3, 4, 5, 6])))
    assert (w2.link, w2.frame, w2.wrench.tolist()) == (7, "link", [1, 2, 3, 4, 5, 6])
    solver = vs.HybridDynamics(kuka, 3, policy="ldlt", near_singular=1e-4, damped=True)
    copy = pickle.loads(pickle.dumps(solver))
    assert (copy.policy, copy.rows, copy.thresholds) == ("ldlt", 3, {"lost": 1e-11, "near_singular": 1e-4, "damped": True})
    a = solver.solve(REGULAR_Q, None, None, GRAVITY, [c])
    b = copy.solve(REGULAR_Q, None, None, GRAVITY, [c2])
    assert np.array_equal(a.qdd, b.qdd) and np.array_equal(a.nu, b.nu)


def _solve_in_child(args):
    model, constraint, q = args
    return vs.HybridDynamics(model, constraint.rows).solve(q, None, None, GRAVITY, [constraint]).qdd


def test_multiprocessing_ships_the_model(kuka):
    c = hold_still(rows=3)
    with multiprocessing.get_context("spawn").Pool(1) as pool:
        child = pool.map(_solve_in_child, [(kuka, c, REGULAR_Q)])[0]
    assert np.array_equal(child, vs.HybridDynamics(kuka, 3).solve(REGULAR_Q, None, None, GRAVITY, [c]).qdd)
