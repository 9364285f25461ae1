"""The Python module far_polar against polar_refine.

Every number the module returns is checked against build/bin/polar_refine run on
the same file (--out writes %.17g, which parses back to the same double, and
--report prints %.17g JSON): positions, faces, limit positions and normals and
the report must be equal exactly. Stencil layouts are checked against
positions(), error messages against polar_refine's stderr line.

Run by ctest (python.pytest) with PYTHONPATH=build/python and
FAR_POLAR_POLAR_REFINE set; by hand:
    PYTHONPATH=build/python /usr/bin/python3 -m pytest -q tests/python
"""
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest
import scipy.sparse

import far_polar as fp

ROOT = pathlib.Path(__file__).resolve().parents[2]
TOOL = os.environ.get("FAR_POLAR_POLAR_REFINE", str(ROOT / "build" / "bin" / "polar_refine"))
BAD = ROOT / "tests" / "data" / "bad"
SHAPES = ROOT / "tests" / "data" / "opensubdiv-shapes"


def data(name):
    return str(ROOT / "data" / name)


def run_tool(path, level, *flags, out=None):
    """polar_refine PATH --level L FLAGS [--out OUT]; returns the CompletedProcess."""
    cmd = [TOOL, str(path), "--level", str(level), *flags]
    if out is not None:
        cmd += ["--out", str(out)]
    return subprocess.run(cmd, capture_output=True, text=True)


def parse_obj(path):
    """v / vn / f of an OBJ written by polar_refine (f as v or v//n, 1-based)."""
    v, vn, sizes, verts = [], [], [], []
    for line in open(path):
        t = line.split()
        if not t:
            continue
        if t[0] == "v":
            v.append([float(x) for x in t[1:4]])
        elif t[0] == "vn":
            vn.append([float(x) for x in t[1:4]])
        elif t[0] == "f":
            sizes.append(len(t) - 1)
            verts += [int(x.split("/")[0]) - 1 for x in t[1:]]
    return np.array(v), np.array(vn), np.array(sizes), np.array(verts)


def tool_result(tmp_path, path, level, *flags, limit=False):
    out = tmp_path / "out.obj"
    extra = ["--report"] + (["--limit-positions"] if limit else [])
    p = run_tool(path, level, *flags, *extra, out=out)
    assert p.returncode == 0, p.stderr
    return parse_obj(out), json.loads(p.stdout)


def refiner(path, level, *flags):
    """The module's refiner for the same polar_refine flags."""
    scheme = "catmark" if "catmark" in flags else "c2ps"
    r = fp.Refiner(fp.read_obj(str(path)), scheme=scheme,
                   uniform_first_step="--no-uniform-first-step" not in flags)
    r.refine(level)
    return r


CASES = [
    (data("globe.obj"), 3, ()),
    (data("globe.obj"), 2, ("--scheme", "catmark")),
    (data("globe.obj"), 2, ("--no-uniform-first-step",)),
    (data("catmark_pole64.obj"), 3, ()),
    (data("finger_tips.obj"), 2, ()),
    (data("cap_valence20.obj"), 3, ()),        # boundary, edge-only
    (data("catmark_bishop.obj"), 2, ()),       # creases, rejected candidates
    (data("mushroom.obj"), 1, ()),
    (str(SHAPES / "catmark_cube_creases1.obj"), 2, ()),  # no poles
    (str(SHAPES / "catmark_pole8.obj"), 3, ("--scheme", "catmark")),
    (str(SHAPES / "catmark_hole_test1.obj"), 2, ()),  # t hole: hole faces left out
    (str(SHAPES / "catmark_edgenone.obj"), 2, ()),    # boundary none: Far's holes
    (str(SHAPES / "catmark_nonman_edges.obj"), 2, ()),  # non-manifold, valid input
]
IDS = [f"{pathlib.Path(p).stem}-L{l}{'-' + '-'.join(f).strip('-') if f else ''}"
       for p, l, f in CASES]


@pytest.mark.parametrize("path,level,flags", CASES, ids=IDS)
def test_positions_faces_and_report_equal_polar_refine_exactly(tmp_path, path, level, flags):
    (v, _, sizes, verts), report = tool_result(tmp_path, path, level, *flags)
    r = refiner(path, level, *flags)
    P = r.positions(level)
    assert P.dtype == np.float64 and P.shape == v.shape
    assert np.array_equal(P, v)
    fs, fv = r.faces(level)
    assert fs.dtype == np.int32 and fv.dtype == np.int32
    assert np.array_equal(fs, sizes) and np.array_equal(fv, verts)
    assert r.report(level) == report
    assert r.poles() == report["poles"]
    assert r.rejected() == report["rejected"]
    assert r.num_vertices(level) == report["vertices"] and r.num_faces(level) == report["faces"]


