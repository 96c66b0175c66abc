#!/usr/bin/env python3
"""Scaling benchmark against the scipy peer, and a same-results check between two CLI builds.

`time`: generates closed motions of N key poses (3 steps, M = 50, T = 1e-14, 8 box-corner
features), times the release CLI (`stats.time_ms`, best of 3) and the scipy peer (RotationSpline
for the rotations, CubicSpline for the translations, sampled at the same number of poses; best
of 3) in one run, and writes docs/benchmarks/scaling.md with the table and a log-log SVG plot.

`same`: solves the benchmark scenes (these motions, the glide scaling loop, every example) with
two CLI builds and reports the largest difference of any pose, point or parameter of any level;
it fails above 1e-9.

Run through `npm run bench:peer` (scripts/bench-peer.sh), which sets up the virtual environment.
"""

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time

MOTION_SIZES = [5, 10, 30, 100, 300, 1000, 3000, 10000]
STEPS = 3
REPEATS = 3
# Rounds of REPEATS runs, this solver's and the peer's alternating, so that a slow spell of a
# shared machine does not fall on one side only; each side's best run counts.
ROUNDS = 5


def motion_scene(n):
    """Key pose i of n at a = 2 pi i / n: a half-turn quaternion about z, a wavy circle."""
    poses = []
    for i in range(n):
        a = 2.0 * math.pi * i / n
        poses.append({
            "q": [math.cos(a / 2), 0.0, 0.0, math.sin(a / 2)],
            "t": [3 * math.cos(a), 3 * math.sin(a), 0.3 * math.sin(3 * a)],
        })
    features = [[x, y, z] for x in (-0.5, 0.5) for y in (-0.3, 0.3) for z in (-0.2, 0.2)]
    return {
        "format": "glide-scene/1",
        "mode": "motion",
        "closed": True,
        "steps": STEPS,
        "max_iterations": 50,
        "tolerance": 1e-14,
        "fixed": {"preset": "plane"},
        "poses": poses,
        "features": features,
    }


def glide_loop_scene(cli, n):
    """The glide scaling loop of benches/glide.rs: n key contacts round the torus, 3 steps."""
    scene = json.loads(run([cli, "example", "cutter-torus-closed"]))
    contacts = []
    for i in range(n):
        t = 2.0 * math.pi * i / n
        contacts.append({
            "fixed_uv": [t, 0.9 + 0.3 * math.sin(3 * t)],
            "moving_uv": [t, -math.pi / 3],
            "angle": 0.5 * math.sin(2 * t),
        })
    scene["contacts"] = contacts
    scene["steps"] = 3
    return scene


