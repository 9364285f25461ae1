#!/usr/bin/env python3
"""Ratios of polar_bench cases to Far's, as the Markdown tables of BENCHMARKS.md.

    polar_bench --benchmark_out=run.json --benchmark_out_format=json
    python3 bench/ratios.py run.json [more.json ...] > tables.md

A case in a later file replaces the same case of an earlier one (e.g. a
repeated run of the build cases over a single run of everything).

Reads Google Benchmark's JSON (plain runs, or the median of repetitions when
--benchmark_repetitions is used). Case names (see bench/polar_bench.cpp):
    Build/<scheme>/<mesh>/<L>, BuildComposed/c2ps/<mesh>/<L>,
    Evaluate/<scheme>/<table>/<mesh>/<L>,
    EvaluateOmp<T>/<scheme>/<table>/<mesh>/<L>  (Osd::OmpEvaluator on T threads,
        wall clock; Google Benchmark appends /real_time, which is dropped here)
Every ratio is ns_per_vertex of the case / ns_per_vertex of Far's case on the
same mesh and level (below 1: far_polar is faster).
"""
import json
import math
import sys

TARGET_EVAL = 1.25
TARGET_BUILD = 2.0
TARGET_VALENCE = 1.5


def load(path):
    with open(path) as f:
        data = json.load(f)
    runs, errors = {}, {}
    has_median = any(b.get("aggregate_name") == "median" for b in data["benchmarks"])
    for b in data["benchmarks"]:
        name = b.get("run_name", b["name"])
        if name.endswith("/real_time"):
            name = name[: -len("/real_time")]
        if b.get("error_occurred"):
            errors[name] = b.get("error_message", "error")
            continue
        if has_median:
            if b.get("aggregate_name") != "median":
                continue
        elif b.get("run_type") == "aggregate":
            continue
        runs[name] = b
    return data.get("context", {}), runs, errors


def key(name):
    p = name.split("/")
    return tuple(p[:-2]), p[-2], int(p[-1])  # (kind...), mesh, level


def fmt(x, digits=0):
    if x is None:
        return "–"
    if digits == 0:
        return f"{x:,.0f}"
    return f"{x:.{digits}f}"


def ratio(a, b):
    if a is None or b is None or b == 0:
        return None
    return a / b


def rcell(r, target):
    if r is None:
        return "–"
    mark = "" if r <= target else " ✗"
    return f"**{r:.2f}×**{mark}" if r <= 1.0 else f"{r:.2f}×{mark}"


def geomean(xs):
    xs = [x for x in xs if x]
    return math.exp(sum(math.log(x) for x in xs) / len(xs)) if xs else None


