#!/usr/bin/env python3
"""The Python module against a PyKDL loop over the same poses (issue 21): batched forward
kinematics, geometric Jacobian and all-8 inverse kinematics of N = 1e5 configurations, per pose,
as ratios (target: >= 100x for FK and IK). Not part of the tests (speed is measured here only).

    PYTHONPATH=build/python /usr/bin/python3 tools/bench/python_bench.py [--n 100000]

KDL has no analytic inverse kinematics: its peer is ChainIkSolverPos_LMA, run on the first
--kdl-ik-n poses and counted per pose, (a) once per pose from a seed 0.1 rad off the answer (one
solution), and (b) eight times per pose, seeded 0.1 rad off each of our eight solutions, the
work KDL needs to return what ours returns (all eight, with labels and residuals). The KDL chain is the 6-segment
one of tests/support/kdl_chain.cpp (make_fast_chain), the fastest KDL form of the PUMA."""

import argparse
import json
import math
import os
import pathlib
import sys
import time

import numpy as np
import PyKDL as kdl

import puma560

SOURCE = pathlib.Path(__file__).resolve().parents[2]


def fast_chain(model_file):
    """Segment i: a RotZ joint whose tip is TransZ(d_i) RotX(alpha_i) TransX(a_i) (the next row's
    fixed part); the last tip TransZ(d_6 + l6) with l6 = 0. Kinematics only."""
    joints = json.loads(pathlib.Path(model_file).read_text())["joints"]
    chain = kdl.Chain()
    for i, j in enumerate(joints):
        tip = kdl.Frame(kdl.Vector(0, 0, j["dh"]["d_m"]))
        if i + 1 < len(joints):
            nxt = joints[i + 1]["dh"]
            tip = tip * kdl.Frame(kdl.Rotation.RotX(math.radians(nxt["alpha_prev_deg"])),
                                  kdl.Vector(nxt["a_prev_m"], 0, 0))
        chain.addSegment(kdl.Segment(kdl.Joint(kdl.Joint.RotZ), tip))
    return chain


def best_of(repeats, f):
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


def jnt(q):
    a = kdl.JntArray(6)
    for i in range(6):
        a[i] = q[i]
    return a


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", type=int, default=100_000, help="poses (default 1e5)")
    ap.add_argument("--kdl-ik-n", type=int, default=5_000, help="poses for KDL's numeric IK")
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()

    model = puma560.Model.default()
    rng = np.random.default_rng(19)
    lo, hi = model.lower_limits_rad, model.upper_limits_rad
    Q = lo + (hi - lo) * rng.random((args.n, 6))
    Q_lists = Q.tolist()
    T = model.fk(Q)

    chain = fast_chain(SOURCE / "lib" / "puma560" / "model" / "puma560_akb.json")
    fk_solver = kdl.ChainFkSolverPos_recursive(chain)
    jac_solver = kdl.ChainJntToJacSolver(chain)
    ik_solver = kdl.ChainIkSolverPos_LMA(chain)

    def kdl_fk():
        X = kdl.Frame()
        for q in Q_lists:
            fk_solver.JntToCart(jnt(q), X)

    def kdl_jac():
        J = kdl.Jacobian(6)
        for q in Q_lists:
            jac_solver.JntToJac(jnt(q), J)

    m = args.kdl_ik_n
    goals = []
    for i in range(m):
        X = kdl.Frame()
        fk_solver.JntToCart(jnt(Q_lists[i]), X)
        goals.append((X, jnt([x + 0.1 for x in Q_lists[i]])))

    def kdl_ik():
        out = kdl.JntArray(6)
        for X, seed in goals:
            ik_solver.CartToJnt(seed, X, out)

    ours_ik = model.ik(T[:m])
    goals_8 = [(X, jnt([x + 0.1 for x in ours_ik.q[i, k]])) for i, (X, _) in enumerate(goals)
               for k in range(int(ours_ik.count[i]))]

    def kdl_ik_8():
        out = kdl.JntArray(6)
        for X, seed in goals_8:
            ik_solver.CartToJnt(seed, X, out)

    def ours_fk_loop():
        for q in Q[: args.n // 10]:
            model.fk(q)

    n = args.n
    rows = [
        ("FK, batched (N, 6)", best_of(args.repeats, lambda: model.fk(Q)) / n,
         best_of(1, kdl_fk) / n, 100),
        ("FK, Python loop of single calls", best_of(1, ours_fk_loop) / (n // 10),
         None, None),
        ("Jacobian (tool point, base frame), batched", best_of(args.repeats, lambda: model.jacobian(Q)) / n,
         best_of(1, kdl_jac) / n, None),
    ]
    ik_ours = best_of(args.repeats, lambda: model.ik(T)) / n
    rows += [
        ("IK, all 8 solutions, batched; KDL LMA x 8 seeds", ik_ours, best_of(1, kdl_ik_8) / m, 100),
        ("IK, all 8 solutions, batched; KDL LMA x 1 (info)", ik_ours, best_of(1, kdl_ik) / m, None),
    ]
    print(f"puma560 {puma560.__version__}, N = {n} poses, Python {sys.version.split()[0]}, "
          f"{os.cpu_count()} cores")
    print(f"{'':52} {'ours us/pose':>13} {'PyKDL us/pose':>14} {'ratio':>8} {'target':>7}")
    failed = False
    for name, ours, peer, target in rows:
        ratio = peer / ours if peer else None
        ok = "" if target is None else ("ok" if ratio >= target else "MISSED")
        failed = failed or ok == "MISSED"
        print(f"{name:52} {ours * 1e6:13.3f} {'' if peer is None else f'{peer * 1e6:14.3f}':>14} "
              f"{'' if ratio is None else f'{ratio:8.1f}':>8} {'' if target is None else f'>= {target}':>7} {ok}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
