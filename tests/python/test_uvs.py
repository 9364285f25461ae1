"""UVs (face-varying channels) through the Python module far_polar.

Checked against things computed without the module's face-varying code:
  - the OBJ's vt / f v/vt parsed here (Mesh.uvs of read_obj);
  - a channel without seams whose values are two coordinates of the points is
    refined as the points are (every rule is affine and Far refines such a
    channel with the vertex rules when fvar_interpolation is not 'all'; the C2PS rules
    act on its own moments at the poles): refined UVs = those coordinates of
    the refined positions;
  - a channel split by a seam refines, with fvar_interpolation='none', each chart as
    that chart cut out as its own open mesh (edge-only boundary) refines its
    points;
  - seams are kept: the seam edges of level L are the 2^L halves of the
    control seam edges, values on a seam of constant u keep that u exactly,
    corner values of 'corners-only' stay where they are;
  - the face-varying stencils of every layout reproduce refine_uvs, and
    fvar_interpolation='all' equals Far's varying (linear) stencils.
Run by ctest (python.pytest) with PYTHONPATH=build/python.
"""
import pathlib

import numpy as np
import pytest
import scipy.sparse
from scipy.spatial import cKDTree

import far_polar as fp

ROOT = pathlib.Path(__file__).resolve().parents[2]
SHAPES = ROOT / "tests" / "data" / "opensubdiv-shapes"
MODES = ["none", "corners-only", "corners-plus1", "corners-plus2", "boundaries", "all"]


def data(name):
    return str(ROOT / "data" / name)


def parse_obj_uvs(path):
    """vt values and the vt index of every face-vertex (0-based) of an OBJ."""
    vt, idx = [], []
    for line in open(path):
        t = line.split()
        if not t:
            continue
        if t[0] == "vt":
            vt.append([float(x) for x in t[1:3]])
        elif t[0] == "f":
            idx += [int(x.split("/")[1]) - 1 for x in t[1:]]
    return np.array(vt), np.array(idx)


def refined(mesh, level, **kw):
    r = fp.Refiner(mesh, **kw)
    r.refine(level)
    return r


def with_uvs(mesh, uvs, uv_indices=None, fvar_interpolation="none"):
    return fp.Mesh(mesh.points, mesh.face_sizes, mesh.face_vertices, creases=mesh.creases,
                   corners=mesh.corners, holes=mesh.holes, boundary=mesh.boundary,
                   uvs=uvs, uv_indices=uv_indices, fvar_interpolation=fvar_interpolation, name=mesh.name)


def match(A, B):
    """Max distance of a bijective nearest-neighbour matching of the rows of A
    onto those of B (inf when it is no bijection)."""
    if A.shape != B.shape:
        return np.inf
    d, i = cKDTree(B).query(A)
    return d.max() if len(np.unique(i)) == len(B) else np.inf


def edges_with_values(fs, fv, uvi):
    """{(v0, v1) sorted: [(value at v0, value at v1) for each face using the edge]}."""
    out = {}
    k = 0
    for n in fs:
        for j in range(n):
            a, b = k + j, k + (j + 1) % n
            va, vb = fv[a], fv[b]
            key, vals = ((va, vb), (uvi[a], uvi[b])) if va < vb else ((vb, va), (uvi[b], uvi[a]))
            out.setdefault(key, []).append(vals)
        k += n
    return out


def seam_edges(fs, fv, uvi):
    """Interior edges whose two faces give different values at an end."""
    return sum(1 for v in edges_with_values(fs, fv, uvi).values()
               if len(v) == 2 and v[0] != v[1])


# ---------------------------------------------------------------------------
# Input.

