#!/usr/bin/env python3
"""The eight inverse-kinematics solutions of one tool pose, drawn as stick figures.

Every solution of (1.19)-(1.59) reaches the same pose X_0E: the figure shows, for each branch
(shoulder left/right, elbow up/down, wrist no_flip/flip), the joint origins of the modified-DH
frames (Model.frames) joined by links, in the x0-z0 and x0-y0 views.

    PYTHONPATH=build/python python3 examples/ik_stick_figures.py [--out FIG.png]
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")  # headless: CI has no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import puma560  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="ik_stick_figures.png", help="the figure (PNG)")
    ap.add_argument("--q", type=float, nargs=6, default=[0.4, -0.7, 1.1, 0.5, 0.8, 0.2],
                    help="the configuration whose pose is solved (rad)")
    args = ap.parse_args()

    robot = puma560.Model.default().with_options(tool_length_m=0.1)
    T = robot.fk(args.q)
    result = robot.ik(T)
    print(f"status {result.status}, {len(result)} solutions")
    Q = np.array([s.q for s in result.solutions])
    frames = robot.frames(Q)  # (8, 7, 4, 4): X_01 .. X_06, X_0E
    points = np.concatenate([np.zeros((len(Q), 1, 3)), frames[:, :, :3, 3]], axis=1)

    fig, axes = plt.subplots(2, 4, figsize=(12, 6), sharex=True, sharey=True)
    for ax, s, p in zip(axes.ravel(), result.solutions, points):
        ax.plot(p[:, 0], p[:, 2], "-o", color="tab:blue", markersize=3, label="x0-z0")
        ax.plot(p[:, 0], p[:, 1], "-", color="tab:gray", alpha=0.5, label="x0-y0")
        ax.plot(T[0, 3], T[2, 3], "r*", markersize=10)
        ax.set_title(f"{s.branch}\nresidual {s.residual:.1e}", fontsize=9)
        ax.set_aspect("equal")
        np.testing.assert_allclose(robot.fk(s.q), T, atol=1e-9)  # every figure reaches the pose
    axes[0, 0].legend(fontsize=7)
    fig.suptitle("PUMA 560: the eight IK solutions of one pose (m; red star: the tool point)")
    fig.tight_layout()
    fig.savefig(args.out, dpi=90)
    print(f"wrote {os.path.abspath(args.out)}")


if __name__ == "__main__":
    main()
