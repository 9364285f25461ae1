#!/usr/bin/env bash
# The README's main command: builds everything into build/ and, for every mesh in
# data/, renders C2PS beside Catmull-Clark with the Gaussian-curvature map of the
# limit surface into out/NAME.png (osd_viewer --offscreen, OSMesa: no display
# needed) and writes out/NAME.report.json (polar_refine --report). The UV meshes
# (data/*_uv.obj) are also rendered with --display texture (a checker through
# their UVs) into out/NAME_texture.png, and on the limit surface (limit UVs,
# --texture-surface limit) into out/NAME_texture_limit.png. A mesh whose report has a "spots" entry
# (pole-like spots that are not polar as made: n-gon caps, quad poles, rejected
# fans; today data/cylinder_default.obj and data/cone_default.obj) is rendered
# with --prepare-poles (the C2PS side on the prepared cage, Catmull-Clark on the
# original one) and also gets out/NAME.prepared.report.json.
#
#   scripts/main.sh            all of data/*.obj
#   scripts/main.sh data/globe.obj ...   only these
#
# Environment: JOBS (parallel build jobs, default 2), LEVEL (render level, default 4),
# SIZE (WxH, default 1280x640). Exits non-zero when the build or any mesh fails
# (the other meshes are still rendered); PNGs and reports are written atomically.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup-deps.sh  # installs only missing Debian packages (apt-get update once)

JOBS="${JOBS:-2}"
LEVEL="${LEVEL:-4}"
SIZE="${SIZE:-1280x640}"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DFAR_POLAR_REQUIRE_ALL=ON
cmake --build build -j"$JOBS"

# Camera per mesh: the defaults look from 40 degrees above the y-up horizon.
view_flags() {
    case "$1" in
        catmark_bishop) echo "--up z" ;;
        globe) echo "--pitch 55" ;;
        catmark_pole64) echo "--pitch -55" ;;  # the pole points down (-y)
        saddle3 | saddle4) echo "--pitch 50" ;;
        globe_uv) echo "--pitch 55" ;;
        dome_uv) echo "--up z --pitch 50" ;;  # z up, UVs projected from above
        cylinder_default) echo "--zoom 1.2" ;;  # (the HUD would cover the top)
        *) echo "" ;;
    esac
}

# Camera of the texture display: the UV sphere's north pole close up (its 16 UV
# values at the pole, a seam per spoke), the cylinder's top cap (a UV island cut
# at the rim, the pole's 1-link), the dome from above (one UV island).
texture_flags() {
    case "$1" in
        globe_uv) echo "--pole 1 --zoom 0.6" ;;
        cylinder_uv) echo "--pole 0" ;;  # the top cap: its own UV island, cut at the rim
        *) view_flags "$1" ;;
    esac
}

mkdir -p out
meshes=("$@")
[ ${#meshes[@]} -gt 0 ] || meshes=(data/*.obj)
failed=()
for obj in "${meshes[@]}"; do
    name="$(basename "$obj" .obj)"
    # The report first: its "spots" entry (present only when there are any) says
    # whether the C2PS side is rendered on the prepared cage.
    prepare=""
    if build/bin/polar_refine "$obj" --level 3 --report >"out/$name.report.json.tmp"; then
        mv "out/$name.report.json.tmp" "out/$name.report.json"
        if grep -q '"spots":' "out/$name.report.json"; then
            prepare="--prepare-poles"
            if build/bin/polar_refine "$obj" --level 3 --report --prepare-poles \
                >"out/$name.prepared.report.json.tmp"; then
                mv "out/$name.prepared.report.json.tmp" "out/$name.prepared.report.json"
            else
                rm -f "out/$name.prepared.report.json.tmp"
                failed+=("$name (prepared report)")
            fi
        fi
    else
        rm -f "out/$name.report.json.tmp"
        failed+=("$name (report)")
    fi
    # shellcheck disable=SC2046,SC2086
    if ! build/bin/osd_viewer --offscreen "out/$name.png" --scheme split --display gauss \
        --level "$LEVEL" --width "${SIZE%x*}" --height "${SIZE#*x}" $prepare \
        $(view_flags "$name") "$obj"; then
        failed+=("$name (render)")
    fi
    if [[ "$name" == *_uv ]]; then
        # shellcheck disable=SC2046
        build/bin/osd_viewer --offscreen "out/${name}_texture.png" --scheme split \
            --display texture --level "$LEVEL" --width "${SIZE%x*}" --height "${SIZE#*x}" \
            $(texture_flags "$name") "$obj" || failed+=("$name (texture)")
        # shellcheck disable=SC2046
        build/bin/osd_viewer --offscreen "out/${name}_texture_limit.png" --scheme split \
            --display texture --texture-surface limit --level "$LEVEL" \
            --width "${SIZE%x*}" --height "${SIZE#*x}" \
            $(texture_flags "$name") "$obj" || failed+=("$name (limit texture)")
        echo "main: $name -> out/${name}_texture.png, out/${name}_texture_limit.png"
    fi
    echo "main: $name -> out/$name.png, out/$name.report.json${prepare:+ (poles prepared)}"
done

# Close-ups of single poles (also used in docs/images/).
if [ $# -eq 0 ]; then
    # cylinder_default's pole 1: its bottom cap, poked and given a new link.
    for spec in "catmark_bishop:2:--up z" "globe:0:" "finger_tips:1:" \
        "cylinder_default:1:--prepare-poles --zoom 0.8"; do
        IFS=: read -r name pole flags <<<"$spec"
        # shellcheck disable=SC2086
        build/bin/osd_viewer --offscreen "out/${name}_pole$pole.png" --scheme split \
            --display gauss --level "$LEVEL" --width "${SIZE%x*}" --height "${SIZE#*x}" \
            --pole "$pole" $flags "data/$name.obj" || failed+=("${name}_pole$pole")
        # shellcheck disable=SC2086
        build/bin/osd_viewer --offscreen "out/${name}_pole${pole}_lines.png" --scheme split \
            --display lines --level "$LEVEL" --width "${SIZE%x*}" --height "${SIZE#*x}" \
            --pole "$pole" $flags "data/$name.obj" || failed+=("${name}_pole${pole}_lines")
    done
    # The limit surface from the patch tables (--display limit, CPU tessellation:
    # exact curvature next to the poles; the bishop's pole 2 has an irregular
    # 2-link, whose 1-2 quads are Far's patches over C2PS level-1 points).
    for spec in "globe:--pole 0" "finger_tips:" "catmark_bishop:--pole 2 --up z"; do
        IFS=: read -r name flags <<<"$spec"
        # shellcheck disable=SC2086
        build/bin/osd_viewer --offscreen "out/${name}_limit.png" --scheme split \
            --display limit --limit-draw cpu --level "$LEVEL" --width "${SIZE%x*}" --height "${SIZE#*x}" \
            $flags "data/$name.obj" || failed+=("${name}_limit")
    done
fi

if [ ${#failed[@]} -gt 0 ]; then
    echo "main: FAILED: ${failed[*]}" >&2
    exit 1
fi
echo "main: done, ${#meshes[@]} meshes in out/"
