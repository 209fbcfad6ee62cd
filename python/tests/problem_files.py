"""A `propopt conmin` problem file (the format of reference/conmin-legacy/<case>/problem.json and
of the lessons' examples/NN-*/*.json) as propopt.conmin.minimize arguments, its expressions with
the legacy driver's Fortran arithmetic (fortran_expressions.py): the Python run then sees the
values the C++ tool sees, bit for bit. Files with "maximize" or "equality" are refused (the
Python API has neither). read_trace reads the C++ tool's trace.csv (and the legacy calls.csv) as
propopt.conmin.Call records; run_conmin runs the C++ tool on a problem file."""

import csv
import json
import re
import subprocess
from pathlib import Path

from fortran_expressions import compile_expression
from propopt import conmin


def read_problem(path):
    """The JSON of a problem file; whole-line // comments (the lesson files' headers) dropped."""
    text = path.read_text()
    return json.loads("\n".join(line for line in text.splitlines() if not re.match(r"\s*//", line)))


def python_problem(problem):
    """minimize() arguments for a problem.json: functions, bounds, options (the loader's rules:
    a missing bound is +-1e20 when any variable is bounded, SCAL defaults to 1)."""
    names = [v["name"] for v in problem["variables"]]
    obj = problem["objective"]
    if obj.get("maximize") or any(c.get("equality") for c in problem.get("constraints", [])):
        raise ValueError(f"{problem.get('name')}: maximize/equality have no minimize() equivalent")
    f = compile_expression(obj["expression"], names)
    kwargs = {"x0": [v["initial"] for v in problem["variables"]]}
    if "gradient" in obj:
        df = [compile_expression(e, names) for e in obj["gradient"]]
        kwargs["jac"] = lambda x: [d(x) for d in df]
    constraints = []
    for c in problem.get("constraints", []):
        g = compile_expression(c["expression"], names)
        con = {"type": "ineq", "fun": (lambda x, g=g: -g(x)), "linear": c.get("linear", False),
               "name": c.get("name", "")}
        if "gradient" in c:
            dg = [compile_expression(e, names) for e in c["gradient"]]
            con["jac"] = lambda x, dg=dg: [-d(x) for d in dg]
        constraints.append(con)
    kwargs["constraints"] = constraints
    if any("lower" in v or "upper" in v for v in problem["variables"]):
        kwargs["bounds"] = [(v.get("lower", -1e20), v.get("upper", 1e20)) for v in problem["variables"]]
    options = dict(problem.get("options", {}))
    if options.get("NSCAL", 0) < 0:
        options["SCAL"] = [v.get("scale", 1.0) for v in problem["variables"]]
    kwargs["options"] = options
    return f, kwargs


def read_trace(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    nx = sum(1 for h in header if h.startswith("x"))
    ng = sum(1 for h in header if h.startswith("g"))
    out = []
    for r in body:
        out.append(conmin.Call(r[1], [float(v) for v in r[2:2 + nx]], float(r[2 + nx]),
                               [float(v) for v in r[3 + nx:3 + nx + ng]], r[3 + nx + ng] == "1",
                               int(r[4 + nx + ng])))
    return out


def run_conmin(binary, problem, out):
    """`propopt conmin PROBLEM --out OUT`: the finished process (stdout and stderr as text) and
    OUT/result.json's JSON (None when the run wrote none)."""
    done = subprocess.run([str(binary), "conmin", str(problem), "--out", str(out)], capture_output=True, text=True)
    result = Path(out) / "result.json"
    return done, (json.loads(result.read_text()) if result.exists() else None)
