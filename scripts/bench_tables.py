#!/usr/bin/env python3
"""Prints the BENCHMARKS.md tables from the JSON reports of scripts/bench-all.sh.

usage: bench_tables.py DIR   (reads DIR/orbit.json, street.json, compare-orbit.json, compare-street.json;
                              any that is missing is skipped)
       bench_tables.py --peer DIR [--into BENCHMARKS.md]
                             (the three.js peer table from scripts/bench-peer.sh's DIR; with --into,
                              written into that file between the bench-peer markers instead of printed)
"""
import json
import os
import sys


def load(path):
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def med(summary):
    return summary["median"] if summary else None


def passes(summary, prefix):
    """Median GPU ms of the passes whose name starts with prefix (tone + tone_late, ...)."""
    return sum(s["median"] for name, s in summary["passes_ms"].items() if name.startswith(prefix))


def fmt(v, digits=1):
    if v is None:
        return "–"
    if isinstance(v, int) or (isinstance(v, float) and v.is_integer() and abs(v) >= 1000):
        return f"{int(v):,}"
    return f"{v:.{digits}f}"


def header(report):
    d = report["device"]
    c = report["config"]
    print(f"device: {d['name']} ({d['driver']}), LP_NUM_THREADS={d['lp_num_threads'] or 'unset'}, "
          f"git {report['git_revision']}, {report['date']}; {c['width']}x{c['height']}, MSAA {c['msaa']}, "
          f"style {c['style']}, {c['workload']}, {c['warmup']} warm-up + {c['frames']} timed frames")
    cal = report.get("calibration")
    if cal:
        print(f"calibrated floor rates: {cal['triangles_per_s'] / 1e6:.2f} M triangles/s, "
              f"{cal['quads_per_s'] / 1e6:.2f} M stroke quads/s, {cal['pixels_per_s'] / 1e6:.0f} M pixels/s")
        dev = cal.get("device_probes")
        if dev:
            print(f"device probe rates (minimal shaders, best of {dev['repeats']}): "
                  f"{dev['triangles_per_s'] / 1e6:.2f} M triangles/s, {dev['quads_per_s'] / 1e6:.2f} M stroke quads/s, "
                  f"{dev['pixels_per_s'] / 1e6:.0f} M pixels/s")
    print()


