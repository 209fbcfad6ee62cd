"""CONMIN from Python: the C++ port of NASA's CONMIN (Vanderplaats 1973, the 1979 NASA-Ames double
precision version), the method of feasible directions.

Two forms:

* ``minimize(fun, x0, jac=None, bounds=None, constraints=(), options=None, callback=None)`` in the
  shape of ``scipy.optimize.minimize``. Constraints follow **scipy's sign convention**: a dict
  ``{'type': 'ineq', 'fun': c, 'jac': dc}`` means ``c(x) >= 0``. CONMIN's own convention is
  ``g(x) <= 0``, so each constraint is handed to CONMIN as ``g = -c(x)`` (and its gradient as
  ``-dc``). The result's ``g``, ``calls`` and ``history`` are CONMIN's records and so carry CONMIN's
  ``g`` (``g <= 0`` feasible); ``constr`` is the same final values in scipy's sign (``c = -g``).
* ``Solver(x0, ncon, ...)``: the reverse-communication form, for teaching. It speaks CONMIN's own
  language: ``for req in solver:`` yields each request; answer an ``'evaluate'`` request with
  ``req.set_values(obj, g)`` (``g_j <= 0`` feasible) and a ``'gradient'`` request with
  ``req.set_gradient(df, dg)``.

Options are CONMIN's legacy control parameters (COMMON /CNMN1/) by their legacy names,
case-insensitive. A value left at 0 means the legacy default, exactly as in the legacy code (the
rule in each row); ``result.substitutions`` lists each substitution and ``result.options``
holds the values used:

=========  ===================================================================================
IPRINT     0..5, level of the legacy printed report, returned as the result's ``report`` text
ITMAX      iteration limit; <= 0 -> 20
ICNDIR     conjugate-direction restart interval; = 0 -> NDV+1
NSCAL      0 no scaling; > 0 rescale every NSCAL iterations; < 0 use ``SCAL``
SCAL       the user scaling vector (NDV entries), used when NSCAL < 0
NFDG       0 all gradients by CONMIN's finite differences; 1 all supplied; 2 supplied objective
           gradient, constraint gradients by finite differences (minimize: from what is given)
LINOBJ     non-zero declares the objective linear
ITRM       consecutive iterations of the convergence tests (DELFUN, DABFUN); <= 0 -> 3
FDCH       relative finite-difference step; <= 0 -> 0.01
FDCHM      minimum absolute finite-difference step; <= 0 -> 0.01
CT         constraint thickness (made negative); = 0 -> -0.1 (constraints normalized to order one,
           e.g. ``stress / allowable - 1``)
CTMIN      minimum abs(CT), the thickness inside which a constraint counts as satisfied; <= 0 -> 0.004
CTL        thickness of linear constraints; = 0 -> -0.01
CTLMIN     minimum abs(CTL); <= 0 -> 0.001
THETA      push-off factor of the feasible direction; <= 0 -> 1.0
PHI        accepted; ignored exactly as in the legacy code (its PHI is internal, starting at 5)
DELFUN     relative objective-change tolerance; <= 0 -> 0.0001
DABFUN     absolute objective-change tolerance; <= 0 -> 0.001*ABS(OBJ0), floored at 1e-10
ALPHAX     largest fractional change of a variable in the first step; <= 0 -> 0.1
ABOBJ1     fractional objective change of the first step; <= 0 -> 0.1
N1..N5     the legacy array dimensions; 0 derives them (N3 = NCON + 2 NDV + 1: a smaller N3 stops
           the run when the active set outgrows it)
CONSTANTS  ``'legacy'`` (the default): the as-written Fortran's single-precision literals, widened;
           ``'double'``: the promoted (-fdefault-real-8) build
=========  ===================================================================================

An unknown name, a value that is not a finite number, a non-integer value for an integer option
(ITMAX, NFDG, ...) or an IPRINT outside 0..5 is a ``ValueError`` naming the option. scipy's names
map onto CONMIN's: ``options={'maxiter': n}`` is ITMAX = n and ``minimize(..., tol=t)`` sets
CONMIN's relative objective-change test, DELFUN = t (giving both names of one option is a
``ValueError``).

**Success.** ``result.success`` is True only when the verdict (the first-order check of the final
point after the run, see :class:`OptimizeResult`) is a KKT point within tolerance, the rule of the
C++ library (``conmin::Summary::success()``), the C API (``conmin_success``) and ``propopt conmin``.
CONMIN's own stop (``termination``, ``solver_status``) never says so by itself: it stops when the
objective stops changing, which can happen far from an optimum.
"""

