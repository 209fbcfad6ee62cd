"""The teaching verdict in propopt.conmin.minimize's result: the first-order (KKT) check of the
final point that `propopt conmin` writes to result.json as "verdict" and "kkt", on the
Python functions. Expected: the same words and numbers as the command line for the same problem
file (its expressions written in Python with the Fortran arithmetic of problem_files.py), on

* the three runs of lesson 08 (examples/08-not-an-optimum/README.md) that CONMIN calls converged
  and are not optima: Rosenbrock on the unit disk (stopped, not an optimum: stationarity
  residual 4.54, g = -0.094), Svanberg's two-bar truss (feasible within CTMIN, g1 = +0.00317, and
  not an optimum) and Rosenbrock
  with a wrong supplied gradient (df/dx1: supplied -1.706, central difference -3.737);
* a legacy case that does end at an optimum, HS21 with analytic gradients
  (reference/conmin-legacy/hs21_analytic: x* = (2, 0));

(test_legacy_traces.py requires the same of all 14 legacy cases in both builds), and a point
where the check cannot be made (a NaN beside it: kind 'not_checked', kkt None, as the CLI).
"""

import json

import pytest

from problem_files import python_problem, read_problem, run_conmin
from propopt import conmin

LESSON = "examples/08-not-an-optimum"
CASES = {
    "rosenbrock_disk": f"{LESSON}/rosenbrock_disk.json",
    "two_bar_truss": f"{LESSON}/two_bar_truss.json",
    "wrong_gradient": f"{LESSON}/wrong_gradient.json",
    "hs21_analytic": "reference/conmin-legacy/hs21_analytic/problem.json",
}


def cli_result(binary, problem_file, out):
    """result.json of `propopt conmin PROBLEM --out OUT` (exit 0 or 3, analysis failed)."""
    done, result = run_conmin(binary, problem_file, out)
    assert done.returncode in (0, 3), done.stderr
    return result, done.stdout


def python_result(problem_file):
    fun, kwargs = python_problem(read_problem(problem_file))
    return conmin.minimize(fun, **kwargs)


@pytest.mark.parametrize("case", sorted(CASES))
def test_verdict_is_the_command_lines(case, root, propopt_binary, tmp_path):
    cli, stdout = cli_result(propopt_binary, root / CASES[case], tmp_path / "run")
    res = python_result(root / CASES[case])
    assert res.x.tolist() == cli["final"]["x"]
    assert res.verdict == cli["verdict"]
    assert res.kkt == cli["kkt"]
    # The terminal's two lines: "...: <stop>, after ..." and "verdict: <text>".
    assert f": {res.verdict['stop']}, after {res.nit} iterations" in stdout
    assert f"verdict: {res.verdict['text']}\n" in stdout


def test_the_lesson_runs_are_not_optima_and_hs21_is(root):
    disk = python_result(root / CASES["rosenbrock_disk"])
    assert disk.termination == "absolute_change" and disk.solver_status == 0  # CONMIN: converged
    assert not disk.success  # the verdict: not an optimum
    assert disk.verdict["kind"] == "not_optimal"
    assert disk.verdict["stop"].startswith("stopped because the objective change")
    assert disk.kkt["stationarity"] == pytest.approx(4.54, abs=0.005)
    assert disk.g[0] == pytest.approx(-0.094, abs=5e-4)

    truss = python_result(root / CASES["two_bar_truss"])
    assert truss.violated == [] and truss.g[0] == pytest.approx(0.00317, abs=5e-6)  # inside CTMIN
    assert truss.verdict["kind"] == "not_optimal"  # feasible within CONMIN's CTMIN, not an optimum
    assert ("feasible within CONMIN's CTMIN = 0.004: g1 (stress in bar 1) = +0.00317"
            in truss.verdict["text"])

    wrong = python_result(root / CASES["wrong_gradient"])
    assert wrong.verdict["kind"] == "not_optimal"
    assert ("the supplied gradient is wrong (df/dx1: supplied -1.706, central difference -3.737)"
            in wrong.verdict["text"])
    assert wrong.verdict["wrong_gradients"][0]["function"] == "f"

    hs21 = python_result(root / CASES["hs21_analytic"])
    assert hs21.verdict["kind"] == "kkt_point"
    assert hs21.verdict["text"] == "KKT point within tolerance" and hs21.success
    assert hs21.kkt["gradients"] == "supplied"


SQRT_AT_BOUND = {
    "name": "sqrt at its bound",
    "variables": [{"name": "x1", "initial": 4.0, "lower": 0.0, "upper": 10.0},
                  {"name": "x2", "initial": 0.0}],
    "objective": {"expression": "sqrt(x1) + (x2 - 1)^2"},
    "options": {"NFDG": 0, "ITMAX": 40},
}


def test_a_nan_beside_the_point_is_not_checked_as_on_the_command_line(propopt_binary, tmp_path):
    # min sqrt(x1) + (x2 - 1)^2 on 0 <= x1 <= 10 ends on the bound x1 = 0, where the central
    # difference x1 - h has no square root: no check (kind 'not_checked', kkt None).
    problem_file = tmp_path / "sqrt.json"
    problem_file.write_text(json.dumps(SQRT_AT_BOUND))
    cli, _ = cli_result(propopt_binary, problem_file, tmp_path / "run")
    res = python_result(problem_file)
    assert res.x[0] == 0.0
    assert res.verdict["kind"] == "not_checked" and res.kkt is None
    assert res.verdict["text"].startswith("not checked: ")
    assert (res.verdict, res.kkt) == (cli["verdict"], cli["kkt"])


def test_no_verdict_when_asked_and_none_from_the_solver():
    res = conmin.minimize(lambda x: (x[0] - 1) ** 2, [0.0], verdict=False)
    assert res.verdict is None and res.kkt is None
    solver = conmin.Solver([0.0])
    for req in solver:
        if req.kind == "evaluate":
            req.set_values((req.x[0] - 1) ** 2)
    assert solver.result().verdict is None


def test_the_check_is_outside_conmins_call_sequence():
    # 1 + 2 n evaluations (the point and its central differences) after the run, none in calls.
    evaluations = []

    def fun(x):
        evaluations.append(x.copy())
        return (x[0] - 1) ** 2 + (x[1] + 2) ** 2

    res = conmin.minimize(fun, [0.0, 0.0], jac=lambda x: [2 * (x[0] - 1), 2 * (x[1] + 2)])
    assert res.verdict["kind"] == "kkt_point" and res.kkt["gradients"] == "supplied"
    assert len(evaluations) == res.nfev + 1 + 2 * 2
    assert sum(1 for c in res.calls if c.kind == "obj") == res.nfev


def test_an_exception_in_the_check_propagates():
    # fun works for exactly the run's own requests and raises at the check's first evaluation.
    class Broke(RuntimeError):
        pass

    def quadratic(x):
        return (x[0] - 1) ** 2

    budget = {"left": len(conmin.minimize(quadratic, [0.0], verdict=False).calls)}

    def fun(x):
        budget["left"] -= 1
        if budget["left"] < 0:
            raise Broke("in the check after the run")
        return quadratic(x)

    with pytest.raises(Broke, match="in the check after the run"):
        conmin.minimize(fun, [0.0])
    assert budget["left"] == -1