def sweep(report):
    header(report)
    print("| buildings | frame median / p95 | GPU | CPU record | cull (early + late) | Hi-Z | tone | edges "
          "| objects drawn | triangles drawn | edges drawn (full / middle) | floor ratio (engine / device) | GPU memory "
          "| host peak | generate + mesh | upload |")
    print("|" + "---|" * 16)
    for run in report["runs"]:
        s = run["summary"]
        frames = run["frames"]
        full = sorted(f["edges_full"] or 0 for f in frames)[len(frames) // 2]
        middle = sorted(f["edges_middle"] or 0 for f in frames)[len(frames) // 2]
        objects = sorted(f["objects_drawn"] for f in frames)[len(frames) // 2]
        tri = med(s["triangles_drawn"])
        print(f"| {run['size']:,} | {fmt(med(s['wall_ms']))} / {fmt(s['wall_ms']['p95'])} ms | {fmt(med(s['gpu_ms']))} ms "
              f"| {fmt(med(s['cpu_record_ms']), 2)} ms | {fmt(passes(s, 'cull'))} ms | {fmt(passes(s, 'hiz'))} ms "
              f"| {fmt(passes(s, 'tone'))} ms | {fmt(passes(s, 'edges'))} ms | {objects:,} | {fmt(tri, 0)} "
              f"| {fmt(med(s['edges_drawn']), 0)} ({full:,} / {middle:,}) "
              f"| {fmt(med(s['floor_ratio']), 2)} / {fmt(med(s.get('device_floor_ratio')), 2)} "
              f"| {run['gpu_memory_bytes'] / 2**20:,.0f} MiB | {run['peak_host_mib']:,.0f} MiB "
              f"| {run['generate_s'] + run['mesh_s']:.1f} s | {run['upload_s']:.1f} s |")
    sc = report.get("scaling")
    if sc:
        parts = []
        for key, fit in sc.items():
            if isinstance(fit, dict) and fit.get("exponent") is not None:
                parts.append(f"{key} ∝ n^{fit['exponent']:.2f}")
        if parts:
            print()
            print("fitted growth with building count n: " + ", ".join(parts))
    print()


def compare(report):
    header(report)
    print("| buildings | mode | frame median | × engine | GPU | CPU record | objects drawn | edges drawn |")
    print("|---|---|---|---|---|---|---|---|")
    for run in report["runs"]:
        s = run["summary"]
        objects = sorted(f["objects_drawn"] for f in run["frames"])[len(run["frames"]) // 2]
        print(f"| {run['size']:,} | engine (GPU-driven) | {fmt(med(s['wall_ms']))} ms | 1.00 | {fmt(med(s['gpu_ms']))} ms "
              f"| {fmt(med(s['cpu_record_ms']), 2)} ms | {objects:,} | {fmt(med(s['edges_drawn']), 0)} |")
        for b in run["baselines"]:
            print(f"| | {b['name']} | {fmt(med(b['wall_ms']))} ms | {b['ratio_to_default']:.2f} | {fmt(med(b['gpu_ms']))} ms "
                  f"| {fmt(med(b['cpu_record_ms']), 2)} ms | {fmt(med(b['objects_drawn']), 0)} | {fmt(med(b['edges_drawn']), 0)} |")
    print()


PEER_BEGIN = "<!-- bench-peer:begin (scripts/bench-peer.sh rewrites what is between these markers) -->"
PEER_END = "<!-- bench-peer:end -->"
PEER_LABELS = {"block": "a mesh per block", "building": "a mesh per building", "city": "one mesh for the whole city"}


def spread(values, digits=0, unit=" ms"):
    """median (min–max) of one number per run."""
    v = sorted(x for x in values if x is not None)
    if not v:
        return "–"
    m = v[len(v) // 2] if len(v) % 2 else (v[len(v) // 2 - 1] + v[len(v) // 2]) / 2
    if len(v) == 1:
        return f"{m:,.{digits}f}{unit}"
    return f"{m:,.{digits}f}{unit} ({v[0]:,.{digits}f}–{v[-1]:,.{digits}f})"


def peer_rows(d, info):
    """Per file: the per-run medians of three.js faces+edges, the engine and the direct baseline."""
    rows = []
    for f in info["files"]:
        three, engine, direct, ratio, objects = [], [], [], [], None
        for r in range(1, info["runs"] + 1):
            run = os.path.join(d, f"run{r}")
            t = load(os.path.join(run, "three.json")) or []
            tm = next((x.get("medianMs") for x in t if x.get("file") == f and x.get("mode") == "faces+edges"
                       and not x.get("error")), None)
            v = load(os.path.join(run, f"vedute_{f[:-4]}.json"))
            vm = dm = None
            if v and v.get("runs"):
                vr = v["runs"][0]
                objects = vr["size"]
                vm = vr["summary"]["wall_ms"]["median"]
                dm = next((b["wall_ms"]["median"] for b in vr["baselines"] if b["name"] == "direct"), None)
            three.append(tm)
            engine.append(vm)
            direct.append(dm)
            ratio.append(tm / vm if tm and vm else None)
        rows.append((f, objects, three, engine, direct, ratio))
    return rows


def peer_table(d):
    info = load(os.path.join(d, "info.json"))
    out = []
    out.append(f"Measured by `scripts/bench-peer.sh` on {info['date']} (git {info['git']}): {info['runs']} runs, "
               f"each three.js on every file, then `vedute-bench --model` on every file; {info['frames']} timed "
               f"frames a file and run, 1280×720, MSAA off. A cell is the median over the runs of each run's median "
               f"frame, with the runs' range in brackets; the ratio is three.js / Vedute engine, paired within a run.")
    out.append("")
    out.append(f"- machine: {info['machine']}; Vedute on {info['vedute_device']}, `LP_NUM_THREADS=2`; three.js "
               f"{info['three']} on {info['chromium']} (WebGL2 on SwiftShader)")
    out.append(f"- load: 1-minute load average {info['load_before']} before, {info['load_after']} after; cores' worth "
               f"of CPU used by other processes during the three.js frames: {info['others']}")
    out.append("")
    out.append("| file | three.js faces + edges | Vedute engine | Vedute direct (everything) | three.js / Vedute |")
    out.append("|---|---|---|---|---|")
    for f, objects, three, engine, direct, ratio in peer_rows(d, info):
        parts = f[:-4].split("_")  # city_<n>_<batch>
        n, batch = (int(parts[1]), parts[2]) if len(parts) == 3 and parts[1].isdigit() else (None, "")
        label = f"`{f}`"
        if n is not None:
            label += f": {n // 1000}k buildings, {PEER_LABELS.get(batch, batch)}"
        if objects is not None:
            label += f" ({objects:,} object{'' if objects == 1 else 's'})"
        out.append(f"| {label} | {spread(three)} | {spread(engine)} | {spread(direct)} "
                   f"| {spread(ratio, 1, '×')} |")
    return "\n".join(out) + "\n"


def write_between_markers(path, text, begin=PEER_BEGIN, end=PEER_END,
                          heading="## Peer: three.js on the same files (issue 14)"):
    """Replaces what is between the markers in path (appends a section with them when absent)."""
    doc = open(path).read() if os.path.exists(path) else ""
    b, e = doc.find(begin), doc.find(end)
    block = begin + "\n" + text + end
    if b >= 0 and e > b:
        doc = doc[:b] + block + doc[e + len(end):]
    else:
        doc = doc.rstrip("\n") + "\n\n" + heading + "\n\n" + block + "\n"
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(doc)
    os.replace(tmp, path)


def peer_main(args):
    if len(args) not in (1, 3) or (len(args) == 3 and args[1] != "--into"):
        print(__doc__.strip(), file=sys.stderr)
        return 1
    text = peer_table(args[0])
    if len(args) == 3:
        write_between_markers(args[2], text)
    else:
        print(text, end="")
    return 0


def main():
    if len(sys.argv) >= 2 and sys.argv[1] == "--peer":
        return peer_main(sys.argv[2:])
    if len(sys.argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 1
    d = sys.argv[1]
    for name, show in (("orbit", sweep), ("street", sweep), ("compare-orbit", compare), ("compare-street", compare)):
        report = load(os.path.join(d, name + ".json"))
        if report is None:
            continue
        print(f"## {name}")
        print()
        show(report)
    return 0


if __name__ == "__main__":
    sys.exit(main())