import inspect
import math
import warnings
from collections import namedtuple

import numpy as np

from . import _core

__all__ = ["minimize", "Solver", "Request", "OptimizeResult", "Call", "UNBOUNDED"]

#: The bound CONMIN receives for an unbounded side (None or +-inf) when another variable has a
#: bound: CONMIN's NSIDE = 1 needs both VLB and VUB for every variable, and does arithmetic on
#: them, so the bound is large but finite (the same value as ``propopt conmin`` problem files).
UNBOUNDED = 1.0e20

#: One request CONMIN made, as the legacy calls.csv records it: ``kind`` 'obj' (the values
#: returned at ``x``) or 'grad' (the current OBJ and G when the gradient was asked for);
#: ``finite_difference`` is INFOG = 1 (a finite-difference point); ``iter`` is ITER then.
Call = namedtuple("Call", "kind x obj g finite_difference iter")

# result.status: the verdict (scipy: 0 is success).
_VERDICT_STATUS = {"kkt_point": 0, "not_optimal": 1, "infeasible": 2, "not_checked": 3}

# result.solver_status: CONMIN's own stop.
_STATUS = {
    "relative_change": 0,
    "absolute_change": 0,
    "iteration_limit": 1,
    "infeasible_limit": 2,
    "active_set_overflow": 3,
    "unbounded_objective": 4,
    "linear_unconstrained": 5,
    "analysis_failed": 6,
    "aborted": 7,
}


try:  # the result is scipy's own type when scipy is there (isinstance checks, its helpers)
    from scipy.optimize import OptimizeResult as _ResultBase
except ImportError:  # pragma: no cover - scipy is optional
    class _ResultBase(dict):
        """A dict whose keys are also attributes (scipy.optimize.OptimizeResult's behaviour)."""

        def __getattr__(self, name):
            try:
                return self[name]
            except KeyError as e:
                raise AttributeError(name) from e

        __setattr__ = dict.__setitem__
        __delattr__ = dict.__delitem__

        def __dir__(self):
            return list(self.keys())


class OptimizeResult(_ResultBase):
    """The result: a ``scipy.optimize.OptimizeResult`` when scipy is importable, else a dict whose
    keys are also attributes.

    ``x, fun, jac, success, status, message, nit, nfev, njev`` as in scipy: ``success`` is True only
    when the verdict is a KKT point within tolerance; ``status`` is the verdict's (0 KKT point, 1 not
    an optimum, 2 infeasible, 3 not checked); ``message`` is the stop in plain words and the verdict
    ("stopped because ...; verdict: ...", the words ``propopt conmin`` prints); ``jac`` the
    objective gradient at x the verdict used (supplied, or central differences; None when not
    checked); nit: the iterations completed, CONMIN's ITER but for an iteration cut short by an
    abort; nfev: the evaluate requests, finite differences included; njev: the gradient requests, 0
    when CONMIN differences itself. ``start_moved``: the entries of x0 outside their bounds that
    CONMIN moved onto them before the first request (``[{'index': i, 'given': v, 'used': b}]``, a
    warning says so too). Then CONMIN's own:
    ``solver_status`` (CONMIN's stop as a number: 0 relative or absolute change, 1 iteration
    limit, 2 infeasible limit, 3 active-set overflow, 4 unbounded objective, 5 linear
    unconstrained, 6 analysis failed, 7 aborted),
    ``termination`` (the reason: 'relative_change', 'absolute_change', 'iteration_limit',
    'infeasible_limit', 'active_set_overflow', 'unbounded_objective', 'linear_unconstrained',
    'analysis_failed', 'aborted'), ``termination_messages`` (the legacy "TERMINATION CRITERION"
    lines that hold), ``history`` (one dict per iteration, iteration 0 = start point: iter, obj, x,
    g, alpha, active, violated, objective_calls), ``calls`` (every request, as :class:`Call`),
    ``g`` (CONMIN's G at x, g <= 0 feasible), ``constr`` (= -g, scipy's sign), ``active``,
    ``violated`` (0-based constraint numbers), ``active_bounds`` (-(i+1): lower bound of x_i,
    +(i+1): upper), ``ncal`` (CONMIN's NCAL(1), NCAL(2)), ``options`` (the effective options),
    ``substitutions`` and ``report`` (the legacy printout at IPRINT).

    ``verdict`` and ``kkt`` (from :func:`minimize`, and from :meth:`Solver.result` given ``check``;
    None otherwise) are ``propopt conmin``'s result.json objects of the same names: the
    first-order (KKT) check of the final point after the run. ``verdict``: ``kind``
    ('kkt_point', 'not_optimal', 'infeasible', 'not_checked'), ``text`` ("KKT point within
    tolerance", "stopped, not an optimum: ...", "infeasible by ..."), ``stop`` (the stop reason in
    plain words: "stopped because ..." or "converged: ..., at a KKT point"), ``success`` and
    ``wrong_gradients`` (supplied gradients that disagree with central differences). ``kkt``:
    the multipliers of the near-active constraints and bounds, the stationarity residual, the
    largest violation, the complementarity, which gradients were used, the feasibility tolerance
    (the run's CTMIN and CTLMIN: a constraint with 0 < g <= CTMIN is feasible for CONMIN, and is
    listed in ``within_tolerance``) (None when a function was NaN or Inf near the point).
    Variables are named x1..xn and constraints g1..gm, CONMIN's 1-based X(I) and G(J), in CONMIN's
    sign (g <= 0); a constraint dict's ``'name'`` is said beside its number ("g1 (disk)").
    """

    def __repr__(self):
        lines = []
        for key in ("message", "success", "status", "fun", "x", "jac", "nit", "nfev", "njev",
                    "termination", "start_moved"):
            if key in self and not (key == "start_moved" and not self[key]):
                lines.append((key, repr(self[key])))
        verdict, kkt = self.get("verdict"), self.get("kkt")
        if verdict:
            lines.append(("verdict", verdict.get("text", "")))
        if kkt:
            multipliers = ", ".join(f"{m['name']} = {m['value']:.4g}" for m in kkt["multipliers"])
            lines.append(("kkt", f"stationarity {kkt['stationarity_relative']:.3g} (relative), "
                                 f"largest violation {kkt['max_violation']:.3g}, "
                                 f"multipliers: {multipliers or 'none'}"))
        if not lines:  # another use of the type (an intermediate result, an Analysis)
            return super().__repr__()
        width = max(len(k) for k, _ in lines)
        return "\n".join(f"{k.rjust(width)}: {v}" for k, v in lines)


