"""far_polar for Blender: C2 polar subdivision (Myles & Peters 2009) of mesh objects.

Object > far_polar Subdivide (object.far_polar_subdivide), or the "far_polar" tab
of the 3D view sidebar (N). Refines the active mesh object with the far_polar
Python module: C2PS at the poles (UV-sphere poles, triangle-fan caps), OpenSubdiv
Catmull-Clark elsewhere, or plain Catmull-Clark (CATMARK) for comparison with
Blender's own Subdivision Surface modifier. The UV maps (all, or the active one)
are refined as face-varying data onto the result, smoothed as the modifier's
"UV Smooth" option says (same items, same OpenSubdiv rules).

The module (build/python/far_polar.cpython-311-*.so, built by the repository's
CMake) is found through the add-on preference "far_polar module path", else a
copy in this add-on's lib/ folder (scripts/install-blender-addon.sh puts one
there), else an installed far_polar on Blender's sys.path.
"""

bl_info = {
    "name": "far_polar: C2 polar subdivision",
    "author": "far_polar",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Sidebar > far_polar; Object > far_polar Subdivide",
    "description": "Bi-3 C2 polar subdivision (Myles & Peters 2009) on OpenSubdiv Far",
    "category": "Mesh",
}

import importlib
import os
import sys

import bpy
import numpy as np
from bpy.props import BoolProperty, EnumProperty, IntProperty, PointerProperty, StringProperty

ADDON_DIR = os.path.dirname(os.path.abspath(__file__))
LIB_DIR = os.path.join(ADDON_DIR, "lib")

# Blender's Subdivision Surface modifier -> far_polar Sdc options (Blender's
# subdiv.cc: ALL -> VTX_BOUNDARY_EDGE_ONLY, PRESERVE_CORNERS -> EDGE_AND_CORNER;
# edge crease c -> sharpness 10 c^2, BKE_subdiv_crease_to_sharpness_f).
BOUNDARY = {"ALL": "edge-only", "PRESERVE_CORNERS": "edge-and-corner"}
# Blender's UV Smooth -> Sdc face-varying linear interpolation, as Blender's
# subdiv.cc (BKE_subdiv_fvar_interpolation_from_uv_smooth) and Cycles map it:
# "None" keeps UVs linear (FVAR_LINEAR_ALL), "All" smooths everything
# (FVAR_LINEAR_NONE). Values are the far_polar module's fvar_interpolation names
# (far_polar.NAMES["fvar_interpolation"], polar_refine --fvar-interpolation's).
UV_SMOOTH = {
    "NONE": "all",
    "PRESERVE_CORNERS": "corners-only",
    "PRESERVE_CORNERS_AND_JUNCTIONS": "corners-plus1",
    "PRESERVE_CORNERS_JUNCTIONS_AND_CONCAVE": "corners-plus2",
    "PRESERVE_BOUNDARIES": "boundaries",
    "SMOOTH_ALL": "none",
}
MAX_REPORTED_REJECTIONS = 12


def crease_to_sharpness(c):
    return 10.0 * c * c


# ---------------------------------------------------------------------------
# Finding the module.

def _prefs(context=None):
    context = context or bpy.context
    addon = context.preferences.addons.get(__name__)
    return addon.preferences if addon else None


def load_far_polar(context=None):
    """Imports far_polar: the preference path, then lib/, then sys.path.
    Raises ImportError with a message naming what was tried."""
    if "far_polar" in sys.modules:
        return sys.modules["far_polar"]
    tried = []
    prefs = _prefs(context)
    path = bpy.path.abspath(prefs.module_path) if prefs and prefs.module_path else ""
    for d in [path, LIB_DIR]:
        if d and os.path.isdir(d):
            tried.append(d)
            if d not in sys.path:
                sys.path.insert(0, d)
    try:
        return importlib.import_module("far_polar")
    except ImportError as e:
        raise ImportError(
            "far_polar module not found (looked in %s and on sys.path: %s); set the add-on "
            "preference to the repository's build/python" % (", ".join(tried) or "no folder", e)
        ) from e


