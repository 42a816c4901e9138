"""Every class of bad input raises the named exception with the command-line program's words
(tests/cli/CMakeLists.txt, docs/task-format.md), and nothing crashes or returns NaN."""

import numpy as np
import pytest

import vereshchagin as vs
from conftest import GRAVITY, REGULAR_Q, ROBOTS, SOURCE_DIR, hold_still, robot

Z = np.zeros(7)


@pytest.fixture()
def solver(kuka):
    return vs.HybridDynamics(kuka, 6)


def message(excinfo):
    return excinfo.value.args[0]  # (str() of a KeyError adds quotes)


# --- joint-space arrays, gravity ------------------------------------------------------------------------


def test_wrong_lengths(solver):
    with pytest.raises(ValueError) as e:
        solver.solve(np.zeros(5), Z, Z, GRAVITY, [hold_still()])
    assert message(e) == "q: expected 7 numbers, got 5 (one per movable joint of the model)"
    with pytest.raises(ValueError, match=r"^qd: expected an array of 7 numbers, got an array of shape \(7, 1\)$"):
        solver.solve(Z, np.zeros((7, 1)), Z, GRAVITY, [hold_still()])
    with pytest.raises(ValueError, match=r"^tau: expected an array of 7 numbers, got str$"):
        solver.solve(Z, Z, "seven", GRAVITY, [hold_still()])
    with pytest.raises(ValueError, match=r"^gravity: expected 3 numbers, got 2 \(\[gx, gy, gz\]\)$"):
        solver.solve(Z, Z, Z, (0, -9.81), [hold_still()])
    with pytest.raises(ValueError, match=r"^q: expected an array of 7 numbers, got None$"):
        solver.solve(None, Z, Z, GRAVITY, [hold_still()])


@pytest.mark.parametrize("field,position", [("q", 0), ("qd", 1), ("tau", 2)])
@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_joint_entries(solver, field, position, bad):
    args = [Z.copy(), Z.copy(), Z.copy()]
    args[position][3] = bad
    with pytest.raises(ValueError) as e:
        solver.solve(*args, GRAVITY, [hold_still()])
    assert message(e) == f"{field}[3]: not a finite number ({'nan' if np.isnan(bad) else ('inf' if bad > 0 else '-inf')})"


def test_non_finite_gravity_and_algorithms(kuka, solver):
    with pytest.raises(ValueError, match=r"^gravity\[2\]: not a finite number \(nan\)$"):
        solver.solve(Z, Z, Z, (0, 0, float("nan")), [hold_still()])
    with pytest.raises(ValueError, match=r"^q\[6\]: not a finite number \(inf\)$"):
        kuka.crba(np.array([0, 0, 0, 0, 0, 0, np.inf]))
    with pytest.raises(ValueError, match=r"^qdd\[0\]: not a finite number \(nan\)$"):
        kuka.rnea(Z, Z, np.array([np.nan, 0, 0, 0, 0, 0, 0]))
    with pytest.raises(ValueError, match=r"^qd: expected 7 numbers, got 6"):
        kuka.aba(Z, np.zeros(6), Z)


def test_overflow_is_reported_not_returned(solver):
    with pytest.raises(ValueError, match="the results are not finite numbers: the task's values are too extreme to solve"):
        solver.solve(Z, np.full(7, 1e200), Z, GRAVITY, [hold_still()])


# --- links, frames, kinds, directions -------------------------------------------------------------------------


def test_unknown_links(kuka, solver):
    with pytest.raises(KeyError) as e:
        solver.solve(Z, Z, Z, GRAVITY, [hold_still("link_9")])
    assert message(e) == f"constraints[0].link: unknown link 'link_9' (not in {robot('kuka_lwr.urdf')})"
    with pytest.raises(KeyError) as e:
        solver.solve(Z, Z, Z, GRAVITY, [hold_still("tool0")])
    assert message(e) == "constraints[0].link: link 'tool0' is not part of the chain 'link_0' -> 'link_7'"
    with pytest.raises(KeyError) as e:
        solver.solve(Z, Z, Z, GRAVITY, [hold_still()], wrenches=[vs.Wrench(42, "link", np.zeros(6))])
    assert message(e) == "wrenches[0].link: link index 42 out of range (the model has 8 links)"
    with pytest.raises(KeyError, match="link: unknown link 'hand'"):
        kuka.jacobian(Z, "hand", "base")
    with pytest.raises(KeyError, match="root: unknown link 'pelvis'"):
        kuka.subtree("pelvis")
    with pytest.raises(ValueError, match="tip: no chain from link 'link_4' to link 'link_2'"):
        kuka.chain("link_4", "link_2")
    with pytest.raises(KeyError, match="joint: joint 'joint_tool0' is fixed"):
        vs.Model.from_urdf(robot("kuka_lwr.urdf")).joint_index("joint_tool0")
    with pytest.raises(TypeError, match=r"link: expected a link name \(str\) or index \(int\), got float"):
        vs.Constraint(7.0, "base", "spatial", np.eye(6))


