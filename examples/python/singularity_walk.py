"""Walk the KUKA LWR into its stretched singularity and plot what the solver sees.

q = s * q_regular for s from 1 (a regular pose) down to 0 (the arm stretched straight up), with
link_7 asked to accelerate along all six axes (base_aligned). Plotted against s: the singular values
of the unit-scaled coupling matrix (from singularity_report), and max |nu| and max |qdd| with exact
enforcement and with damped least squares (HybridDynamics(..., damped=True)).

    PYTHONPATH=build/test/python /usr/bin/python3 examples/python/singularity_walk.py [--output FILE]
"""

import argparse
import pathlib

import numpy as np

import vereshchagin as vs

ROOT = pathlib.Path(__file__).resolve().parents[2]
Q_REGULAR = np.array([0.4, 0.9, 0.3, -1.2, 0.5, 0.8, 0.2])  # tests/cli/tasks/kuka_feasible.json


def walk(s_values):
    kuka = vs.Model.from_urdf(str(ROOT / "robots" / "kuka_lwr.urdf")).chain("link_0", "link_7")
    # A task the stretched arm cannot do: accelerate link_7 a little along every axis.
    task = [vs.Constraint("link_7", "base_aligned", "spatial", np.eye(6), np.full(6, 0.1))]
    exact = vs.HybridDynamics(kuka, 6, policy="svd")
    damped = vs.HybridDynamics(kuka, 6, policy="svd", damped=True)
    rows = []
    for s in s_values:
        q = s * Q_REGULAR
        e = exact.solve(q, None, None, (0, 0, -9.81), task)
        report = exact.singularity_report()
        d = damped.solve(q, None, None, (0, 0, -9.81), task)
        rows.append((report["singular_values"], np.abs(e.nu).max(), np.abs(e.qdd).max(), np.abs(d.nu).max(),
                     np.abs(d.qdd).max(), report["rank"]))
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--output", default=str(ROOT / "docs" / "figures" / "python_singularity_walk.png"))
    args = parser.parse_args()
    # Checked before the walk: savefig at its end would fail with a traceback.
    if not pathlib.Path(args.output).resolve().parent.is_dir():
        parser.error(f"--output {args.output}: its directory does not exist")
    try:
        import matplotlib

        matplotlib.use("Agg")  # no display needed
        import matplotlib.pyplot as plt
    except ImportError:
        parser.exit(1, "singularity_walk.py: the figure needs matplotlib (Debian: python3-matplotlib)\n")

    s_values = np.concatenate([np.linspace(1.0, 0.05, 96), np.geomspace(0.05, 1e-7, 120), [0.0]])
    rows = walk(s_values)
    sv = np.array([r[0] for r in rows])
    floor = 1e-18  # log axes: exact zeros drawn at the floor
    fig, axes = plt.subplots(3, 1, figsize=(7.5, 9), sharex=True)
    x = np.maximum(s_values, 1e-8)

    for k in range(sv.shape[1]):
        axes[0].loglog(x, np.maximum(sv[:, k], floor), label=f"$\\tilde\\sigma_{k + 1}$")
    axes[0].axhline(1e-11, color="grey", ls=":", lw=1)
    axes[0].text(1.5e-8, 2e-11, "lost threshold 1e-11 (relative)", color="grey", fontsize=8)
    axes[0].set_ylabel("singular values of\nunit-scaled L")
    axes[0].legend(ncol=3, fontsize=8)

    for i, name in ((1, "exact"), (3, "damped")):
        axes[1].loglog(x, [r[i] for r in rows], label=name)
        axes[2].loglog(x, [r[i + 1] for r in rows], label=name)
    axes[1].set_ylabel("max |ν|")
    axes[2].set_ylabel("max |q̈|  [rad/s²]")
    axes[2].set_xlabel("s  (q = s · q_regular; s = 0 is the stretched arm, drawn at 1e-8)")
    for ax in axes[1:]:
        ax.legend()
    for ax in axes:
        ax.invert_xaxis()
        ax.grid(True, which="major", alpha=0.3)
    fig.suptitle("KUKA LWR walked into the stretched singularity (link_7: 6 rows, base_aligned)")
    fig.tight_layout()
    fig.savefig(args.output, dpi=110)
    ranks = sorted({r[5] for r in rows})
    print(f"wrote {args.output}: {len(s_values)} poses, ranks {ranks}, "
          f"max |nu| exact {max(r[1] for r in rows):.3g}, damped {max(r[3] for r in rows):.3g}")


if __name__ == "__main__":
    main()