def module_status(context=None):
    try:
        fp = load_far_polar(context)
        return True, fp.__file__
    except ImportError as e:
        return False, str(e)


# ---------------------------------------------------------------------------
# bpy mesh <-> arrays (foreach_get / foreach_set, no OBJ round trip).

def loop_order(me):
    """Loop indices in face-vertex order (polygon by polygon)."""
    npoly = len(me.polygons)
    sizes = np.empty(npoly, np.int32)
    starts = np.empty(npoly, np.int32)
    me.polygons.foreach_get("loop_total", sizes)
    me.polygons.foreach_get("loop_start", starts)
    if not npoly:
        return sizes, np.zeros(0, np.int64)
    if np.array_equal(starts, np.concatenate(([0], np.cumsum(sizes)[:-1]))):
        return sizes, np.arange(int(sizes.sum()), dtype=np.int64)
    return sizes, np.concatenate([np.arange(s, s + n) for s, n in zip(starts, sizes)])


def uv_layer_names(me, uv_maps="ALL"):
    """The UV maps carried: all, the active one, or none."""
    if uv_maps == "NONE" or not len(me.uv_layers):
        return []
    if uv_maps == "ACTIVE":
        act = me.uv_layers.active
        return [act.name] if act is not None else []
    return [l.name for l in me.uv_layers]


# Blender's own converter (subdiv_converter_mesh.cc) joins the loops of a
# vertex whose UVs differ by less than STD_UV_CONNECT_LIMIT in u and in v.
UV_CONNECT_LIMIT = 1e-4


def weld_uvs(loop_uv, fv, limit=UV_CONNECT_LIMIT):
    """Per-loop UVs (face-vertex order) as a face-varying channel: loops of
    the same vertex whose UVs are within limit (in u and v) of a first one
    share its value (continuous there, as Blender's Subdivision Surface joins
    them); UVs further apart at a vertex make a seam. Returns (values, indices)."""
    key = np.concatenate([fv[:, None].astype(np.float64), loop_uv.astype(np.float64)], axis=1)
    _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
    inverse = inverse.ravel()
    values = loop_uv[first].astype(np.float64)
    vert = fv[first]
    # Distinct UVs at one vertex closer than limit: join them to the first.
    # np.unique sorts by (vertex, u, v), so a vertex's values are consecutive
    # and two of them within limit in u have neighbours within limit in u:
    # only such vertices need the pairwise look.
    remap = np.arange(len(values))
    near = (np.diff(vert) == 0) & (np.abs(np.diff(values[:, 0])) < limit)
    if near.any():
        starts = np.flatnonzero(np.concatenate(([True], np.diff(vert) != 0)))
        ends = np.concatenate((starts[1:], [len(values)]))
        todo = set(vert[np.flatnonzero(near)].tolist())
        for s, e in zip(starts, ends):
            if vert[s] not in todo:
                continue
            reps = []
            for k in range(s, e):
                for r in reps:
                    if np.all(np.abs(values[k] - values[r]) < limit):
                        remap[k] = r
                        break
                else:
                    reps.append(k)
    kept = np.flatnonzero(remap == np.arange(len(values)))
    new_index = np.full(len(values), -1)
    new_index[kept] = np.arange(len(kept))
    return values[kept], new_index[remap[inverse]].astype(np.int32)