def test_frames_and_kinds(kuka):
    with pytest.raises(ValueError) as e:
        vs.Constraint("link_7", "world", "spatial", np.eye(6))
    assert message(e) == "frame: unknown frame 'world' (expected base, link or base_aligned)"
    with pytest.raises(ValueError) as e:
        vs.Constraint("link_7", "base", "inertial", np.eye(6))
    assert message(e) == "kind: unknown acceleration 'inertial' (expected spatial or classical)"
    with pytest.raises(ValueError, match=r"^frame: unknown frame 'body'"):
        kuka.jacobian(Z, "link_7", "body")
    with pytest.raises(ValueError, match=r"^frame: unknown frame 'World'"):
        vs.Wrench("link_7", "World", np.zeros(6))


def test_directions_and_energies():
    with pytest.raises(ValueError, match=r"^directions: expected an array of shape \(6, m\).*got shape \(3, 6\)$"):
        vs.Constraint("link_7", "base", "spatial", np.eye(6)[:3])
    with pytest.raises(ValueError, match=r"^directions: expected at least one direction"):
        vs.Constraint("link_7", "base", "spatial", np.zeros((6, 0)))
    with pytest.raises(ValueError) as e:
        vs.Constraint("link_7", "base", "spatial", np.array([[1, 0], [0, 0], [0, 0], [0, 0], [0, 0], [0, 0]]))
    assert message(e) == "directions[:, 1]: zero direction (a constraint direction must be a non-zero unit force)"
    bad = np.eye(6)
    bad[2, 4] = np.nan
    with pytest.raises(ValueError, match=r"^directions\[2, 4\]: not a finite number \(nan\)$"):
        vs.Constraint("link_7", "base", "spatial", bad)
    with pytest.raises(ValueError) as e:
        vs.Constraint("link_7", "base", "spatial", np.eye(6)[:, :3], [0, 0])
    assert message(e) == "acceleration_energy: expected 3 numbers, got 2 (one per direction)"
    with pytest.raises(ValueError, match=r"^acceleration_energy\[1\]: not a finite number \(inf\)$"):
        vs.Constraint("link_7", "base", "spatial", np.eye(6)[:, :3], [0, np.inf, 0])
    with pytest.raises(ValueError, match=r"^wrench: expected 6 numbers, got 5"):
        vs.Wrench("link_7", "base", np.zeros(5))


# --- the solver ---------------------------------------------------------------------------------------------------


def test_solver_arguments(kuka, solver):
    with pytest.raises(ValueError) as e:
        solver.solve(Z, Z, Z, GRAVITY, [hold_still(rows=3)])
    assert message(e) == "constraints: 3 rows in total, but the solver was made for 6 (HybridDynamics(model, rows=6))"
    with pytest.raises(ValueError) as e:
        vs.HybridDynamics(kuka, 6, policy="qr")
    assert message(e) == "policy: unknown policy 'qr' (expected svd, ldlt or rrqr)"
    with pytest.raises(ValueError, match=r"^rows: HybridDynamics: negative constraint count \(-1\)$"):
        vs.HybridDynamics(kuka, -1)
    with pytest.raises(ValueError, match=r"^lost: expected a relative threshold in \[0, 1\), got nan$"):
        vs.HybridDynamics(kuka, 6, lost=float("nan"))
    with pytest.raises(ValueError, match=r"^near_singular: expected a relative threshold in \[lost, 1\)"):
        vs.HybridDynamics(kuka, 6, lost=1e-6, near_singular=1e-9)
    with pytest.raises(TypeError, match=r"^constraints\[1\]: expected a vereshchagin.Constraint, got dict$"):
        solver.solve(Z, Z, Z, GRAVITY, [hold_still(rows=3), {"link": "link_7"}])
    fresh = vs.HybridDynamics(kuka, 6)
    with pytest.raises(ValueError, match="^singularity_report: no solution to report on"):
        fresh.singularity_report()
    # A failed solve leaves no stale report behind.
    solver.solve(Z, Z, Z, GRAVITY, [hold_still()])
    with pytest.raises(ValueError):
        solver.solve(Z, Z, np.full(7, np.nan), GRAVITY, [hold_still()])
    with pytest.raises(ValueError, match="^singularity_report: no solution"):
        solver.singularity_report()


