"""Headless test of the far_polar Blender add-on (ctest: blender.addon).

    blender --background --factory-startup --python-exit-code 1 \
        --python tests/blender/test_addon.py -- --module-path build/python \
        --polar-refine build/bin/polar_refine

Registers blender/far_polar_addon, adds Blender's UV sphere (32 segments, 16
rings), a triangle-fan cylinder and a cone, runs object.far_polar_subdivide and
checks:
  - vertex and face counts, faces and positions against polar_refine run on the
    same mesh exported by Blender's OBJ exporter (6 decimals, so positions agree
    to 1e-5) and on a full-precision export of the same float32 coordinates
    (positions agree to float32 rounding of the result);
  - CATMARK with limit_surface against Blender's own Subdivision Surface modifier
    (Use Limit Surface, same levels, same boundary option) on the same object, as
    point sets (Blender numbers vertices differently), to float rounding;
  - the poles and rejections the operator reports, selection, smooth shading,
    replacing the previous result, replacing the mesh in place, and errors;
  - UV maps: CATMARK loop positions and UVs against Blender's own modifier
    (without the limit surface: plain OpenSubdiv refinement) in all six UV
    Smooth modes; C2PS on the UV sphere: the UV maps carried, one UV per loop,
    inside [0, 1], the u = 0 | 1 seam kept; several maps, the active one, none;
    with the limit surface every map = the module's limit_uvs (float32).
Any failed check raises; --python-exit-code 1 turns that into exit status 1.
"""
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import time

import addon_utils
import bpy
import numpy as np
from scipy.spatial import cKDTree

T0 = time.time()
ROOT = pathlib.Path(__file__).resolve().parents[2]
argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []


def arg(name, default):
    return argv[argv.index(name) + 1] if name in argv else default


MODULE_PATH = os.path.abspath(arg("--module-path", str(ROOT / "build" / "python")))
POLAR_REFINE = os.path.abspath(arg("--polar-refine", str(ROOT / "build" / "bin" / "polar_refine")))
TMP = tempfile.mkdtemp(prefix="far_polar_blender_")
CHECKS = []


def check(cond, what):
    CHECKS.append(what)
    if not cond:
        raise AssertionError(what)


# ---------------------------------------------------------------------------
# Register the add-on the way Blender does (addon_utils), point it at the module.

sys.path.insert(0, str(ROOT / "blender"))
mod = addon_utils.enable("far_polar_addon", default_set=True, handle_error=None)
check(mod is not None, "add-on far_polar_addon enabled")
check(mod.bl_info["blender"] == (3, 4, 0), "bl_info targets Blender 3.4")
check(hasattr(bpy.types, "VIEW3D_PT_far_polar"), "sidebar panel registered")
check(bpy.types.VIEW3D_PT_far_polar.bl_category == "far_polar", "panel in the far_polar tab")
prefs = bpy.context.preferences.addons["far_polar_addon"].preferences
prefs.module_path = MODULE_PATH
fp = mod.load_far_polar()
check(os.path.dirname(fp.__file__) == MODULE_PATH, "module loaded from the preference path")


def clear_scene():
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o, do_unlink=True)
    for m in list(bpy.data.meshes):
        bpy.data.meshes.remove(m)


def make(kind):
    clear_scene()
    if kind == "uvsphere":
        bpy.ops.mesh.primitive_uv_sphere_add(segments=32, ring_count=16)
    elif kind == "cylinder_trifan":
        bpy.ops.mesh.primitive_cylinder_add(vertices=32, end_fill_type="TRIFAN")
    elif kind == "cone":
        bpy.ops.mesh.primitive_cone_add(vertices=32)
    elif kind == "cube":
        bpy.ops.mesh.primitive_cube_add()
    elif kind == "torus":
        bpy.ops.mesh.primitive_torus_add(major_segments=24, minor_segments=8)
    elif kind == "open_cylinder":
        bpy.ops.mesh.primitive_cylinder_add(vertices=16, end_fill_type="NOTHING")
    elif kind == "grid":  # open, with four boundary corners
        bpy.ops.mesh.primitive_grid_add(x_subdivisions=5, y_subdivisions=4)
        me = bpy.context.active_object.data
        for v in me.vertices:
            v.co.z = 0.3 * np.sin(3 * v.co.x) * np.cos(2 * v.co.y)
    elif kind == "creased_cube":
        bpy.ops.mesh.primitive_cube_add()
        # Semi-sharp creases that have decayed by the level compared (sharpness
        # 10 c^2 = 0.9): Blender's patch evaluation and Far's limit masks then
        # agree. Creases still sharp at the compared level (crease 0.7, sharpness
        # 4.9 at level 2) differ by 4.6e-2 at quality 3 and 1.3e-2 at quality 6,
        # shrinking with quality; which side is exact there is not established.
        me = bpy.context.active_object.data
        me.edges[0].crease = 0.3
        me.edges[5].crease = 0.3
        # A vertex crease (corner sharpness 10 c^2 = 0.9) on vertex 6, through bmesh.
        import bmesh
        bpy.ops.object.mode_set(mode="EDIT")
        bm = bmesh.from_edit_mesh(me)
        layer = bm.verts.layers.crease.verify()
        bm.verts.ensure_lookup_table()
        bm.verts[6][layer] = 0.3
        bmesh.update_edit_mesh(me)
        bpy.ops.object.mode_set(mode="OBJECT")
        check(len(me.vertex_creases) == 1, "creased cube has a vertex crease layer")
    obj = bpy.context.active_object
    obj.name = kind
    return obj