@pytest.mark.parametrize("name", ["catmark_fvar_bound1", "catmark_fvar_project0"])
def test_read_obj_gives_the_files_vt_as_uv_channel_0(name):
    path = SHAPES / (name + ".obj")
    vt, idx = parse_obj_uvs(path)
    m = fp.read_obj(str(path))
    assert m.num_uv_channels == 1 and m.uv_names == ["uv"]
    values, indices = m.uvs()
    assert values.dtype == np.float64 and values.shape == vt.shape
    assert np.array_equal(values, vt) and np.array_equal(indices, idx)
    assert len(indices) == len(m.face_vertices)
    assert m.fvar_interpolation == "all"  # Far's default when the file has no tag


def test_mesh_keeps_the_uvs_it_was_given():
    m = fp.read_obj(str(SHAPES / "catmark_fvar_bound1.obj"))
    values, indices = m.uvs()
    m2 = with_uvs(m, values, indices, fvar_interpolation="corners-plus2")
    v2, i2 = m2.uvs()
    assert np.array_equal(v2, values) and np.array_equal(i2, indices)
    assert m2.fvar_interpolation == "corners-plus2"
    # Python lists work as well; one value per vertex needs no indices.
    m3 = with_uvs(m, values.tolist(), indices.tolist())
    assert np.array_equal(m3.uvs()[0], values)
    m4 = with_uvs(m, m.points[:, :2])
    assert np.array_equal(m4.uvs()[1], m.face_vertices)
    # The OBJ tag sets the mode as the argument does.
    text = open(SHAPES / "catmark_fvar_bound1.obj").read()
    for k, mode in enumerate(MODES):
        # K = 0 none, 1 corners-only, 2 corners-plus1, 3 corners-plus2, 4 boundaries, 5 all.
        tagged = fp.read_obj_string(text + "t facevaryinginterpolateboundary 1/0/0 %d\n" % k,
                                    "tagged")
        assert tagged.fvar_interpolation == mode


def test_several_channels_refine_each_as_alone():
    g = fp.read_obj(data("globe.obj"))
    P = g.points
    both = fp.Mesh(P, g.face_sizes, g.face_vertices, uvs=[P[:, [0, 2]], P[:, :2]],
                   uv_names=["top", "side"], fvar_interpolation="none")
    assert both.num_uv_channels == 2 and both.uv_names == ["top", "side"]
    alone = fp.Mesh(P, g.face_sizes, g.face_vertices, uvs=P[:, :2], fvar_interpolation="none")
    a, b = refined(both, 2), refined(alone, 2)
    for x, y in zip(a.refine_uvs(2, channel=1), b.refine_uvs(2)):
        assert np.array_equal(x, y)
    with pytest.raises(ValueError, match="UV channel 2 does not exist"):
        a.refine_uvs(2, channel=2)


# ---------------------------------------------------------------------------
# A channel without seams: the positions' coordinates.

SEAMLESS = [("globe.obj", [0, 2]), ("cap_valence20.obj", [0, 2]),
            ("catmark_pole64.obj", [0, 1]), ("finger_tips.obj", [0, 1])]


CLOSED = {"globe.obj", "finger_tips.obj"}
# 'boundaries' is linear on the mesh boundary, a face-varying boundary, so
# only closed meshes there (test_boundaries_mode_keeps_the_mesh_boundary_linear).
SEAMLESS_CASES = [(n, a, mode) for mode in MODES[:5] for n, a in SEAMLESS
                  if mode != "boundaries" or n in CLOSED]


@pytest.mark.parametrize("name,axes,mode", SEAMLESS_CASES,
                         ids=["%s-%s" % (n, mode) for n, _, mode in SEAMLESS_CASES])
def test_seamless_uvs_equal_the_refined_positions_coordinates(name, axes, mode):
    m = fp.read_obj(data(name))
    assert (name in CLOSED) == (not boundary_edges(m.face_sizes, m.face_vertices))
    mesh = with_uvs(m, m.points[:, axes], fvar_interpolation=mode)
    level = 2 if name == "catmark_pole64.obj" else 3
    r = refined(mesh, level)
    assert r.num_poles > 0 and r.uv_pole_continuous().all()
    scale = np.abs(m.points).max()
    for L in range(1, level + 1):
        values, uvi = r.refine_uvs(L)
        fs, fv = r.faces(L)
        assert values.dtype == np.float64 and uvi.dtype == np.int32 and len(uvi) == len(fv)
        assert values.shape == (r.num_vertices(L), 2)  # no seam: one value per vertex
        want = r.positions(L)[fv][:, axes]
        assert np.abs(values[uvi] - want).max() <= 1e-13 * scale, (name, mode, L)


