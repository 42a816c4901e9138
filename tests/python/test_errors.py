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
    # A part of a part still knows the file's links (it said "unknown link 'tool0' (not in kuka_lwr.urdf)").
    wrist = kuka.chain("link_2", "link_7")
    with pytest.raises(KeyError) as e:
        wrist.fk(np.zeros(5), "tool0")
    assert message(e) == "link: link 'tool0' is not part of the chain 'link_2' -> 'link_7'"
    with pytest.raises(KeyError) as e:
        kuka.subtree("link_3").on_base("planar").fk(np.zeros(7), "link_1")
    assert message(e).startswith("link: link 'link_1' is not part of ")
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


# --- overflow, numbers that are not real, arguments named right ------------------------------------------------

OVERFLOW = "the results are not finite numbers: the task's values are too extreme to solve"


def two_link_urdf(origin="0.3 0 0", axis="0 0 1"):
    inertial = ("<inertial><mass value='1'/><origin xyz='0.1 0 0'/>"
                "<inertia ixx='0.01' iyy='0.01' izz='0.01' ixy='0' ixz='0' iyz='0'/></inertial>")
    limit = "<limit lower='-3' upper='3' effort='10' velocity='1'/>"
    return (f"<robot name='two'><link name='base'/><link name='l1'>{inertial}</link><link name='l2'>{inertial}</link>"
            f"<joint name='j1' type='revolute'><parent link='base'/><child link='l1'/><axis xyz='0 0 1'/>{limit}</joint>"
            f"<joint name='j2' type='revolute'><parent link='l1'/><child link='l2'/><origin xyz='{origin}'/>"
            f"<axis xyz='{axis}'/>{limit}</joint></robot>")


def test_overflowing_algorithms_are_reported_not_returned(kuka):
    # Before, rnea, crba and integrate returned inf or NaN here, and aba blamed the inertias.
    for call in (lambda: kuka.rnea(Z, Z, np.full(7, 1e308)), lambda: kuka.rnea(Z, np.full(7, 1e200), Z),
                 lambda: kuka.integrate(Z, np.full(7, 1e308), 1e308)):
        with pytest.raises(ValueError) as e:
            call()
        assert message(e) == OVERFLOW
    far = vs.Model.from_urdf(two_link_urdf(origin="1e300 0 0"))
    for call in (lambda: far.crba([0.3, 0.5]), lambda: far.aba([0.3, 0.5], [0, 0], [0, 0])):
        with pytest.raises(ValueError) as e:
            call()
        assert message(e) == OVERFLOW


def test_overflowing_directions_are_not_a_singular_task(kuka):
    # The coupling matrix overflows: before, its row was dropped as lost and the solve "succeeded".
    big = vs.Constraint("link_7", "base", "spatial", np.array([1e300, 0, 0, 0, 0, 0]), [1.0])
    with pytest.raises(ValueError) as e:
        vs.HybridDynamics(kuka, 1).solve(REGULAR_Q, Z, Z, GRAVITY, [big])
    assert message(e) == OVERFLOW


def test_an_axis_whose_norm_overflows_is_a_direction():
    # (0, 0, 1e200) used to be normalised to zero: M = 0 and a Jacobian of zeros, without an error.
    big, unit = vs.Model.from_urdf(two_link_urdf(axis="0 0 1e200")), vs.Model.from_urdf(two_link_urdf())
    q = np.array([0.3, 0.5])
    assert np.array_equal(big.crba(q), unit.crba(q))
    assert np.array_equal(big.jacobian(q, "l2", "base"), unit.jacobian(q, "l2", "base"))


@pytest.mark.parametrize("bad,dtype", [(np.full(7, 1 + 2j), "complex128"), (np.ones(7, dtype=bool), "bool"),
                                       (["1"] * 7, "<U1")])
def test_arrays_that_are_not_real_numbers_are_refused(kuka, solver, bad, dtype):
    # numpy's cast would drop the imaginary part (with a warning only) or read booleans and strings as numbers.
    with pytest.raises(TypeError) as e:
        kuka.aba(bad, Z, Z)
    assert message(e) == f"q: expected real numbers, got an array of {dtype}"
    with pytest.raises(TypeError) as e:
        vs.Constraint("link_7", "base", "spatial", np.resize(np.asarray(bad), 6))
    assert message(e) == f"directions: expected real numbers, got an array of {dtype}"
    with pytest.raises(TypeError) as e:
        solver.solve_batch(np.resize(np.asarray(bad), (3, 7)), None, None, GRAVITY, [hold_still()])
    assert message(e) == f"Q: expected real numbers, got an array of {dtype}"
    with pytest.raises(TypeError, match=r"^gravity: expected real numbers, got an array of bool$"):
        solver.solve(Z, Z, Z, (True, False, False), [hold_still()])
    # Integers are numbers.
    assert np.array_equal(kuka.aba(np.zeros(7, dtype=np.int32), Z, Z), kuka.aba(Z, Z, Z))