def mesh_to_far_polar(fp, me, boundary="edge-only", use_creases=True, name="<mesh>",
                      fvar_interpolation="boundaries", uv_maps="ALL"):
    """A far_polar Mesh of a bpy mesh: positions, faces (loop order), creases,
    and the UV maps (uv_maps 'ALL', 'ACTIVE' or 'NONE') as UV channels named
    after them; fvar_interpolation is the module's name of the UV smoothing
    (Blender's default UV Smooth, PRESERVE_BOUNDARIES, is "boundaries")."""
    nv, nl = len(me.vertices), len(me.loops)
    co = np.empty(3 * nv, np.float32)
    me.vertices.foreach_get("co", co)
    sizes, order = loop_order(me)
    loop_v = np.empty(nl, np.int32)
    me.loops.foreach_get("vertex_index", loop_v)
    fv = loop_v[order]
    kw = {}
    names = uv_layer_names(me, uv_maps)
    if names:
        values, indices = [], []
        for n in names:
            uv = np.empty(2 * nl, np.float32)
            me.uv_layers[n].data.foreach_get("uv", uv)
            v, i = weld_uvs(uv.reshape(-1, 2)[order], fv)
            values.append(v)
            indices.append(i)
        kw.update(uvs=values, uv_indices=indices, uv_names=names)
    if use_creases:
        ne = len(me.edges)
        crease = np.zeros(ne, np.float32)
        if ne and hasattr(me.edges[0], "crease"):
            me.edges.foreach_get("crease", crease)
        sel = np.flatnonzero(crease > 0)
        if len(sel):
            ev = np.empty(2 * ne, np.int32)
            me.edges.foreach_get("vertices", ev)
            kw["creases"] = (ev.reshape(-1, 2)[sel], crease_to_sharpness(crease[sel].astype(float)))
        layers = getattr(me, "vertex_creases", None)
        if layers is not None and len(layers) and nv:
            vc = np.empty(nv, np.float32)
            layers[0].data.foreach_get("value", vc)
            selv = np.flatnonzero(vc > 0)
            if len(selv):
                kw["corners"] = (selv, crease_to_sharpness(vc[selv].astype(float)))
    return fp.Mesh(co.astype(np.float64).reshape(-1, 3), sizes, fv, boundary=boundary,
                   fvar_interpolation=fvar_interpolation, name=name, **kw)


def arrays_to_mesh(name, points, face_sizes, face_vertices, normals=None, uvs=(), active_uv=None):
    """A bpy mesh from arrays; uvs: (name, per-loop UVs (loops, 2)) pairs, made
    UV maps in that order, active_uv (a name) made the active and render one."""
    me = bpy.data.meshes.new(name)
    me.vertices.add(len(points))
    me.vertices.foreach_set("co", np.ascontiguousarray(points, np.float32).ravel())
    me.loops.add(len(face_vertices))
    me.loops.foreach_set("vertex_index", np.ascontiguousarray(face_vertices, np.int32))
    me.polygons.add(len(face_sizes))
    starts = np.concatenate(([0], np.cumsum(face_sizes)[:-1])).astype(np.int32)
    me.polygons.foreach_set("loop_start", starts)
    me.polygons.foreach_set("loop_total", np.ascontiguousarray(face_sizes, np.int32))
    me.polygons.foreach_set("use_smooth", np.ones(len(face_sizes), bool))
    me.update(calc_edges=True)
    for uv_name, loop_uv in uvs:
        layer = me.uv_layers.new(name=uv_name, do_init=False)
        layer.data.foreach_set("uv", np.ascontiguousarray(loop_uv, np.float32).ravel())
    if uvs:
        act = me.uv_layers.get(active_uv) if active_uv else None
        act = act if act is not None else me.uv_layers[0]
        me.uv_layers.active = act
        act.active_render = True
    if normals is not None:
        # The exact limit normals as custom split normals (Blender 3.4 needs auto smooth on).
        me.use_auto_smooth = True
        me.auto_smooth_angle = np.pi
        me.normals_split_custom_set_from_vertices(
            np.asarray(normals, np.float32).reshape(-1, 3).tolist())
    return me


# ---------------------------------------------------------------------------
# The operator.