def _options(options):
    """Legacy-name options -> (numeric pairs, constants, SCAL) for propopt._core.Solver."""
    numeric, constants, scal = [], "", []
    for name, value in (options or {}).items():
        key = str(name).upper()
        if key == "SCAL":
            scal = [float(v) for v in np.asarray(value, dtype=float).ravel()]
        elif key == "CONSTANTS" and isinstance(value, str):
            constants = value
        else:
            try:
                numeric.append((key, float(value)))
            except (TypeError, ValueError):
                raise ValueError(f"option {key} must be a number, got {value!r}") from None
    return numeric, constants, scal


def _bounds(bounds, n):
    """scipy-style bounds (a Bounds object, or n (low, high) pairs with None for unbounded) ->
    (VLB, VUB) lists, both empty when no variable is bounded (NSIDE = 0)."""
    if bounds is None:
        return [], []
    if hasattr(bounds, "lb") and hasattr(bounds, "ub"):  # scipy.optimize.Bounds
        lb = np.broadcast_to(np.asarray(bounds.lb, dtype=float), (n,))
        ub = np.broadcast_to(np.asarray(bounds.ub, dtype=float), (n,))
        pairs = list(zip(lb, ub))
    else:
        pairs = list(bounds)
        if len(pairs) != n:
            raise ValueError(f"bounds: {len(pairs)} (low, high) pairs given, x0 has {n} entries")
    lower, upper, any_bound = [], [], False
    for i, pair in enumerate(pairs):
        try:
            lo, hi = pair
        except (TypeError, ValueError):
            raise ValueError(f"bounds[{i}] must be a (low, high) pair, got {pair!r}") from None
        lo = -math.inf if lo is None else float(lo)
        hi = math.inf if hi is None else float(hi)
        if math.isnan(lo) or math.isnan(hi) or lo > hi:
            raise ValueError(f"bounds[{i}] = ({lo}, {hi}): need low <= high (None or inf: unbounded)")
        any_bound = any_bound or math.isfinite(lo) or math.isfinite(hi)
        lower.append(max(lo, -UNBOUNDED))
        upper.append(min(hi, UNBOUNDED))
    return (lower, upper) if any_bound else ([], [])


def _start(x0):
    """x0 as a 1-D float array (a scalar is one variable); a 2-D x0 is refused, as scipy does."""
    x0 = np.asarray(x0, dtype=float)
    if x0.ndim > 1:
        raise ValueError(f"x0 must be 1-D (one value per variable), got an array of shape {x0.shape}")
    return x0.ravel()