def test_huge_integers_and_wrong_types_name_their_field(kuka, solver):
    huge = 2**70
    with pytest.raises(KeyError) as e:
        kuka.fk(Z, huge)
    assert message(e) == f"link: link index {huge} out of range (the model has 8 links)"
    with pytest.raises(KeyError) as e:
        kuka.link_name(2**64)
    assert message(e) == f"link: link index {2**64} out of range (the model has 8 links)"
    with pytest.raises(KeyError) as e:
        solver.solve(Z, Z, Z, GRAVITY, [vs.Constraint(huge, "base", "spatial", np.eye(6))])
    assert message(e) == f"constraints[0].link: link index {huge} out of range (the model has 8 links)"
    for value, error, text in (("x", TypeError, "expected a number, got str"), (None, TypeError, "expected a number, got NoneType"),
                               (True, TypeError, "expected a number, got bool"),
                               (2**1100, ValueError, "not a finite number (too large for a double)")):
        with pytest.raises(error) as e:
            vs.Model.from_urdf(robot("kuka_lwr.urdf"), rotor_inertia={"joint_a1": value})
        assert message(e) == f"rotor_inertia['joint_a1']: {text}"
    # A numpy number is a number: its rotor inertia lands on joint_a1's diagonal entry of M.
    with_rotor = vs.Model.from_urdf(robot("kuka_lwr.urdf"), rotor_inertia={"joint_a1": np.float32(0.5)})
    bare = vs.Model.from_urdf(robot("kuka_lwr.urdf"))
    assert abs(with_rotor.crba(REGULAR_Q)[0, 0] - bare.crba(REGULAR_Q)[0, 0] - 0.5) < 1e-12


def test_numpy_integers_are_link_indices_and_numpy_booleans_are_not_numbers(kuka, solver):
    # An index from numpy (np.arange, np.argmax) is an index like a Python int.
    for index in (np.int64(7), np.int32(7), np.uint8(7)):
        assert kuka.link_name(index) == "link_7"
        assert np.array_equal(kuka.fk(REGULAR_Q, index), kuka.fk(REGULAR_Q, 7))
        held = vs.Constraint(index, "base_aligned", "spatial", np.eye(6))
        assert type(held.link) is int and held.link == 7
        assert np.array_equal(solver.solve(REGULAR_Q, Z, Z, GRAVITY, [held]).qdd,
                              solver.solve(REGULAR_Q, Z, Z, GRAVITY, [hold_still()]).qdd)
    with pytest.raises(KeyError) as e:
        kuka.fk(Z, np.int64(-1))
    assert message(e) == "link: link index -1 out of range (the model has 8 links)"
    # numpy's bool is no link and no rotor inertia (it converts to 1.0 or 1 without a word).
    with pytest.raises(TypeError) as e:
        kuka.fk(Z, np.True_)
    assert message(e) == "link: expected a link name (str) or index (int), got numpy.bool_"
    with pytest.raises(TypeError) as e:
        vs.Constraint(np.True_, "base", "spatial", np.eye(6))
    assert message(e) == "link: expected a link name (str) or index (int), got numpy.bool_"
    with pytest.raises(TypeError) as e:
        vs.Model.from_urdf(robot("kuka_lwr.urdf"), rotor_inertia={"joint_a1": np.True_})
    assert message(e) == "rotor_inertia['joint_a1']: expected a number, got numpy.bool_"


def test_integrate_and_difference_name_the_argument_that_is_wrong():
    flyer = vs.Model.from_urdf(robot("planar_2r.urdf"), root_joint="floating")
    q0 = flyer.neutral_configuration()
    q1 = q0.copy()
    q1[0] = np.nan
    with pytest.raises(ValueError) as e:
        flyer.difference(q0, q1)
    assert message(e) == "q1[0]: not a finite number (nan)"
    with pytest.raises(ValueError) as e:
        flyer.difference(q1, q0)
    assert message(e) == "q0[0]: not a finite number (nan)"
    q1 = q0.copy()
    q1[3] = 2.0  # the quaternion (2, 0, 0, 0)
    with pytest.raises(ValueError, match=r"^q1\[3:7\]: the quaternion \(qw, qx, qy, qz\) has norm 2.0: "):
        flyer.difference(q0, q1)
    v = np.zeros(flyer.nv)
    v[2] = np.inf
    with pytest.raises(ValueError) as e:
        flyer.integrate(q0, v, 0.1)
    assert message(e) == "v[2]: not a finite number (inf)"


def test_a_urdf_path_with_a_nul_is_refused():
    # The file system would read the path up to the NUL: another file than the one named.
    with pytest.raises(ValueError, match="the path contains a NUL character$"):
        vs.Model.from_urdf(robot("kuka_lwr.urdf") + "\0junk")
