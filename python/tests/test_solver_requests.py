"""The reverse-communication form, propopt.conmin.Solver, in CONMIN's own sign convention
(g <= 0): driving it by hand gives the same requests as minimize (which is built on it), it asks
for gradients of the active/violated constraints only (NFDG = 1), and it refuses answers out of
protocol."""

import numpy as np
import pytest

from propopt import conmin


# HS21 as in reference/conmin-legacy/hs21_analytic/problem.json (g = 1 - x1 + 0.1 x2 <= 0).
def f(x):
    return 0.01 * x[0] * x[0] + x[1] * x[1] - 100


def g(x):
    return [1 - x[0] + 0.1 * x[1]]


BOUNDS = [(2, 50), (-50, 50)]


def test_for_req_in_solver_reaches_the_hs21_optimum_with_the_legacy_counts():
    solver = conmin.Solver([-1.0, -1.0], ncon=1, bounds=BOUNDS, options={"NFDG": 1, "ITMAX": 50})
    kinds = []
    for req in solver:
        kinds.append(req.kind)
        if req.kind == "evaluate":
            req.set_values(f(req.x), g(req.x))
        else:
            assert req.obj == solver.obj
            req.set_gradient([0.02 * req.x[0], 2 * req.x[1]], [[-1.0, 0.1]] * len(req.wanted))
    assert not solver.result().success  # nothing claimed without the functions
    res = solver.result(check=lambda x: (f(x), g(x)))
    assert solver.finished and res.success, res.message
    np.testing.assert_allclose(res.x, [2.0, 0.0], atol=1e-4)
    # reference/conmin-legacy/hs21_analytic/result.json: 13 objective calls (as written).
    assert kinds.count("evaluate") == res.nfev == 13
    assert kinds.count("gradient") == res.njev


def test_hand_driven_solver_makes_the_same_requests_as_minimize():
    solver = conmin.Solver([-1.0, -1.0], ncon=1, bounds=BOUNDS, options={"NFDG": 0})
    for req in solver:
        req.set_values(f(req.x), g(req.x))
    res = conmin.minimize(f, [-1.0, -1.0], bounds=BOUNDS,
                          constraints={"type": "ineq", "fun": lambda x: -g(x)[0]})
    assert len(solver.calls) == len(res.calls)
    for a, b in zip(solver.calls, res.calls):
        assert (a.kind, a.x.tolist(), a.obj, a.g.tolist(), a.finite_difference, a.iter) == \
               (b.kind, b.x.tolist(), b.obj, b.g.tolist(), b.finite_difference, b.iter)
    assert any(c.finite_difference for c in solver.calls)


def test_gradient_requests_name_the_wanted_constraints():
    # Two constraints; only x1 <= 1 becomes active: its gradient alone is wanted near the end.
    solver = conmin.Solver([0.0, 0.0], ncon=2, options={"NFDG": 1})
    wanted = []
    for req in solver:
        x = req.x
        if req.kind == "evaluate":
            req.set_values((x[0] - 3) ** 2 + (x[1] + 1) ** 2, [x[0] - 1, -x[1] - 10])
        else:
            wanted.append(list(req.wanted))
            full = np.array([[1.0, 0.0], [0.0, -1.0]])  # the whole Jacobian is accepted too
            req.set_gradient([2 * (x[0] - 3), 2 * (x[1] + 1)], full)
    assert [0] in wanted and all(1 not in w for w in wanted)
    np.testing.assert_allclose(solver.x, [1.0, -1.0], atol=1e-2)


def test_answers_out_of_protocol_are_refused():
    solver = conmin.Solver([0.0], ncon=0, options={"NFDG": 1})
    requests = iter(solver)
    req = next(requests)
    assert req.kind == "evaluate"
    with pytest.raises(ValueError, match="no gradient request is pending"):
        req.set_gradient([0.0])
    with pytest.raises(ValueError, match="g .* has 1 entries, expected 0"):
        req.set_values(1.0, [0.0])
    with pytest.raises(ValueError, match="not answered"):
        next(requests)


def test_abort_keeps_the_last_accepted_design():
    solver = conmin.Solver([0.0, 0.0], ncon=0, options={"NFDG": 0})
    for req in solver:
        if solver.iteration == 2:
            solver.abort("analysis_failed")
            break
        req.set_values((req.x[0] - 3) ** 2 + (req.x[1] + 1) ** 2, [])
    res = solver.result()
    assert (res.termination, res.solver_status) == ("analysis_failed", 6)
    np.testing.assert_array_equal(res.x, res.history[-1]["x"])
