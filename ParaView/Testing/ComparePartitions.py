"""Partition invariance: each picture RenderPartitioned.py made at 2 and 4
ranks against the same picture at 1 rank.

    /usr/bin/python3 ParaView/Testing/ComparePartitions.py OUT_DIR [--check CONFIG ...] [--markdown FILE]
    /usr/bin/python3 ParaView/Testing/ComparePartitions.py OUT_DIR --against BASELINE_DIR [--check CONFIG ...]

Prints, per scene, configuration and rank count: the largest difference (of
255), the share of pixels more than 1/255 and more than 3/255 off. The goal
(issue 15): within 3/255 at all but 0.05 % of pixels, and at most 0.1 % of
pixels above 1/255. With --check, exits 1 if a listed configuration misses
it (the others are reported only). Runs with Debian's VTK (no ParaView).

With --against BASELINE_DIR: each BASELINE_DIR/<scene>-<config>.png against
the fresh OUT_DIR/<scene>-<config>-np1.png instead (the regression test of
the 1-rank pictures; ParaView/Testing/Baseline). The tolerance there: within
3/255 at all but 0.05 % of pixels.
"""
import argparse
import glob
import os
import re
import sys

import numpy as np
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pvtesting  # noqa: E402

GOAL_ABOVE3 = 0.05  # % of pixels
GOAL_ABOVE1 = 0.1


load = pvtesting.load_png


def compare(a, b):
    if a.shape != b.shape:
        return 255, 100.0, 100.0
    d = np.abs(a - b).max(axis=2)
    n = d.size
    return int(d.max()), 100.0 * (d > 1).sum() / n, 100.0 * (d > 3).sum() / n


def against_baselines(out_dir, baseline_dir, check):
    """Fresh 1-rank pictures against the committed baselines."""
    rows = []
    for baseline in sorted(glob.glob(os.path.join(baseline_dir, "*.png"))):
        name = os.path.basename(baseline)[:-len(".png")]
        match = re.match(r"(.+?)-(.+)$", name)
        if not match:
            continue
        fresh = os.path.join(out_dir, name + "-np1.png")
        if os.path.exists(fresh):
            worst, above1, above3 = compare(load(baseline), load(fresh))
        else:
            worst, above1, above3 = None, 100.0, 100.0
        rows.append((match.group(1), match.group(2), worst, above1, above3,
                     worst is not None and above3 <= GOAL_ABOVE3))
    if not rows:
        print("ComparePartitions: no baselines in " + baseline_dir)
        return 1
    lines = ["| scene | configuration | max diff /255 | pixels > 1/255 | pixels > 3/255 | baseline |",
             "| --- | --- | --- | --- | --- | --- |"]
    for scene, config, worst, above1, above3, met in rows:
        lines.append("| %s | %s | %s | %.3f %% | %.3f %% | %s |" %
                     (scene, config, "no picture" if worst is None else worst, above1, above3,
                      "met" if met else "missed"))
    print("\n".join(lines))
    status = 0
    for scene, config, worst, above1, above3, met in rows:
        if config in check and not met:
            print("MISSED: %s %s against %s: %s" % (
                scene, config, os.path.join(baseline_dir, "%s-%s.png" % (scene, config)),
                "no picture %s-%s-np1.png in %s" % (scene, config, out_dir) if worst is None
                else "%.3f %% of pixels > 3/255 (max %d/255)" % (above3, worst)))
            status = 1
    absent = [c for c in check if c not in {r[1] for r in rows}]
    if absent:
        print("MISSED: no baselines of " + ", ".join(absent))
        status = 1
    return status


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("out_dir")
    parser.add_argument("--check", nargs="*", default=[])
    parser.add_argument("--markdown")
    parser.add_argument("--against", metavar="BASELINE_DIR",
                        help="compare OUT_DIR's 1-rank pictures with BASELINE_DIR/<scene>-<config>.png")
    args = parser.parse_args()
    if args.against:
        return against_baselines(args.out_dir, args.against, args.check)
    rows = []
    for one in sorted(glob.glob(os.path.join(args.out_dir, "*-np1.png"))):
        match = re.match(r"(.+?)-(.+)-np1\.png$", os.path.basename(one))
        scene, config = match.group(1), match.group(2)
        reference = load(one)
        for ranks in (2, 4):
            other = one.replace("-np1.png", "-np%d.png" % ranks)
            if not os.path.exists(other):
                # No picture at that rank count: a checked configuration
                # misses its goal (a rank run that died left none).
                rows.append((scene, config, ranks, None, 100.0, 100.0, False))
                continue
            worst, above1, above3 = compare(reference, load(other))
            met = above3 <= GOAL_ABOVE3 and above1 <= GOAL_ABOVE1
            rows.append((scene, config, ranks, worst, above1, above3, met))
    if not rows:
        print("ComparePartitions: no pictures in " + args.out_dir)
        return 1
    header = "| scene | configuration | ranks | max diff /255 | pixels > 1/255 | pixels > 3/255 | goal |"
    lines = [header, "| --- | --- | --- | --- | --- | --- | --- |"]
    for scene, config, ranks, worst, above1, above3, met in rows:
        lines.append("| %s | %s | %d | %s | %.3f %% | %.3f %% | %s |" %
                     (scene, config, ranks, "no picture" if worst is None else worst, above1,
                      above3, "met" if met else "missed"))
    print("\n".join(lines))
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write("\n".join(lines) + "\n")
    missed = [r for r in rows if r[1] in args.check and not r[6]]
    checked = [r for r in rows if r[1] in args.check]
    for scene, config, ranks, worst, above1, above3, met in missed:
        if worst is None:
            print("MISSED: %s %s at %d ranks: no picture %s-%s-np%d.png in %s" %
                  (scene, config, ranks, scene, config, ranks, args.out_dir))
        else:
            print("MISSED: %s %s at %d ranks: %.3f %% > 3/255, %.3f %% > 1/255" %
                  (scene, config, ranks, above3, above1))
    absent = [c for c in args.check if c not in {r[1] for r in checked}]
    if absent:
        print("MISSED: no pictures of " + ", ".join(absent))
        return 1
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
