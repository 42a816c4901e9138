"""Floating and planar bases from Python (docs/python.md, "Floating and planar bases").

The module's numbers equal `vereshchagin solve --format json` on the tasks with a "base" key, exactly;
q has nq entries and qd, tau nv; the manifold helpers invert each other; bad quaternions and wrong
lengths raise ValueError with the field named.
"""

import pickle

import numpy as np
import pytest

import vereshchagin as vs
from conftest import GRAVITY, TASKS, load_task, robot, run_cli

POLICIES = ["svd", "ldlt", "rrqr"]


def six_rows(link="link_7"):
    return [vs.Constraint(link, "base_aligned", "spatial", np.eye(6), np.zeros(6))]


@pytest.mark.parametrize("policy", POLICIES)
@pytest.mark.parametrize("task_name,base,rank", [("kuka_floating_stretched.json", "floating", 6),
                                                 ("kuka_planar_stretched.json", "planar", 4)])
def test_base_tasks_equal_cli(task_name, base, rank, policy):
    expected = run_cli(robot("kuka_lwr.urdf"), TASKS / task_name, policy, [])
    model = vs.Model.from_urdf(robot("kuka_lwr.urdf")).chain("link_0", "link_7").on_base(base)
    task = load_task(task_name)
    q = np.array(task["q"]) if "q" in task else model.neutral_configuration()
    solver = vs.HybridDynamics(model, 6, policy=policy)
    r = solver.solve(q, None, None, GRAVITY, six_rows())
    assert model.joint_names == expected["joints"]
    assert model.configuration_names == expected["configuration"]
    assert model.movable_joint_names == expected["movable_joints"]
    assert r.qdd.tolist() == expected["qdd"]
    assert r.tau_constraint.tolist() == expected["tau_constraint"]
    assert r.nu.tolist() == expected["nu"]
    report = solver.singularity_report()
    assert report["rank"] == rank == expected["singularity"]["rank"]
    assert report["rank_by_joint"] == expected["singularity"]["rank_by_joint"]


def test_sizes_names_and_loader_option():
    loaded = vs.Model.from_urdf(robot("kuka_lwr.urdf"), root_joint="floating")
    assert (loaded.nq, loaded.nv, loaded.dof) == (14, 13, 13)
    assert loaded.configuration_names[:7] == ["root_joint." + c for c in ("x", "y", "z", "qw", "qx", "qy", "qz")]
    assert loaded.joint_names[:6] == ["root_joint." + c for c in ("vx", "vy", "vz", "wx", "wy", "wz")]
    assert loaded.link_names[0] == "world"
    # joint_index is the joint's entry of q (it returned the entry of qd: 6, which is root_joint.qz in q).
    assert loaded.joint_index("joint_a1") == loaded.configuration_names.index("joint_a1") == 7
    assert loaded.joint_index("root_joint") == 0
    planar = vs.Model.from_urdf(robot("kuka_lwr.urdf"), root_joint="planar")
    assert (planar.nq, planar.nv) == (10, 10)
    mobile = vs.Model.from_urdf(robot("kuka_lwr_mobile.urdf"))
    assert mobile.movable_joint_names[0] == "base_planar" and mobile.nv == 10
    biped = vs.Model.from_urdf(robot("biped.urdf"), root_joint="floating")
    assert (biped.nq, biped.nv) == (20, 19)


def test_manifold_helpers_invert_each_other():
    model = vs.Model.from_urdf(robot("biped.urdf"), root_joint="floating")
    rng = np.random.default_rng(4)
    for seed in range(5):
        q = model.random_configuration(seed=seed)
        assert abs(np.linalg.norm(q[3:7]) - 1.0) < 1e-15
        v = rng.standard_normal(model.nv)
        q1 = model.integrate(q, v, 0.25)
        assert abs(np.linalg.norm(q1[3:7]) - 1.0) < 1e-15
        np.testing.assert_allclose(model.difference(q, q1), 0.25 * v, atol=1e-12)
    q0 = model.neutral_configuration()
    assert q0[3] == 1.0 and np.count_nonzero(q0) == 1


def test_floating_pickle_round_trip():
    model = vs.Model.from_urdf(robot("kuka_lwr.urdf"), root_joint="floating")
    copy = pickle.loads(pickle.dumps(model))
    assert copy.configuration_names == model.configuration_names
    q = model.random_configuration(seed=1)
    qd = np.linspace(-1, 1, model.nv)
    tau = np.zeros(model.nv)
    assert copy.aba(q, qd, tau).tolist() == model.aba(q, qd, tau).tolist()


def test_floating_bad_input():
    model = vs.Model.from_urdf(robot("kuka_lwr.urdf"), root_joint="floating")
    solver = vs.HybridDynamics(model, 6)
    q = model.neutral_configuration()
    bad = q.copy()
    bad[3] = 1.1
    with pytest.raises(ValueError, match=r"q\[3:7\]: the quaternion \(qw, qx, qy, qz\) has norm 1.1"):
        solver.solve(bad, None, None, GRAVITY, six_rows())
    with pytest.raises(ValueError, match=r"q: expected 14 numbers, got 13 \(one per configuration coordinate"):
        model.fk(np.zeros(13))
    with pytest.raises(ValueError, match=r"qd: expected 13 numbers, got 14 \(one per velocity coordinate"):
        model.aba(q, np.zeros(14), np.zeros(13))
    with pytest.raises(ValueError, match=r"root_joint: unknown root joint 'flying'"):
        vs.Model.from_urdf(robot("kuka_lwr.urdf"), root_joint="flying")
    with pytest.raises(ValueError, match=r"base: a floating root joint needs a new root link 'world'"):
        model.on_base("floating")
    batch = np.tile(q, (3, 1))
    batch[2, 3] = 0.5
    with pytest.raises(ValueError, match=r"Q\[2, 3:7\]: the quaternion"):
        solver.solve_batch(batch, None, None, GRAVITY, six_rows(), threads=2)