SCHEMES = [
    ("C2PS", "C\u00b2PS", "C2 polar subdivision at poles, Catmull-Clark elsewhere"),
    ("CATMARK", "Catmull-Clark", "Plain OpenSubdiv Catmull-Clark everywhere (as Blender's modifier)"),
]
UV_SMOOTH_ITEMS = [  # Blender's own items and names (SubsurfModifier.uv_smooth)
    ("NONE", "None", "UVs are not smoothed, boundaries are kept sharp (OpenSubdiv linear all)"),
    ("PRESERVE_CORNERS", "Keep Corners",
     "UVs are smoothed, corners on discontinuous boundary are kept sharp (corners only)"),
    ("PRESERVE_CORNERS_AND_JUNCTIONS", "Keep Corners, Junctions",
     "UVs are smoothed, corners on discontinuous boundary and junctions of 3 or more regions "
     "are kept sharp (corners plus1)"),
    ("PRESERVE_CORNERS_JUNCTIONS_AND_CONCAVE", "Keep Corners, Junctions, Concave",
     "UVs are smoothed, corners on discontinuous boundary, junctions of 3 or more regions and "
     "darts and concave corners are kept sharp (corners plus2)"),
    ("PRESERVE_BOUNDARIES", "Keep Boundaries",
     "UVs are smoothed, boundaries are kept sharp (OpenSubdiv boundaries; Blender's default)"),
    ("SMOOTH_ALL", "All", "UVs and boundaries are smoothed (OpenSubdiv linear none)"),
]
UV_MAPS_ITEMS = [
    ("ALL", "All", "Carry every UV map through face-varying refinement"),
    ("ACTIVE", "Active", "Carry the active UV map only"),
    ("NONE", "None", "No UV maps on the result"),
]
BOUNDARY_ITEMS = [
    ("ALL", "All", "Smooth boundaries and corners (OpenSubdiv edge-only; Blender's default)"),
    ("PRESERVE_CORNERS", "Keep Corners", "Sharp boundary corners (OpenSubdiv edge-and-corner)"),
]


def refine_object(fp, obj, levels, scheme, limit_surface, boundary_smooth="ALL", use_creases=True,
                  uv_smooth="PRESERVE_BOUNDARIES", uv_maps="ALL", prepare_poles=False):
    """Refines obj's base mesh (modifiers ignored) in its local coordinates.
    Returns (refiner, points, face_sizes, face_vertices, normals or None, uvs),
    uvs a list of (UV map name, per-loop UVs of the result (loops, 2)): the UV
    maps refined as face-varying data (refine_uvs), and with the limit surface
    their limits (limit_uvs: each loop's in its own face, seams kept)."""
    mesh = mesh_to_far_polar(fp, obj.data, BOUNDARY[boundary_smooth], use_creases, obj.name,
                             UV_SMOOTH[uv_smooth], uv_maps)
    r = fp.Refiner(mesh, scheme=scheme.lower(), prepare_poles=prepare_poles)
    r.refine(levels)
    fs, fv = r.faces(levels)
    uvs = []
    for c, name in enumerate(mesh.uv_names):
        uvs_of = r.limit_uvs if limit_surface else r.refine_uvs
        values, indices = uvs_of(levels, channel=c)
        uvs.append((name, values[indices]))
    if limit_surface:
        lim = r.limit(levels)
        return r, lim["positions"], fs, fv, lim["normals"], uvs
    return r, r.positions(levels), fs, fv, None, uvs


def report_lines(r, levels, scheme, uv_names=()):
    acc = [c for c in r.candidates() if c["accepted"]]
    rej = r.rejected()
    head = "far_polar %s level %d: %d vertices, %d faces; %d pole%s found%s, %d rejected" % (
        scheme, levels, r.num_vertices(levels), r.num_faces(levels), len(acc),
        "" if len(acc) == 1 else "s",
        (" (" + ", ".join("vertex %d valence %d" % (c["vertex"], c["valence"]) for c in acc) + ")")
        if acc else "", len(rej))
    if scheme == "CATMARK" and acc:
        head += "; CATMARK refines them by Catmull-Clark"
    lines = [head]
    for c, name in enumerate(uv_names if r.num_poles else ()):
        cont = r.uv_pole_continuous(c)
        lines.append("far_polar: UV map '%s': C2PS on the UVs at %d pole%s, OpenSubdiv's "
                     "face-varying rules at %d (a UV seam there, or linear UVs)" % (
                         name, int(cont.sum()), "" if int(cont.sum()) == 1 else "s",
                         int((~cont).sum())))
    for c in rej[:MAX_REPORTED_REJECTIONS]:
        lines.append("far_polar: vertex %d rejected: %s" % (c["vertex"], c["reason"]))
    # Pole-like spots (n-gon caps, quad poles, fans a new link fixes): what
    # "Make poles polar" did, or would do.
    for p in r.spots()[:MAX_REPORTED_REJECTIONS]:
        where = "face %d" % p["face"] if p["face"] >= 0 else "vertex %d" % p["vertex"]
        lines.append("far_polar: %s at %s (%s): %s" % (
            p["kind"], where, p["reason"],
            ("made polar: " + ", ".join(p["edits"])) if p["polar"] else
            (p["remaining"] or p["remedy"] + " (Make poles polar)")))
    if len(rej) > MAX_REPORTED_REJECTIONS:
        lines.append("far_polar: ... and %d more rejected" % (len(rej) - MAX_REPORTED_REJECTIONS))
    return lines


