#!/usr/bin/env python3
"""Prints the BENCHMARKS.md tables from the JSON reports of scripts/bench-all.sh.

usage: bench_tables.py DIR   (reads DIR/orbit.json, street.json, compare-orbit.json, compare-street.json;
                              any that is missing is skipped)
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
    print()


def sweep(report):
    header(report)
    print("| buildings | frame median / p95 | GPU | CPU record | cull (early + late) | Hi-Z | tone | edges "
          "| objects drawn | triangles drawn | edges drawn (full / middle) | floor ratio | GPU memory | host peak "
          "| generate + mesh | upload |")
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
              f"| {fmt(med(s['edges_drawn']), 0)} ({full:,} / {middle:,}) | {fmt(med(s['floor_ratio']), 2)} "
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


def main():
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