def _moved_start(x0, lower, upper):
    """The entries of x0 outside their bounds, as CONMIN moves them on entry, with a warning."""
    moved = []
    for i, v in enumerate(x0):
        if lower and (v < lower[i] or v > upper[i]):
            used = lower[i] if v < lower[i] else upper[i]
            moved.append({"index": i, "given": float(v), "used": float(used)})
    if moved:
        text = ", ".join(f"x0[{m['index']}] = {m['given']:g} -> {m['used']:g}" for m in moved)
        warnings.warn(f"x0 is outside its bounds; CONMIN starts on the bounds: {text}",
                      RuntimeWarning, stacklevel=3)
    return moved


def _vector(values, size, what):
    v = np.asarray(values, dtype=float).ravel()
    if v.size != size:
        raise ValueError(f"{what} has {v.size} entries, expected {size}")
    return v


class Request:
    """One request of a :class:`Solver`: ``kind`` is 'evaluate' (answer with :meth:`set_values`)
    or 'gradient' (answer with :meth:`set_gradient`). ``x`` is the point (a copy);
    ``finite_difference`` tells that x is a finite-difference perturbation (INFOG = 1) and
    ``finite_difference_index`` which variable is perturbed; ``wanted`` lists the constraints
    (0-based) whose gradients a gradient request needs (NFDG = 1: the active and violated ones);
    ``obj`` and ``g`` are the current values at a gradient request."""

    def __init__(self, solver, kind):
        core = solver._core
        self._solver = solver
        self.kind = kind
        self.x = core.x
        self.iteration = core.iteration
        self.finite_difference = core.finite_difference_point if kind == "evaluate" else False
        self.finite_difference_index = core.finite_difference_index
        self.wanted = core.wanted_constraint_gradients if kind == "gradient" else []
        self.obj = core.obj
        self.g = core.g

    def __repr__(self):
        extra = " (finite difference)" if self.finite_difference else ""
        return f"Request({self.kind!r}, x={self.x!r}, iteration={self.iteration}){extra}"

    def set_values(self, obj, g=()):
        """Answer an 'evaluate' request: the objective and the NCON constraint values (g <= 0)."""
        self._solver._set_values(self, obj, g)

    def set_gradient(self, df, dg=None):
        """Answer a 'gradient' request: df, the objective gradient (NDV entries), and for NFDG = 1
        dg, the gradients of the ``wanted`` constraints (len(wanted) x NDV, in that order; a full
        NCON x NDV Jacobian is accepted too, its wanted rows are used)."""
        self._solver._set_gradient(self, df, dg)


def _core_property(name, doc):
    return property(lambda self: getattr(self._core, name), doc=doc)