def verts_of(me):
    co = np.empty(3 * len(me.vertices), np.float32)
    me.vertices.foreach_get("co", co)
    return co.reshape(-1, 3).astype(np.float64)


def faces_of(me):
    fs = np.empty(len(me.polygons), np.int32)
    me.polygons.foreach_get("loop_total", fs)
    lv = np.empty(len(me.loops), np.int32)
    me.loops.foreach_get("vertex_index", lv)
    return fs, lv


def parse_obj(path):
    v, sizes, fv = [], [], []
    for line in open(path):
        t = line.split()
        if not t:
            continue
        if t[0] == "v":
            v.append([float(x) for x in t[1:4]])
        elif t[0] == "f":
            sizes.append(len(t) - 1)
            fv += [int(x.split("/")[0]) - 1 for x in t[1:]]
    return np.array(v), np.array(sizes), np.array(fv)


def export_blender(obj, path):
    for o in bpy.context.view_layer.objects:
        o.select_set(o == obj)
    bpy.context.view_layer.objects.active = obj
    bpy.ops.wm.obj_export(filepath=path, export_selected_objects=True, forward_axis="Y",
                          up_axis="Z", export_uv=False, export_normals=False,
                          export_materials=False, apply_modifiers=False)


def export_exact(obj, path):
    P = verts_of(obj.data)
    fs, lv = faces_of(obj.data)
    with open(path, "w") as f:
        for p in P:
            f.write("v %.17g %.17g %.17g\n" % tuple(p))
        k = 0
        for n in fs:
            f.write("f " + " ".join(str(i + 1) for i in lv[k:k + n]) + "\n")
            k += n


def polar_refine(path, level, scheme):
    out = path + ".L%d.%s.out.obj" % (level, scheme)
    p = subprocess.run([POLAR_REFINE, path, "--level", str(level), "--scheme", scheme.lower(),
                        "--out", out, "--report"], capture_output=True, text=True)
    check(p.returncode == 0, "polar_refine %s: %s" % (path, p.stderr.strip()))
    return parse_obj(out), json.loads(p.stdout)


def subdivide(obj, **props):
    for o in bpy.context.view_layer.objects:
        o.select_set(False)
    obj.hide_set(False)
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj
    res = bpy.ops.object.far_polar_subdivide(**props)
    check(res == {"FINISHED"}, "operator finished")
    return bpy.context.active_object


MEASURED = {}

# ---------------------------------------------------------------------------
# 1. The operator against polar_refine on Blender's export of the same mesh.

