#!/usr/bin/env python3
"""The eight inverse-kinematics solutions of one tool pose, drawn as stick figures.

Every solution of (1.19)-(1.59) reaches the same pose X_0E: the figure shows, for each branch
(shoulder left/right, elbow up/down, wrist no_flip/flip), the joint origins of the modified-DH
frames (Model.frames) joined by links, in 3-D, with the x axis of frame 5 (5 cm, orange) to show the
wrist flip (the origins of frames 4, 5, 6 coincide at the wrist centre).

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

    fig, axes = plt.subplots(2, 4, figsize=(13, 7), subplot_kw={"projection": "3d"})
    for ax, s, p, X in zip(axes.ravel(), result.solutions, points, frames):
        ax.plot(p[:, 0], p[:, 1], p[:, 2], "-o", color="tab:blue", markersize=3)
        wrist, x5 = X[4, :3, 3], X[4, :3, 0]  # frame 5: origin at the wrist centre, its x axis
        ax.plot(*np.transpose([wrist, wrist + 0.05 * x5]), color="tab:orange", linewidth=2)
        ax.scatter(*T[:3, 3], color="red", marker="*", s=60)
        ax.set_title(f"{s.branch}\nresidual {s.residual:.1e}", fontsize=9)
        ax.set_xlim(-0.5, 0.5), ax.set_ylim(-0.5, 0.5), ax.set_zlim(-0.3, 0.7)
        ax.set_box_aspect((1, 1, 1))
        ax.tick_params(labelsize=6)
        np.testing.assert_allclose(robot.fk(s.q), T, atol=1e-9)  # every figure reaches the pose
    fig.suptitle("PUMA 560: the eight IK solutions of one pose (m; red star: the tool point)")
    fig.tight_layout()
    fig.savefig(args.out, dpi=90)
    print(f"wrote {os.path.abspath(args.out)}")


if __name__ == "__main__":
    main()