class Solver:
    """Reverse-communication CONMIN (conmin::Solver), in CONMIN's sign convention g_j(x) <= 0::

        solver = propopt.conmin.Solver(x0, ncon=1, bounds=[(2, 50), (-50, 50)],
                                       options={"NFDG": 0})
        for req in solver:
            if req.kind == "evaluate":
                req.set_values(f(req.x), [g1(req.x)])
        print(solver.result().x)

    ``linear`` marks linear constraints (ISC > 0). Every request is recorded in ``calls``.
    """

    def __init__(self, x0, ncon=0, bounds=None, linear=None, options=None):
        x0 = _start(x0)
        if x0.size == 0:
            raise ValueError("x0 must have at least one entry (NDV >= 1)")
        self.ndv = int(x0.size)
        self.ncon = int(ncon)
        if self.ncon < 0:
            raise ValueError(f"ncon must be >= 0, got {ncon}")
        lower, upper = _bounds(bounds, self.ndv)
        self._lower, self._upper = lower, upper
        self.start_moved = _moved_start(x0, lower, upper)
        self._linear = [bool(flag) for flag in linear] if linear is not None else []
        isc = [] if linear is None else [1 if flag else 0 for flag in linear]
        if isc and len(isc) != self.ncon:
            raise ValueError(f"linear has {len(isc)} entries, expected ncon = {self.ncon}")
        numeric, constants, scal = _options(options)
        self._core = _core.Solver(list(x0), self.ncon, lower, upper, isc, numeric, constants, scal)
        self.nfdg = int(self._core.effective_options["NFDG"])
        self.calls = []
        self.gradient_requests = 0

    def __iter__(self):
        while True:
            kind = self._core.next()
            if kind == "finished":
                return
            req = Request(self, kind)
            if kind == "gradient":
                self.gradient_requests += 1
                self.calls.append(Call("grad", req.x, req.obj, req.g, False, req.iteration))
            yield req

    # --- answers -------------------------------------------------------------------------------
    def _record_values(self, req, obj, g):
        self.calls.append(Call("obj", req.x, obj, g, req.finite_difference, req.iteration))

    def _set_values(self, req, obj, g):
        g = _vector(g, self.ncon, "g (constraint values)")
        obj = float(obj)
        self._record_values(req, obj, g)
        self._core.set_values(obj, list(g))

    def _set_gradient(self, req, df, dg):
        df = _vector(df, self.ndv, "df (objective gradient)")
        rows = []
        if self.nfdg == 1 and req.wanted:
            if dg is None:
                raise ValueError(f"dg: the gradients of constraints {req.wanted} are wanted (NFDG = 1)")
            dg = np.asarray(dg, dtype=float).reshape(-1, self.ndv)
            if dg.shape[0] == self.ncon and self.ncon != len(req.wanted):
                dg = dg[req.wanted]
            if dg.shape[0] != len(req.wanted):
                raise ValueError(f"dg has {dg.shape[0]} rows, expected {len(req.wanted)} "
                                 f"(the wanted constraints {req.wanted}) or ncon = {self.ncon}")
            rows = list(dg.ravel())
        self._core.set_gradient(list(df), rows)

    def abort(self, reason="aborted"):
        """Stop at the last accepted iterate ('aborted' or 'analysis_failed')."""
        self._core.abort(reason)

    # --- state (read from conmin::Solver) --------------------------------------------------------
    finished = _core_property("finished", "True once CONMIN has stopped")
    x = _core_property("x", "the current (or final) point")
    obj = _core_property("obj", "OBJ held by the solver")
    g = _core_property("g", "G(1..NCON) held by the solver (g <= 0 feasible)")
    iteration = _core_property("iteration", "ITER")
    history = _core_property("history", "one dict per completed iteration (0 = start point)")
    report = _core_property("report", "the legacy printed report (at the IPRINT option) so far")

    def result(self, message=None, check=None):
        """The run as an :class:`OptimizeResult` (see its documentation). ``check(x) -> (obj, g)``
        (CONMIN's sign, g <= 0): the functions of the run, for the verdict at the final point
        (central differences, outside the call sequence); without it the verdict is not checked
        and ``success`` is False."""
        core = self._core
        reason = core.reason
        violated = core.violated_constraints
        g = core.g
        history = core.history
        res = OptimizeResult(
            x=core.x, fun=core.obj, jac=None, success=False, status=_VERDICT_STATUS["not_checked"],
            message=(message + "; " if message else "") + core.stop + "; verdict: not checked",
            solver_status=_STATUS.get(reason, 7), start_moved=list(self.start_moved),
            nit=history[-1]["iter"] if history else 0,
            nfev=sum(1 for c in self.calls if c.kind == "obj"),
            njev=self.gradient_requests,
            termination=reason, termination_messages=core.termination_messages,
            history=history, calls=list(self.calls), g=g, constr=-g,
            active=core.active_constraints, violated=violated,
            active_bounds=core.active_side_constraints,
            ncal=(core.objective_calls, core.gradient_calls),
            options=core.effective_options, substitutions=core.substitutions,
            report=core.report, verdict=None, kkt=None)
        if check is not None:
            def evaluate(x):
                obj, gx = check(x.copy())
                return _number(obj, "check"), _vector(gx, self.ncon, "check's g")

            def supplied(_x):
                return None, [None] * self.ncon

            out = self._core.verdict([f"x{i + 1}" for i in range(self.ndv)], self._lower,
                                     self._upper, evaluate, supplied, False, [False] * self.ncon,
                                     [], self._linear)
            _apply_verdict(res, out, message)
        return res


# --- minimize ----------------------------------------------------------------------------------

