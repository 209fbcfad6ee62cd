"""The coupled aeroelastic analysis of a composite propeller blade from Python (the paper's Fig. 2:
blade element loads -> FSDT plate -> elastic twist -> new loads, until the twist settles), the same
code as ``propopt analyze`` and ``propopt sweep``.

* ``load_case(path=None, laminate=None, rpm=None, chord_scale=None)``: a case file (default
  reference/cases/default.json) with the command line's overrides.
* ``analyze(case=None, laminate=None, J=None, beta75=None, values=None, metal=False,
  zero_coupling=False)``: one analysis -> :class:`Analysis` (C_T, C_P, eta, tip twist, the station
  table as numpy arrays).
* ``sweep(case=None, laminate="[0/90/theta]s", theta=..., J=None, beta75=None, ...)``: the theta
  sweep of Figs. 5-7 -> a dict of numpy columns (the columns of sweep.csv).

Ply angles are in degrees from the span axis toward the leading edge; twist is nose-up positive.
A case beyond its divergence speed raises :class:`DivergenceError`, a loop that does not settle
:class:`NonConvergenceError` (both :class:`AnalysisError`); bad input is a ``ValueError`` naming
the field.
"""

import errno
import os
import pathlib

import numpy as np

from . import _core
from .conmin import OptimizeResult

__all__ = ["load_case", "analyze", "sweep", "Case", "Analysis", "AnalysisError",
           "DivergenceError", "NonConvergenceError"]

AnalysisError = _core.AnalysisError
DivergenceError = _core.DivergenceError
NonConvergenceError = _core.NonConvergenceError


class Case:
    """A loaded case file and its coupled-analysis set-up (mesh, load transfer, metal blade), made
    once and reused by every analysis of the case."""

    def __init__(self, path=None, laminate=None, rpm=None, chord_scale=None):
        path = _default_case() if path is None else os.fspath(path)
        if path and not os.path.exists(path):  # the C++ loader's error would be a ValueError
            raise FileNotFoundError(errno.ENOENT, "case file not found", path)
        self._core = _core.Case(path, laminate, rpm, chord_scale)
        self._analysis = None

    @property
    def analysis(self):
        if self._analysis is None:
            self._analysis = _core.CoupledAnalysis(self._core)
        return self._analysis

    file = property(lambda self: self._core.file, doc="the case file read")
    laminate = property(lambda self: self._core.laminate, doc="the case's stacking sequence")
    laminate_variables = property(lambda self: self._core.laminate_variables)
    laminate_values = property(lambda self: self._core.laminate_values)
    J = property(lambda self: self._core.J, doc="default advance ratio (operating.J[0])")
    beta75 = property(lambda self: self._core.beta75, doc="default blade angle at 0.75 R, deg")
    rpm = property(lambda self: self._core.rpm)
    diameter = property(lambda self: self._core.diameter, doc="propeller diameter, m")

    def __repr__(self):
        return f"Case({self.file!r}, laminate={self.laminate!r}, J={self.J}, beta75={self.beta75})"


def shipped_reference():
    """The reference data next to the package: the nearest share/propopt/reference above it, the
    rule the propopt executable applies to its own location (app/io/formats/src/reference_data.cpp):
    <build>/share/propopt/reference (a link to the checkout's reference/) for <build>/python, and
    <prefix>/share/propopt/reference after ``cmake --install``. None when there is none."""
    for folder in pathlib.Path(__file__).resolve().parents:
        candidate = folder / "share" / "propopt" / "reference"
        if candidate.is_dir():
            return candidate
    return None


def _default_case():
    """The default case: "" (the C++ loader's choice: $PROPOPT_DEFAULT_CASE, else
    $PROPOPT_REFERENCE_DIR/cases/default.json) when either is set, else the shipped reference
    data's cases/default.json, else "" (the loader then searches from the interpreter's location)."""
    if os.environ.get("PROPOPT_DEFAULT_CASE") or os.environ.get("PROPOPT_REFERENCE_DIR"):
        return ""
    reference = shipped_reference()
    return str(reference / "cases" / "default.json") if reference else ""


def load_case(path=None, laminate=None, rpm=None, chord_scale=None):
    """A :class:`Case` from a case file (None: reference/cases/default.json) with the overrides of
    ``propopt analyze --laminate/--rpm/--chord-scale``."""
    return Case(path, laminate, rpm, chord_scale)


def _case(case):
    return case if isinstance(case, Case) else Case(case)