def run(cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


def solve(cli, scene_path, out_path):
    run([cli, "solve", scene_path, "-o", out_path])
    with open(out_path) as f:
        return json.load(f)


def time_cli(cli, scene, tmp):
    path = os.path.join(tmp, "scene.json")
    with open(path, "w") as f:
        json.dump(scene, f)
    out = os.path.join(tmp, "result.json")
    best = math.inf
    poses = 0
    for _ in range(REPEATS):
        r = solve(cli, path, out)
        best = min(best, r["stats"]["time_ms"])
        poses = len(r["levels"][-1]["poses"])
    return best, poses


def peak_rss_mb(cli, scene, tmp):
    """The CLI's peak resident memory (solve, result JSON and all) by /usr/bin/time -v, in MB."""
    if not os.path.exists("/usr/bin/time"):
        return None
    path = os.path.join(tmp, "scene.json")
    with open(path, "w") as f:
        json.dump(scene, f)
    out = subprocess.run(["/usr/bin/time", "-v", cli, "solve", path, "-o", os.path.join(tmp, "r.json")],
                         check=True, capture_output=True, text=True).stderr
    for line in out.splitlines():
        if "Maximum resident set size" in line:
            return int(line.split(":")[1]) / 1024
    return None


def time_peer(scene, samples):
    """scipy's answer to the same request: a smooth closed motion through the key poses."""
    import numpy as np
    from scipy.interpolate import CubicSpline
    from scipy.spatial.transform import Rotation, RotationSpline

    q = np.array([p["q"] for p in scene["poses"]])
    t = np.array([p["t"] for p in scene["poses"]])
    n = len(q)
    best = math.inf
    for _ in range(REPEATS):
        start = time.perf_counter()
        # Closed: repeat the first key pose at the end; scipy wants the quaternion scalar last.
        keys = np.arange(n + 1, dtype=float)
        quat = np.vstack([q, q[:1]])[:, [1, 2, 3, 0]]
        rot = RotationSpline(keys, Rotation.from_quat(quat))
        trans = CubicSpline(keys, np.vstack([t, t[:1]]), bc_type="periodic")
        at = np.arange(samples) * (n / samples)
        out_q = rot(at).as_quat()
        out_t = trans(at)
        best = min(best, (time.perf_counter() - start) * 1e3)
    assert out_q.shape == (samples, 4) and out_t.shape == (samples, 3)
    return best


def svg_plot(rows):
    """A log-log plot of time against key poses, both solvers."""
    w, h, left, right, top, bottom = 640, 420, 70, 20, 20, 50
    xs = [r[0] for r in rows]
    ys = [v for r in rows for v in (r[2], r[3])]
    x0, x1 = math.log10(min(xs)), math.log10(max(xs))
    y0, y1 = math.floor(math.log10(min(ys))), math.ceil(math.log10(max(ys)))

    def px(x):
        return left + (math.log10(x) - x0) / (x1 - x0) * (w - left - right)

    def py(y):
        return h - bottom - (math.log10(y) - y0) / (y1 - y0) * (h - top - bottom)

    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" '
           f'viewBox="0 0 {w} {h}" font-family="sans-serif" font-size="12">',
           f'<rect width="{w}" height="{h}" fill="white"/>']
    for e in range(int(y0), int(y1) + 1):
        y = py(10.0 ** e)
        out.append(f'<line x1="{left}" y1="{y:.1f}" x2="{w - right}" y2="{y:.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{left - 6}" y="{y + 4:.1f}" text-anchor="end">{10.0 ** e:g}</text>')
    for x in xs:
        out.append(f'<line x1="{px(x):.1f}" y1="{top}" x2="{px(x):.1f}" y2="{h - bottom}" stroke="#eee"/>')
        out.append(f'<text x="{px(x):.1f}" y="{h - bottom + 16}" text-anchor="middle">{x}</text>')
    out.append(f'<text x="{(left + w - right) / 2}" y="{h - 10}" text-anchor="middle">key poses</text>')
    out.append(f'<text x="16" y="{(top + h - bottom) / 2}" text-anchor="middle" '
               f'transform="rotate(-90 16 {(top + h - bottom) / 2})">time (ms)</text>')
    for col, colour, label in [(2, "#c33", "glide (this solver)"), (3, "#36c", "scipy peer")]:
        pts = " ".join(f"{px(r[0]):.1f},{py(r[col]):.1f}" for r in rows)
        out.append(f'<polyline points="{pts}" fill="none" stroke="{colour}" stroke-width="2"/>')
        for r in rows:
            out.append(f'<circle cx="{px(r[0]):.1f}" cy="{py(r[col]):.1f}" r="3" fill="{colour}"/>')
        ly = top + 14 + 18 * (col - 2)
        out.append(f'<line x1="{left + 12}" y1="{ly - 4}" x2="{left + 36}" y2="{ly - 4}" '
                   f'stroke="{colour}" stroke-width="2"/>')
        out.append(f'<text x="{left + 42}" y="{ly}">{label}</text>')
    out.append("</svg>")
    return "\n".join(out) + "\n"