class OBJECT_OT_far_polar_subdivide(bpy.types.Operator):
    """Refine the active mesh with C2 polar subdivision (far_polar)"""

    bl_idname = "object.far_polar_subdivide"
    bl_label = "far_polar Subdivide"
    bl_options = {"REGISTER", "UNDO"}

    levels: IntProperty(name="Levels", default=2, min=1, max=6, description="Refinement levels")
    scheme: EnumProperty(name="Scheme", items=SCHEMES, default="C2PS")
    limit_surface: BoolProperty(
        name="Limit Surface", default=False,
        description="Move the refined vertices to the limit surface and use its normals; "
                    "the UV maps get their limits too")
    keep_original: BoolProperty(
        name="Keep Original", default=True,
        description="Put the result in a new object (replaced on the next run) and hide the "
                    "original (viewport and render); off: replace the object's own mesh")
    boundary_smooth: EnumProperty(name="Boundary Smooth", items=BOUNDARY_ITEMS, default="ALL")
    use_creases: BoolProperty(name="Use Creases", default=True,
                              description="Edge and vertex creases as OpenSubdiv sharpness")
    uv_smooth: EnumProperty(name="UV Smooth", items=UV_SMOOTH_ITEMS, default="PRESERVE_BOUNDARIES",
                            description="How UVs are smoothed, as the Subdivision Surface "
                                        "modifier's UV Smooth (OpenSubdiv face-varying rules)")
    uv_maps: EnumProperty(name="UV Maps", items=UV_MAPS_ITEMS, default="ALL",
                          description="Which UV maps the result carries")
    prepare_poles: BoolProperty(
        name="Make poles polar", default=False,
        description="Poke n-gon caps, split quad poles and insert a new link where a pole's "
                    "1-link is irregular, creased or shared, so that C2PS refines them (the "
                    "surface moves a few per cent of its size on one-row cages)")

    @classmethod
    def poll(cls, context):
        obj = context.active_object
        return obj is not None and obj.type == "MESH" and context.mode == "OBJECT"

    def execute(self, context):
        try:
            fp = load_far_polar(context)
        except ImportError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        src = context.active_object
        try:
            r, P, fs, fv, N, uvs = refine_object(fp, src, self.levels, self.scheme,
                                                 self.limit_surface, self.boundary_smooth,
                                                 self.use_creases, self.uv_smooth, self.uv_maps,
                                                 self.prepare_poles)
        except (ValueError, MemoryError) as e:
            self.report({"ERROR"}, "far_polar: %s" % e)
            return {"CANCELLED"}
        active = src.data.uv_layers.active
        me = arrays_to_mesh(src.data.name + ".far_polar", P, fs, fv, N, uvs,
                            active.name if active is not None else None)
        for mat in src.data.materials:
            me.materials.append(mat)
        if self.keep_original:
            dst = next((o for o in bpy.data.objects if o.get("far_polar_source") == src.name
                        and o is not src), None)
            if dst is None:
                dst = bpy.data.objects.new(src.name + ".far_polar", me)
                for coll in src.users_collection:
                    coll.objects.link(dst)
                dst["far_polar_source"] = src.name
            else:
                old = dst.data
                dst.data = me
                if old.users == 0:
                    bpy.data.meshes.remove(old)
            dst.matrix_world = src.matrix_world.copy()
            src.hide_set(True)
            src.hide_render = True  # hidden in renders too: it would overlap the result
        else:
            dst = src
            old = src.data
            src.data = me
            if old.users == 0:
                bpy.data.meshes.remove(old)
        dst["far_polar_levels"] = self.levels
        dst["far_polar_scheme"] = self.scheme
        dst["far_polar_limit_surface"] = self.limit_surface
        for o in context.view_layer.objects:
            o.select_set(False)
        dst.hide_set(False)
        dst.select_set(True)
        context.view_layer.objects.active = dst
        for line in report_lines(r, self.levels, self.scheme, [n for n, _ in uvs]):
            self.report({"INFO"}, line)
        return {"FINISHED"}


