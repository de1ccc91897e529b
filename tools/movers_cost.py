#!/usr/bin/env python3
"""Processing time per frame against the movers in view, from mmvo's own outputs.

Usage: movers_cost.py [--svg FIGURE] NAME=BENCH_JSON,EVAL_JSON ...

BENCH_JSON is `mmvo bench run --json` of a dataset (its per-frame `frame_ms`), EVAL_JSON
`mmvo eval --json` of a run on the same dataset (its per-frame `movers_in_view`, from the ground
truth's instance images). Frames are pooled over all pairs; the script fits
ms = intercept + slope * movers by least squares, prints the fit and the mean per count of
movers, and with --svg draws those means (one colour per NAME) and the fit line.
Standard library only.
"""

import argparse
import json
import sys

COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"]


def load_pair(spec):
    name, _, files = spec.partition("=")
    bench_path, _, eval_path = files.partition(",")
    if not name or not bench_path or not eval_path:
        sys.exit(f"movers_cost.py: '{spec}': expected NAME=BENCH_JSON,EVAL_JSON")
    try:
        with open(bench_path) as f:
            frame_ms = json.load(f)["frame_ms"]
        with open(eval_path) as f:
            movers = json.load(f)["movers_in_view"]
    except (OSError, KeyError, json.JSONDecodeError) as e:
        sys.exit(f"movers_cost.py: {spec}: {e!r} (frame_ms from mmvo bench run --json, "
                 "movers_in_view from mmvo eval --json)")
    pairs = [(m, ms) for m, ms in zip(movers, frame_ms) if m is not None]
    if not pairs:
        sys.exit(f"movers_cost.py: {spec}: no frame with both a time and a count of movers")
    return name, pairs


def fit(points):
    n = len(points)
    mx = sum(x for x, _ in points) / n
    my = sum(y for _, y in points) / n
    sxx = sum((x - mx) ** 2 for x, _ in points)
    sxy = sum((x - mx) * (y - my) for x, y in points)
    slope = sxy / sxx if sxx > 0 else 0.0
    return my - slope * mx, slope


def means_by_count(points):
    groups = {}
    for x, y in points:
        groups.setdefault(x, []).append(y)
    return {x: (sum(ys) / len(ys), len(ys)) for x, ys in sorted(groups.items())}


def svg(series, intercept, slope, path):
    width, height, margin = 640, 400, 56
    xs = [x for _, means in series for x in means]
    ys = [m for _, means in series for m, _ in means.values()]
    x_max = max(xs + [1])
    y_max = max(ys + [intercept + slope * x_max]) * 1.1

    def px(x, y):
        return (margin + x / x_max * (width - 2 * margin),
                height - margin - y / y_max * (height - 2 * margin))

    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           'font-family="sans-serif" font-size="12">',
           f'<rect width="{width}" height="{height}" fill="white"/>']
    x0, y0 = px(0, 0)
    x1, y1 = px(x_max, y_max)
    out.append(f'<rect x="{x0}" y="{y1}" width="{x1 - x0}" height="{y0 - y1}" fill="none" '
               'stroke="black"/>')
    for k in range(6):
        y = y_max * k / 5
        _, yp = px(0, y)
        out.append(f'<text x="{x0 - 6}" y="{yp + 4}" text-anchor="end">{y:.0f}</text>')
    step = max(1, round(x_max / 10))
    for x in range(0, int(x_max) + 1, step):
        xp, _ = px(x, 0)
        out.append(f'<text x="{xp}" y="{y0 + 16}" text-anchor="middle">{x}</text>')
    out.append(f'<text x="{(x0 + x1) / 2}" y="{height - 12}" text-anchor="middle">'
               'movers in view (ground truth)</text>')
    out.append(f'<text x="14" y="{(y0 + y1) / 2}" text-anchor="middle" '
               f'transform="rotate(-90 14 {(y0 + y1) / 2})">ms per frame (mean)</text>')
    fx0, fy0 = px(0, intercept)
    fx1, fy1 = px(x_max, intercept + slope * x_max)
    out.append(f'<line x1="{fx0}" y1="{fy0}" x2="{fx1}" y2="{fy1}" stroke="gray" '
               'stroke-dasharray="6 4"/>')
    out.append(f'<text x="{x0 + 8}" y="{y1 + 16}">fit: {intercept:.1f} ms + {slope:.2f} ms per '
               'mover</text>')
    for i, (name, means) in enumerate(series):
        colour = COLOURS[i % len(COLOURS)]
        for x, (m, count) in means.items():
            xp, yp = px(x, m)
            radius = 2 + min(4, count ** 0.5 / 6)
            out.append(f'<circle cx="{xp}" cy="{yp}" r="{radius:.1f}" fill="{colour}"/>')
        out.append(f'<text x="{x0 + 8}" y="{y1 + 34 + 16 * i}" fill="{colour}">{name}</text>')
    out.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("pairs", nargs="+", metavar="NAME=BENCH_JSON,EVAL_JSON")
    parser.add_argument("--svg", help="write the figure to this SVG file")
    args = parser.parse_args()
    series = [load_pair(spec) for spec in args.pairs]
    pooled = [p for _, pairs in series for p in pairs]
    intercept, slope = fit(pooled)
    print(f"{len(pooled)} frames: ms per frame = {intercept:.2f} + {slope:.3f} * movers in view")
    print(f"{'set':16s} {'movers':>6s} {'frames':>7s} {'mean ms':>8s} {'fit ms':>7s}")
    by_set = []
    for name, pairs in series:
        means = means_by_count(pairs)
        by_set.append((name, means))
        for x, (m, count) in means.items():
            print(f"{name:16s} {x:6d} {count:7d} {m:8.2f} {intercept + slope * x:7.2f}")
    if args.svg:
        svg(by_set, intercept, slope, args.svg)
        print(f"wrote {args.svg}")


if __name__ == "__main__":
    main()