POLES_EXPECTED = {"uvsphere": 2, "cylinder_trifan": None, "cone": None}
for kind, levels in (("uvsphere", (1, 2, 3)), ("cylinder_trifan", (2,)), ("cone", (2,))):
    for scheme in ("C2PS", "CATMARK"):
        for level in levels:
            if scheme == "CATMARK" and level != 2:
                continue
            src = make(kind)
            exp_blender = os.path.join(TMP, kind + ".blender.obj")
            exp_exact = os.path.join(TMP, kind + ".exact.obj")
            export_blender(src, exp_blender)
            export_exact(src, exp_exact)
            (vb, fsb, fvb), rep_b = polar_refine(exp_blender, level, scheme)
            (ve, fse, fve), rep_e = polar_refine(exp_exact, level, scheme)
            tag = "%s %s level %d" % (kind, scheme, level)
            check(len(vb) == len(ve) and np.array_equal(fsb, fse) and np.array_equal(fvb, fve),
                  tag + ": Blender's export and the exact export refine to the same topology")

            res = subdivide(src, levels=level, scheme=scheme, limit_surface=False,
                            keep_original=True)
            check(res is not src and res.select_get() and not src.visible_get()
                  and src.hide_render and not res.hide_render,
                  tag + ": result is a new active, selected object; original hidden (also in "
                  "renders)")
            P = verts_of(res.data)
            fs, fv = faces_of(res.data)
            check(len(P) == rep_e["vertices"] == len(ve), tag + ": vertex count = polar_refine's")
            check(len(fs) == rep_e["faces"] == len(fse), tag + ": face count = polar_refine's")
            check(np.array_equal(fs, fse) and np.array_equal(fv, fve), tag + ": faces = polar_refine's")
            smooth = np.empty(len(fs), bool)
            res.data.polygons.foreach_get("use_smooth", smooth)
            check(smooth.all(), tag + ": smooth shading")
            d_exact = np.abs(P - ve).max()
            d_blender = np.abs(P - vb).max()
            # float32 storage of the result: half an ulp of |x| <= 1.
            check(d_exact <= 1.2e-7, tag + ": positions = polar_refine's (exact export) to float32 "
                  "rounding, max diff %.3g" % d_exact)
            check(d_blender <= 1e-5, tag + ": positions = polar_refine's (Blender's 6-decimal "
                  "export), max diff %.3g" % d_blender)
            MEASURED[tag] = (d_exact, d_blender)

            # What the operator reports: the poles and rejections polar_refine reports.
            r = fp.Refiner(mod.mesh_to_far_polar(fp, src.data), scheme=scheme.lower())
            r.refine(level)
            check(r.poles() == rep_e["poles"] and r.rejected() == rep_e["rejected"],
                  tag + ": poles and rejections = polar_refine --report")
            lines = mod.report_lines(r, level, scheme)
            acc = [c for c in r.candidates() if c["accepted"]]
            for c in acc:
                check(("vertex %d valence %d" % (c["vertex"], c["valence"])) in lines[0],
                      tag + ": report names pole %d" % c["vertex"])
            for c in rep_e["rejected"][: mod.MAX_REPORTED_REJECTIONS]:
                check(any(("vertex %d rejected: %s" % (c["vertex"], c["reason"])) in l for l in lines),
                      tag + ": report gives the rejection of vertex %d" % c["vertex"])
            if kind == "uvsphere":
                check(len(acc) == 2 and len(rep_b["poles"]) == (2 if scheme == "C2PS" else 0),
                      tag + ": both UV-sphere poles accepted")
            print("%-28s V %6d F %6d poles %d rejected %d  |P-exact| %.2g |P-blender| %.2g" % (
                tag, len(P), len(fs), len(acc), len(rep_e["rejected"]), d_exact, d_blender))

# ---------------------------------------------------------------------------
# 2. CATMARK + limit surface = Blender's Subdivision Surface modifier.


def modifier_points(obj, level, boundary_smooth, quality=3):
    m = obj.modifiers.new("subsurf", "SUBSURF")
    m.levels = level
    m.quality = quality
    m.use_limit_surface = True
    m.boundary_smooth = boundary_smooth
    deps = bpy.context.evaluated_depsgraph_get()
    ev = obj.evaluated_get(deps)
    me = ev.to_mesh()
    P, nf = verts_of(me), len(me.polygons)
    ev.to_mesh_clear()
    obj.modifiers.remove(m)
    return P, nf


def match_points(A, B):
    """Max distance of a bijective nearest-neighbour matching of A onto B
    (inf when the nearest neighbours are not a bijection)."""
    if len(A) != len(B):
        return np.inf
    d, i = cKDTree(B).query(A)
    return d.max() if len(np.unique(i)) == len(B) else np.inf


