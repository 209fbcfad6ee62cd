"""The Python examples (examples/python/*.py) run headless (MPLBACKEND=Agg) and do what their
docstrings promise: they print the optimum and write their plot."""

import os
import re
import subprocess
import sys

import pytest


def run_example(root, name, out, *extra):
    env = dict(os.environ, MPLBACKEND="Agg")
    done = subprocess.run([sys.executable, str(root / "examples/python" / name), "--out", str(out), *extra],
                          env=env, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_first_constrained_problem_finds_the_hand_optimum_and_plots_it(root, tmp_path):
    text = run_example(root, "first_constrained_problem.py", tmp_path)
    assert (tmp_path / "beam_section.png").stat().st_size > 10_000
    # The hand solution: b = (6 M / (4 sigma))^(1/3) = 6.30 cm, h = 2 b, A = 79.4 cm^2.
    b, h, area = (float(v) for v in re.search(r"iter.*\n(?:.*\n)*?\s*\d+\s+(\S+)\s+(\S+)\s+(\S+)\ncalls",
                                              text).groups())
    assert b == pytest.approx(6.30, abs=0.05)
    assert h == pytest.approx(12.60, abs=0.1)
    assert area == pytest.approx(79.37, rel=5e-3)
    assert "exact:  b = 6.2996" in text
    # propopt conmin's first-order check agrees that CONMIN's stop is an optimum.
    assert "verdict: KKT point within tolerance" in text and "(success = True)" in text


def test_ply_angle_sweep_prints_the_sweep_and_a_negative_thrust_optimum(root, tmp_path):
    text = run_example(root, "ply_angle_sweep.py", tmp_path, "--step", "45")
    assert (tmp_path / "ply_angle_sweep.png").stat().st_size > 10_000
    rows = re.findall(r"^\s+(-?\d+\.\d)\s+(\d\.\d+)\s+(\d\.\d+)\s+(\d\.\d+)\s+(-?\d+\.\d+)$", text, re.M)
    assert [float(r[0]) for r in rows] == [-90.0, -45.0, 0.0, 45.0, 90.0]
    # The paper's thrust mechanism: the optimum ply angle for C_T is negative (Table 1: -22.9 deg)
    # and beats the metal blade.
    theta, gain = (float(v) for v in re.search(r"theta = (-?\d+\.\d+) deg, C_T = \S+ \(([+-]\d+\.\d+) %",
                                               text).groups())
    assert -60 < theta < 0 and gain > 0
