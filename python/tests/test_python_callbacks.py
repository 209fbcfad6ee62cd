"""What happens to the Python functions' mistakes inside propopt.conmin.minimize:

* an exception raised by fun, jac, a constraint or the callback propagates unchanged, with the
  traceback down to the line that raised it;
* a NaN or infinite value stops the run as "analysis failed" (solver_status 6, success False) with the
  last accepted iterate as x, and the failing request as the last entry of calls: at the request
  where `propopt conmin` stops on the same problem (exit 3), with its design and verdict;
* bad arguments are ValueErrors naming the argument or the CONMIN option;
* callback(xk) runs once per iteration; StopIteration or True stops the run ('aborted').
"""

import json
import math
import re
import traceback

import numpy as np
import pytest

from problem_files import python_problem, read_trace, run_conmin
from propopt import _core, conmin

QUADRATIC = dict(fun=lambda x: (x[0] - 3) ** 2 + (x[1] + 1) ** 2, x0=[0.0, 0.0],
                 jac=lambda x: np.array([2 * (x[0] - 3), 2 * (x[1] + 1)]))


class AnalysisBroke(RuntimeError):
    pass


def broken_analysis(x):
    if x[0] > 1.0:
        raise AnalysisBroke(f"mesh failed at x = {x}")
    return (x[0] - 3) ** 2 + (x[1] + 1) ** 2


def frames(excinfo):
    return [frame.name for frame in traceback.extract_tb(excinfo.tb)]


def test_exception_in_fun_propagates_with_its_traceback():
    with pytest.raises(AnalysisBroke, match="mesh failed") as excinfo:
        conmin.minimize(broken_analysis, [0.0, 0.0])
    assert frames(excinfo)[-1] == "broken_analysis"


@pytest.mark.parametrize("where", ["jac", "constraint fun", "constraint jac", "callback"])
def test_exception_elsewhere_propagates(where):
    def boom(*_):
        raise AnalysisBroke(where)

    kwargs = dict(QUADRATIC)
    con = {"type": "ineq", "fun": lambda x: 1 - x[0], "jac": lambda x: np.array([-1.0, 0.0])}
    if where == "jac":
        kwargs["jac"] = boom
    elif where == "constraint fun":
        con["fun"] = boom
    elif where == "constraint jac":
        con["fun"] = lambda x: -1 - x[0]  # violated at x0: its gradient is wanted at once
        con["jac"] = boom
    else:
        kwargs["callback"] = boom
    with pytest.raises(AnalysisBroke, match=where) as excinfo:
        conmin.minimize(**kwargs, constraints=[con])
    assert frames(excinfo)[-1] == "boom"


@pytest.mark.parametrize("bad", [math.nan, math.inf])
def test_non_finite_objective_is_analysis_failed(bad):
    def fun(x):
        return bad if x[0] > 1.0 else (x[0] - 3) ** 2 + (x[1] + 1) ** 2

    res = conmin.minimize(fun, [0.0, 0.0], jac=QUADRATIC["jac"])
    assert res.termination == "analysis_failed"
    assert (res.solver_status, res.success) == (6, False)
    assert "analysis failed" in res.message and "fun returned NaN or Inf" in res.message
    assert res.calls[-1].kind == "obj" and res.calls[-1].x[0] > 1.0
    assert not math.isfinite(res.calls[-1].obj)
    # The last accepted iterate, finite, is the result.
    last = res.history[-1]
    np.testing.assert_array_equal(res.x, last["x"])
    assert res.fun == last["obj"] and math.isfinite(res.fun)


def test_nan_constraint_and_nan_gradient_are_analysis_failed():
    res = conmin.minimize(**QUADRATIC, constraints=[
        {"type": "ineq", "fun": lambda x: math.nan if x[0] > 1 else 2 - x[0],
         "jac": lambda x: np.array([-1.0, 0.0])}])
    assert res.termination == "analysis_failed" and "a constraint" in res.message
    res = conmin.minimize(QUADRATIC["fun"], [0.0, 0.0], jac=lambda x: np.array([math.nan, 0.0]))
    assert res.termination == "analysis_failed" and "jac returned" in res.message
    assert res.nit == 0 and res.x.tolist() == [0.0, 0.0]  # stopped at the first gradient


