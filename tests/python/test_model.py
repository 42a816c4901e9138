"""Model: loading, names and indices, chains and subtrees, and fk/jacobian/rnea/crba/aba against
each other and against closed forms."""

import numpy as np
import pytest

import vereshchagin as vs
from conftest import REGULAR_Q, ROBOTS, robot


def test_names_and_indices(kuka_full, kuka, torso):
    assert (kuka_full.dof, kuka_full.link_count, kuka_full.root_link) == (7, 9, "link_0")
    assert kuka_full.joint_names == [f"joint_a{k}" for k in range(1, 8)]
    assert kuka_full.link_names[-1] == "tool0" and kuka_full.tip_links == ["tool0"]
    assert abs(kuka_full.total_mass - 16.0) < 1e-12  # `vereshchagin info`: total mass 16 kg
    assert kuka_full.link_index("link_4") == 4 and kuka_full.link_name(4) == "link_4"
    assert kuka_full.joint_index("joint_a3") == 2
    assert (kuka.dof, kuka.link_count) == (7, 8)
    assert "the chain 'link_0' -> 'link_7'" in repr(kuka)
    assert (torso.dof, torso.link_count, torso.root_link) == (9, 13, "torso")
    assert torso.joint_names[:2] == ["waist_joint", "left_shoulder_joint"]
    assert sorted(torso.tip_links) == ["head", "left_tool0", "right_tool0"]
    arm = torso.subtree("left_shoulder_link")
    assert (arm.root_link, arm.dof, arm.link_count) == ("left_shoulder_link", 3, 5)


def test_from_string_and_pathlike(kuka_full):
    text = (ROBOTS / "planar_2r.urdf").read_text()
    from_text = vs.Model.from_urdf(text)
    from_path = vs.Model.from_urdf(ROBOTS / "planar_2r.urdf")  # os.PathLike
    assert from_text.source == "<string>" and from_path.source.endswith("planar_2r.urdf")
    q = np.array([0.3, -0.7])
    assert np.array_equal(from_text.crba(q), from_path.crba(q))


def test_rotor_inertia_adds_to_the_diagonal():
    plain = vs.Model.from_urdf(robot("planar_2r.urdf"))
    joint = plain.joint_names[1]
    geared = vs.Model.from_urdf(robot("planar_2r.urdf"), rotor_inertia={joint: 0.25})
    q = np.array([0.2, 0.4])
    diff = geared.crba(q) - plain.crba(q)
    assert diff[1, 1] == pytest.approx(0.25, abs=1e-15)
    assert np.count_nonzero(np.abs(diff) > 1e-15) == 1


def test_planar_2r_closed_form():
    """robots/README.md: at q = 0, M = [[2.51333, 0.61333], [0.61333, 0.21333]], G = (21.0915, 3.924)."""
    arm = vs.Model.from_urdf(robot("planar_2r.urdf"))
    q = np.zeros(2)
    np.testing.assert_allclose(arm.crba(q), [[2.51333, 0.61333], [0.61333, 0.21333]], atol=1e-5)
    np.testing.assert_allclose(arm.rnea(q, q, q, gravity=(0, -9.81, 0)), [21.0915, 3.924], atol=1e-4)
    # tests/cli: a 10 N upward push on tool0 gives these accelerations.
    push = vs.Wrench("tool0", "base_aligned", [0, 10, 0, 0, 0, 0])
    np.testing.assert_allclose(arm.aba(q, q, q, gravity=(0, -9.81, 0), wrenches=[push]), [-19.7466667, 75.8779167], atol=1e-6)


def test_dynamics_agree(kuka):
    rng = np.random.default_rng(3)
    q, qd, qdd = rng.uniform(-1, 1, (3, 7))
    g = (0.0, 0.0, -9.81)
    tau = kuka.rnea(q, qd, qdd, g)
    np.testing.assert_allclose(kuka.aba(q, qd, tau, g), qdd, atol=1e-10)           # ABA inverts RNEA
    mass = kuka.crba(q)
    assert np.array_equal(mass, mass.T) and np.all(np.linalg.eigvalsh(mass) > 0)
    bias = kuka.rnea(q, qd, np.zeros(7), g)
    np.testing.assert_allclose(mass @ qdd + bias, tau, atol=1e-10)                   # M q̈ + h = τ


def test_fk_and_jacobian(kuka_full):
    q = REGULAR_Q
    poses = kuka_full.fk(q)
    assert poses.shape == (9, 4, 4)
    assert np.array_equal(poses[0], np.eye(4))                 # the root
    tool = kuka_full.fk(q, "tool0")
    assert np.array_equal(tool, poses[8])
    np.testing.assert_allclose(tool[:3, :3] @ tool[:3, :3].T, np.eye(3), atol=1e-14)
    stretched = kuka_full.fk(np.zeros(7), "tool0")
    assert abs(stretched[0, 3]) < 1e-15 and abs(stretched[1, 3]) < 1e-15 and stretched[2, 3] > 1.0  # straight up
    # The base_aligned Jacobian's linear rows are d(tool position)/dq: against central differences.
    jac = kuka_full.jacobian(q, "tool0", "base_aligned")
    assert jac.shape == (6, 7)
    h = 1e-6
    for j in range(7):
        dq = np.zeros(7)
        dq[j] = h
        numeric = (kuka_full.fk(q + dq, "tool0")[:3, 3] - kuka_full.fk(q - dq, "tool0")[:3, 3]) / (2 * h)
        np.testing.assert_allclose(jac[:3, j], numeric, atol=1e-8)
    # Joint axes are unit vectors: the angular rows' columns have norm 1.
    np.testing.assert_allclose(np.linalg.norm(jac[3:], axis=0), np.ones(7), atol=1e-14)
    # A link that joints 5-7 do not move: zero columns.
    assert np.count_nonzero(kuka_full.jacobian(q, "link_3", "base")[:, 3:]) == 0