@pytest.mark.parametrize("path,level,flags", CASES[:7], ids=IDS[:7])
def test_limit_positions_and_normals_equal_polar_refine_exactly(tmp_path, path, level, flags):
    (v, vn, _, _), _ = tool_result(tmp_path, path, level, *flags, limit=True)
    lim = refiner(path, level, *flags).limit(level)
    assert np.array_equal(lim["positions"], v)
    assert np.array_equal(lim["normals"], vn)
    kind = lim["kind"]
    # Curvature where the limit rows give it (pole closed form, bi-3 rule), NaN elsewhere.
    has = kind != fp.LIMIT_CATMARK
    assert np.all(np.isfinite(lim["gaussian"][has])) and np.all(np.isnan(lim["gaussian"][~has]))


def test_pole_curvature_in_limit_equals_the_report():
    r = refiner(data("globe.obj"), 2)
    lim = r.limit(2)
    poles = r.poles()
    pole_rows = np.flatnonzero(lim["kind"] == fp.LIMIT_POLE)
    assert len(pole_rows) == len(poles) == 2
    # The poles are the level-2 children of the control poles; their limit is eq. (32).
    got = sorted(zip(lim["gaussian"][pole_rows], lim["mean"][pole_rows]))
    want = sorted((p["gaussian"], p["mean"]) for p in poles)
    assert np.allclose(got, want, rtol=1e-12, atol=0)


def chain_apply(mats, P0):
    x = P0
    for M in mats:
        assert M.shape[1] == x.shape[0]
        x = M @ x
    return x


@pytest.mark.parametrize("path,level,flags", [CASES[0], CASES[1], CASES[5], CASES[6]],
                         ids=[IDS[0], IDS[1], IDS[5], IDS[6]])
def test_every_stencil_layout_reproduces_positions(path, level, flags):
    r = refiner(path, level, *flags)
    P0 = fp.read_obj(str(path)).points
    want = r.positions(level)
    V = r.num_vertices(level)
    scale = np.abs(want).max()

    S = r.stencils(level, layout="flattened")
    assert isinstance(S, scipy.sparse.csr_matrix) and S.dtype == np.float64
    assert S.shape == (V, len(P0))
    assert np.abs(S @ P0 - want).max() <= 1e-13 * scale
    assert np.allclose(np.asarray(S.sum(axis=1)).ravel(), 1.0, rtol=0, atol=1e-12)  # affine

    E, C = r.stencils(level, layout="composed")
    nm = 5 * r.num_poles
    assert E.shape == (len(P0) + nm, len(P0)) and C.shape == (V, len(P0) + nm)
    assert np.array_equal((E @ P0)[: len(P0)], P0)  # E starts with the identity
    assert np.abs(C @ (E @ P0) - want).max() <= 1e-13 * scale

    chain = r.stencils(level, layout="per-level")
    assert len(chain) == level + 1
    # The per-level chain is the arithmetic positions() does: equal exactly.
    assert np.array_equal(chain_apply(chain, P0)[:V], want)
    # Each level's table ends at that level's vertices, then its moments.
    for m in range(level):
        assert chain[m + 1].shape[0] == r.num_vertices(m + 1) + nm
    # A lower level from the same refiner.
    assert np.array_equal(chain_apply(r.stencils(1, layout="per-level"), P0)[: r.num_vertices(1)],
                          r.positions(1))


def test_per_level_tables_weights_per_row_stay_small_at_valence_64():
    """Polar rows of the per-level tables are a handful of weights on the pole and
    the moments; only the flattened table is dense there."""
    r = refiner(data("catmark_pole64.obj"), 3)
    chain = r.stencils(3, layout="per-level")
    for T in chain[1:]:
        assert np.diff(T.indptr).max() <= 16
    S = r.stencils(3, layout="flattened")
    assert np.diff(S.indptr).max() >= 64