LIMIT_TOL = 2e-6
for kind, levels, boundaries in (("uvsphere", (1, 2, 3), ("ALL",)),
                                 ("cylinder_trifan", (2,), ("ALL",)),
                                 ("cone", (2,), ("ALL",)),
                                 ("open_cylinder", (2,), ("ALL",)),
                                 ("grid", (2,), ("ALL", "PRESERVE_CORNERS")),
                                 ("creased_cube", (1, 3), ("ALL",))):
    for level in levels:
        for bs in boundaries:
            src = make(kind)
            Pm, nfm = modifier_points(src, level, bs)
            res = subdivide(src, levels=level, scheme="CATMARK", limit_surface=True,
                            keep_original=True, boundary_smooth=bs)
            P = verts_of(res.data)
            tag = "%s CATMARK limit level %d boundary %s" % (kind, level, bs)
            check(len(res.data.polygons) == nfm, tag + ": face count = the modifier's")
            if kind == "grid" and bs == "ALL":
                # Edge-only boundaries make the four valence-2 corners extraordinary:
                # there Blender's patches (isolated to `quality` levels, then end
                # caps) approximate the limit, and converge to far_polar's (Far's
                # limit masks) as quality rises. Everywhere else: float rounding.
                far = np.argsort(-np.abs(P[:, :2]).sum(axis=1))[:4]  # the corner vertices
                corners = np.zeros(len(P), bool)
                corners[far] = True
                check(len({(x > 0, y > 0) for x, y in P[far, :2]}) == 4,
                      tag + ": one corner vertex per quadrant")
                dq = {}
                for q in (3, 6):
                    Pq, _ = modifier_points(src, level, bs, quality=q)
                    dist, idx = cKDTree(Pq).query(P)
                    check(len(np.unique(idx)) == len(Pq) == len(P), tag + ": bijective matching")
                    check(dist[~corners].max() <= LIMIT_TOL,
                          tag + ": quality %d, non-corner limit points = the modifier's (%.3g)" % (
                              q, dist[~corners].max()))
                    dq[q] = dist[corners].max()
                check(dq[6] < dq[3] / 20, tag + ": corner difference shrinks with the modifier's "
                      "quality (%.3g at 3, %.3g at 6)" % (dq[3], dq[6]))
                MEASURED[tag + " corners q3/q6"] = (dq[3], dq[6])
                print("%-50s corner |P - modifier| %.3g (quality 3), %.3g (quality 6)" % (
                    tag, dq[3], dq[6]))
                continue
            d = match_points(P, Pm)
            check(d <= LIMIT_TOL, tag + ": limit points = Blender's modifier (max %.3g)" % d)
            MEASURED[tag] = d
            print("%-50s V %6d  max |P - modifier| %.3g" % (tag, len(P), d))
            if kind == "creased_cube":
                fm = mod.mesh_to_far_polar(fp, src.data)
                check(fm.corners[0].tolist() == [6] and abs(fm.corners[1][0] - 0.9) < 1e-6
                      and len(fm.creases[0]) == 2, tag + ": creases read as sharpness 10 c^2")
                plain = subdivide(src, levels=level, scheme="CATMARK", limit_surface=True,
                                  keep_original=True, use_creases=False)
                d0 = match_points(verts_of(plain.data), Pm)
                check(d0 > 1e-3, tag + ": without creases far from the modifier (%.3g)" % d0)
            if kind == "grid" and bs == "PRESERVE_CORNERS":
                # The boundary option matters: the other one is far from this modifier.
                other = subdivide(src, levels=level, scheme="CATMARK", limit_surface=True,
                                  keep_original=True, boundary_smooth="ALL")
                check(other is res, "a second run replaces the previous result object")
                check(sum(1 for o in bpy.data.objects if o.get("far_polar_source") == src.name) == 1,
                      "one result object per source")
                d1 = match_points(verts_of(other.data), Pm)
                check(d1 > 1e-3, "grid: ALL is far from the modifier's PRESERVE_CORNERS (%.3g)" % d1)

# C2PS differs from Catmull-Clark at the sphere's poles (and only near them).
src = make("uvsphere")
Pm, _ = modifier_points(src, 2, "ALL")
res = subdivide(src, levels=2, scheme="C2PS", limit_surface=True, keep_original=True)
check(match_points(verts_of(res.data), Pm) > 1e-3, "C2PS limit differs from Catmull-Clark's")
check(res.data.has_custom_normals, "limit surface: custom normals from the limit normals")

# ---------------------------------------------------------------------------
# 3. keep_original off replaces the object's mesh; errors are reported.

src = make("uvsphere")
src.location = (1.0, -2.0, 0.5)
src.rotation_euler = (0.3, 0.0, 1.1)
bpy.context.view_layer.update()
res = subdivide(src, levels=1, scheme="C2PS", limit_surface=False, keep_original=True)
# float32 matrices, recomposed from location/rotation/scale: 1e-6.
check(res is not src and all(abs(a - b) < 1e-6 for ra, rb in zip(res.matrix_world, src.matrix_world)
                             for a, b in zip(ra, rb)),
      "the result object takes the source's transform (mesh refined in local coordinates)")
