"""A student's first constrained problem: the lightest rectangular beam section, with CONMIN.

A cantilever carries a bending moment M = 40 kN m at its root. Choose the width b and the height h
(in cm) of its rectangular section so that the area A = b h (the weight per length) is as small as
possible, while
  * the bending stress 6 M / (b h^2) stays below the allowable 240 MPa, and
  * the section is not too slender: h <= 2 b,
  * 1 cm <= b, h <= 30 cm.
Both constraints are written normalized (order one), in scipy's sign convention c(x) >= 0:
  c1 = 1 - 6 M / (b h^2 sigma_allow) >= 0,   c2 = 1 - h / (2 b) >= 0.
By hand: both are active at the optimum, h = 2 b and b^3 = 6 M / (4 sigma_allow), so b = 6.30 cm,
h = 12.6 cm, A = 79.4 cm^2.

Run:  PYTHONPATH=build/python /usr/bin/python3 examples/python/first_constrained_problem.py --out DIR
It prints CONMIN's iterations and the verdict on its final point (the first-order check of
`propopt conmin`), compares with scipy's SLSQP, and draws DIR/beam_section.png: the
contours of A, the two constraint boundaries, the feasible region, CONMIN's path and the optimum.
"""

import argparse
import pathlib

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
from scipy.optimize import minimize as scipy_minimize

from propopt import conmin

M = 40e3 * 100        # bending moment, N cm (40 kN m)
SIGMA_ALLOW = 24000.0  # allowable stress, N/cm^2 (240 MPa)


def area(x):
    b, h = x
    return b * h


def area_gradient(x):
    b, h = x
    return np.array([h, b])


def stress_margin(x):  # c1 >= 0: stress below the allowable
    b, h = x
    return 1 - 6 * M / (b * h * h * SIGMA_ALLOW)


def stress_margin_gradient(x):
    b, h = x
    k = 6 * M / SIGMA_ALLOW
    return np.array([k / (b * b * h * h), 2 * k / (b * h ** 3)])


def slenderness_margin(x):  # c2 >= 0: h <= 2 b
    b, h = x
    return 1 - h / (2 * b)


def slenderness_margin_gradient(x):
    b, h = x
    return np.array([h / (2 * b * b), -1 / (2 * b)])


PROBLEM = dict(
    fun=area, x0=[12.0, 18.0], jac=area_gradient, bounds=[(1, 30), (1, 30)],
    constraints=[{"type": "ineq", "fun": stress_margin, "jac": stress_margin_gradient},
                 {"type": "ineq", "fun": slenderness_margin, "jac": slenderness_margin_gradient}])


def plot(result, slsqp, path):
    b, h = np.meshgrid(np.linspace(2, 16, 300), np.linspace(2, 24, 300))
    fig, ax = plt.subplots(figsize=(6.4, 5.2))
    levels = ax.contour(b, h, b * h, levels=[25, 50, 79.4, 100, 150, 200, 250], colors="0.55")
    ax.clabel(levels, fmt="A = %g", fontsize=7)
    feasible = (stress_margin((b, h)) >= 0) & (slenderness_margin((b, h)) >= 0)
    ax.contourf(b, h, feasible, levels=[0.5, 1.5], colors=["#d8ecd8"])
    ax.contour(b, h, stress_margin((b, h)), levels=[0], colors="C3")
    ax.contour(b, h, slenderness_margin((b, h)), levels=[0], colors="C0")
    path_x = np.array([r["x"] for r in result.history])
    ax.plot(path_x[:, 0], path_x[:, 1], "k.-", label=f"CONMIN ({result.nit} iterations)")
    ax.plot(*slsqp.x, "C1x", markersize=10, label="scipy SLSQP")
    ax.plot([], [], "C3", label="stress = allowable")
    ax.plot([], [], "C0", label="h = 2 b")
    ax.set(xlabel="width b (cm)", ylabel="height h (cm)", title="Lightest beam section (feasible: green)")
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=".", help="folder for beam_section.png (default: here)")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    result = conmin.minimize(**PROBLEM, options={"ITMAX": 50, "DELFUN": 1e-5})
    print(f"CONMIN: {result.verdict['stop']}")
    print(f"verdict: {result.verdict['text']} (success = {result.success})")
    print(" iter      b (cm)      h (cm)   A (cm^2)")
    for r in result.history:
        print(f"{r['iter']:5d} {r['x'][0]:11.4f} {r['x'][1]:11.4f} {r['obj']:10.3f}")
    print(f"calls: {result.nfev} analyses, {result.njev} gradients; "
          f"constraint margins c = {np.round(result.constr, 4) + 0.0} (>= 0 is feasible)")
    slsqp = scipy_minimize(method="SLSQP", **PROBLEM)
    exact_b = (6 * M / (4 * SIGMA_ALLOW)) ** (1 / 3)
    print(f"SLSQP:  b = {slsqp.x[0]:.4f}, h = {slsqp.x[1]:.4f}, A = {slsqp.fun:.3f}")
    print(f"exact:  b = {exact_b:.4f}, h = {2 * exact_b:.4f}, A = {2 * exact_b ** 2:.3f}")
    plot(result, slsqp, out / "beam_section.png")
    print(f"plot: {out / 'beam_section.png'} (matplotlib backend {matplotlib.get_backend()})")


if __name__ == "__main__":
    main()