def test_other_control_points_refine_linearly():
    r = refiner(data("globe.obj"), 2)
    P0 = fp.read_obj(data("globe.obj")).points
    # Doubling is exact in floating point, so the refinement doubles exactly.
    assert np.array_equal(r.positions(2, points=2.0 * P0), 2.0 * r.positions(2))
    Q = P0 + np.array([1.0, -2.0, 0.5])
    S = r.stencils(2, layout="flattened")
    assert np.abs(r.positions(2, points=Q) - S @ Q).max() < 1e-13
    with pytest.raises(ValueError, match="expected 182 control points"):
        r.positions(2, points=P0[:-1])


def test_mesh_from_arrays_equals_read_obj():
    m = fp.read_obj(data("catmark_bishop.obj"))
    pairs, sharp = m.creases
    assert len(pairs) > 0
    m2 = fp.Mesh(m.points, m.face_sizes, m.face_vertices, creases=(pairs, sharp),
                 corners=m.corners, boundary=m.boundary)
    for level in (1, 2):
        a, b = fp.Refiner(m), fp.Refiner(m2)
        a.refine(level)
        b.refine(level)
        assert np.array_equal(a.positions(level), b.positions(level))
        ra, rb = a.report(level), b.report(level)
        # The file's vt make a face-varying channel the arrays (no UVs) lack.
        assert len(ra.pop("fvarChannels")) == 1 and rb.pop("fvarChannels") == []
        assert ra == rb
    # Python lists work as well as arrays.
    m3 = fp.Mesh(m.points.tolist(), list(m.face_sizes), list(m.face_vertices))
    assert m3.num_vertices == m.num_vertices and m3.num_faces == m.num_faces


OPEN_QUAD = """v 0 0 0
v 1 0 0
v 2 0 0
v 0 1 0
v 1 1 1
v 2 1 0
v 0 2 0
v 1 2 0
v 2 2 0
f 1 2 5 4
f 2 3 6 5
f 4 5 8 7
f 5 6 9 8
"""


@pytest.mark.parametrize("boundary,tag", [("none", 0), ("edge-and-corner", 1), ("edge-only", 2)])
def test_boundary_option_equals_the_obj_tag(tmp_path, boundary, tag):
    path = tmp_path / f"grid_{tag}.obj"
    path.write_text(OPEN_QUAD + f"t interpolateboundary 1/0/0 {tag}\n")
    (v, _, _, _), _ = tool_result(tmp_path, path, 2)
    m = fp.read_obj(str(path))
    assert m.boundary == boundary
    arrays = fp.Mesh(m.points, m.face_sizes, m.face_vertices, boundary=boundary)
    r = fp.Refiner(arrays)
    r.refine(2)
    assert np.array_equal(r.positions(2), v)


def test_crease_and_corner_arrays_equal_the_obj_tags(tmp_path):
    path = tmp_path / "creased.obj"
    path.write_text(OPEN_QUAD + "t crease 2/1/0 1 4 2.5\nt crease 2/1/0 4 5 2.5\nt corner 1/1/0 8 3\n")
    (v, _, _, _), _ = tool_result(tmp_path, path, 2)
    m = fp.read_obj(str(path))
    plain = fp.read_obj_string(OPEN_QUAD, "grid")
    r = fp.Refiner(fp.Mesh(plain.points, plain.face_sizes, plain.face_vertices,
                           creases=([[1, 4], [4, 5]], 2.5), corners=([8], [3.0])))
    r.refine(2)
    assert np.array_equal(r.positions(2), v)
    pairs, sharp = m.creases
    # OpenSubdiv's tags index vertices from 0.
    assert pairs.tolist() == [[1, 4], [4, 5]] and sharp.tolist() == [2.5, 2.5]
    # And the tags do something: without them the result differs.
    r0 = fp.Refiner(plain)
    r0.refine(2)
    assert not np.array_equal(r0.positions(2), v)


def test_hole_array_equals_the_obj_tag():
    tagged = fp.read_obj(str(SHAPES / "catmark_hole_test1.obj"))
    assert tagged.holes.size > 0
    plain = fp.Mesh(tagged.points, tagged.face_sizes, tagged.face_vertices,
                    holes=tagged.holes)
    a, b = fp.Refiner(tagged), fp.Refiner(plain)
    a.refine(2)
    b.refine(2)
    assert np.array_equal(a.positions(2), b.positions(2))
    for x, y in zip(a.faces(2), b.faces(2)):
        assert np.array_equal(x, y)
    # The holes are left out of faces(), kept by faces(holes=True).
    all_sizes, _ = a.faces(2, holes=True)
    assert a.hole_faces(2).sum() > 0
    assert len(a.faces(2)[0]) == len(all_sizes) - a.hole_faces(2).sum()


