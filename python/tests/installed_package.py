"""The installed package alone (CTest python.installed_package, run by install_test.cmake after
`cmake --install` into a staging root ROOT, DESTDIR=ROOT): with PYTHONPATH = ROOT + the package's
install folder and no PROPOPT_REFERENCE_DIR, Debian's /usr/bin/python3 must

* import propopt (and its compiled part propopt._core) from the staged folder, not the build tree;
* when the package's folder is the interpreter's own site-packages (the default prefix
  /usr/local), find it on the plain interpreter's path: a real `cmake --install build` then needs
  no PYTHONPATH;
* minimize HS21 (Hock & Schittkowski 1981, problem 21: x* = (2, 0), f* = -99.96) and call the
  optimum a KKT point;
* find the installed reference data (ROOT + PREFIX/share/propopt/reference) and give the installed
  `propopt analyze --values -22.5 --J 0.5 --beta75 15`'s C_T and C_P exactly.

usage: installed_package.py ROOT PREFIX PACKAGE_DIR SITE_PACKAGES
"""

import json
import pathlib
import subprocess
import sys


def main(root, prefix, package_dir, site_packages):
    staged = pathlib.Path(root + package_dir).resolve()
    import propopt
    from propopt import _core, conmin

    for module in (propopt, _core):
        where = pathlib.Path(module.__file__).resolve().parent
        assert where == staged / "propopt", f"{module.__name__} imported from {where}, not {staged}"
    if package_dir == site_packages:
        assert package_dir in sys.path, f"{package_dir} is not on {sys.executable}'s path {sys.path}"
    print(f"imported propopt from {staged / 'propopt'} (install folder {package_dir})")

    res = conmin.minimize(lambda x: 0.01 * x[0] ** 2 + x[1] ** 2 - 100, [-1.0, -1.0],
                          jac=lambda x: [0.02 * x[0], 2 * x[1]], bounds=[(2, 50), (-50, 50)],
                          constraints=[{"type": "ineq", "fun": lambda x: 10 * x[0] - x[1] - 10,
                                        "jac": lambda x: [10.0, -1.0], "linear": True}])
    assert res.success, res.message
    assert abs(res.x[0] - 2) < 1e-3 and abs(res.x[1]) < 1e-3 and abs(res.fun + 99.96) < 1e-3, res
    assert res.verdict["kind"] == "kkt_point", res.verdict
    print(f"HS21: x = {res.x.tolist()}, f = {res.fun}, {res.nit} iterations; {res.verdict['text']}")

    case = propopt.load_case()
    reference = pathlib.Path(root + prefix) / "share" / "propopt" / "reference"
    assert pathlib.Path(case.file).resolve() == (reference / "cases" / "default.json").resolve(), case.file
    r = propopt.analyze(case, values=[-22.5], J=0.5, beta75=15)
    out = pathlib.Path("analyze")
    subprocess.run([root + prefix + "/bin/propopt", "analyze", "--out", str(out), "--values", "-22.5",
                    "--J", "0.5", "--beta75", "15"], check=True, capture_output=True)
    cli = json.loads((out / "result.json").read_text())
    assert (r.CT, r.CP) == (cli["CT"], cli["CP"]), ((r.CT, r.CP), (cli["CT"], cli["CP"]))
    print(f"analyze: C_T = {r.CT}, C_P = {r.CP} (the installed propopt analyze's)")


if __name__ == "__main__":
    main(*sys.argv[1:5])
