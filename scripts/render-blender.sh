#!/usr/bin/env bash
# Renders Blender's UV sphere (32 segments, 16 rings) twice with Cycles on the
# CPU, same levels, camera and light: left Blender's own Subdivision Surface
# modifier (Catmull-Clark, Use Limit Surface), right the far_polar add-on's
# C2PS (limit surface). A mirror-like glossy material reflects a procedural
# sky of zebra stripes, so the poles' reflection lines show the difference.
#
#   scripts/render-blender.sh [OUT.png]    (default docs/images/blender_uvsphere.png)
#
# Environment: LEVELS (default 3), SAMPLES (default 48), SIZE (default 1280x640),
# BUILD (default build: the module is BUILD/python), BLENDER (default blender).
# Not part of the test command. Build the module first (target far_polar_python).
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(realpath -m "${1:-docs/images/blender_uvsphere.png}")
mkdir -p "$(dirname "$out")"
build=$(realpath "${BUILD:-build}")
script=$(mktemp /tmp/far_polar_render.XXXXXX.py)
trap 'rm -f "$script"' EXIT
cat >"$script" <<'PY'
import math, os, sys
import addon_utils, bpy

a = dict(zip(sys.argv[sys.argv.index("--") + 1::2], sys.argv[sys.argv.index("--") + 2::2]))
levels, samples = int(a["levels"]), int(a["samples"])
width, height = (int(x) for x in a["size"].split("x"))
sys.path.insert(0, os.path.join(a["root"], "blender"))
mod = addon_utils.enable("far_polar_addon", default_set=True, handle_error=None)
bpy.context.preferences.addons["far_polar_addon"].preferences.module_path = a["module"]

for o in list(bpy.data.objects):
    bpy.data.objects.remove(o, do_unlink=True)
scene = bpy.context.scene

# Glossy, nearly mirror material.
mat = bpy.data.materials.new("glossy")
mat.use_nodes = True
nt = mat.node_tree
nt.nodes.clear()
gl = nt.nodes.new("ShaderNodeBsdfGlossy")
gl.inputs["Color"].default_value = (0.9, 0.9, 0.92, 1)
gl.inputs["Roughness"].default_value = 0.03
outm = nt.nodes.new("ShaderNodeOutputMaterial")
nt.links.new(gl.outputs[0], outm.inputs["Surface"])

# World: zebra stripes, sin(28 x) of the direction: reflection lines that run
# straight across a pole seen from above when the surface is smooth there.
world = bpy.data.worlds.new("bands")
scene.world = world
world.use_nodes = True
wt = world.node_tree
wt.nodes.clear()
tc = wt.nodes.new("ShaderNodeTexCoord")
sep = wt.nodes.new("ShaderNodeSeparateXYZ")
mul = wt.nodes.new("ShaderNodeMath"); mul.operation = "MULTIPLY"; mul.inputs[1].default_value = 28.0
sin = wt.nodes.new("ShaderNodeMath"); sin.operation = "SINE"
ramp = wt.nodes.new("ShaderNodeValToRGB")
ramp.color_ramp.elements[0].position = 0.45
ramp.color_ramp.elements[0].color = (0.02, 0.03, 0.06, 1)
ramp.color_ramp.elements[1].position = 0.55
ramp.color_ramp.elements[1].color = (1.0, 0.85, 0.6, 1)
bg = wt.nodes.new("ShaderNodeBackground"); bg.inputs["Strength"].default_value = 1.2
wout = wt.nodes.new("ShaderNodeOutputWorld")
wt.links.new(tc.outputs["Generated"], sep.inputs[0])
wt.links.new(sep.outputs["X"], mul.inputs[0])
wt.links.new(mul.outputs[0], sin.inputs[0])
wt.links.new(sin.outputs[0], ramp.inputs["Fac"])
wt.links.new(ramp.outputs["Color"], bg.inputs["Color"])
wt.links.new(bg.outputs[0], wout.inputs["Surface"])

def uvsphere(x, name):
    bpy.ops.mesh.primitive_uv_sphere_add(segments=32, ring_count=16, location=(x, 0, 0))
    o = bpy.context.active_object
    o.name = name
    o.data.materials.append(mat)
    return o

left = uvsphere(-1.15, "blender_subsurf")
m = left.modifiers.new("subsurf", "SUBSURF")
m.levels = m.render_levels = levels
m.use_limit_surface = True
bpy.ops.object.shade_smooth()
right = uvsphere(1.15, "far_polar_src")
res = bpy.ops.object.far_polar_subdivide(levels=levels, scheme="C2PS", limit_surface=True,
                                         keep_original=True)
assert res == {"FINISHED"}, res
fpobj = bpy.context.active_object
assert fpobj.name.startswith("far_polar_src") and fpobj is not right
right.hide_render = True

cam_data = bpy.data.cameras.new("cam")
cam = bpy.data.objects.new("cam", cam_data)
scene.collection.objects.link(cam)
scene.camera = cam

def look(obj, eye, target):
    from mathutils import Vector
    obj.location = eye
    d = Vector(target) - Vector(eye)
    obj.rotation_euler = d.to_track_quat("-Z", "Y").to_euler()

scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = samples
scene.cycles.use_denoising = False
scene.render.resolution_x, scene.render.resolution_y = width, height
scene.render.resolution_percentage = 100
scene.render.image_settings.file_format = "PNG"
scene.render.image_settings.compression = 100
scene.render.film_transparent = False

cam_data.lens = 50
look(cam, (0, -3.4, 7.6), (0, 0, 0.0))
scene.render.filepath = a["out"]
bpy.ops.render.render(write_still=True)

PY
start=$(date +%s)
"${BLENDER:-blender}" --background --factory-startup --python-exit-code 1 --python "$script" -- \
    root "$PWD" module "$build/python" out "$out" levels "${LEVELS:-3}" samples "${SAMPLES:-48}" \
    size "${SIZE:-1280x640}" 2>&1 | grep -E "^Info|Saved|Error|Traceback|assert" || true
[ -f "$out" ] || { echo "render-blender: no $out written"; exit 1; }
echo "render-blender: wrote $out in $(( $(date +%s) - start )) s"