class _Constraints:
    """scipy-style inequality constraints c(x) >= 0 as CONMIN's g(x) = -c(x) <= 0."""

    def __init__(self, constraints, x0):
        if isinstance(constraints, dict):
            constraints = [constraints]
        self.items = []
        self.given_names = []
        for k, con in enumerate(constraints):
            if not isinstance(con, dict):
                raise TypeError(f"constraints[{k}] must be a dict with 'type', 'fun' (and 'jac')")
            kind = con.get("type")
            if kind != "ineq":
                raise ValueError(
                    f"constraints[{k}]: type {kind!r} is not supported: CONMIN handles inequality "
                    "constraints only ('ineq', c(x) >= 0)")
            unknown = set(con) - {"type", "fun", "jac", "args", "linear", "name"}
            if unknown:
                raise ValueError(f"constraints[{k}]: unknown keys {sorted(unknown)} "
                                 "(allowed: type, fun, jac, args, linear, name)")
            if not callable(con.get("fun")):
                raise TypeError(f"constraints[{k}]['fun'] must be callable")
            jac = con.get("jac")
            if jac is not None and not callable(jac):
                raise TypeError(f"constraints[{k}]['jac'] must be callable or absent")
            self.items.append((con["fun"], jac, tuple(con.get("args", ())),
                               bool(con.get("linear", False))))
            self.given_names.append(str(con.get("name", "")))
        # The sizes come from the values at x0; they are kept to answer CONMIN's first request.
        self.x0 = np.array(x0, dtype=float)
        self.first = self._c(self.x0)
        self.sizes = [v.size for v in self.first]
        self.ncon = sum(self.sizes)
        self.rows = [(k, r) for k, m in enumerate(self.sizes) for r in range(m)]

    def _c(self, x):
        out = []
        for k, (fun, _, a, _) in enumerate(self.items):
            value = fun(x.copy(), *a)
            if value is None:
                raise TypeError(f"constraints[{k}]['fun'] returned None; it must return a number "
                                "or an array of numbers (c(x) >= 0 feasible)")
            v = np.asarray(value, dtype=float).ravel()
            if hasattr(self, "sizes") and v.size != self.sizes[k]:
                raise ValueError(f"constraints[{k}]['fun'] returned {v.size} values, "
                                 f"{self.sizes[k]} at x0")
            out.append(v)
        return out

    @property
    def all_have_jac(self):
        return all(jac is not None for _, jac, _, _ in self.items)

    @property
    def linear(self):
        return [lin for (_, _, _, lin), m in zip(self.items, self.sizes) for _ in range(m)]

    def values(self, x):
        """CONMIN's G(1..NCON) = -c(x)."""
        if self.first is not None and np.array_equal(x, self.x0):
            c, self.first = self.first, None
        else:
            c = self._c(x)
        return -np.concatenate(c) if c else np.zeros(0)

    @property
    def names(self):
        """Per CONMIN constraint: its dict's 'name' ("" when none; an array constraint's entries
        are name[0], name[1], ...)."""
        return [name if m == 1 or not name else f"{name}[{r}]"
                for name, m in zip(self.given_names, self.sizes) for r in range(m)]

    @property
    def has_jac_rows(self):
        """Per CONMIN constraint: whether its dict has a 'jac'."""
        return [jac is not None for (_, jac, _, _), m in zip(self.items, self.sizes) for _ in range(m)]

    def supplied_rows(self, x, n):
        """Per CONMIN constraint: its gradient row (-dc) where 'jac' is given, else None."""
        wanted = [j for j, has in enumerate(self.has_jac_rows) if has]
        rows = dict(zip(wanted, self.gradients(x, wanted, n)))
        return [rows[j].tolist() if j in rows else None for j in range(self.ncon)]

    def gradients(self, x, wanted, n):
        """Rows of CONMIN's constraint Jacobian (-dc) for the wanted constraints, in order."""
        jacs = {}
        rows = []
        for j in wanted:
            k, r = self.rows[j]
            if k not in jacs:
                fun, jac, a, _ = self.items[k]
                m = np.asarray(jac(x.copy(), *a), dtype=float)
                if m.size != self.sizes[k] * n:
                    raise ValueError(f"constraints[{k}]['jac'] returned shape {m.shape}, "
                                     f"expected ({self.sizes[k]}, {n})")
                jacs[k] = m.reshape(self.sizes[k], n)
            rows.append(-jacs[k][r])
        return np.array(rows).reshape(len(rows), n)


def _number(out, what):
    """A function's scalar return as a float; None or a non-number is a TypeError (not a NaN)."""
    if out is None:
        raise TypeError(f"{what} returned None; it must return a number (the objective value)")
    try:
        v = np.asarray(out, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"{what} must return a number, got {type(out).__name__}") from None
    if v.size != 1:
        raise ValueError(f"{what} must return a scalar, got an array of shape {v.shape}")
    return float(v.reshape(()))


def _objective(fun, jac, args):
    """(value(x), gradient(x)) from scipy's fun/jac conventions (jac=True: fun returns (f, df))."""
    cache = {}

    def value(x):
        out = fun(x.copy(), *args)
        if jac is True:
            if not isinstance(out, (tuple, list)) or len(out) != 2:
                raise TypeError("jac=True: fun must return the pair (f, df), got "
                                f"{type(out).__name__} {out!r}")
            out, df = out
            cache["x"], cache["df"] = x.copy(), np.asarray(df, dtype=float)
        return _number(out, "fun")

    def gradient(x):
        if jac is True:
            if "x" not in cache or not np.array_equal(cache["x"], x):
                value(x)
            return cache["df"]
        return jac(x.copy(), *args)

    return value, gradient