def ply_angles(laminate, values=None, case=None):
    """The full ply stack (bottom to top, degrees) of a laminate: a stacking-sequence text such as
    "[0/90/theta]s" with ``values`` for its variables (in order of appearance), or a sequence of
    ply angles as it is. None: the case's laminate (with its values unless ``values`` is given)."""
    if laminate is None:
        if case is None:
            raise ValueError("laminate: give a stacking sequence or a case")
        laminate = case.laminate
        if values is None:
            values = case.laminate_values
    if isinstance(laminate, str):
        return _core.ply_angles(laminate, [] if values is None else
                                [float(v) for v in np.atleast_1d(values)])
    if values is not None:
        raise ValueError("values: only for a stacking-sequence text with variables")
    angles = [float(a) for a in laminate]
    for i, a in enumerate(angles):
        if not -90.0 <= a <= 90.0:
            raise ValueError(f"laminate[{i}] = {a}: a ply angle must be in [-90, 90] degrees")
    return angles


class Analysis(OptimizeResult):
    """One coupled analysis (a dict with attribute access): ``CT, CP, eta`` of the deformed blade
    (``eta_meaningful`` False when C_T <= 0), ``CT_rigid, CP_rigid, eta_rigid`` of the same blade
    undeformed, ``tip_twist_deg``, ``tip_deflection_m``, ``converged``, ``passes``, ``loop_gain``,
    ``thrust_N``, ``power_W``, ``ply_angles_deg`` (empty for the metal blade), ``J``, ``beta75``,
    and ``stations``: the per-blade-element table as numpy arrays ``r_over_R``, ``twist_deg``,
    ``deflection_m``."""

    def __repr__(self):
        keys = ["CT", "CP", "eta", "tip_twist_deg", "converged", "passes", "J", "beta75"]
        return "Analysis(" + ", ".join(f"{k}={self[k]!r}" for k in keys) + ")"


def _analysis(raw):
    raw = dict(raw)
    raw["stations"] = {k: np.asarray(raw.pop(k)) for k in ("r_over_R", "twist_deg", "deflection_m")}
    raw["ply_angles_deg"] = np.asarray(raw["ply_angles_deg"])
    return Analysis(raw)


def analyze(case=None, laminate=None, J=None, beta75=None, values=None, metal=False,
            zero_coupling=False):
    """One coupled analysis, as ``propopt analyze``: the composite blade of ``laminate`` (see
    :func:`ply_angles`; None: the case's) at advance ratio ``J`` and blade angle ``beta75`` (deg;
    None: the case's defaults), or with ``metal=True`` the isotropic reference blade.
    ``zero_coupling=True`` sets D16 = D26 = 0 (only the centre-of-pressure offset twists the blade).
    ``case``: a :class:`Case`, a case-file path or None (the default case)."""
    case = _case(case)
    J = case.J if J is None else float(J)
    beta75 = case.beta75 if beta75 is None else float(beta75)
    if metal:
        if laminate is not None or values is not None:
            raise ValueError("metal=True analyzes the metal blade: give no laminate or values")
        return _analysis(case.analysis.run_metal(J, beta75))
    plies = ply_angles(laminate, values, case)
    return _analysis(case.analysis.run(plies, J, beta75, bool(zero_coupling)))


def sweep(case=None, laminate="[0/90/theta]s", theta=tuple(range(-90, 91, 15)), J=None, beta75=None,
          keep_going=False, threads=0):
    """The theta sweep of Figs. 5-7, as ``propopt sweep``: the one-variable ``laminate`` at every
    ``theta`` (deg), ``J`` and ``beta75`` (lists; None: the case's defaults), with the metal blade
    at every operating point. Returns a dict of numpy arrays, one entry per row in the order
    beta75, J, theta: theta_deg, J, beta75_deg, CT, CP, eta, converged, passes, tip_twist_deg,
    CT_metal, CP_metal, eta_metal, tip_twist_metal_deg, CT_rigid, CP_rigid, eta_rigid, and the list
    ``error`` (why a row did not converge, with keep_going=True; otherwise the first failure
    raises). ``threads`` 0: one per core."""
    case = _case(case)
    Js = [case.J] if J is None else [float(v) for v in np.atleast_1d(J)]
    betas = [case.beta75] if beta75 is None else [float(v) for v in np.atleast_1d(beta75)]
    thetas = [float(v) for v in np.atleast_1d(theta)]
    raw = case.analysis.sweep(laminate, thetas, Js, betas, bool(keep_going), int(threads))
    out = {k: np.asarray(v) for k, v in raw.items() if k != "error"}
    out["error"] = list(raw["error"])
    return out