def boundary_edges(fs, fv):
    return [e for e, v in edges_with_values(fs, fv, fv).items() if len(v) == 1]


def distance_to_segments(X, A, B):
    """Distance of each point of X (K, 2) to the nearest segment A[i]-B[i]."""
    d = B - A
    t = np.clip(((X[:, None, :] - A[None]) * d[None]).sum(-1) / (d * d).sum(-1)[None], 0, 1)
    return np.linalg.norm(X[:, None, :] - (A[None] + t[..., None] * d[None]), axis=-1).min(1)


def test_boundaries_mode_keeps_the_mesh_boundary_linear():
    m = fp.read_obj(data("cap_valence20.obj"))
    ctrl = np.array(boundary_edges(m.face_sizes, m.face_vertices))
    assert len(ctrl) == 20
    xz = m.points[:, [0, 2]]  # the cap's axis is y; its boundary lies in y = 0
    A, B = xz[ctrl[:, 0]], xz[ctrl[:, 1]]
    far = {}
    for mode in ("boundaries", "none"):
        r = refined(with_uvs(m, xz, fvar_interpolation=mode), 3)
        values, idx = r.refine_uvs(3)
        fs, fv = r.faces(3)
        edges = np.array(boundary_edges(fs, fv))
        assert len(edges) == 20 * 2 ** 3
        on = np.isin(fv, edges.ravel())
        far[mode] = distance_to_segments(values[idx[on]], A, B).max()
    assert far["boundaries"] <= 1e-15  # on the control boundary polygon in UV space
    assert far["none"] > 1e-3  # smoothed inwards


@pytest.mark.parametrize("name,axes", SEAMLESS[:2], ids=[n for n, _ in SEAMLESS[:2]])
def test_linear_uvs_differ_from_the_positions_near_the_poles(name, axes):
    m = fp.read_obj(data(name))
    r = refined(with_uvs(m, m.points[:, axes], fvar_interpolation="all"), 2)
    values, uvi = r.refine_uvs(2)
    fs, fv = r.faces(2)
    assert np.abs(values[uvi] - r.positions(2)[fv][:, axes]).max() > 1e-2


# ---------------------------------------------------------------------------
# A seam along the globe's equator: two charts.

def equator_charts(offset=5.0):
    """The globe with UVs (x, z) on the northern faces and (x + offset, z) on the
    southern ones; the equator (y = 0) is a seam. Returns the mesh and each
    hemisphere as its own open mesh."""
    g = fp.read_obj(data("globe.obj"))
    P, fs, fv = g.points, g.face_sizes, g.face_vertices
    starts = np.concatenate(([0], np.cumsum(fs)[:-1]))
    north = np.array([P[fv[s:s + n], 1].min() >= -1e-9 for s, n in zip(starts, fs)])
    south = np.array([P[fv[s:s + n], 1].max() <= 1e-9 for s, n in zip(starts, fs)])
    assert np.all(north ^ south)
    face_of = np.repeat(np.arange(len(fs)), fs)
    key = fv + len(P) * (~north[face_of])  # (vertex, chart)
    used, uvi = np.unique(key, return_inverse=True)
    uvs = P[used % len(P)][:, [0, 2]]
    uvs[:, 0] += np.where(used >= len(P), offset, 0.0)
    charts = []
    for sel in (north, south):
        fsel = np.repeat(sel, fs)
        verts = np.unique(fv[fsel])
        remap = np.full(len(P), -1)
        remap[verts] = np.arange(len(verts))
        charts.append(fp.Mesh(P[verts], fs[sel], remap[fv[fsel]], boundary="edge-only"))
    return g, uvs, uvi, charts


