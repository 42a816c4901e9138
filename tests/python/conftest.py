"""Shared fixtures of the Python tests (run by ctest: tests/python/CMakeLists.txt sets the environment).

VERESHCHAGIN_SOURCE_DIR  the repository (robots/, tests/cli/tasks/)
VERESHCHAGIN_CLI         the built `vereshchagin` program (the CLI agreement tests skip without it)
PYTHONPATH               the directory of the built module
"""

import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import vereshchagin as vs

SOURCE_DIR = pathlib.Path(os.environ.get("VERESHCHAGIN_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
TASKS = SOURCE_DIR / "tests" / "cli" / "tasks"
ROBOTS = SOURCE_DIR / "robots"
GRAVITY = (0.0, 0.0, -9.81)


def robot(name):
    return str(ROBOTS / name)


@pytest.fixture(scope="session")
def kuka_full():
    return vs.Model.from_urdf(robot("kuka_lwr.urdf"))


@pytest.fixture(scope="session")
def kuka(kuka_full):
    """The KUKA LWR chain link_0 -> link_7 (7 joints, 8 links), as the reference tasks use it."""
    return kuka_full.chain("link_0", "link_7")


@pytest.fixture(scope="session")
def torso():
    return vs.Model.from_urdf(robot("torso_two_arms.urdf"))


def hold_still(link="link_7", frame="base_aligned", rows=6, kind="spatial"):
    """`rows` of the 6 axes of `link` held still (the reference KUKA task of docs/singularity.md)."""
    return vs.Constraint(link, frame, kind, np.eye(6)[:, :rows], np.zeros(rows))


REGULAR_Q = np.array([0.4, 0.9, 0.3, -1.2, 0.5, 0.8, 0.2])  # tests/cli/tasks/kuka_feasible.json


def random_states(n, count, seed=7):
    rng = np.random.default_rng(seed)
    return (rng.uniform(-2.0, 2.0, (count, n)), rng.uniform(-1.0, 1.0, (count, n)), rng.uniform(-5.0, 5.0, (count, n)))


# --- a task file of the command-line program, in Python ---------------------------------------------------


class Problem:
    """A task file (docs/task-format.md) as the Python API's arguments."""

    def __init__(self, urdf, task, allow_nonphysical_inertia=False):
        self.urdf = urdf
        self.task = task
        full = vs.Model.from_urdf(urdf, allow_nonphysical_inertia=allow_nonphysical_inertia)
        root = task.get("root", full.root_link)
        part = full.chain(root, task["tip"]) if "tip" in task else full.subtree(root)
        if "rotor_inertia" in task:  # the task's per-joint list as the loader's {joint: inertia}
            rotor = dict(zip(part.joint_names, task["rotor_inertia"]))
            full = vs.Model.from_urdf(urdf, allow_nonphysical_inertia=allow_nonphysical_inertia, rotor_inertia=rotor)
            part = full.chain(root, task["tip"]) if "tip" in task else full.subtree(root)
        self.model = part
        n = part.dof
        self.q = np.array(task.get("q", np.zeros(n)), dtype=float)
        self.qd = np.array(task.get("qd", np.zeros(n)), dtype=float)
        self.tau = np.array(task.get("tau", np.zeros(n)), dtype=float)
        self.gravity = tuple(task.get("gravity", GRAVITY))
        self.constraints = [
            vs.Constraint(c["link"], c["frame"], c.get("acceleration", "spatial"), np.array(c["directions"], dtype=float).T,
                          c["acceleration_energy"])
            for c in task.get("constraints", [])
        ]
        self.wrenches = [vs.Wrench(w["link"], w["frame"], w["wrench"]) for w in task.get("external_wrenches", [])]
        self.rows = sum(c.rows for c in self.constraints)


def load_task(name):
    return json.loads((TASKS / name).read_text())


def run_cli(urdf, task_file, policy, extra=()):
    cli = os.environ.get("VERESHCHAGIN_CLI")
    if not cli:
        pytest.skip("VERESHCHAGIN_CLI is not set (the vereshchagin program is not built)")
    out = subprocess.run([cli, "solve", urdf, str(task_file), "--policy", policy, "--format", "json", *extra],
                         capture_output=True, text=True, timeout=60, check=False)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)
