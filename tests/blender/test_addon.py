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
    replacing the previous result, replacing the mesh in place, and errors.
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
        # agree; see NOTES-python.md for creases still sharp at the limit.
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
            check(res is not src and res.select_get() and not src.visible_get(),
                  tag + ": result is a new active, selected object; original hidden")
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

path_bad = os.path.join(TMP, "bad.obj")
clear_scene()
with open(path_bad, "w") as f:
    f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 1 1 1\nf 1 2 3\nf 1 2 4\nf 1 2 5\n")
bpy.ops.wm.obj_import(filepath=path_bad, forward_axis="Y", up_axis="Z")
bad = bpy.context.selected_objects[0]
p = subprocess.run([POLAR_REFINE, path_bad, "--level", "1"], capture_output=True, text=True)
check(p.returncode == 2, "polar_refine refuses the non-manifold mesh")
tool_msg = p.stderr.strip().split(": ", 2)[-1]
print("test_addon: the next 'Error: far_polar: ...' line is expected (refused input)")
try:
    subdivide(bad, levels=1)
    check(False, "operator refuses a non-manifold mesh")
except RuntimeError as e:
    check(tool_msg in str(e), "operator error carries polar_refine's message (%s | %s)" % (
        tool_msg, str(e).strip()))

print("test_addon: %d checks passed in %.1f s" % (len(CHECKS), time.time() - T0))