def failing_corpus():
    """Files of the hostile corpus that polar_refine refuses (exit 2)."""
    files = []
    for f in sorted(BAD.iterdir()):
        if f.suffix not in (".obj", ".bin"):
            continue
        p = run_tool(f, 2)
        if p.returncode == 2:
            files.append((f, p.stderr))
    return files


def test_errors_raise_value_error_with_polar_refines_message():
    cases = failing_corpus()
    assert len(cases) >= 20  # the corpus README lists the failing files
    for path, stderr in cases:
        lines = stderr.splitlines()
        assert len(lines) == 1 and lines[0].startswith("polar_refine: "), stderr
        want = lines[0][len("polar_refine: "):]
        with pytest.raises(ValueError) as err:
            r = fp.Refiner(fp.read_obj(str(path)))
            r.refine(2)
        assert str(err.value) == want, path.name


def test_read_obj_string_errors_name_the_given_name():
    with pytest.raises(ValueError, match=r"^mine:2: "):
        fp.read_obj_string("v 0 0 0\nf 1 2\n", "mine")


def test_bad_arrays_and_options_raise_value_error():
    m = fp.read_obj(data("globe.obj"))
    P, fs, fv = m.points, m.face_sizes, m.face_vertices
    bad = fv.copy()
    bad[0] = 10_000
    with pytest.raises(ValueError, match="10000"):
        fp.Mesh(P, fs, bad)
    with pytest.raises(ValueError, match=r"shape \(N, 3\)"):
        fp.Mesh(P[:, :2], fs, fv)
    with pytest.raises(ValueError, match="expected integers"):
        fp.Mesh(P, fs.astype(float), fv)
    with pytest.raises(ValueError, match="unknown boundary 'smooth'"):
        fp.Mesh(P, fs, fv, boundary="smooth")
    with pytest.raises(ValueError, match="unknown scheme 'loop'"):
        fp.Refiner(m, scheme="loop")
    r = fp.Refiner(m)
    with pytest.raises(ValueError, match=r"level 2 is not refined.*refine\(2\)"):
        r.positions(2)
    r.refine(1)
    with pytest.raises(ValueError, match="unknown stencil layout"):
        r.stencils(1, layout="dense")
    with pytest.raises(ValueError):
        r.refine(fp.MAX_LEVEL + 1)
    nan = P.copy()
    nan[3, 1] = np.nan
    with pytest.raises(ValueError):
        fp.Mesh(nan, fs, fv)


def test_level_refusals_equal_polar_refine(tmp_path):
    # The memory limit: RefineUniform's own message, as polar_refine prints it.
    p = run_tool(data("catmark_bishop.obj"), 11)
    assert p.returncode == 2
    r = fp.Refiner(fp.read_obj(data("catmark_bishop.obj")))
    with pytest.raises(ValueError) as err:
        r.refine(11)
    assert "polar_refine: " + str(err.value) == p.stderr.strip()


def test_reader_warnings_are_kept():
    m = fp.read_obj(str(BAD / "unknown_tags.obj"))
    assert len(m.warnings) >= 1


@pytest.mark.parametrize("name", ["globe.obj", "catmark_bishop.obj", "cap_valence20.obj"])
def test_pole_faces_are_the_fans_of_valence_n_times_2_to_the_level(name):
    r = refiner(data(name), 3)
    mask = r.pole_faces(3)
    fs, _ = r.faces(3)
    assert mask.dtype == bool and mask.shape == fs.shape
    assert np.all(fs[mask] == 3)
    assert mask.sum() == sum(p["valence"] for p in r.poles()) * 2 ** 3
    e = r.estimate(3)  # computed from the base level alone
    assert e["faces"] == r.num_faces(3) and e["vertices"] >= r.num_vertices(3)


# --- One spelling, one set of defaults (far_polar/names.h) -----------------