@pytest.mark.parametrize("level", [1, 2, 3])
def test_each_chart_refines_as_its_own_open_mesh_with_mode_none(level):
    g, uvs, uvi, charts = equator_charts()
    r = refined(with_uvs(g, uvs, uvi, fvar_interpolation="none"), level)
    assert r.num_poles == 2 and r.uv_pole_continuous().all()  # the seam is far from them
    values, _ = r.refine_uvs(level)
    for k, chart in enumerate(charts):
        c = refined(chart, level)
        assert c.num_poles == 1  # each hemisphere keeps its pole
        mine = values[(values[:, 0] > 2.5) == (k == 1)] - [5.0 * k, 0.0]
        d = match(mine, c.positions(level)[:, [0, 2]])
        assert d <= 1e-13, (k, d)


@pytest.mark.parametrize("mode", MODES)
def test_the_equator_seam_is_kept_in_every_mode(mode):
    g, uvs, uvi, _ = equator_charts()
    level = 3
    r = refined(with_uvs(g, uvs, uvi, fvar_interpolation=mode), level)
    values, idx = r.refine_uvs(level)
    fs, fv = r.faces(level)
    P = r.positions(level)
    n0 = 20  # the equator's control edges
    assert seam_edges(g.face_sizes, g.face_vertices, uvi) == n0
    assert seam_edges(fs, fv, idx) == n0 * 2 ** level
    # Two values at every equator vertex, one on each chart, the same vertex.
    on = np.abs(P[fv, 1]) < 1e-12
    assert on.sum() > 0
    per_vertex = {}
    for v, i in zip(fv[on], idx[on]):
        per_vertex.setdefault(v, set()).add(i)
    assert len(per_vertex) == n0 * 2 ** level
    for v, ids in per_vertex.items():
        assert len(ids) == 2
        a, b = sorted(values[list(ids)], key=lambda x: x[0])
        assert np.abs(b - a - [5.0, 0.0]).max() <= 1e-12


# ---------------------------------------------------------------------------
# A UV sphere with Blender's seam (u = 0 | 1 on one meridian, a UV per pole triangle).

def uv_sphere(segments=16, rings=8):
    """Blender's primitive_uv_sphere_add layout: poles on z, u = j / segments
    around, v = 1 - i / rings down; each pole triangle has its own pole UV."""
    P = [[0.0, 0.0, 1.0]]
    for i in range(1, rings):
        t = np.pi * i / rings
        for j in range(segments):
            a = 2 * np.pi * j / segments
            P.append([np.sin(t) * np.cos(a), np.sin(t) * np.sin(a), np.cos(t)])
    P.append([0.0, 0.0, -1.0])
    V = lambda i, j: 1 + (i - 1) * segments + j % segments  # ring i = 1..rings-1
    south = len(P) - 1
    faces, uvs = [], []
    for j in range(segments):
        u0, u1 = j / segments, (j + 1) / segments
        faces.append([0, V(1, j), V(1, j + 1)])
        uvs.append([((u0 + u1) / 2, 1.0), (u0, 1 - 1 / rings), (u1, 1 - 1 / rings)])
        for i in range(1, rings - 1):
            faces.append([V(i, j), V(i + 1, j), V(i + 1, j + 1), V(i, j + 1)])
            va, vb = 1 - i / rings, 1 - (i + 1) / rings
            uvs.append([(u0, va), (u0, vb), (u1, vb), (u1, va)])
        faces.append([V(rings - 1, j), south, V(rings - 1, j + 1)])
        uvs.append([(u0, 1 / rings), ((u0 + u1) / 2, 0.0), (u1, 1 / rings)])
    fs = np.array([len(f) for f in faces])
    fv = np.concatenate(faces)
    flat = np.array([uv for f in uvs for uv in f])
    # Weld equal UVs at the same vertex into one value (as the add-on does).
    key = np.concatenate([fv[:, None], flat], axis=1)
    _, first, uvi = np.unique(key, axis=0, return_index=True, return_inverse=True)
    return np.array(P), fs, fv, flat[first], uvi.ravel()


