"""What propopt.conmin.minimize's result says: ``success`` only when the verdict (the
first-order check of the final point) is a KKT point within tolerance, ``status`` and ``message``
from the verdict in the words ``propopt conmin`` prints, CONMIN's own stop kept in
``termination``/``solver_status``; the result a ``scipy.optimize.OptimizeResult`` with ``jac``,
``verdict`` and ``kkt`` in its printout; scipy's names (maxiter, tol, '2-point') mapped onto
CONMIN's and the rest refused with the argument's name.

Expected figures: the README's ``minimize`` example (python/README.md) stops at
x = (0.941, -0.9997), f = 4.2377 (the optimum is f = 4 at (1, -1)): no success, "stopped, not an
optimum"; Rosenbrock from (-1.2, 1) with CONMIN's differences (scipy.optimize.rosen) stops short of
(1, 1): no success.
"""

import math
import warnings

import numpy as np
import pytest
import scipy.optimize

import propopt
from propopt import conmin


def readme_example():
    return conmin.minimize(lambda x: (x[0] - 3) ** 2 + (x[1] + 1) ** 2, [0.0, 0.0],
                           constraints=[{"type": "ineq", "fun": lambda x: 1 - x[0]}],
                           options={"ITMAX": 40, "DELFUN": 1e-5})


def test_readme_minimize_example_is_no_success_in_the_verdicts_words():
    res = readme_example()
    assert res.fun == pytest.approx(4.2377, abs=5e-5)
    assert res.x[0] == pytest.approx(0.941, abs=5e-4)
    assert res.success is False
    assert res.status == 1 and res.verdict["kind"] == "not_optimal"
    assert res.verdict["text"].startswith("stopped, not an optimum")
    assert res.message == f"{res.verdict['stop']}; verdict: {res.verdict['text']}"
    assert res.message.startswith("stopped because")
    assert res.termination in ("relative_change", "absolute_change") and res.solver_status == 0


def test_rosenbrock_by_differences_is_no_success():
    res = conmin.minimize(scipy.optimize.rosen, [-1.2, 1.0])
    assert res.fun > 1e-3  # short of the optimum f = 0 at (1, 1)
    assert res.success is False and res.status != 0
    assert "verdict: stopped, not an optimum" in res.message


def test_a_kkt_point_is_a_success_with_the_same_words_as_the_cli():
    # HS21 (reference/conmin-legacy/hs21_analytic): x* = (2, 0), f* = -99.96.
    res = conmin.minimize(lambda x: 0.01 * x[0] ** 2 + x[1] ** 2 - 100, [2.0, -1.0],
                          jac=lambda x: np.array([0.02 * x[0], 2 * x[1]]),
                          bounds=[(2, 50), (-50, 50)],
                          constraints=[{"type": "ineq", "fun": lambda x: 10 * x[0] - x[1] - 10,
                                        "jac": lambda x: np.array([[10.0, -1.0]])}],
                          options={"ITMAX": 40})
    assert res.success is True and res.status == 0
    assert res.verdict["success"] is True
    assert res.message.startswith("converged: ") and res.message.endswith("KKT point within tolerance")


def test_result_is_scipys_type_with_jac_and_a_printout_of_the_verdict():
    res = readme_example()
    assert isinstance(res, scipy.optimize.OptimizeResult)
    assert res.jac.shape == (2,)
    assert res.jac[0] == pytest.approx(2 * (res.x[0] - 3), rel=1e-5)
    text = repr(res)
    for word in ("message", "success", "jac", "verdict: stopped, not an optimum", "kkt", "multipliers"):
        assert word in text


def test_maxiter_is_itmax_and_tol_is_delfun():
    res = conmin.minimize(scipy.optimize.rosen, [-1.2, 1.0], options={"maxiter": 3}, tol=1e-6)
    assert res.options["ITMAX"] == 3 and res.nit == 3 and res.termination == "iteration_limit"
    assert res.options["DELFUN"] == pytest.approx(1e-6)
    with pytest.raises(ValueError, match="ITMAX"):
        conmin.minimize(scipy.optimize.rosen, [-1.2, 1.0], options={"maxiter": 3, "ITMAX": 4})
    with pytest.raises(ValueError, match="tol and options 'DELFUN'"):
        conmin.minimize(scipy.optimize.rosen, [-1.2, 1.0], options={"DELFUN": 1e-3}, tol=1e-6)


def test_two_point_is_conmins_differences_and_three_point_is_refused():
    a = conmin.minimize(scipy.optimize.rosen, [-1.2, 1.0], jac="2-point")
    b = conmin.minimize(scipy.optimize.rosen, [-1.2, 1.0])
    assert a.options["NFDG"] == 0 and np.array_equal(a.x, b.x)
    for kind in ("3-point", "cs"):
        with pytest.raises(ValueError, match=f"jac='{kind}' is not available: CONMIN differences forward"):
            conmin.minimize(scipy.optimize.rosen, [-1.2, 1.0], jac=kind)


def test_none_returns_and_a_scalar_for_jac_true_are_type_errors():
    with pytest.raises(TypeError, match="fun returned None"):
        conmin.minimize(lambda x: None, [1.0])
    with pytest.raises(TypeError, match=r"jac=True: fun must return the pair \(f, df\)"):
        conmin.minimize(lambda x: float(x[0] ** 2), [1.0], jac=True)
    with pytest.raises(TypeError, match=r"constraints\[0\]\['fun'\] returned None"):
        conmin.minimize(lambda x: x[0] ** 2, [1.0], constraints=[{"type": "ineq", "fun": lambda x: None}])


def test_a_two_dimensional_x0_is_refused():
    with pytest.raises(ValueError, match=r"x0 must be 1-D .* shape \(2, 1\)"):
        conmin.minimize(lambda x: float(np.sum(x ** 2)), [[1.0], [2.0]])


def test_a_start_outside_its_bounds_is_moved_with_a_warning_and_said_in_the_result():
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        res = conmin.minimize(lambda x: (x[0] - 3) ** 2, [10.0], bounds=[(0, 5)])
    assert any("x0[0] = 10 -> 5" in str(w.message) for w in caught)
    assert res.start_moved == [{"index": 0, "given": 10.0, "used": 5.0}]
    assert "start_moved" in res.message and "start_moved" in repr(res)


def test_constraint_names_are_said_in_the_verdict():
    res = conmin.minimize(lambda x: -x[0], [0.0],
                          constraints=[{"type": "ineq", "fun": lambda x: 1 - x[0], "name": "the wall"}])
    names = [m["name"] for m in res.kkt["multipliers"]]
    assert names == ["g1 (the wall)"]


def test_a_missing_case_file_is_file_not_found():
    with pytest.raises(FileNotFoundError):
        propopt.load_case("no/such/case.json")


def test_a_sweep_error_names_the_python_argument():
    with pytest.raises(ValueError) as error:
        propopt.sweep(theta=[100.0])
    assert str(error.value).startswith("theta: 100") and "--theta" not in str(error.value)
    with pytest.raises(ValueError) as error:  # J = 5: no thrust at all
        propopt.sweep(theta=[0.0], J=[5.0])
    assert str(error.value).startswith("J 5: the rigid blade produces no thrust") and "--J" not in str(error.value)
    with pytest.raises(ValueError, match=r"^load_case\(laminate, rpm, chord_scale\): operating.rpm"):
        propopt.load_case(rpm=-5)


def test_the_package_has_a_version():
    assert isinstance(propopt.__version__, str) and propopt.__version__.count(".") == 2
    assert not math.isnan(float(propopt.__version__.split(".")[0]))