def test_defaults_are_the_library_s_and_polar_refine_s(tmp_path):
    """Mesh() without options is a file without tags (read_obj, polar_refine);
    stencils() is the composed chain, as polar_refine --stencils writes it."""
    g = fp.read_obj(data("globe.obj"))
    m = fp.Mesh(g.points, g.face_sizes, g.face_vertices)
    for key in ("boundary", "fvar_interpolation", "creasing", "triangle_subdivision"):
        assert getattr(m, key) == getattr(g, key), key
    assert (m.boundary, m.fvar_interpolation) == ("edge-only", "all")
    r = fp.Refiner(m)
    assert r.scheme == "c2ps"
    r.refine(2)
    default = r.stencils(2)
    composed = r.stencils(2, layout="composed")
    assert len(default) == 2
    for a, b in zip(default, composed):
        assert (a != b).nnz == 0
    # the report of a UV mesh without a tag names the mode polar_refine uses
    obj = tmp_path / "uv.obj"
    obj.write_text("".join("v %r %r %r\n" % tuple(p) for p in g.points) +
                   "".join("vt %r %r\n" % (p[0], p[2]) for p in g.points) +
                   "".join("f " + " ".join("%d/%d" % (v + 1, v + 1) for v in f) + "\n"
                           for f in np.split(g.face_vertices, np.cumsum(g.face_sizes)[:-1])))
    tool = json.loads(run_tool(obj, 1, "--report").stdout)
    assert tool["fvarChannels"][0]["fvarInterpolation"] == "all"
    ru = fp.Refiner(fp.read_obj(str(obj)))
    ru.refine(1)
    assert ru.report(1) == tool


def test_former_spellings_warn_and_mean_the_same():
    g = fp.read_obj(data("globe.obj"))
    args = (g.points, g.face_sizes, g.face_vertices)
    uv = dict(uvs=g.points[:, [0, 2]])
    with pytest.warns(DeprecationWarning, match="fvar_linear.*fvar_interpolation"):
        old = fp.Mesh(*args, fvar_linear="corners-only", **uv)
    assert old.fvar_interpolation == "corners-only"
    with pytest.warns(DeprecationWarning, match="Mesh.fvar_interpolation"):
        assert old.fvar_linear == "corners-only"
    with pytest.warns(DeprecationWarning):
        same = fp.Mesh(*args, fvar_linear="none", fvar_interpolation="none", **uv)
    assert same.fvar_interpolation == "none"
    with pytest.warns(DeprecationWarning), pytest.raises(ValueError, match="disagree"):
        fp.Mesh(*args, fvar_linear="none", fvar_interpolation="boundaries", **uv)
    with pytest.warns(DeprecationWarning), pytest.raises(ValueError,
                                                         match="unknown fvar_linear 'smooth'"):
        fp.Mesh(*args, fvar_linear="smooth", **uv)
    with pytest.raises(ValueError, match=r"unknown fvar_interpolation 'smooth' \(none, "
                                         r"corners-only, corners-plus1, corners-plus2, "
                                         r"boundaries or all\)"):
        fp.Mesh(*args, fvar_interpolation="smooth", **uv)
    r = fp.Refiner(fp.Mesh(*args))
    r.refine(2)
    new = r.stencils(2, layout="per-level")
    with pytest.warns(DeprecationWarning, match="per-level"):
        former = r.stencils(2, layout="per_level")
    assert len(former) == len(new) == 3
    for a, b in zip(former, new):
        assert (a != b).nnz == 0
    with pytest.raises(ValueError, match=r"unknown stencil layout 'dense' \(composed, "
                                         r"flattened or per-level\)"):
        r.stencils(2, layout="dense")


def test_names_and_defaults_are_exposed_for_front_ends():
    assert fp.NAMES["fvar_interpolation"] == ["none", "corners-only", "corners-plus1",
                                              "corners-plus2", "boundaries", "all"]
    assert fp.NAMES["stencil_layout"] == ["composed", "flattened", "per-level"]
    assert fp.NAMES["scheme"] == ["c2ps", "catmark"]
    g = fp.read_obj(data("globe.obj"))  # no tags: the defaults
    for key in ("boundary", "fvar_interpolation", "creasing", "triangle_subdivision"):
        assert fp.DEFAULTS[key] == getattr(g, key) and fp.DEFAULTS[key] in fp.NAMES[key]
    assert fp.DEFAULTS["scheme"] == "c2ps" and fp.DEFAULTS["stencil_layout"] == "composed"
    # Every name the Blender add-on maps Blender's options to is the module's
    # (its dict literals, read without importing bpy).
    import ast
    source = (ROOT / "blender" / "far_polar_addon" / "__init__.py").read_text()
    tables = {}
    for table in ("BOUNDARY", "UV_SMOOTH"):
        start = source.index(table + " = {") + len(table) + 3
        tables[table] = ast.literal_eval(source[start: source.index("}", start) + 1])
    assert set(tables["BOUNDARY"].values()) <= set(fp.NAMES["boundary"])
    assert set(tables["UV_SMOOTH"].values()) == set(fp.NAMES["fvar_interpolation"])
