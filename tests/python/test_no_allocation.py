"""No heap allocation inside the C++ compute while Python calls it.

ctest runs this file with tests/support/no_allocation.cpp (the C++ tests' counting allocator) preloaded
into the interpreter; the module finds that counter and reads it around each compute() it makes
(src/python/module.cpp). The conversions around compute may allocate; compute itself must not.
"""

import os

import numpy as np
import pytest

import vereshchagin as vs
from conftest import GRAVITY, REGULAR_Q, hold_still, random_states

debug = vs._debug

# ctest says it preloaded the counter: then a missing counter is a failure, not a skip.
REQUIRED = os.environ.get("VERESHCHAGIN_REQUIRE_ALLOCATION_COUNTER") == "1"
pytestmark = pytest.mark.skipif(not REQUIRED and not debug.allocation_counter_loaded(),
                                reason="run by ctest with the allocation counter preloaded (python.no_allocation)")


def test_the_counter_is_loaded():
    assert debug.allocation_counter_loaded()


def test_the_counter_sees_allocations():
    assert debug.counts_malloc()  # malloc too, not only operator new: Eigen allocates with malloc
    assert debug.count_allocations(lambda: bytearray(1 << 20)) >= 1
    assert debug.count_allocations(lambda: np.empty(100000)) >= 1


@pytest.mark.parametrize("policy", ["svd", "ldlt", "rrqr"])
def test_solve_and_batch_do_not_allocate_in_compute(kuka, torso, policy):
    constraints = [hold_still(rows=6)]
    solver = vs.HybridDynamics(kuka, 6, policy=policy)
    debug.reset()
    for q in (REGULAR_Q, np.zeros(7), 1e-8 * REGULAR_Q):  # regular, singular, near singular
        solver.solve(q, REGULAR_Q, REGULAR_Q, GRAVITY, constraints)
    Q, QD, TAU = random_states(7, 200)
    solver.solve_batch(Q, QD, TAU, GRAVITY, constraints, threads=2)
    tree = vs.HybridDynamics(torso, 5, policy=policy)
    tree_constraints = [hold_still("left_tool0", rows=3), hold_still("right_tool0", "link", rows=2, kind="classical")]
    Q9, QD9, TAU9 = random_states(9, 50)
    tree.solve_batch(Q9, QD9, TAU9, GRAVITY, tree_constraints, threads=1)
    tree.solve(Q9[0], QD9[0], TAU9[0], GRAVITY, tree_constraints, wrenches=[vs.Wrench("head", "link", np.ones(6))])
    assert debug.compute_calls() == 3 + 200 + 50 + 1  # every compute was measured
    assert debug.compute_allocations() == 0


def test_warm_start_does_not_allocate_in_compute(kuka):
    constraints = [hold_still(rows=6)]
    solver = vs.HybridDynamics(kuka, 6, warm_start=True)
    debug.reset()
    for k in range(50):  # near calls start warm, the jump to the stretched pose and back cold
        q = REGULAR_Q + 1e-3 * k if k != 25 else np.zeros(7)
        solver.solve(q, REGULAR_Q, REGULAR_Q, GRAVITY, constraints)
    solver.warm_start = False
    solver.solve(REGULAR_Q, REGULAR_Q, REGULAR_Q, GRAVITY, constraints)
    assert debug.compute_calls() == 51
    assert debug.compute_allocations() == 0
