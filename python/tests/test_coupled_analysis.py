"""propopt.analyze and propopt.sweep against the command-line tool on the default case
(reference/cases/default.json, [0/90/theta]s): the same C++ analysis, so the same numbers.

* `propopt analyze --values -22.5 --J 0.5 --beta75 15` (the paper's Table 1 angle region):
  result.json's C_T, C_P, eta, tip twist and per-element table equal the Python result exactly
  (JSON keeps every digit), and so do its metal blade and its D16 = D26 = 0 run;
* `propopt sweep --theta -90:90:45 --J 0.5 --beta75 15`: sweep.csv (8 significant digits) equals
  the Python columns to 1e-7 relative.
"""

import csv
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import propopt

J, BETA75 = 0.5, 15.0


@pytest.fixture(scope="module")
def case():
    return propopt.load_case()


@pytest.fixture(scope="module")
def cli_analyze(propopt_binary, tmp_path_factory):
    out = tmp_path_factory.mktemp("analyze")
    subprocess.run([str(propopt_binary), "analyze", "--out", str(out), "--values", "-22.5",
                    "--J", str(J), "--beta75", str(BETA75)], check=True, capture_output=True)
    return json.loads((out / "result.json").read_text())


def test_the_build_tree_needs_only_pythonpath(case):
    # CTest runs this file with PYTHONPATH=<build>/python alone (python/README.md: "Use it from the build
    # tree with one variable"): the default case comes from <build>/share/propopt/reference, the
    # build tree's link to reference/, as for the propopt executable.
    assert "PROPOPT_REFERENCE_DIR" not in os.environ and "PROPOPT_DEFAULT_CASE" not in os.environ
    build = pathlib.Path(propopt.__file__).resolve().parents[2]
    assert pathlib.Path(case.file) == build / "share/propopt/reference/cases/default.json"
    assert pathlib.Path(case.file).resolve() == (pathlib.Path(__file__).resolve().parents[2]
                                                 / "reference/cases/default.json")


def test_analyze_equals_the_command_line(case, cli_analyze):
    r = propopt.analyze(case, values=[-22.5], J=J, beta75=BETA75)
    cli = cli_analyze
    for key in ("CT", "CP", "eta", "tip_twist_deg", "tip_deflection_m", "passes", "converged",
                "thrust_N", "power_W"):
        assert r[key] == cli[key], key
    assert (r.CT_rigid, r.CP_rigid, r.eta_rigid) == (cli["rigid"]["CT"], cli["rigid"]["CP"],
                                                     cli["rigid"]["eta"])
    np.testing.assert_array_equal(r.ply_angles_deg, cli["ply_angles_deg"])
    np.testing.assert_array_equal(r.ply_angles_deg, [0, 90, -22.5, -22.5, 90, 0])
    for key in ("r_over_R", "twist_deg", "deflection_m"):
        assert isinstance(r.stations[key], np.ndarray)
        np.testing.assert_array_equal(r.stations[key], cli[key])
    assert r.stations["twist_deg"][-1] == r.tip_twist_deg


def test_metal_and_uncoupled_runs_equal_the_command_line(case, cli_analyze):
    metal = propopt.analyze(case, J=J, beta75=BETA75, metal=True)
    for key in ("CT", "CP", "eta", "tip_twist_deg", "passes"):
        assert metal[key] == cli_analyze["metal"][key], key
    assert metal.ply_angles_deg.size == 0
    uncoupled = propopt.analyze(case, "[0/90/theta]s", values=-22.5, J=J, beta75=BETA75,
                                zero_coupling=True)
    for key in ("CT", "CP", "eta", "tip_twist_deg"):
        assert uncoupled[key] == cli_analyze["mechanisms"]["coupling_zeroed"][key], key
    # A full stack gives the same blade as the notation with its value.
    same = propopt.analyze(case, [0, 90, -22.5, -22.5, 90, 0], J=J, beta75=BETA75)
    assert same.CT == cli_analyze["CT"]


def test_sweep_equals_the_command_line(case, propopt_binary, tmp_path):
    subprocess.run([str(propopt_binary), "sweep", "--theta", "-90:90:45", "--J", str(J),
                    "--beta75", str(BETA75), "--quiet", "--out", str(tmp_path)],
                   check=True, capture_output=True)
    with open(tmp_path / "sweep.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    s = propopt.sweep(case, "[0/90/theta]s", theta=[-90, -45, 0, 45, 90], J=[J], beta75=[BETA75])
    assert len(rows) == len(s["theta_deg"]) == 5
    for column in rows[0]:
        expected = np.array([float(r[column]) for r in rows])
        np.testing.assert_allclose(s[column].astype(float), expected, rtol=1e-7, atol=0, err_msg=column)
    # theta = -90 and +90 are the same laminate (computed once).
    assert s["CT"][0] == s["CT"][-1]


def test_negative_theta_raises_thrust_over_positive(case):
    # The paper's mechanism (Table 1, Fig. 5): negative ply angles twist the blade nose-up under
    # load and raise C_T; positive ones lower it (and C_P).
    minus = propopt.analyze(case, values=[-22.5], J=J, beta75=BETA75)
    plus = propopt.analyze(case, values=[22.5], J=J, beta75=BETA75)
    assert minus.tip_twist_deg > plus.tip_twist_deg
    assert minus.CT > plus.CT and minus.CP > plus.CP


def test_bad_input_names_the_field(case):
    with pytest.raises(ValueError, match="laminate"):
        propopt.analyze(case, "[0/90/bogus!]s", values=[1.0])
    with pytest.raises(ValueError):
        propopt.analyze(case, "[0/90/theta]s", values=[1.0, 2.0])  # one variable, two values
    with pytest.raises(ValueError, match=r"laminate\[1\]"):
        propopt.analyze(case, [0, 120, 0])
    with pytest.raises(ValueError, match="exactly one variable|one variable"):
        propopt.sweep(case, "[0/90/theta1/theta2]s", theta=[0.0])
    with pytest.raises(FileNotFoundError):
        propopt.load_case("no/such/case.json")