@pytest.mark.parametrize("mode", MODES)
def test_uv_sphere_seam_keeps_u_0_and_1_and_values_stay_in_the_unit_square(mode):
    P, fs, fv, uvs, uvi = uv_sphere()
    mesh = fp.Mesh(P, fs, fv, uvs=uvs, uv_indices=uvi, fvar_interpolation=mode)
    level = 3
    r = refined(mesh, level)
    assert r.num_poles == 2
    # The seam and the pole UVs cut links 0-2: Far's face-varying rules there.
    assert not r.uv_pole_continuous().any()
    values, idx = r.refine_uvs(level)
    Q = r.positions(level)
    fsL, fvL = r.faces(level)
    assert np.all((values >= -1e-15) & (values <= 1 + 1e-15)), mode
    # Vertices on the seam meridian (y = 0, x > 0) between control rings 2 and
    # rings - 2: each has its u = 0 loops and its u = 1 loops, nothing between.
    # (Nearer the poles the value-space boundary runs on through the pole
    # triangles' own UVs, which the smooth modes blend in, as Far and Blender do.)
    seam = (np.abs(Q[fvL, 1]) < 1e-12) & (Q[fvL, 0] > 1e-9) & (np.abs(Q[fvL, 2]) < 0.65)
    verts = np.unique(fvL[seam])
    assert len(verts) >= 3 * 2 ** level
    u = values[idx[seam], 0]
    assert np.all((np.abs(u) <= 1e-15) | (np.abs(u - 1) <= 1e-15))
    for v in verts:
        us = values[idx[fvL == v], 0]
        assert (np.abs(us) <= 1e-15).any() and (np.abs(us - 1) <= 1e-15).any()
    # One seam edge per control seam edge half, per level.
    assert seam_edges(fsL, fvL, idx) >= seam_edges(fs, fv, uvi) * 2 ** level


# ---------------------------------------------------------------------------
# OpenSubdiv's fvar shapes (no poles): the modes act as Far's documentation says.

def corner_values(fs, fv, uvi):
    """Values used by exactly one face-vertex of a vertex that lies in more than
    one face: the face-varying corners that 'corners-only' keeps sharp."""
    count = {}
    faces_at = np.bincount(fv)
    for v, i in zip(fv, uvi):
        count[(v, i)] = count.get((v, i), 0) + 1
    return sorted({i for (v, i), c in count.items() if c == 1 and faces_at[v] > 1})


@pytest.mark.parametrize("name", ["catmark_fvar_bound1", "catmark_fvar_bound0"])
def test_corners_only_keeps_the_fvar_corners_and_none_moves_them(name):
    m = fp.read_obj(str(SHAPES / (name + ".obj")))
    uvs, uvi = m.uvs()
    corners = corner_values(m.face_sizes, m.face_vertices, uvi)
    assert len(corners) >= 4
    level = 2
    moved = {}
    for mode in ("corners-only", "none"):
        r = refined(with_uvs(m, uvs, uvi, fvar_interpolation=mode), level)
        assert r.num_poles == 0
        values, idx = r.refine_uvs(level)
        fs, fv = r.faces(level)
        # Seams neither lost nor added.
        n0 = seam_edges(m.face_sizes, m.face_vertices, uvi)
        assert n0 > 0 and seam_edges(fs, fv, idx) == n0 * 2 ** level
        d, _ = cKDTree(values).query(uvs[corners])
        moved[mode] = d
    assert moved["corners-only"].max() <= 1e-15
    assert moved["none"].max() > 1e-3


# ---------------------------------------------------------------------------
# Stencils.

def chain_apply(mats, x):
    for M in mats:
        assert M.shape[1] == x.shape[0]
        x = M @ x
    return x


