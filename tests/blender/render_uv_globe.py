"""Renders docs/images/blender_uv_globe.png: Blender's UV sphere with a checker
texture on its UV map, refined by the far_polar add-on (C2PS, left) and by
Blender's own Subdivision Surface modifier (Catmull-Clark, right), both at
level 3 with UV Smooth "Keep Boundaries", seen obliquely from above the north
pole; with --closeup, docs/images/blender_uv_globe_pole.png: each north pole
from straight above (left far_polar, right Blender's modifier). Cycles on the
CPU, headless:

    blender --background --factory-startup --python tests/blender/render_uv_globe.py -- \
        --module-path build/python [--closeup] [--out PNG] [--samples 32]
"""
import os
import pathlib
import sys
import time

import addon_utils
import bpy

ROOT = pathlib.Path(__file__).resolve().parents[2]
argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []


def arg(name, default):
    return argv[argv.index(name) + 1] if name in argv else default


MODULE_PATH = os.path.abspath(arg("--module-path", str(ROOT / "build" / "python")))
CLOSEUP = "--closeup" in argv
OUT = os.path.abspath(arg("--out", str(ROOT / "docs" / "images" / (
    "blender_uv_globe_pole.png" if CLOSEUP else "blender_uv_globe.png"))))
SAMPLES = int(arg("--samples", "32"))
LEVEL = 3
T0 = time.time()

sys.path.insert(0, str(ROOT / "blender"))
mod = addon_utils.enable("far_polar_addon", default_set=True, handle_error=None)
bpy.context.preferences.addons["far_polar_addon"].preferences.module_path = MODULE_PATH
mod.load_far_polar()

for o in list(bpy.data.objects):
    bpy.data.objects.remove(o, do_unlink=True)

# The checker material, on the UV map.
mat = bpy.data.materials.new("checker")
mat.use_nodes = True
nt = mat.node_tree
bsdf = nt.nodes["Principled BSDF"]
bsdf.inputs["Roughness"].default_value = 0.6
tex = nt.nodes.new("ShaderNodeTexChecker")
tex.inputs["Scale"].default_value = 16.0
tex.inputs["Color1"].default_value = (0.9, 0.9, 0.85, 1)
tex.inputs["Color2"].default_value = (0.08, 0.12, 0.35, 1)
coords = nt.nodes.new("ShaderNodeTexCoord")
nt.links.new(coords.outputs["UV"], tex.inputs["Vector"])
nt.links.new(tex.outputs["Color"], bsdf.inputs["Base Color"])


def sphere(name, x):
    bpy.ops.mesh.primitive_uv_sphere_add(segments=32, ring_count=16, location=(x, 0, 0))
    obj = bpy.context.active_object
    obj.name = name
    obj.data.materials.append(mat)
    return obj


left = sphere("far_polar_src", -1.15)
res = None
for o in bpy.context.view_layer.objects:
    o.select_set(o == left)
bpy.context.view_layer.objects.active = left
assert bpy.ops.object.far_polar_subdivide(levels=LEVEL, scheme="C2PS", keep_original=True,
                                          uv_smooth="PRESERVE_BOUNDARIES") == {"FINISHED"}
res = bpy.context.active_object
assert len(res.data.uv_layers) == 1 and len(res.data.uv_layers[0].data) == len(res.data.loops)

right = sphere("blender_subsurf", 1.15)
m = right.modifiers.new("subsurf", "SUBSURF")
m.levels = m.render_levels = LEVEL
m.uv_smooth = "PRESERVE_BOUNDARIES"
for p in right.data.polygons:
    p.use_smooth = True

# Camera obliquely above the north poles (z), two lights, grey world.
bpy.ops.object.camera_add(location=(0, -4.2, 4.0))
cam = bpy.context.active_object
cam.rotation_euler = (0.80, 0, 0)
cam.data.lens = 42
bpy.context.scene.camera = cam
bpy.ops.object.light_add(type="SUN", location=(2, -2, 5))
sun = bpy.context.active_object
sun.data.energy = 3.5
sun.rotation_euler = (0.5, 0.3, 0.4)
bpy.ops.object.light_add(type="AREA", location=(-3, -3, 2))
bpy.context.active_object.data.energy = 300
world = bpy.context.scene.world or bpy.data.worlds.new("world")
bpy.context.scene.world = world
world.use_nodes = True
world.node_tree.nodes["Background"].inputs["Color"].default_value = (0.35, 0.35, 0.38, 1)

scene = bpy.context.scene
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = SAMPLES
scene.cycles.use_denoising = False
scene.render.resolution_x = 1200
scene.render.resolution_y = 600
scene.render.resolution_percentage = 100
scene.render.filepath = OUT
scene.render.image_settings.file_format = "PNG"
os.makedirs(os.path.dirname(OUT), exist_ok=True)
if not CLOSEUP:
    bpy.ops.render.render(write_still=True)
else:
    # Each pole from above, 600 x 600, then side by side into one picture.
    import numpy as np
    halves = []
    scene.render.resolution_x = scene.render.resolution_y = 600
    for k, x in enumerate((-1.15, 1.15)):
        cam.location = (x, -0.5, 2.1)
        cam.rotation_euler = (0.25, 0, 0)
        cam.data.lens = 60
        scene.render.filepath = OUT + ".half%d.png" % k
        bpy.ops.render.render(write_still=True)
        img = bpy.data.images.load(scene.render.filepath)
        px = np.empty(600 * 600 * 4, np.float32)
        img.pixels.foreach_get(px)
        halves.append(px.reshape(600, 600, 4))
        bpy.data.images.remove(img)
        os.remove(scene.render.filepath)
    both = np.concatenate(halves, axis=1)
    both[:, 598:602, :3] = 1.0  # a white divider
    out = bpy.data.images.new("closeup", 1200, 600, alpha=True)
    out.pixels.foreach_set(both.ravel())
    out.filepath_raw = OUT
    out.file_format = "PNG"
    out.save()
print("render_uv_globe: wrote %s (%d samples) in %.1f s" % (OUT, SAMPLES, time.time() - T0))
