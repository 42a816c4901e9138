"""The Python module gives exactly the numbers, names and words of `vereshchagin solve --format json`.

Both link the same precompiled solvers, and the JSON writer prints doubles so that they read back
exactly, so every comparison here is ==, not approximate.
"""

import numpy as np
import pytest

import vereshchagin as vs
from conftest import TASKS, Problem, load_task, robot, run_cli

CASES = [
    # (robot, task, allow_nonphysical_inertia): the KUKA at q = 0 (stretched: rank 3 of 6) and at a
    # regular pose (three sets, three frames, a classical row, moving), the torso tree (both tools; the
    # folded left arm losing one direction), and KDL's test task (rotor inertias, an external wrench).
    ("kuka_lwr.urdf", "kuka_singular.json", False),
    ("kuka_lwr.urdf", "kuka_feasible.json", False),
    ("torso_two_arms.urdf", "tree_two_tools.json", False),
    ("torso_two_arms.urdf", "tree_left_arm_folded.json", False),
    ("kuka_lwr_kdl.urdf", "kdl_vereshchagin_test.json", True),
]
POLICIES = ["svd", "ldlt", "rrqr"]


@pytest.mark.parametrize("policy", POLICIES)
@pytest.mark.parametrize("urdf,task_name,nonphysical", CASES, ids=[c[1].removesuffix(".json") for c in CASES])
def test_solve_equals_cli(urdf, task_name, nonphysical, policy):
    extra = ["--allow-nonphysical-inertia"] if nonphysical else []
    expected = run_cli(robot(urdf), TASKS / task_name, policy, extra)
    p = Problem(robot(urdf), load_task(task_name), allow_nonphysical_inertia=nonphysical)

    solver = vs.HybridDynamics(p.model, p.rows, policy=policy)
    assert solver.policy == expected["policy"]
    r = solver.solve(p.q, p.qd, p.tau, p.gravity, p.constraints, wrenches=p.wrenches)

    assert p.model.joint_names == expected["joints"]
    assert r.qdd.tolist() == expected["qdd"]
    assert r.tau_constraint.tolist() == expected["tau_constraint"]
    assert r.tau_command.tolist() == expected["tau_command"]
    assert r.nu.tolist() == expected["nu"]
    assert len(expected["constraint_wrenches"]) == len(p.constraints)
    for k, w in enumerate(expected["constraint_wrenches"]):
        assert (p.constraints[k].link, p.constraints[k].frame) == (w["link"], w["frame"])
        assert r.constraint_wrenches[k].tolist() == w["wrench"]
    assert p.model.link_names == list(expected["link_accelerations"])
    assert r.link_accelerations.tolist() == list(expected["link_accelerations"].values())

    report = solver.singularity_report()
    assert report == expected["singularity"]  # every field, every word, every number
    assert (r.rank, r.status) == (report["rank"], report["status"])


def test_reference_case_in_words(kuka):
    """The stretched KUKA (docs/singularity.md): the values the CLI tests also check, from Python alone."""
    solver = vs.HybridDynamics(kuka, 6, policy="svd")
    solver.solve(np.zeros(7), np.zeros(7), np.zeros(7), (0, 0, -9.81),
                 [vs.Constraint("link_7", "base_aligned", "spatial", np.eye(6))])
    report = solver.singularity_report()
    assert (report["rank"], report["status"], report["singular_values_source"]) == (3, "singular", "policy")
    assert report["lost_in_words"][0]["lost"] == "linear y, linear z, angular x"
    assert report["lost_in_words"][0]["axis_aligned"] is True
    assert report["rank_by_joint"][0] == 3
    assert abs(report["singular_values"][3]) < 1e-12
    assert report["thresholds"] == {"lost": 1e-11, "near_singular": 1e-6}