@pytest.mark.parametrize("case", ["globe-continuous", "globe-equator", "uv-sphere", "bound1"])
def test_face_varying_stencils_of_every_layout_reproduce_refine_uvs(case):
    if case == "globe-continuous":
        g = fp.read_obj(data("globe.obj"))
        mesh = with_uvs(g, g.points[:, [0, 2]], fvar_interpolation="boundaries")
    elif case == "globe-equator":
        g, uvs, uvi, _ = equator_charts()
        mesh = with_uvs(g, uvs, uvi, fvar_interpolation="none")
    elif case == "uv-sphere":
        P, fs, fv, uvs, uvi = uv_sphere()
        mesh = fp.Mesh(P, fs, fv, uvs=uvs, uv_indices=uvi, fvar_interpolation="corners-plus1")
    else:
        m = fp.read_obj(str(SHAPES / "catmark_fvar_bound1.obj"))
        mesh = with_uvs(m, *m.uvs(), fvar_interpolation="corners-only")
    level = 3
    r = refined(mesh, level)
    U0 = mesh.uvs()[0]
    want, _ = r.refine_uvs(level)
    nm = 5 * int(r.uv_pole_continuous().sum())
    S = r.stencils(level, layout="flattened", interpolation="face-varying")
    assert isinstance(S, scipy.sparse.csr_matrix) and S.shape == (len(want), len(U0))
    assert np.abs(S @ U0 - want).max() <= 1e-13
    assert np.allclose(np.asarray(S.sum(axis=1)).ravel(), 1.0, rtol=0, atol=1e-12)
    E, C = r.stencils(level, layout="composed", interpolation="face-varying")
    assert E.shape == (len(U0) + nm, len(U0)) and C.shape == (len(want), len(U0) + nm)
    assert np.abs(C @ (E @ U0) - want).max() <= 1e-13
    chain = r.stencils(level, layout="per-level", interpolation="face-varying", channel=0)
    assert len(chain) == level + 1
    assert np.array_equal(chain_apply(chain, U0)[: len(want)], want)


def test_linear_uvs_equal_far_varying_interpolation():
    """fvar_interpolation='all' is Far's linear face-varying rule: on a seamless channel
    it equals Far's varying (linear) refinement of the same data."""
    g = fp.read_obj(data("globe.obj"))
    xz = g.points[:, [0, 2]]
    r = refined(with_uvs(g, xz, fvar_interpolation="all"), 3, varying=True)
    values, idx = r.refine_uvs(3)
    _, fv = r.faces(3)
    S = r.stencils(3, layout="flattened", interpolation="varying")
    assert S.shape == (r.num_vertices(3), g.num_vertices)
    assert np.abs(values[idx] - (S @ xz)[fv]).max() <= 1e-14
    # Linear rows: weights in [0, 1] that sum to 1.
    assert S.data.min() >= 0 and np.allclose(np.asarray(S.sum(axis=1)).ravel(), 1.0)
    for layout in ("composed", "per-level"):
        mats = r.stencils(3, layout=layout, interpolation="varying")
        assert np.abs(chain_apply(mats, xz)[: r.num_vertices(3)] - S @ xz).max() <= 1e-14
    # refine_varying: the same rows applied level by level, any width.
    rgb = np.random.default_rng(1).random((g.num_vertices, 3))
    assert np.abs(r.refine_varying(rgb, 3) - S @ rgb).max() <= 1e-14
    assert np.abs(r.refine_varying(xz, 3)[fv] - values[idx]).max() <= 1e-14
    with pytest.raises(ValueError, match=r"expected an array of shape \(182, K\)"):
        r.refine_varying(rgb[:-1], 3)
    with pytest.raises(ValueError, match=r"needs Refiner\(\.\.\., varying=True\)"):
        refined(g, 1).refine_varying(rgb, 1)


# ---------------------------------------------------------------------------
# Errors.