def _wants_intermediate_result(callback):
    try:
        return list(inspect.signature(callback).parameters) == ["intermediate_result"]
    except (TypeError, ValueError):
        return False


def minimize(fun, x0, jac=None, bounds=None, constraints=(), options=None, callback=None, *,
             args=(), tol=None, verdict=True):
    """Minimize fun(x, *args) with CONMIN, in the shape of ``scipy.optimize.minimize``.

    jac: callable df(x, *args), True (fun returns (f, df)), or None / '2-point' (CONMIN's own
    forward differences, steps FDCH/FDCHM); '3-point' and 'cs' are a ValueError (CONMIN has no
    central or complex-step differences). bounds: a ``scipy.optimize.Bounds`` or n
    (low, high) pairs, None or +-inf for unbounded (see UNBOUNDED); an x0 outside them is moved onto
    them by CONMIN, with a RuntimeWarning and ``result.start_moved``. constraints: dicts
    ``{'type': 'ineq', 'fun': c, 'jac': dc, 'args': (), 'linear': False, 'name': ''}`` meaning
    c(x) >= 0 (scipy's sign; CONMIN gets g = -c <= 0); ``fun`` may return an array (one constraint
    per entry), ``jac`` then an (m, n) array; ``linear: True`` marks it linear (CONMIN's ISC);
    ``name`` is said in the verdict. options: CONMIN's legacy names (module docstring), and
    ``maxiter`` (ITMAX); ``tol`` is DELFUN. NFDG, when not given, follows from what is supplied: 0
    without jac, 1 with jac and every constraint's jac, 2 with jac but not all constraint jacs; an
    explicit NFDG = 0 leaves jac unused (CONMIN differences everything itself).
    callback(xk) runs after each iteration (or callback(intermediate_result) with an
    OptimizeResult holding x and fun); returning True or raising StopIteration stops the run
    (termination 'aborted', the last iterate kept).

    An exception raised by fun, jac or a constraint propagates unchanged (with its traceback); a
    function returning None is a TypeError. A NaN or infinite value stops the run: termination
    'analysis_failed', x and fun the last accepted iterate, the failing request the last entry of
    ``calls``.

    After the run, ``verdict=True`` checks the final point as ``propopt conmin`` does (the result's
    ``verdict``, ``kkt`` and ``jac``, see :class:`OptimizeResult`): fun and the constraints at x and
    at the 2 n central-difference points, jac and the constraint jacs at x, outside CONMIN's call
    sequence (not in ``calls``, ``nfev``, ``njev``). ``success`` is True only when that verdict
    is a KKT point within tolerance; ``verdict=False`` skips the check (``success`` False,
    ``status`` 3, verdict and kkt None).
    """
    x0 = _start(x0)
    args = tuple(args) if isinstance(args, (tuple, list)) else (args,)
    jac = _jac_choice(jac)
    cons = _Constraints(constraints, x0)
    options = _scipy_options(options, tol)
    keys = {str(k).upper(): k for k in options}
    if "NFDG" not in keys:
        options["NFDG"] = 0 if jac is None else (1 if cons.all_have_jac else 2)
    nfdg = int(options[keys.get("NFDG", "NFDG")])
    if nfdg in (1, 2) and jac is None:
        raise ValueError(f"options NFDG = {nfdg} needs the objective gradient jac")
    if nfdg == 1 and not cons.all_have_jac:
        raise ValueError("options NFDG = 1 needs 'jac' in every constraint (NFDG = 2: constraint "
                         "gradients by finite differences)")
    value, gradient = _objective(fun, jac, args)
    solver = Solver(x0, cons.ncon, bounds, cons.linear if any(cons.linear) else None, options)
    notify = _wants_intermediate_result(callback) if callback else False
    seen = solver._core.history_length
    failure = None
    for req in solver:
        if callback and solver._core.history_length > seen:
            if _run_callback(callback, notify, solver, seen):
                solver.abort("aborted")
                break
            seen = solver._core.history_length
        if req.kind == "evaluate":
            obj, g = value(req.x), cons.values(req.x)
            if not (math.isfinite(obj) and np.all(np.isfinite(g))):
                solver._record_values(req, obj, g)
                failure = _failure_text("fun" if not math.isfinite(obj) else "a constraint",
                                        len(solver.calls), req.x)
                solver.abort("analysis_failed")
                break
            req.set_values(obj, g)
        else:
            df = np.asarray(gradient(req.x), dtype=float).ravel()
            dg = cons.gradients(req.x, req.wanted, solver.ndv) if nfdg == 1 else None
            if not (np.all(np.isfinite(df)) and (dg is None or np.all(np.isfinite(dg)))):
                failure = _failure_text("jac" if not np.all(np.isfinite(df)) else "a constraint jac",
                                        len(solver.calls), req.x)
                solver.abort("analysis_failed")
                break
            req.set_gradient(df, dg)
    else:  # the run finished by itself: the last iteration(s) completed inside the final next()
        if callback and solver._core.history_length > seen:
            _run_callback(callback, notify, solver, seen)
    res = solver.result(failure)
    if jac is not None and not verdict:
        res.jac = _vector(gradient(np.array(res.x)), solver.ndv, "jac (objective gradient)")
    if verdict:
        _apply_verdict(res, _verdict(solver, value, gradient if jac is not None else None, cons),
                       failure)
    return res