def test_nan_constraint_gradient_is_analysis_failed():
    res = conmin.minimize(**QUADRATIC, constraints=[
        {"type": "ineq", "fun": lambda x: -1 - x[0],  # violated at x0: its gradient is wanted
         "jac": lambda x: np.array([math.nan, 0.0])}])
    assert res.termination == "analysis_failed" and "a constraint jac returned" in res.message
    assert res.nit == 0 and res.x.tolist() == [0.0, 0.0]


SQRT_WALL = {  # the first line search steps past x1 = 2, where sqrt(2 - x1) is NaN
    "name": "sqrt wall",
    "variables": [{"name": "x1", "initial": 0.0}, {"name": "x2", "initial": 1.0}],
    "objective": {"expression": "(x1 - 3)^2 + x2^2 + sqrt(2 - x1)"},
    "options": {"NFDG": 0, "ITMAX": 40},
}


def test_a_nan_stops_the_run_where_the_command_line_stops(propopt_binary, tmp_path):
    # `propopt conmin` on the same problem exits 3 ("analysis failed") with the NaN request as the
    # last row of trace.csv and the last good design in result.json: the Python run must make the
    # same requests (bit for bit), stop at the same one and return the same design and verdict.
    problem_file = tmp_path / "sqrt_wall.json"
    problem_file.write_text(json.dumps(SQRT_WALL))
    done, cli = run_conmin(propopt_binary, problem_file, tmp_path / "run")
    assert done.returncode == 3 and "analysis failed" in done.stderr
    trace = read_trace(tmp_path / "run/trace.csv")
    fun, kwargs = python_problem(SQRT_WALL)
    res = conmin.minimize(fun, **kwargs)
    assert (res.termination, res.solver_status, res.success) == ("analysis_failed", 6, False)
    assert f"fun returned NaN or Inf at request {len(trace)}" in res.message
    assert [(c.kind, list(c.x), c.finite_difference, c.iter) for c in res.calls] == \
        [(c.kind, c.x, c.finite_difference, c.iter) for c in trace]
    assert [c.obj for c in res.calls[:-1]] == [c.obj for c in trace[:-1]]
    assert math.isnan(res.calls[-1].obj) and math.isnan(trace[-1].obj)
    assert res.x.tolist() == cli["final"]["x"] and res.fun == cli["final"]["obj"]
    assert (res.verdict, res.kkt) == (cli["verdict"], cli["kkt"])


def test_callback_sees_every_iteration_and_can_stop_the_run():
    seen = []
    res = conmin.minimize(**QUADRATIC, callback=lambda xk: seen.append(xk.copy()))
    assert res.success
    assert len(seen) == res.nit
    np.testing.assert_array_equal(seen[-1], res.x)

    def stop_after_two(intermediate_result):
        if intermediate_result.nit == 2:
            raise StopIteration

    res = conmin.minimize(**QUADRATIC, callback=stop_after_two)
    # CONMIN's stop is the abort; success is the verdict's on the last iterate (one rule everywhere).
    assert (res.termination, res.solver_status) == ("aborted", 7)
    assert res.success == (res.verdict["kind"] == "kkt_point")
    assert res.nit in (2, 3)  # stopped at the first request after iteration 2
    np.testing.assert_array_equal(res.x, res.history[2]["x"])


