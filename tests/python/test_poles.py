"""Pole preparation (issue 19) through the Python module: Refiner(..., prepare_poles=True).

Checked against the library's own C++ entry points only through what they must
agree on: every stencil layout, applied to the ORIGINAL control points, gives
positions(L) (which the C++ tests compare with a refiner of the prepared cage);
spots() lists what --prepare-poles did, and what polar_refine --report lists.
Run by ctest (python.pytest) with PYTHONPATH=build/python.
"""
import json
import os
import pathlib
import subprocess

import numpy as np

import far_polar as fp

ROOT = pathlib.Path(__file__).resolve().parents[2]
DEFAULTS = [ROOT / "data" / "cylinder_default.obj", ROOT / "data" / "cone_default.obj"]


def test_prepare_poles_makes_blender_defaults_polar():
    for path in DEFAULTS:
        m = fp.read_obj(str(path))
        assert len(fp.Refiner(m).poles()) == 0
        r = fp.Refiner(m, prepare_poles=True)
        assert len(r.poles()) == 2
        spots = r.spots()
        assert spots and all(s["polar"] and s["edits"] for s in spots)
        plain = fp.Refiner(m).spots()  # reported without the option, nothing edited
        assert [s["kind"] for s in plain] == [s["kind"] for s in spots]
        assert all(not s["edits"] and not s["polar"] and s["remaining"] == "" for s in plain)


def test_stencils_take_the_original_control_points():
    for path in DEFAULTS:
        m = fp.read_obj(str(path))
        r = fp.Refiner(m, prepare_poles=True)
        r.refine(2)
        P = np.asarray(m.points)
        pos = np.asarray(r.positions(2))
        F = r.stencils(2, "flattened")
        assert F.shape[1] == P.shape[0]
        assert abs(F @ P - pos).max() < 1e-12
        C = r.stencils(2, "composed")
        assert abs(C[1] @ (C[0] @ P) - pos).max() < 1e-12
        y = None
        for M in r.stencils(2, "per-level"):
            y = M @ (P if y is None else y)
        assert abs(y[: pos.shape[0]] - pos).max() < 1e-12


def test_report_spots_match_polar_refine():
    tool = os.environ.get("FAR_POLAR_POLAR_REFINE", str(ROOT / "build" / "bin" / "polar_refine"))
    for path in DEFAULTS:
        out = subprocess.run([tool, str(path), "--level", "1", "--report", "--prepare-poles"],
                             check=True, capture_output=True, text=True).stdout
        rep = json.loads(out)
        r = fp.Refiner(fp.read_obj(str(path)), prepare_poles=True)
        assert rep["spots"] == r.spots()