def test_batch_arguments(solver):
    Q = np.zeros((30, 7))
    with pytest.raises(ValueError, match=r"^Q: expected an array of shape \(N, 7\) .*got shape \(30, 6\)$"):
        solver.solve_batch(np.zeros((30, 6)), None, None, GRAVITY, [hold_still()])
    with pytest.raises(ValueError, match=r"^QD: expected an array of shape \(30, 7\) like Q .*got shape \(29, 7\)$"):
        solver.solve_batch(Q, np.zeros((29, 7)), None, GRAVITY, [hold_still()])
    bad = Q.copy()
    bad[17, 3] = np.nan
    bad[25, 1] = np.inf
    for threads in (1, 2):  # the first bad state, whichever thread meets it
        with pytest.raises(ValueError) as e:
            solver.solve_batch(bad, None, None, GRAVITY, [hold_still()], threads=threads)
        assert message(e) == "Q[17, 3]: not a finite number (nan)"
    with pytest.raises(ValueError, match=r"^TAU\[4, 0\]: not a finite number \(-inf\)$"):
        TAU = np.zeros((30, 7))
        TAU[4, 0] = -np.inf
        solver.solve_batch(Q, None, TAU, GRAVITY, [hold_still()], threads=2)
    with pytest.raises(ValueError, match=r"^threads: expected a number of threads >= 1 \(0: one per core\), got -2$"):
        solver.solve_batch(Q, None, None, GRAVITY, [hold_still()], threads=-2)
    with pytest.raises(ValueError, match="^constraints: 3 rows in total, but the solver was made for 6"):
        solver.solve_batch(Q, None, None, GRAVITY, [hold_still(rows=3)])


# --- URDF ----------------------------------------------------------------------------------------------------------


def test_urdf_errors():
    with pytest.raises(FileNotFoundError) as e:
        vs.Model.from_urdf("robots/no_such_robot.urdf")
    assert message(e) == "robots/no_such_robot.urdf: file not found"
    with pytest.raises(ValueError) as e:
        vs.Model.from_urdf(robot("malformed/negative_mass.urdf"))
    assert message(e).startswith(robot("malformed/negative_mass.urdf") + ": ") and "link_1" in message(e)
    assert "allow_nonphysical_inertia=True" in message(e)
    with pytest.raises(ValueError, match=r"^<string>: "):
        vs.Model.from_urdf("<robot name='r'><link name='a'/><joint name='j' type='revolute'><parent link='a'/></joint></robot>")
    with pytest.raises(ValueError, match="joint 'joint_1' moves no mass"):
        vs.Model.from_urdf(robot("malformed/massless_leaf.urdf"), allow_nonphysical_inertia=True)
    with pytest.raises(ValueError, match=r"rotor_inertia\['joint_a1'\]: not a finite number \(nan\)"):
        vs.Model.from_urdf(robot("kuka_lwr.urdf"), rotor_inertia={"joint_a1": float("nan")})
    with pytest.raises(ValueError, match="no_such_joint"):
        vs.Model.from_urdf(robot("kuka_lwr.urdf"), rotor_inertia={"no_such_joint": 1.0})


def test_indefinite_mass_matrix_is_reported():
    path = str(SOURCE_DIR / "tests" / "cli" / "robots" / "indefinite_two_link.urdf")
    model = vs.Model.from_urdf(path, allow_nonphysical_inertia=True)
    solver = vs.HybridDynamics(model, 0)
    expected = (f"{path}: the mass matrix is not positive definite at this configuration (the articulated inertia of "
                f"joint 'joint_2' is not positive): the inertias are not physical")
    with pytest.raises(ValueError) as e:
        solver.solve(np.zeros(2), None, None, GRAVITY, [])
    assert message(e) == expected
    with pytest.raises(ValueError) as e:
        solver.solve_batch(np.zeros((3, 2)), None, None, GRAVITY, [], threads=2)
    assert message(e) == "state 0: " + expected
    with pytest.raises(ValueError, match="the mass matrix is not positive definite"):
        model.aba(np.zeros(2), np.zeros(2), np.zeros(2))
