"""The 14 legacy CONMIN reference cases (reference/conmin-legacy/<case>/) through the Python API.

The objective and constraints are written in Python from each case's problem.json (with the legacy
driver's Fortran arithmetic, fortran_expressions.py) and handed to propopt.conmin.minimize in
scipy's sign convention (c = -g >= 0). Expected, for the as-written build (constants 'legacy',
calls.csv) and the promoted build ('double', calls.r8.csv):

* the call trace equals the C++ port's (`propopt conmin PROBLEM --constants ...`, trace.csv) bit
  for bit: same requests in the same order, same x, obj, g, infog and iter;
* the same trace agrees with the legacy Fortran's calls*.csv to 1e-10 relative, the criterion of
  the C++ legacy suite (tests/legacy/legacy_cli_test.cpp), with the same final design, counts and
  termination lines as result*.json;
* the legacy printout at IPRINT = 5 (result.report) equals the C++ tool's report.txt, and the
  result's verdict and kkt equal result.json's (the first-order check after the run).
"""

import json
import pathlib
import subprocess

import numpy as np
import pytest

from problem_files import python_problem, read_trace
from propopt import conmin

LEGACY = pathlib.Path(__file__).resolve().parents[2] / "reference" / "conmin-legacy"
CASES = sorted(p.parent.name for p in LEGACY.glob("*/problem.json"))
BUILDS = [("legacy", ""), ("double", ".r8")]
RELATIVE = 1e-10


def close(a, b):
    return a == b or abs(a - b) <= RELATIVE * max(abs(a), abs(b))


@pytest.fixture(scope="module")
def cli_runs(propopt_binary, tmp_path_factory, root):
    """The C++ tool on every case and build, at IPRINT 5: (trace.csv rows, result.json, report)."""
    runs = {}
    for case in CASES:
        for constants, _ in BUILDS:
            out = tmp_path_factory.mktemp(f"{case}-{constants}")
            subprocess.run([str(propopt_binary), "conmin",
                            str(root / "reference/conmin-legacy" / case / "problem.json"),
                            "--out", str(out / "run"), "--constants", constants, "--iprint", "5"],
                           check=True, capture_output=True)
            runs[case, constants] = (read_trace(out / "run/trace.csv"),
                                     json.loads((out / "run/result.json").read_text()),
                                     legacy_part((out / "run/report.txt").read_text()))
    return runs


def legacy_part(report):
    """report.txt of `propopt conmin` is the legacy printout, then propopt's VERDICT block two
    blank lines after it; the Python API returns only the legacy printout."""
    mark = "\n\n\n     VERDICT (propopt:"
    return report[:report.index(mark) + 1] if mark in report else report


@pytest.mark.parametrize("constants,suffix", BUILDS, ids=[b[0] for b in BUILDS])
@pytest.mark.parametrize("case", CASES)
def test_python_trace_is_the_cpp_trace_and_the_legacy_one(case, constants, suffix, root, cli_runs):
    folder = root / "reference/conmin-legacy" / case
    fun, kwargs = python_problem(json.loads((folder / "problem.json").read_text()))
    kwargs["options"].update({"CONSTANTS": constants, "IPRINT": 5})
    res = conmin.minimize(fun, **kwargs)
    cpp_trace, cpp_result, cpp_report = cli_runs[case, constants]

    # Bit for bit the C++ port's trace.
    assert len(res.calls) == len(cpp_trace)
    for k, (py, cpp) in enumerate(zip(res.calls, cpp_trace), start=1):
        assert (py.kind, py.finite_difference, py.iter) == (cpp.kind, cpp.finite_difference, cpp.iter), k
        assert list(py.x) == cpp.x, f"call {k} x"
        assert py.obj == cpp.obj, f"call {k} obj"
        assert list(py.g) == cpp.g, f"call {k} g"
    assert res.report == cpp_report
    # propopt conmin's verdict of the final point, word for word and digit for digit.
    assert res.verdict == cpp_result["verdict"]
    assert res.kkt == cpp_result["kkt"]
    assert res.nit == cpp_result["iterations"]
    assert res.nfev == cpp_result["n_obj_calls"]
    assert res.njev == cpp_result["n_grad_calls"]

    # The legacy Fortran's trace and result, to 1e-10 relative.
    legacy_trace = read_trace(folder / f"calls{suffix}.csv")
    legacy = json.loads((folder / f"result{suffix}.json").read_text())
    assert len(res.calls) == len(legacy_trace)
    for k, (py, old) in enumerate(zip(res.calls, legacy_trace), start=1):
        assert (py.kind, py.finite_difference, py.iter) == (old.kind, old.finite_difference, old.iter), k
        values = list(py.x) + [py.obj] + list(py.g)
        expected = old.x + [old.obj] + old.g
        assert all(close(a, b) for a, b in zip(values, expected)), f"call {k}: {values} vs {expected}"
    assert all(close(a, b) for a, b in zip(res.x, legacy["final"]["x"]))
    assert close(res.fun, legacy["final"]["obj"])
    assert all(close(a, b) for a, b in zip(res.g, legacy["final"]["g"]))
    assert np.array_equal(res.constr, -res.g)
    assert res.nit == legacy["iterations"]
    assert res.ncal == (legacy["conmin_counters"]["NCAL1_function_evaluations"],
                        legacy["conmin_counters"]["NCAL2_gradient_evaluations"])
    assert res.termination_messages == legacy["termination"]


def test_the_cases_are_all_there():
    # The 14 public cases of reference/conmin-legacy/README.md (a missing folder must not shrink
    # the comparison silently).
    assert len(CASES) == 14
