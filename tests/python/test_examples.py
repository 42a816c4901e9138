"""The examples of examples/python refuse bad arguments by name, before any work, and the singularity
walk runs through to its figure (where matplotlib is installed)."""

import os
import pathlib
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR

EXAMPLES = pathlib.Path(SOURCE_DIR) / "examples" / "python"


def run(script, *args):
    return subprocess.run([sys.executable, str(EXAMPLES / script), *args], capture_output=True, text=True,
                          env=dict(os.environ), timeout=120)


@pytest.mark.parametrize("args,text", [(["--states", "0"], "--states must be at least 1, got 0"),
                                       (["--chunk", "-5"], "--chunk must be at least 1, got -5")])
def test_dask_batch_refuses_counts_below_one(args, text):
    pytest.importorskip("distributed")
    r = run("dask_batch.py", *args)
    assert r.returncode == 2 and text in r.stderr, r.stderr


def test_singularity_walk_refuses_an_output_in_a_missing_directory(tmp_path):
    target = tmp_path / "no_such_dir" / "walk.png"
    r = run("singularity_walk.py", "--output", str(target))
    assert r.returncode == 2 and f"--output {target}: its directory does not exist" in r.stderr, r.stderr
    assert not target.parent.exists()


def test_singularity_walk_writes_its_figure(tmp_path):
    pytest.importorskip("matplotlib")
    target = tmp_path / "walk.png"
    r = run("singularity_walk.py", "--output", str(target))
    assert r.returncode == 0, r.stderr
    assert target.stat().st_size > 10_000
    # 217 poses from regular (rank 6) to stretched, where the arm loses directions.
    assert r.stdout.startswith(f"wrote {target}: 217 poses, ranks [")
    ranks = [int(k) for k in r.stdout.split("ranks [")[1].split("]")[0].split(",")]
    assert max(ranks) == 6 and min(ranks) < 6