def cmd_time(args):
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in args.sizes:
            scene = motion_scene(n)
            ours, peer = math.inf, math.inf
            for _ in range(ROUNDS):
                run_ours, samples = time_cli(args.cli, scene, tmp)
                ours = min(ours, run_ours)
                peer = min(peer, time_peer(scene, samples))
            rows.append((n, samples, ours, peer))
            print(f"N = {n:6d} -> {samples:6d} poses: glide {ours:9.3f} ms, scipy {peer:9.3f} ms, "
                  f"ratio {ours / peer:.2f}", flush=True)
        largest = max(args.sizes)
        rss = peak_rss_mb(args.cli, motion_scene(largest), tmp)
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    svg = os.path.join(os.path.dirname(args.out), "scaling.svg")
    with open(svg, "w") as f:
        f.write(svg_plot(rows))
    import numpy
    import scipy
    lines = [
        "# Scaling against the scipy peer",
        "",
        "Written by `npm run bench:peer` (scripts/bench-peer.sh, scripts/bench-peer.py); do not edit",
        "by hand. Closed motion, key pose i of N at a = 2 pi i / N with q = (cos(a/2), 0, 0, sin(a/2)),",
        "t = (3 cos a, 3 sin a, 0.3 sin 3a), 8 box-corner features (+-0.5, +-0.3, +-0.2), 3 steps,",
        "M = 50, T = 1e-14. This solver: the release CLI's `stats.time_ms` (solver time, parsing and",
        "printing excluded). The peer: scipy `RotationSpline` for the rotations plus a periodic",
        "`CubicSpline` for the translations, built and sampled at the same number of poses (numpy",
        f"{numpy.__version__}, scipy {scipy.__version__}, OpenBLAS defaults). Each side's best of {ROUNDS * REPEATS} runs, in {ROUNDS} rounds of",
        f"{REPEATS} that alternate between the two, on a shared machine: compare the ratios, not the absolute figures.",
        "",
        f"Measured {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}.",
        "",
        "| key poses | poses out | glide | scipy peer | glide / scipy |",
        "|---|---|---|---|---|",
    ]
    for n, samples, ours, peer in rows:
        lines.append(f"| {n} | {samples} | {ours:.3g} ms | {peer:.3g} ms | {ours / peer:.2f} |")
    # A pose in memory is a unit quaternion and a translation: 7 doubles.
    poses_mb = sum(largest * 2 ** s for s in range(STEPS + 1)) * 56 / 2 ** 20
    lines += ["", "![time against key poses, log-log](scaling.svg)", ""]
    if rss is not None:
        lines += [f"Peak resident memory of `glide solve` at N = {largest}: {rss:.0f} MiB (/usr/bin/time -v;",
                  f"parsing, solve and writing the result included). The result's poses, all levels, take",
                  f"{poses_mb:.1f} MiB in memory ({rss / poses_mb:.1f}x).", ""]
    with open(args.out, "w") as f:
        f.write("\n".join(lines))
    print(f"wrote {args.out} and {svg}")


def max_difference(a, b, path="result"):
    """The largest absolute difference between two results' numbers; structure must match."""
    if isinstance(a, dict):
        if set(a) != set(b):
            raise ValueError(f"{path}: fields differ: {sorted(a)} vs {sorted(b)}")
        return max([max_difference(a[k], b[k], f"{path}.{k}") for k in a
                    if k not in ("time_ms",)] + [0.0])
    if isinstance(a, list):
        if len(a) != len(b):
            raise ValueError(f"{path}: lengths differ: {len(a)} vs {len(b)}")
        return max([max_difference(x, y, f"{path}[{i}]") for i, (x, y) in enumerate(zip(a, b))]
                   + [0.0])
    if isinstance(a, bool) or isinstance(a, str) or a is None:
        if a != b:
            raise ValueError(f"{path}: {a!r} vs {b!r}")
        return 0.0
    return abs(a - b)


def cmd_same(args):
    worst = 0.0
    with tempfile.TemporaryDirectory() as tmp:
        scenes = [(f"motion {n}", motion_scene(n)) for n in args.sizes]
        scenes += [(f"glide loop {n}", glide_loop_scene(args.cli, n)) for n in (10, 100, 1000)]
        names = run([args.cli, "example"]).split()
        scenes += [(name, json.loads(run([args.cli, "example", name]))) for name in names]
        for label, scene in scenes:
            path = os.path.join(tmp, "scene.json")
            with open(path, "w") as f:
                json.dump(scene, f)
            a = solve(args.baseline, path, os.path.join(tmp, "a.json"))
            b = solve(args.cli, path, os.path.join(tmp, "b.json"))
            d = max_difference(a, b)
            worst = max(worst, d)
            print(f"{label:24s} levels {len(a['levels'])}, max difference {d:.2e}", flush=True)
    print(f"largest difference {worst:.2e} (limit 1e-9)")
    if worst > 1e-9:
        sys.exit(1)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="command", required=True)
    t = sub.add_parser("time", help="time the CLI and the scipy peer, write the notes")
    t.add_argument("--cli", required=True)
    t.add_argument("--out", default="docs/benchmarks/scaling.md")
    t.add_argument("--sizes", type=int, nargs="+", default=MOTION_SIZES)
    s = sub.add_parser("same", help="compare two CLI builds' results on the benchmark scenes")
    s.add_argument("--cli", required=True)
    s.add_argument("--baseline", required=True)
    s.add_argument("--sizes", type=int, nargs="+", default=MOTION_SIZES)
    args = p.parse_args()
    {"time": cmd_time, "same": cmd_same}[args.command](args)


if __name__ == "__main__":
    main()
