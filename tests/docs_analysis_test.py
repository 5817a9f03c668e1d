#!/usr/bin/env python3
"""Runs the code blocks of docs/analysis.md, as a user would, against a
fresh study of its own (named quick, as the page's, but two small cases),
so that the page says only what works.

  docs_analysis_test.py PNEUMAP SOURCE_DIR {sqlite|pandas|paraview}

sqlite: the blocks that need nothing beyond Python's standard library;
pandas: the one that imports pandas (python3-pandas); paraview: the one run
with pvpython (paraview). Exit 0 passed, 1 failed, 77 skipped (the tool the
block needs is not installed: said so, and counted skipped by ctest)."""
import os, re, shutil, subprocess, sys, tempfile

pneumap, source, which = os.path.abspath(sys.argv[1]), sys.argv[2], sys.argv[3]
blocks = re.findall(r"```python\n(.*?)```", open(os.path.join(source, "docs/analysis.md")).read(), re.S)
chosen = [b for b in blocks if ("paraview" in b) == (which == "paraview") and ("pandas" in b) == (which == "pandas")]
if not chosen:
    sys.exit(f"FAILED: docs/analysis.md has no {which} block")
def python_with(module):
    """The first Python here that imports `module`: this one, or the system's."""
    for exe in dict.fromkeys([sys.executable, shutil.which("python3"), "/usr/bin/python3"]):
        if exe and subprocess.run([exe, "-c", f"import {module}"], capture_output=True).returncode == 0:
            return exe
    return None

interpreter = [sys.executable]
if which == "pandas":
    exe = python_with("pandas")
    if not exe:
        print("SKIPPED: pandas is not installed (Debian: python3-pandas)")
        sys.exit(77)
    interpreter = [exe]
if which == "paraview":
    if not shutil.which("pvpython"):
        print("SKIPPED: pvpython is not installed (Debian: paraview)")
        sys.exit(77)
    interpreter = ["pvpython", "--force-offscreen-rendering"]

work = tempfile.mkdtemp(prefix="pneumap-docs-")
try:
    scene = ("pipe: {orientation: horizontal, length: 0.2, diameter: 0.04, ends: closed_until_gas}\n"
             "particles: {count: 60, init: random}\n"
             "gas: {velocity: 10.0, start: 0.01, cell: 4.0e-3}\n"
             "time: {duration: 0.04}\noutput: {every: 0.005, vtk: true}\n")
    open(os.path.join(work, "scene.yaml"), "w").write(scene)
    open(os.path.join(work, "quick.yaml"), "w").write(
        "study: quick\nscene: scene.yaml\nsweep: {gas.velocity: [8.0, 12.0]}\n")
    for args in (["run", "quick.yaml", "--quiet"], ["sim", "scene.yaml", "--out", "results/vtk-example", "--quiet"]):
        subprocess.run([pneumap] + args, cwd=work, check=True)
    for k, block in enumerate(chosen):
        print(f"--- block {k + 1} of {len(chosen)} ({which}) ---", flush=True)
        r = subprocess.run(interpreter + ["-c", block], cwd=work, capture_output=True, text=True)
        print(r.stdout, end="")
        if r.returncode != 0:
            print(r.stderr)
            sys.exit(f"FAILED: block {k + 1} of docs/analysis.md ({which}) exited {r.returncode}")
    print("PASSED")
finally:
    shutil.rmtree(work, ignore_errors=True)