def test_bad_uvs_raise_value_error_naming_the_problem():
    m = fp.read_obj(str(SHAPES / "catmark_fvar_bound1.obj"))
    P, fs, fv = m.points, m.face_sizes, m.face_vertices
    uvs, uvi = m.uvs()
    mk = lambda **kw: fp.Mesh(P, fs, fv, **kw)
    with pytest.raises(ValueError, match=r"uvs: expected an array of shape \(N, 2\)"):
        mk(uvs=np.zeros((len(uvs), 3)), uv_indices=uvi)
    nan = uvs.copy()
    nan[7, 1] = np.nan
    with pytest.raises(ValueError, match=r"channel 0 \('uv'\): value 7 is not finite"):
        mk(uvs=nan, uv_indices=uvi)
    bad = uvi.copy()
    bad[5] = len(uvs)
    with pytest.raises(ValueError,
                       match=r"value index %d at face-vertex 5 out of range" % len(uvs)):
        mk(uvs=uvs, uv_indices=bad)
    bad[5] = -1
    with pytest.raises(ValueError, match=r"value index -1 at face-vertex 5 out of range"):
        mk(uvs=uvs, uv_indices=bad)
    with pytest.raises(ValueError, match=r"%d value indices, expected one per face-vertex \(%d\)"
                       % (len(uvi) - 1, len(uvi))):
        mk(uvs=uvs, uv_indices=uvi[:-1])
    with pytest.raises(ValueError, match="uv_indices: expected integers"):
        mk(uvs=uvs, uv_indices=uvi.astype(float))
    with pytest.raises(ValueError, match="uv_indices: given without uvs"):
        mk(uv_indices=uvi)
    with pytest.raises(ValueError, match=r"uvs: 38 values need uv_indices"):
        mk(uvs=uvs)
    with pytest.raises(ValueError, match="uv_names: 2 names for 1 UV channels"):
        mk(uvs=uvs, uv_indices=uvi, uv_names=["a", "b"])
    with pytest.raises(ValueError, match=r"uvs\[1\]: expected an array of shape \(N, 2\)"):
        mk(uvs=[uvs, uvs[:, :1]], uv_indices=[uvi, uvi])
    with pytest.raises(ValueError, match="unknown fvar_interpolation 'smooth'"):
        mk(uvs=uvs, uv_indices=uvi, fvar_interpolation="smooth")
    with pytest.raises(ValueError, match="UV channel 0 does not exist"):
        fp.Mesh(P, fs, fv).uvs()
    r = refined(mk(uvs=uvs, uv_indices=uvi), 1)
    with pytest.raises(ValueError, match="level 2 is not refined"):
        r.refine_uvs(2)
    with pytest.raises(ValueError, match="unknown interpolation 'linear'"):
        r.stencils(1, interpolation="linear")
    with pytest.raises(ValueError, match=r"needs Refiner\(\.\.\., varying=True\)"):
        r.stencils(1, interpolation="varying")
    with pytest.raises(ValueError, match="face-varying channel 1 does not exist"):
        r.stencils(1, interpolation="face-varying", channel=1)


@pytest.mark.parametrize("name,axes,mode,want", [
    ("cap_valence20.obj", [0, 2], "boundaries", True),   # boundary at ring 4, links 1-2 inside
    ("catmark_pole64.obj", [0, 1], "boundaries", False),  # the 2-link is the boundary: linear
    ("catmark_pole64.obj", [0, 1], "corners-plus2", True),
    ("globe.obj", [0, 2], "all", False),                  # linear UVs: Far's rules everywhere
])
def test_uv_pole_continuous_says_which_rules_refine_the_pole(name, axes, mode, want):
    m = fp.read_obj(data(name))
    r = refined(with_uvs(m, m.points[:, axes], fvar_interpolation=mode), 2)
    cont = r.uv_pole_continuous()
    assert cont.dtype == bool and len(cont) == r.num_poles and np.all(cont == want)
    # The channel's moments: five per pole where C2PS refines it.
    E, _ = r.stencils(2, layout="composed", interpolation="face-varying")
    assert E.shape[0] - E.shape[1] == 5 * int(cont.sum())
