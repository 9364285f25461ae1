#!/usr/bin/env bash
# Installs the far_polar Blender add-on into the user's Blender and enables it.
#
#   scripts/install-blender-addon.sh [--link] [BUILD_DIR]     (BUILD_DIR default: build)
#
# Copies blender/far_polar_addon into Blender's user add-on folder
# (bpy.utils.user_resource('SCRIPTS', path='addons'), e.g.
# ~/.config/blender/3.4/scripts/addons/; BLENDER_USER_SCRIPTS moves it), puts a
# copy of the built module BUILD_DIR/python/far_polar.cpython-311-*.so in the
# add-on's lib/ folder, enables the add-on and saves the user preferences.
# --link: no module copy; the add-on preference "far_polar module path" is set
# to BUILD_DIR/python instead (rebuilds are picked up on Blender's next start).
# BLENDER (default: blender) names the executable. Build first:
#   cmake -S . -B build && cmake --build build -j2 --target far_polar_python
set -euo pipefail
cd "$(dirname "$0")/.."

link=0
if [ "${1:-}" = "--link" ]; then link=1; shift; fi
build=$(realpath "${1:-build}")
blender=${BLENDER:-blender}
command -v "$blender" >/dev/null || { echo "install-blender-addon: no '$blender' (apt-get install blender)"; exit 1; }
module=$(ls "$build"/python/far_polar.cpython-*.so 2>/dev/null | head -1 || true)
[ -n "$module" ] || { echo "install-blender-addon: no $build/python/far_polar.cpython-*.so; build the far_polar_python target first"; exit 1; }

addons=$("$blender" --background --factory-startup --python-expr \
    "import bpy; print('ADDONS=' + bpy.utils.user_resource('SCRIPTS', path='addons', create=True))" \
    2>/dev/null | sed -n 's/^ADDONS=//p')
[ -n "$addons" ] || { echo "install-blender-addon: could not ask $blender for its add-on folder"; exit 1; }

dest="$addons/far_polar_addon"
rm -rf "$dest"
mkdir -p "$dest"
cp blender/far_polar_addon/*.py "$dest/"
path=""
if [ "$link" -eq 1 ]; then
    path="$build/python"
else
    mkdir -p "$dest/lib"
    cp "$module" "$dest/lib/"
fi

# Enable it (and set the module path with --link) in the saved user preferences.
"$blender" --background --python-exit-code 1 --python-expr "
import addon_utils, bpy, sys
mod = addon_utils.enable('far_polar_addon', default_set=True, handle_error=None)
if mod is None:
    sys.exit('far_polar_addon failed to enable')
prefs = bpy.context.preferences.addons['far_polar_addon'].preferences
prefs.module_path = '$path'
fp = mod.load_far_polar()
bpy.ops.wm.save_userpref()
print('FAR_POLAR_MODULE=' + fp.__file__)
" 2>&1 | sed -n 's/^FAR_POLAR_MODULE=/install-blender-addon: module /p'
echo "install-blender-addon: add-on in $dest, enabled (Edit > Preferences > Add-ons: far_polar)"
