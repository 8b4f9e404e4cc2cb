"""Equal-error speed-up of the post-process motion blur over accumulation.

Reads the CSV that ReportMotionBlur writes and, per scene, finds the setting
of vtkRadiusMotionBlurPass that is fastest relative to vtkSimpleMotionBlurPass
at the same RMSE. vtkSimpleMotionBlurPass's cost at a given RMSE is
interpolated log-log along its curve (1 subframe being VTK's sharp frame,
then 1 to 32 subframes); settings whose RMSE lies outside that curve are
left out. Then, per scene and number of renders K, the RMSE of our blurred
subframes (SetSubFrames(K), each method) beside vtkSimpleMotionBlurPass's
with the same K renders.

  /usr/bin/python3 Testing/Benchmarks/MotionBlurSpeedup.py out/motion_blur/report_motion_blur.csv
"""
import csv
import math
import sys


def accumulation_cost(curve, error):
    """Milliseconds vtkSimpleMotionBlurPass needs for `error` (None: outside)."""
    for (ms0, e0), (ms1, e1) in zip(curve, curve[1:]):
        if e1 <= error <= e0 and e0 > e1:
            t = (math.log(e0) - math.log(error)) / (math.log(e0) - math.log(e1))
            return math.exp(math.log(ms0) + t * (math.log(ms1) - math.log(ms0)))
    return None


def main(path):
    rows = list(csv.DictReader(open(path)))
    scenes = list(dict.fromkeys(row["scene"] for row in rows))
    print("scene | best speed-up at equal RMSE | method | setting | RMSE | ms | accumulation ms")
    for scene in scenes:
        mine = [row for row in rows if row["scene"] == scene]
        sharp = next(row for row in mine if row["method"] == "sharp frame (forward)")
        curve = [(float(sharp["median_ms"]), float(sharp["rmse"]))] + sorted(
            (float(row["median_ms"]), float(row["rmse"]))
            for row in mine if row["method"] == "vtkSimpleMotionBlurPass")
        best = None
        for row in mine:
            if row["method"].startswith(("vtkSimpleMotionBlurPass", "sharp frame", "static frame")):
                continue
            cost = accumulation_cost(curve, float(row["rmse"]))
            if cost is not None:
                speedup = cost / float(row["median_ms"])
                if best is None or speedup > best[0]:
                    best = (speedup, row, cost)
        if best is None:
            print("%s | none in range" % scene)
        else:
            speedup, row, cost = best
            print("%s | %.2f | %s | %s | %.4f | %.0f | %.0f" % (scene, speedup, row["method"],
                  row["setting"], float(row["rmse"]), float(row["median_ms"]), cost))
    subframe_table(rows, scenes)


def renders(row):
    """The number of renders in a row's setting ("K subframes..."), or None."""
    words = row["setting"].split()
    return int(words[0]) if len(words) > 1 and words[1].startswith("subframes") else None


def subframe_table(rows, scenes):
    """RMSE of our blurred subframes against vtkSimpleMotionBlurPass with as many renders."""
    methods = list(dict.fromkeys(row["method"] for row in rows
                                 if row["method"].endswith(" subframes")))
    if not methods:
        return
    print()
    print("scene | renders | vtkSimpleMotionBlurPass RMSE (ms) | " +
          " | ".join("%s RMSE (ms)" % m for m in methods) + " | all lower?")
    for scene in scenes:
        mine = [row for row in rows if row["scene"] == scene]
        simple = {renders(row): row for row in mine if row["method"] == "vtkSimpleMotionBlurPass"}
        for k in sorted(x for x in simple if x is not None):
            ours = [next((row for row in mine if row["method"] == m and renders(row) == k), None)
                    for m in methods]
            if all(row is None for row in ours):
                continue
            cells = ["%.4f (%.0f)" % (float(row["rmse"]), float(row["median_ms"])) if row else "-"
                     for row in ours]
            lower = all(row is not None and float(row["rmse"]) < float(simple[k]["rmse"])
                        for row in ours)
            print("%s | %d | %.4f (%.0f) | %s | %s" % (scene, k, float(simple[k]["rmse"]),
                  float(simple[k]["median_ms"]), " | ".join(cells), "yes" if lower else "no"))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/motion_blur/report_motion_blur.csv")