# ---------------------------------------------------------------------------
# Sidebar panel, its settings, preferences.

class FarPolarSettings(bpy.types.PropertyGroup):
    levels: IntProperty(name="Levels", default=2, min=1, max=6)
    scheme: EnumProperty(name="Scheme", items=SCHEMES, default="C2PS")
    limit_surface: BoolProperty(name="Limit Surface", default=False)
    keep_original: BoolProperty(name="Keep Original", default=True)
    boundary_smooth: EnumProperty(name="Boundary Smooth", items=BOUNDARY_ITEMS, default="ALL")
    use_creases: BoolProperty(name="Use Creases", default=True)
    uv_smooth: EnumProperty(name="UV Smooth", items=UV_SMOOTH_ITEMS, default="PRESERVE_BOUNDARIES")
    uv_maps: EnumProperty(name="UV Maps", items=UV_MAPS_ITEMS, default="ALL")
    prepare_poles: BoolProperty(name="Make poles polar", default=False)


PANEL_PROPS = ("levels", "scheme", "limit_surface", "keep_original", "boundary_smooth",
               "use_creases", "uv_smooth", "uv_maps", "prepare_poles")


class VIEW3D_PT_far_polar(bpy.types.Panel):
    bl_label = "far_polar"
    bl_idname = "VIEW3D_PT_far_polar"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "far_polar"

    def draw(self, context):
        layout = self.layout
        s = context.scene.far_polar_settings
        col = layout.column()
        for prop in PANEL_PROPS:
            col.prop(s, prop)
        op = col.operator(OBJECT_OT_far_polar_subdivide.bl_idname, icon="MOD_SUBSURF")
        for prop in PANEL_PROPS:
            setattr(op, prop, getattr(s, prop))
        ok, where = module_status(context)
        box = layout.box()
        box.label(text=("module: " + os.path.basename(where)) if ok else "far_polar module not found",
                  icon="CHECKMARK" if ok else "ERROR")
        obj = context.active_object
        if obj is not None and "far_polar_levels" in obj:
            box.label(text="%s, level %d%s" % (obj.get("far_polar_scheme"), obj["far_polar_levels"],
                                               ", limit" if obj.get("far_polar_limit_surface") else ""))


class FarPolarPreferences(bpy.types.AddonPreferences):
    bl_idname = __name__

    module_path: StringProperty(
        name="far_polar module path", subtype="DIR_PATH", default="",
        description="Folder holding far_polar.cpython-311-*.so (the repository's build/python)")

    def draw(self, context):
        self.layout.prop(self, "module_path")
        ok, where = module_status(context)
        self.layout.label(text=where, icon="CHECKMARK" if ok else "ERROR")


def menu_func(self, context):
    self.layout.operator(OBJECT_OT_far_polar_subdivide.bl_idname)


CLASSES = (FarPolarPreferences, FarPolarSettings, OBJECT_OT_far_polar_subdivide,
           VIEW3D_PT_far_polar)


def register():
    for c in CLASSES:
        bpy.utils.register_class(c)
    bpy.types.Scene.far_polar_settings = PointerProperty(type=FarPolarSettings)
    bpy.types.VIEW3D_MT_object.append(menu_func)


def unregister():
    bpy.types.VIEW3D_MT_object.remove(menu_func)
    del bpy.types.Scene.far_polar_settings
    for c in reversed(CLASSES):
        bpy.utils.unregister_class(c)
