"""A ply-angle study of the composite propeller blade from Python: the sweep of the paper's
Figs. 5-7 and a CONMIN optimization of the ply angle, both on the coupled aeroelastic analysis.

The blade is the [0/90/theta]s laminate of the default case (reference/cases/default.json). The
sweep runs theta from -90 to 90 deg at one operating point (advance ratio J, blade angle beta75)
and draws C_T, C_P and eta against theta, with the metal (isotropic) blade as the reference line.
Then CONMIN (propopt.conmin.minimize) looks for the theta of maximum thrust from theta = 0, with
propopt.analyze as its analysis: the bending-twisting coupling of a negative theta twists the blade
nose-up under load and raises C_T (the paper's Table 1 finds -22.9 deg for max C_T; at the default
J = 0.5, beta75 = 15 deg this model gives -22.92 deg, +2.27 % over the metal blade).

Run:  PYTHONPATH=build/python /usr/bin/python3 examples/python/ply_angle_sweep.py --out DIR
It prints the sweep table and the optimum, and writes DIR/ply_angle_sweep.png.
"""

import argparse
import pathlib

import matplotlib.pyplot as plt
import numpy as np

import propopt
from propopt import conmin


def optimize_thrust(case, J, beta75, CT_metal):
    """max C_T over theta in [-90, 90] deg: CONMIN minimizes -C_T / C_T,metal (order one)."""
    def objective(x):
        return -propopt.analyze(case, values=x, J=J, beta75=beta75).CT / CT_metal

    return conmin.minimize(objective, [0.0], bounds=[(-90, 90)], options={"ITMAX": 20})


def plot(s, best, path, J, beta75):
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.6))
    for ax, key, label in zip(axes, ["CT", "CP", "eta"], ["thrust coefficient C_T",
                                                          "power coefficient C_P", "efficiency eta"]):
        ax.plot(s["theta_deg"], s[key], "o-", label="[0/90/theta]s")
        ax.plot(s["theta_deg"], s[key + "_metal"], "k--", label="metal blade")
        ax.set(xlabel="theta (deg)", title=label)
        ax.set_xticks(np.arange(-90, 91, 30))
    axes[0].axvline(best.x[0], color="C3", lw=0.8, label=f"CONMIN's max C_T: theta = {best.x[0]:.1f} deg")
    # One key below the three panels: inside a panel it covers the curves.
    fig.legend(*axes[0].get_legend_handles_labels(), loc="lower center", ncol=3, fontsize=9, frameon=False)
    fig.suptitle(f"ply-angle sweep at J = {J}, beta75 = {beta75} deg")
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=".", help="folder for ply_angle_sweep.png (default: here)")
    parser.add_argument("--step", type=float, default=15.0, help="theta step of the sweep, deg")
    parser.add_argument("--J", type=float, default=0.5, help="advance ratio")
    parser.add_argument("--beta75", type=float, default=15.0, help="blade angle at 0.75 R, deg")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    case = propopt.load_case()
    theta = np.arange(-90.0, 90.0 + args.step / 2, args.step)
    s = propopt.sweep(case, "[0/90/theta]s", theta=theta, J=[args.J], beta75=[args.beta75])
    print(" theta_deg        CT        CP       eta   tip_twist_deg")
    for i in range(len(s["theta_deg"])):
        print(f"{s['theta_deg'][i]:10.1f} {s['CT'][i]:9.5f} {s['CP'][i]:9.5f} {s['eta'][i]:9.5f}"
              f" {s['tip_twist_deg'][i]:15.4f}")
    print(f"metal blade: CT {s['CT_metal'][0]:.5f}  CP {s['CP_metal'][0]:.5f}  eta {s['eta_metal'][0]:.5f}")

    best = optimize_thrust(case, args.J, args.beta75, s["CT_metal"][0])
    CT_best = -best.fun * s["CT_metal"][0]
    print(f"CONMIN max C_T: theta = {best.x[0]:.2f} deg, C_T = {CT_best:.5f} "
          f"({100 * (CT_best / s['CT_metal'][0] - 1):+.2f} % vs metal); {best.message}; "
          f"{best.nit} iterations, {best.nfev} analyses")
    plot(s, best, out / "ply_angle_sweep.png", args.J, args.beta75)
    print(f"plot: {out / 'ply_angle_sweep.png'}")


if __name__ == "__main__":
    main()