def main():
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    ctx, runs, errors = load(sys.argv[1])
    for extra in sys.argv[2:]:
        _, more, more_errors = load(extra)
        for name in more:
            errors.pop(name, None)
        for name in more_errors:
            runs.pop(name, None)
        runs.update(more)
        errors.update(more_errors)
    meshes, levels, omp_threads = [], {}, set()
    for name in list(runs) + list(errors):
        kind, mesh, level = key(name)
        if kind[0].startswith("EvaluateOmp"):
            omp_threads.add(int(kind[0][len("EvaluateOmp"):]))
        if mesh not in meshes:
            meshes.append(mesh)
        levels.setdefault(mesh, set()).add(level)

    def get(kind, mesh, level, counter="ns_per_vertex"):
        b = runs.get("/".join(kind + (mesh, str(level))))
        return None if b is None else b.get(counter)

    def err(kind, mesh, level):
        return errors.get("/".join(kind + (mesh, str(level))))

    out = []
    w = out.append
    far_b, c2_b, c2c_b, om_b = ("Build", "catmark"), ("Build", "c2ps"), ("BuildComposed", "c2ps"), ("Build", "openmesh")
    far_e = ("Evaluate", "catmark", "far")
    evals = [("Evaluate", "c2ps", "per-level"), ("Evaluate", "c2ps", "composed"),
             ("Evaluate", "catmark", "per-level"), ("Evaluate", "catmark", "composed")]

    # ---------------------------------------------------------------- build
    w("### Build: topology refinement + stencil tables (ns per level-L vertex, CPU time)\n")
    w("| mesh | L | vertices | Far | c2ps per-level | ratio | c2ps + composed | ratio | OpenMesh CC | ratio "
      "| weights/vertex Far / c2ps / +composed | table MiB Far / c2ps / +composed | peak RSS MiB |")
    w("|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|")
    build_r, buildc_r = [], []
    for mesh in meshes:
        for L in sorted(levels[mesh]):
            f, c, cc, om = (get(k, mesh, L) for k in (far_b, c2_b, c2c_b, om_b))
            if all(x is None and not err(k, mesh, L) for x, k in zip((f, c, cc, om), (far_b, c2_b, c2c_b, om_b))):
                continue  # no build case of this mesh and level in the run
            rc, rcc, rom = ratio(c, f), ratio(cc, f), ratio(om, f)
            if rc:
                build_r.append((rc, mesh, L))
            if rcc:
                buildc_r.append((rcc, mesh, L))
            fw, cw, ccw = (get(k, mesh, L, "weights_per_vertex") for k in (far_b, c2_b, c2c_b))
            fb, cb, ccb = (get(k, mesh, L, "table_bytes") for k in (far_b, c2_b, c2c_b))
            mb = lambda x: None if x is None else x / 2**20
            peak = max([x for x in (get(k, mesh, L, "case_peak_rss_mb") for k in (far_b, c2_b, c2c_b)) if x] or [0])
            verts = get(c2_b, mesh, L, "vertices")
            fcell = fmt(f) if f is not None else ("skipped¹" if err(far_b, mesh, L) else "–")
            w(f"| {mesh} | {L} | {fmt(verts)} | {fcell} | {fmt(c)} | {rcell(rc, TARGET_BUILD)} | {fmt(cc)} "
              f"| {rcell(rcc, TARGET_BUILD)} | {fmt(om)} | {rcell(rom, 99)} "
              f"| {fmt(fw, 1)} / {fmt(cw, 1)} / {fmt(ccw, 1)} | {fmt(mb(fb), 1)} / {fmt(mb(cb), 1)} / {fmt(mb(ccb), 1)} "
              f"| {fmt(peak)} |")
    w("")

    # ---------------------------------------------------------------- evaluate
    w("### Evaluate: `Osd::CpuEvaluator::EvalStencils`, control points moving (ns per level-L vertex, CPU time)\n")
    w("| mesh | L | vertices | Far table | c2ps per-level | ratio | c2ps composed | ratio "
      "| catmark per-level | ratio | catmark composed | ratio | weights/vertex Far / c2ps per-level / c2ps composed |")
    w("|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|")
    eval_r = {k: [] for k in evals}
    for mesh in meshes:
        for L in sorted(levels[mesh]):
            f = get(far_e, mesh, L)
            if all(get(k, mesh, L) is None and not err(k, mesh, L) for k in (far_e,) + tuple(evals)):
                continue  # no CpuEvaluator case of this mesh and level in the run
            cells = []
            for k in evals:
                v = get(k, mesh, L)
                r = ratio(v, f)
                if r:
                    eval_r[k].append((r, mesh, L))
                vcell = fmt(v, 1) if v is not None else ("skipped¹" if err(k, mesh, L) else "–")
                cells.append(f"{vcell} | {rcell(r, TARGET_EVAL)}")
            fcell = fmt(f, 1) if f is not None else ("skipped¹" if err(far_e, mesh, L) else "–")
            ws = " / ".join(fmt(get(k, mesh, L, "weights_per_vertex"), 1) for k in (far_e,) + tuple(evals[:2]))
            verts = get(evals[0], mesh, L, "vertices")
            w(f"| {mesh} | {L} | {fmt(verts)} | {fcell} | " + " | ".join(cells) + f" | {ws} |")
    w("")
    w("¹ skipped: Catmull-Clark tables composed over the control points hold O(n²·4^L) weights around a "
      "vertex of valence n (estimated above `--far-max-weights`, default 2·10⁸ weights ≈ 1.6 GB).\n")

    # ---------------------------------------------------------------- OpenMP
    omp_r = {}
    if omp_threads:
        ts = sorted(omp_threads)
        base = ts[0]
        w("### Evaluate: `Osd::OmpEvaluator::EvalStencils`, control points moving (ns per level-L vertex, "
          "wall clock)\n")
        w(f"Ratios to Far's table on the same thread count; scaling: time on T threads / time on {base}.\n")
        w(f"| mesh | L | vertices | threads | Far table | c2ps per-level | ratio | c2ps composed | ratio "
          f"| scaling Far / c2ps per-level / c2ps composed |")
        w("|---|---|--:|--:|--:|--:|--:|--:|--:|--:|")
        for mesh in meshes:
            for L in sorted(levels[mesh]):
                for T in ts:
                    kf, kp, kc = ((f"EvaluateOmp{T}",) + k for k in (("catmark", "far"), ("c2ps", "per-level"),
                                                                      ("c2ps", "composed")))
                    f, pl, co = (get(k, mesh, L) for k in (kf, kp, kc))
                    if f is None and pl is None and co is None and not err(kf, mesh, L):
                        continue
                    rp, rc = ratio(pl, f), ratio(co, f)
                    for r, which in ((rp, "per-level"), (rc, "composed")):
                        if r:
                            omp_r.setdefault((T, which), []).append((r, mesh, L))
                    scal = []
                    for k in (kf, kp, kc):
                        b1 = get((f"EvaluateOmp{base}",) + k[1:], mesh, L)
                        scal.append(fmt(ratio(get(k, mesh, L), b1), 2) if T != base else "1")
                    fcell = fmt(f, 1) if f is not None else ("skipped¹" if err(kf, mesh, L) else "–")
                    verts = get(kp, mesh, L, "vertices")
                    w(f"| {mesh} | {L} | {fmt(verts)} | {T} | {fcell} | {fmt(pl, 1)} | {rcell(rp, TARGET_EVAL)} "
                      f"| {fmt(co, 1)} | {rcell(rc, TARGET_EVAL)} | {' / '.join(scal)} |")
        w("")

    # ---------------------------------------------------------------- valence
    globes = sorted([m for m in meshes if m.startswith("globe")], key=lambda m: int(m[5:]))
    val_r = []
    if globes:
        lo, hi = globes[0], globes[-1]
        w(f"### Valence: ns per vertex on {hi} / {lo} (same control face count)\n")
        kinds = [("Build c2ps", c2_b), ("Build c2ps + composed", c2c_b), ("Evaluate c2ps per-level", evals[0]),
                 ("Evaluate c2ps composed", evals[1]), ("Build Far", far_b), ("Evaluate Far", far_e)]
        common = sorted(levels.get(lo, set()) & levels.get(hi, set()))
        w("| case | " + " | ".join(f"L{L}" for L in common) + " |")
        w("|---|" + "--:|" * len(common))
        for label, k in kinds:
            cells = []
            for L in common:
                a, b = get(k, hi, L), get(k, lo, L)
                r = ratio(a, b)
                if r and "c2ps" in label:
                    val_r.append((r, label, L))
                cells.append("skipped¹" if a is None and err(k, hi, L) else rcell(r, TARGET_VALENCE if "c2ps" in label else 99))
            w(f"| {label} | " + " | ".join(cells) + " |")
        w("")

    # ---------------------------------------------------------------- headline
    def summary(rs, target):
        if not rs:
            return "no data"
        worst = max(rs)
        g = geomean([r for r, *_ in rs])
        n_ok = sum(1 for r, *_ in rs if r <= target)
        return (f"geometric mean {g:.2f}×, worst {worst[0]:.2f}× ({worst[1]} L{worst[2]}), "
                f"{n_ok}/{len(rs)} within {target}×")

    w("### Headline ratios\n")
    w(f"- Evaluate c2ps per-level / Far: {summary(eval_r[evals[0]], TARGET_EVAL)}")
    w(f"- Evaluate c2ps composed / Far: {summary(eval_r[evals[1]], TARGET_EVAL)}")
    w(f"- Build c2ps (per-level tables) / Far: {summary(build_r, TARGET_BUILD)}")
    w(f"- Build c2ps + composed table / Far: {summary(buildc_r, TARGET_BUILD)}")
    for (T, which), rs in sorted(omp_r.items()):
        w(f"- Evaluate c2ps {which} / Far, `Osd::OmpEvaluator` on {T} thread{'s' if T > 1 else ''}: "
          f"{summary(rs, TARGET_EVAL)}")
    if val_r:
        worst = max(val_r)
        w(f"- valence {globes[-1][5:]} / valence {globes[0][5:]}, per vertex, c2ps cases: "
          f"{summary([(r, l, L) for r, l, L in val_r], TARGET_VALENCE)}")
    print("\n".join(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