check(res.users_collection[:] == src.users_collection[:], "result in the source's collections")

src = make("cone")
res = subdivide(src, levels=1, scheme="C2PS", limit_surface=False, keep_original=False)
check(res is src and len(src.data.vertices) > 33, "keep_original off: the object's mesh is replaced")

# A non-manifold mesh (three triangles on one edge) is valid input, as for Far:
# the operator refines it as polar_refine does.
path_fin = os.path.join(TMP, "fin.obj")
clear_scene()
with open(path_fin, "w") as f:
    f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 1 1 1\nf 1 2 3\nf 1 2 4\nf 1 2 5\n")
bpy.ops.wm.obj_import(filepath=path_fin, forward_axis="Y", up_axis="Z")
fin = bpy.context.selected_objects[0]
(fin_pts, fin_sizes, _), fin_report = polar_refine(path_fin, 1, "C2PS")
res = subdivide(fin, levels=1, scheme="C2PS", limit_surface=False, keep_original=True)
check(len(res.data.vertices) == len(fin_pts) and len(res.data.polygons) == len(fin_sizes),
      "operator refines a non-manifold mesh as polar_refine does (%d vertices, %d faces)" %
      (len(fin_pts), len(fin_sizes)))

# Refused input: a non-finite coordinate. The operator's error carries the
# module's one-line message for the same arrays.
clear_scene()
me = bpy.data.meshes.new("nan")
me.from_pydata([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [], [(0, 1, 2)])
me.vertices[0].co = (float("nan"), 0.0, 0.0)
bad = bpy.data.objects.new("nan", me)
bpy.context.collection.objects.link(bad)
import far_polar as fp  # the module the add-on uses
try:
    fp.Mesh(np.array([[np.nan, 0, 0], [1, 0, 0], [0, 1, 0]]), np.array([3], dtype=np.int32),
            np.array([0, 1, 2], dtype=np.int32))
    check(False, "the module refuses a non-finite coordinate")
except ValueError as e:
    module_msg = str(e).split(": ", 1)[-1]
print("test_addon: the next 'Error: far_polar: ...' line is expected (refused input)")
try:
    subdivide(bad, levels=1)
    check(False, "operator refuses a non-finite coordinate")
except RuntimeError as e:
    check(module_msg in str(e), "operator error carries the module's message (%s | %s)" % (
        module_msg, str(e).strip()))

# ---------------------------------------------------------------------------
# 4. UV maps: refined as face-varying data onto the result.


def loop_uvs(me, name=None):
    layer = me.uv_layers[name] if name else me.uv_layers.active
    uv = np.empty(2 * len(me.loops), np.float32)
    layer.data.foreach_get("uv", uv)
    return uv.reshape(-1, 2).astype(np.float64)


def modifier_mesh(obj, level, uv_smooth):
    """Blender's Subdivision Surface modifier without the limit surface (plain
    OpenSubdiv uniform refinement): positions and UVs of every loop."""
    m = obj.modifiers.new("subsurf", "SUBSURF")
    m.levels = level
    m.use_limit_surface = False
    m.uv_smooth = uv_smooth
    deps = bpy.context.evaluated_depsgraph_get()
    ev = obj.evaluated_get(deps)
    me = ev.to_mesh()
    _, lv = faces_of(me)
    out = verts_of(me)[lv], loop_uvs(me)
    ev.to_mesh_clear()
    obj.modifiers.remove(m)
    return out


def loops_of(me):
    _, lv = faces_of(me)
    return verts_of(me)[lv], loop_uvs(me)


def match_loops(A, B):
    """Hausdorff distance in (position, uv) between loops A and B, inf when
    their numbers differ. (Loops of one vertex with one UV coincide, so a
    nearest-neighbour matching is no bijection; both directions instead.)"""
    a, b = np.concatenate(A, axis=1), np.concatenate(B, axis=1)
    if a.shape != b.shape:
        return np.inf
    return max(cKDTree(b).query(a)[0].max(), cKDTree(a).query(b)[0].max())


uv_prop = bpy.types.SubsurfModifier.bl_rna.properties["uv_smooth"]
blender_items = [(i.identifier, i.name) for i in uv_prop.enum_items]
check(blender_items == [(k, n) for k, n, _ in mod.UV_SMOOTH_ITEMS],
      "the add-on's UV Smooth items are Blender's modifier's (%s)" % blender_items)
op_prop = bpy.ops.object.far_polar_subdivide.get_rna_type().properties["uv_smooth"]
check(op_prop.default == uv_prop.default == "PRESERVE_BOUNDARIES",
      "UV Smooth defaults to the modifier's default (Keep Boundaries)")

# 4a. CATMARK: loop positions and UVs = Blender's own modifier, every UV Smooth
# mode, on closed meshes (UV seams only). On the open grid Blender's modifier
# keeps the mesh boundary's UVs linear in "Keep Corners", "Keep Corners,
# Junctions" and "All" where OpenSubdiv Far (and so far_polar) smooths them
# (0.0625 apart at level 2: u 0.5375 vs 0.6 at (0.2, -0.5); the cause in
# Blender's converter is not known); the other three modes agree.
UV_TOL = 2e-6
GRID_MODES = ("NONE", "PRESERVE_CORNERS_JUNCTIONS_AND_CONCAVE", "PRESERVE_BOUNDARIES")
for kind in ("uvsphere", "cylinder_trifan", "cube", "torus", "grid"):
    src = make(kind)
    check(len(src.data.uv_layers) == 1, kind + ": Blender's primitive has a UV map")
    diffs = {}
    for bl_mode in (GRID_MODES if kind == "grid" else mod.UV_SMOOTH):
        ref = modifier_mesh(src, 2, bl_mode)
        res = subdivide(src, levels=2, scheme="CATMARK", limit_surface=False, keep_original=True,
                        uv_smooth=bl_mode)
        got = loops_of(res.data)
        d = match_loops(got, ref)
        tag = "%s CATMARK level 2 uv_smooth %s" % (kind, bl_mode)
        check(d <= UV_TOL, tag + ": loop positions and UVs = Blender's modifier (max %.3g)" % d)
        MEASURED[tag] = d
        diffs[bl_mode] = got
        print("%-60s max |(P, uv) - modifier| %.3g" % (tag, d))
    # The modes matter: linear UVs ("None") against fully smoothed ones ("All").
    # (Not on the grid: its UVs are an affine image of its planar points there.)
    if kind != "grid":
        d = np.abs(diffs["NONE"][1] - diffs["SMOOTH_ALL"][1]).max()
        check(d > 1e-3, kind + ": UV Smooth None and All give different UVs (%.3g)" % d)

# 4a'. OpenSubdiv's face-varying regression shapes (seams, islands, open
# boundaries), imported with their vt by Blender's OBJ importer: loop positions
# and UVs = Blender's modifier in every UV Smooth mode and both boundary options.
SHAPES = ROOT / "tests" / "data" / "opensubdiv-shapes"
for name in ("catmark_fvar_bound0", "catmark_fvar_bound1", "catmark_fvar_bound2",
             "catmark_fvar_bound3", "catmark_fvar_bound4", "catmark_fvar_project0"):
    clear_scene()
    bpy.ops.wm.obj_import(filepath=str(SHAPES / (name + ".obj")), forward_axis="Y", up_axis="Z")
    src = bpy.context.selected_objects[0]
    vt_count = sum(1 for line in open(SHAPES / (name + ".obj")) if line.startswith("vt "))
    check(len(src.data.uv_layers) == 1, name + ": imported with its UVs")
    # Welded by value as Blender's modifier welds them: at most the file's vt
    # (a file may repeat one UV under two vt indices at a vertex).
    n_values = len(mod.mesh_to_far_polar(fp, src.data).uvs()[0])
    check(0 < n_values <= vt_count,
          name + ": %d welded UV values for the file's %d vt" % (n_values, vt_count))
    worst = 0.0
    for bs in ("ALL", "PRESERVE_CORNERS"):
        for bl_mode in mod.UV_SMOOTH:
            m = src.modifiers.new("subsurf", "SUBSURF")
            m.levels = 2
            m.use_limit_surface = False
            m.uv_smooth = bl_mode
            m.boundary_smooth = bs
            deps = bpy.context.evaluated_depsgraph_get()
            ev = src.evaluated_get(deps)
            me = ev.to_mesh()
            ref = loops_of(me)
            ev.to_mesh_clear()
            src.modifiers.remove(m)
            res = subdivide(src, levels=2, scheme="CATMARK", limit_surface=False,
                            keep_original=True, uv_smooth=bl_mode, boundary_smooth=bs)
            d = match_loops(loops_of(res.data), ref)
            check(d <= UV_TOL, "%s CATMARK level 2 %s %s: loop positions and UVs = Blender's "
                  "modifier (max %.3g)" % (name, bs, bl_mode, d))
            worst = max(worst, d)
    MEASURED[name + " fvar vs modifier"] = worst
    print("%-30s 12 modes x boundaries: max |(P, uv) - modifier| %.3g" % (name, worst))

# 4b. C2PS on Blender's UV sphere: one UV per loop, inside [0, 1], the seam kept.
for level in (1, 2, 3):
    for bl_mode in ("PRESERVE_BOUNDARIES", "SMOOTH_ALL", "NONE"):
        src = make("uvsphere")
        names = [l.name for l in src.data.uv_layers]
        uv0 = loop_uvs(src.data)
        P0, _ = loops_of(src.data)
        # The seam: loops with u = 0 and u = 1 at the same vertices.
        seam0 = np.flatnonzero(uv0[:, 0] == 0.0)
        _, lv0 = faces_of(src.data)
        seam_verts0 = set(lv0[seam0].tolist())
        check(seam_verts0 == set(lv0[uv0[:, 0] == 1.0].tolist()) and len(seam_verts0) == 15,
              "Blender's UV sphere has a u = 0 | 1 seam on 15 ring vertices")
        seam_x = P0[seam0, 0].mean()  # the seam meridian lies in y = 0 at this x sign
        res = subdivide(src, levels=level, scheme="C2PS", limit_surface=False, keep_original=True,
                        uv_smooth=bl_mode)
        me = res.data
        tag = "uvsphere C2PS level %d uv_smooth %s" % (level, bl_mode)
        check([l.name for l in me.uv_layers] == names and me.uv_layers.active.name == names[0],
              tag + ": the UV maps carried, the active one active")
        check(len(me.uv_layers[0].data) == len(me.loops), tag + ": one UV per loop")
        P, uv = loops_of(me)
        check(uv.min() >= 0.0 and uv.max() <= 1.0,
              tag + ": UVs inside [0, 1] (%.3g .. %.3g)" % (uv.min(), uv.max()))
        _, lv = faces_of(me)
        # Seam vertices of the result away from the poles (|z| < 0.65, well
        # inside control rings 2..14; nearer the poles the value-space boundary
        # runs on through the pole triangles' own UVs, which the smooth modes
        # blend in, as Far and Blender do): u = 0 loops and u = 1 loops only.
        on = (np.abs(P[:, 1]) < 1e-6) & (np.sign(P[:, 0]) == np.sign(seam_x)) & \
             (np.abs(P[:, 2]) < 0.65)
        verts = np.unique(lv[on])
        check(len(verts) >= 7 * 2 ** level, tag + ": seam vertices found (%d)" % len(verts))
        u_on = uv[on, 0]
        check(np.all((u_on == 0.0) | (u_on == 1.0)), tag + ": seam loops keep u = 0 or u = 1")
        both = all((uv[lv == v, 0] == 0.0).any() and (uv[lv == v, 0] == 1.0).any() for v in verts)
        check(both, tag + ": every seam vertex has its u = 0 and its u = 1 loops")
        # The add-on's UVs are the module's refine_uvs of the same mesh (float32 storage).
        fm = mod.mesh_to_far_polar(fp, src.data, fvar_interpolation=mod.UV_SMOOTH[bl_mode])
        r = fp.Refiner(fm)
        r.refine(level)
        values, idx = r.refine_uvs(level)
        check(np.abs(uv - values[idx]).max() <= 6e-8, tag + ": UVs = the module's refine_uvs")
        check(r.num_poles == 2 and not r.uv_pole_continuous().any(),
              tag + ": both poles C2PS, their UVs on the seam (Far's face-varying rules)")
        lines = mod.report_lines(r, level, "C2PS", fm.uv_names)
        check(any("UV map 'UVMap': C2PS on the UVs at 0 poles" in l and "rules at 2" in l
                  for l in lines), tag + ": the report says which rules refine the poles' UVs")
        print("%-50s loops %6d uv [%.3g, %.3g] seam vertices %d" % (
            tag, len(lv), uv.min(), uv.max(), len(verts)))

# 4c. Welding loop UVs into values as Blender's converter does: UVs of a vertex
# closer than 1e-4 (in u and v) are one value, further apart a seam.
src = make("uvsphere")
layer = src.data.uv_layers.active
uv = loop_uvs(src.data)
values0, idx0 = mod.mesh_to_far_polar(fp, src.data).uvs()
jitter = uv + np.where(np.arange(len(uv)) % 3 == 0, 3e-5, 0.0)[:, None]
layer.data.foreach_set("uv", jitter.astype(np.float32).ravel())
values1, idx1 = mod.mesh_to_far_polar(fp, src.data).uvs()
check(len(values1) == len(values0) and np.array_equal(idx1, idx0),
      "UVs 3e-5 apart at a vertex are welded into one value (%d values)" % len(values1))
shared = np.flatnonzero(np.bincount(idx0)[idx0] >= 3)[0]  # a loop whose value 3+ loops share
gap = uv.copy()
gap[shared] += 1e-3
layer.data.foreach_set("uv", gap.astype(np.float32).ravel())
values2, idx2 = mod.mesh_to_far_polar(fp, src.data).uvs()
check(len(values2) == len(values0) + 1, "a UV 1e-3 apart makes its own value (a seam)")

# 4d. Several UV maps; the active one only; none; the limit surface's limit UVs.
src = make("uvsphere")
second = src.data.uv_layers.new(name="Second")
P0, _ = loops_of(src.data)
second.data.foreach_set("uv", (0.5 + 0.5 * P0[:, :2]).astype(np.float32).ravel())
src.data.uv_layers.active = second
res = subdivide(src, levels=2, scheme="C2PS", limit_surface=False, keep_original=True)
check([l.name for l in res.data.uv_layers] == ["UVMap", "Second"]
      and res.data.uv_layers.active.name == "Second", "all UV maps carried, the active one active")
# "Second" has no seam (one UV per vertex): C2PS acts on it at both poles.
fm = mod.mesh_to_far_polar(fp, src.data)
r = fp.Refiner(fm)
r.refine(2)
check(fm.uv_names == ["UVMap", "Second"] and r.uv_pole_continuous(1).all(),
      "a seamless UV map is continuous at both poles")
lines = mod.report_lines(r, 2, "C2PS", fm.uv_names)
check(any("UV map 'Second': C2PS on the UVs at 2 poles" in l for l in lines),
      "the report names the UV map refined by C2PS at both poles")
P, uv2 = loops_of(res.data)  # the active map, "Second": 0.5 + 0.5 (x, y) of the refined points
check(np.abs(uv2 - (0.5 + 0.5 * P[:, :2])).max() <= 1e-6,
      "a UV map that is an affine image of the points refines as the points (C2PS at the poles)")
# With the limit surface every UV map gets its limits: the module's limit_uvs
# (float32 in Blender), which differ from the refined UVs; on "Second" (an
# affine image of the points) they are that image of the limit points.
with_limit = subdivide(src, levels=2, scheme="C2PS", limit_surface=True, keep_original=True)
for c, name in enumerate(fm.uv_names):
    lv, li = r.limit_uvs(2, channel=c)
    rv, ri = r.refine_uvs(2, channel=c)
    got = loop_uvs(with_limit.data, name)
    d = np.abs(got - lv[li]).max()
    MEASURED["limit UVs %s - limit_uvs" % name] = d
    check(len(got) == len(li) and d <= 1e-6,
          "limit surface: UV map %s = the module's limit_uvs (max %.3g)" % (name, d))
    moved = np.abs(got - rv[ri]).max()
    print("limit surface: UV map %s: - limit_uvs %.3g, - refine_uvs %.3g" % (name, d, moved))
    check(moved > 1e-4, "limit surface: UV map %s is not the refined (%.3g)" % (name, moved))
Pl, uvl = loops_of(with_limit.data)
d = np.abs(uvl - (0.5 + 0.5 * Pl[:, :2])).max()
MEASURED["limit UVs Second - 0.5 + 0.5 (x, y) of the limit"] = d
print("limit surface: UV map Second - 0.5 + 0.5 (x, y) of the limit points %.3g" % d)
check(d <= 1e-6, "limit surface: the seamless map is the points' image of the limit points (%.3g)" % d)
res = subdivide(src, levels=2, scheme="C2PS", keep_original=True, uv_maps="ACTIVE")
check([l.name for l in res.data.uv_layers] == ["Second"], "uv_maps ACTIVE: the active map only")
res = subdivide(src, levels=2, scheme="C2PS", keep_original=True, uv_maps="NONE")
check(len(res.data.uv_layers) == 0, "uv_maps NONE: no UV maps")
src = make("cone")
while len(src.data.uv_layers):
    src.data.uv_layers.remove(src.data.uv_layers[0])
res = subdivide(src, levels=2, scheme="C2PS", keep_original=True)
check(len(res.data.uv_layers) == 0 and len(res.data.polygons) > 0, "a mesh without UV maps refines")

print("test_addon: %d checks passed in %.1f s" % (len(CHECKS), time.time() - T0))