def test_bad_arguments_name_what_is_wrong():
    with pytest.raises(ValueError, match="unknown CONMIN option \"MAXITERS\""):
        conmin.minimize(**QUADRATIC, options={"maxiters": 10})
    with pytest.raises(ValueError, match="ITMAX must be an integer"):
        conmin.minimize(**QUADRATIC, options={"ITMAX": 2.5})
    with pytest.raises(ValueError, match="constants must be"):
        conmin.minimize(**QUADRATIC, options={"CONSTANTS": "quad"})
    with pytest.raises(ValueError, match=r"bounds\[1\]"):
        conmin.minimize(**QUADRATIC, bounds=[(0, 1), (2, 1)])
    with pytest.raises(ValueError, match="inequality constraints only"):
        conmin.minimize(**QUADRATIC, constraints={"type": "eq", "fun": lambda x: x[0]})
    with pytest.raises(ValueError, match="NFDG = 1 needs 'jac' in every constraint"):
        conmin.minimize(**QUADRATIC, constraints={"type": "ineq", "fun": lambda x: x[0]},
                        options={"NFDG": 1})
    with pytest.raises(ValueError, match="fun must return a scalar"):
        conmin.minimize(lambda x: x, [0.0, 0.0])
    with pytest.raises(ValueError, match="IPRINT must be in 0..5"):
        conmin.minimize(**QUADRATIC, options={"IPRINT": 7})


def test_options_by_legacy_name_and_their_substitutions():
    res = conmin.minimize(**QUADRATIC, options={"itmax": 3, "DELFUN": 0, "IPRINT": 1})
    assert res.nit == 3 and res.termination == "iteration_limit" and res.solver_status == 1
    assert res.options["ITMAX"] == 3 and res.options["DELFUN"] == pytest.approx(1e-4)
    assert any(s["name"] == "DELFUN" for s in res.substitutions)
    assert "OBJECTIVE FUNCTION WAS EVALUATED" in res.report  # the legacy printout, IPRINT = 1


def test_every_legacy_option_is_documented_with_its_default():
    # propopt.conmin's docstring has one row per option CONMIN accepts (propopt._core.OPTION_NAMES,
    # conmin/include/conmin/options.hpp), and each legacy default CONMIN substitutes for a 0 is
    # stated in its row as the rule CONMIN reports ("ITMAX <= 0 -> 20"), with that value used
    # (single-precision literals widened: 0.01 -> 0.0099999998).
    doc = conmin.__doc__
    rows = dict(re.findall(r"^([A-Z][A-Z0-9.]+) +(.*)$", doc, re.M))
    for name in _core.OPTION_NAMES:
        assert name in rows or (re.fullmatch(r"N[1-5]", name) and "N1..N5" in rows), name
    zeros = ["ITMAX", "ITRM", "ICNDIR", "FDCH", "FDCHM", "CT", "CTMIN", "CTL", "CTLMIN", "THETA",
             "DELFUN", "DABFUN", "ALPHAX", "ABOBJ1"]
    res = conmin.minimize(**QUADRATIC, options={name: 0 for name in zeros})
    assert sorted(s["name"] for s in res.substitutions) == sorted(zeros)
    for sub in res.substitutions:
        rule = sub["rule"].removeprefix(sub["name"] + " ")
        assert rule in rows[sub["name"]], (sub, rows[sub["name"]])
        stated = re.search(r"-> (-?[0-9.]+)$", rule)
        if stated:  # a number (not NDV+1, 0.001*ABS(OBJ0))
            assert sub["used"] == pytest.approx(float(stated.group(1)), rel=1e-7), sub


def test_nfdg_follows_from_what_is_supplied():
    con = {"type": "ineq", "fun": lambda x: 1 - x[0]}
    assert conmin.minimize(QUADRATIC["fun"], [0.0, 0.0]).options["NFDG"] == 0
    assert conmin.minimize(**QUADRATIC).options["NFDG"] == 1
    assert conmin.minimize(**QUADRATIC, constraints=[con]).options["NFDG"] == 2
    with_jac = dict(con, jac=lambda x: np.array([-1.0, 0.0]))
    res = conmin.minimize(**QUADRATIC, constraints=[with_jac])
    assert res.options["NFDG"] == 1 and res.success
    np.testing.assert_allclose(res.x, [1.0, -1.0], atol=1e-2)  # on the constraint x1 <= 1
    assert 0 in res.active

    def fun_and_grad(x):
        return QUADRATIC["fun"](x), QUADRATIC["jac"](x)

    both = conmin.minimize(fun_and_grad, [0.0, 0.0], jac=True, constraints=[with_jac])
    assert [c.x.tolist() for c in both.calls] == [c.x.tolist() for c in res.calls]