def _jac_choice(jac):
    """scipy's jac argument: a callable, True, or None for CONMIN's own forward differences."""
    if isinstance(jac, str):
        if jac == "2-point":
            return None
        if jac in ("3-point", "cs"):
            raise ValueError(f"jac={jac!r} is not available: CONMIN differences forward only (its "
                             "FDCH, FDCHM steps); use jac=None or '2-point', or supply jac")
        raise ValueError(f"jac={jac!r}: allowed a callable, True, None or '2-point'")
    if jac is not None and jac is not True and not callable(jac):
        raise TypeError("jac must be callable, True, None or '2-point'")
    return jac


#: scipy's option names and the CONMIN option each one is (case-insensitive).
_SCIPY_NAMES = {"MAXITER": "ITMAX"}


def _scipy_options(options, tol):
    """options with scipy's names mapped onto CONMIN's (maxiter -> ITMAX, tol -> DELFUN)."""
    out = {}
    given = {}
    for name, value in dict(options or {}).items():
        key = _SCIPY_NAMES.get(str(name).upper(), str(name).upper())
        if key in given:
            raise ValueError(f"options: {given[key]!r} and {name!r} both set {key}")
        given[key] = name
        out[key] = value
    if tol is not None:
        if "DELFUN" in given:
            raise ValueError(f"tol and options {given['DELFUN']!r} both set DELFUN")
        out["DELFUN"] = tol
    return out


def _apply_verdict(res, out, failure=None):
    """The verdict's words into the result: success, status, message and jac (the solver's own
    stop stays in termination and solver_status)."""
    res.verdict, res.kkt = out["verdict"], out["kkt"]
    if out.get("jac") is not None and res.get("jac") is None:
        res.jac = np.asarray(out["jac"], dtype=float)
    kind = res.verdict["kind"]
    res.success = kind == "kkt_point"
    res.status = _VERDICT_STATUS.get(kind, 3)
    head = failure if failure else res.verdict["stop"]
    res.message = f"{head}; verdict: {res.verdict['text']}"
    if res.start_moved:
        res.message += "; the start was outside its bounds and moved onto them (start_moved)"


def _verdict(solver, value, gradient, cons):
    """propopt conmin's verdict, kkt and jac at the solver's final point (propopt_studies'
    conmin_verdict through propopt._core), on these functions in CONMIN's sign."""
    n = solver.ndv

    def evaluate(x):
        return value(x), cons.values(x)

    def supplied(x):
        df = None if gradient is None else _vector(gradient(x), n, "jac (objective gradient)")
        return df, cons.supplied_rows(x, n)

    names = [f"x{i + 1}" for i in range(n)]
    return solver._core.verdict(names, solver._lower, solver._upper, evaluate, supplied,
                                gradient is not None, cons.has_jac_rows, cons.names,
                                cons.linear)


def _failure_text(what, call, x):
    return f"analysis failed: {what} returned NaN or Inf at request {call} (x = {list(x)})"


def _run_callback(callback, notify, solver, seen):
    """Calls the callback once per new iteration; True when it asks to stop."""
    for record in solver._core.history_from(seen):
        if record["iter"] == 0:
            continue
        try:
            if notify:
                stop = callback(OptimizeResult(x=record["x"], fun=record["obj"], nit=record["iter"]))
            else:
                stop = callback(record["x"].copy())
        except StopIteration:
            return True
        if stop is True:
            return True
    return False
