"""Writes data/globe_uv.obj: Blender's own UV sphere (16 segments, 8 rings) with its UVs.

Run from the repository root (deterministic; rewrites the file):

    blender --background --factory-startup --python scripts/make_uv_globe.py

Blender's layout is what a modeller hands over: a valence-16 triangle fan at each
pole whose pole corners each take the u of their own triangle's centre (16 UV
values at one vertex, a UV seam along every spoke) and a u-seam from pole to pole
(u = 0 and u = 1 on one meridian). The OBJ exporter writes y up (Blender's z),
no normals, no materials, the faces as they are (quads and the fan triangles).
"""
import os
import sys

import bpy

out = os.path.join(os.getcwd(), "data", "globe_uv.obj")
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.mesh.primitive_uv_sphere_add(segments=16, ring_count=8, radius=1.0, calc_uvs=True)
tmp = out + ".tmp.obj"
bpy.ops.wm.obj_export(
    filepath=tmp,
    export_selected_objects=False,
    export_uv=True,
    export_normals=False,
    export_materials=False,
    export_triangulated_mesh=False,
    forward_axis="NEGATIVE_Z",
    up_axis="Y",
)
with open(tmp) as f:
    # Blender's header names its version; keep the file's first line ours instead.
    body = [line for line in f if not line.startswith("# Blender")]
os.remove(tmp)
with open(out, "w") as f:
    f.write("# globe_uv.obj: Blender %s UV sphere (segments 16, rings 8) with its UVs;\n"
            "# made by scripts/make_uv_globe.py (wm.obj_export, y up, no triangulation)\n"
            % bpy.app.version_string)
    f.writelines(body)
print("make_uv_globe: wrote", out, file=sys.stderr)
