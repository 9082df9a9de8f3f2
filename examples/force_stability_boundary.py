#!/usr/bin/env python3
"""The force loop's stability boundary over (K_f, k_e), from batched simulations.

The planar DNL/PID case-1 scenario, shortened so that the tool reaches the inclined plane after
0.4 s (a 2 cm semicircle instead of 10 cm), with the controller sampled every T_s = 1 ms (zero-
order hold): for each force gain K_f of (3.28) and each environment stiffness k_e the run is
stable when it completes with its force error |F - F^d| settled below 5 N (F^d = 10 N); analysis/gain_margins finds the same
boundary from the linearised loop (largest stable k_e about 2.3e4 N/m at K_f = 100, T_s = 1 ms).

    PYTHONPATH=build/python python3 examples/force_stability_boundary.py [--out FIG.png] [--fine]
"""

import argparse
import os
import pathlib

import matplotlib

if __name__ == "__main__":
    matplotlib.use("Agg")  # headless: CI has no display (a notebook keeps its own backend)
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import puma560  # noqa: E402

SCENARIOS = pathlib.Path(__file__).resolve().parents[1] / "scenarios"


def short_contact_scenario(K_f, k_e_N_m, end_time_s=0.8):
    """The planar DNL case 1, with contact from t = 0.4 s, as a dict (edit anything)."""
    d = puma560.load_scenario(SCENARIOS / "planar_dnl_case1.json").to_dict()
    d["task"].update(radius_m=0.02, free_duration_s=0.4, free_acceleration_time_s=0.1,
                     sliding_duration_s=1.0, sliding_acceleration_time_s=0.25, sliding_end_r_m=-0.02)
    d["controller"]["contact_entry"] = {"rule": "clock", "force_ramp_s": 0.05}
    d["controller"]["gains"]["K_f"] = float(K_f)
    d["environment"]["standoff_m"] = 0.0
    d["environment"]["k_e"]["initial_N_m"] = float(k_e_N_m)
    d["simulation"]["controller_sample_period_s"] = 1e-3
    d["simulation"]["end_time_s"] = end_time_s
    return puma560.Scenario.from_dict(d, origin=f"K_f={K_f}, k_e={k_e_N_m}")


def settled_force_error_N(run, window_s=0.15):
    """max |F - F^d| over the last window of the run [N]; inf when it did not complete."""
    if run.status != "completed":
        return np.inf
    t = run.trace["t_s"]
    late = t > t[-1] - window_s
    return float(np.max(np.abs(run.trace["F_measured_N"][late] - run.trace["F_desired_N"][late])))


def sweep(K_f_values, k_e_values, threads=0):
    """The settled force error [N] of every (K_f, k_e), shape (len(K_f), len(k_e))."""
    scenarios = [short_contact_scenario(K_f, k_e) for K_f in K_f_values for k_e in k_e_values]
    runs = puma560.simulate_many(scenarios, threads=threads)
    return np.array([settled_force_error_N(r) for r in runs]).reshape(len(K_f_values), len(k_e_values))


# Stable: the force error has settled below half of F^d = 10 N by the end of the run (the
# unstable runs of the grid bounce on the unilateral surface with errors of 19 N and more).
STABLE_BELOW_N = 5.0
# analysis/gain_margins: at K_f = 100 and T_s = 1 ms, stable up to k_e = 2.3e4 N/m.
GAIN_MARGINS_K_F, GAIN_MARGINS_K_E_N_M = 100.0, 2.3e4


def plot(K_f_values, k_e_values, error_N, path=None):
    """The stable and unstable grid points; saved to `path` when given. Returns the figure."""
    fig, ax = plt.subplots(figsize=(6, 4.5))
    K, E = np.meshgrid(K_f_values, k_e_values, indexing="ij")
    stable = error_N < STABLE_BELOW_N
    ax.scatter(E[stable], K[stable], marker="o", color="tab:green",
               label=f"stable: settled |F - F^d| < {STABLE_BELOW_N:g} N")
    ax.scatter(E[~stable], K[~stable], marker="x", color="tab:red", label="unstable or diverged")
    k_e = np.geomspace(k_e_values[0], k_e_values[-1], 50)
    ax.plot(k_e, GAIN_MARGINS_K_F * GAIN_MARGINS_K_E_N_M / k_e, "--", color="gray",
            label="K_f k_e constant through gain_margins' limit at K_f = 100")
    ax.set_ylim(K_f_values[0] / 1.5, K_f_values[-1] * 1.5)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("environment stiffness k_e [N/m]")
    ax.set_ylabel("force gain K_f")
    ax.set_title("Force loop (3.28), planar DNL/PID, T_s = 1 ms")
    ax.legend(loc="lower left", fontsize=8)
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=100)
    return fig


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="force_stability_boundary.png", help="the figure (PNG)")
    ap.add_argument("--fine", action="store_true", help="a finer grid (a minute instead of seconds)")
    args = ap.parse_args()
    n = 8 if args.fine else 3
    K_f_values = np.geomspace(25, 400, n)
    k_e_values = np.geomspace(2e3, 2e5, n + 1)
    error_N = sweep(K_f_values, k_e_values)
    print("settled max |F - F^d| [N] over the last 0.15 s; columns k_e =",
          " ".join(f"{k:.3g}" for k in k_e_values), "N/m")
    for K_f, row in zip(K_f_values, error_N):
        print(f"K_f = {K_f:7.1f}: " + "  ".join(f"{e:9.3g}" for e in row))
    plt.close(plot(K_f_values, k_e_values, error_N, args.out))
    print(f"wrote {os.path.abspath(args.out)}")
    # The boundary exists in the grid: the softest contact with the smallest gain is stable,
    # the stiffest with the largest gain is not.
    stable = error_N < STABLE_BELOW_N
    assert stable[0, 0] and not stable[-1, -1], "no boundary inside the grid"


if __name__ == "__main__":
    main()
