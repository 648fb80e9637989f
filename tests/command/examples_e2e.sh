#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The shipped models on the shipped examples, through CONFIG (default: the
# default pipeline): the panel count is right on at least 6 of the 8 (the
# model card: 98 % on seen types, 46 % on unseen ones; two of the examples are
# unseen types); batched, the patterns are the same; a scan turned to Z-up, in
# metres and moved on every axis gives the same pattern, placed as the scan
# was, once pcl.align is told its axes. Where CONFIG has the fit check
# (post.refit), also: all 8 patterns sew, and the turned scan's drapes as
# close as the plain one's.
#
#   bash tests/command/examples_e2e.sh NEURALTAILOR WORK_DIR SOURCE_DIR [CONFIG]
set -euo pipefail
nt=$1 work=$2 src=$3 config=${4:-$3/configs/neuraltailor.yaml}
checked=$(grep -q -- '- stage: post.refit' "$config" && echo 1 || echo 0)
rm -rf "$work" && mkdir -p "$work"
"$nt" run "$config" --input "$src/examples" --output "$work/out" --quiet
python3 - "$src/examples" "$work/out" "$checked" <<'PY'
import json, os, sys
examples, out, checked = sys.argv[1], sys.argv[2], sys.argv[3] == "1"
right, rows = 0, []
for t in sorted(os.listdir(examples)):
    truth = json.load(open(os.path.join(examples, t, "specification.json")))
    folder = os.path.join(out, t, t + "_scan")
    for f in ("specification.json", "pattern.svg", "pattern.dxf", "panels.obj", "summary.json", "attention.ply"):
        assert os.path.getsize(os.path.join(folder, f)) > 0, (t, f)
    pred = json.load(open(os.path.join(folder, "specification.json")))
    n_true, n_pred = len(truth["pattern"]["panels"]), len(pred["pattern"]["panels"])
    right += n_true == n_pred
    rows.append(f"{t}: {n_pred} panels predicted, {n_true} true")
print("\n".join(rows))
share = right / len(rows)
print(f"panel count right on {right} of {len(rows)} examples ({100 * share:.0f} %)")
assert right >= 6, "fewer than 6 of the 8 examples have the right panel count"
# Where the fit check ran, it sewed and draped every written pattern: all 8 sew
# (through the fallback models where the first could not), within 3 cm of the
# scan. The hooded tee (a type training never saw) sews only as a noisy
# reading of the parts-and-outfits model reads it, with a jacket's split
# front (9 panels for 8): its right panel set keeps a seam open.
sewn = []
for t in sorted(os.listdir(examples)) if checked else []:
    s = json.load(open(os.path.join(out, t, t + "_scan", "summary.json")))
    assert s["metadata"]["refit.placed"] == "as given (the input lies on the body)", (t, s["metadata"])
    if s["metrics"]["refit.sewn"] == 1 and s["metrics"]["refit.chamfer_cm"] < 3:
        sewn.append(t)
if checked:
    print(f"{len(sewn)} of {len(rows)} patterns sew and drape within 3 cm of the scan")
assert not checked or len(sewn) == len(rows), sorted(set(os.listdir(examples)) - set(sewn))
PY
# Batched through the stages (--batch 4), the patterns are the same.
"$nt" run "$config" --input "$src/examples" --output "$work/batched" --batch 4 --quiet
python3 - "$src/examples" "$work/out" "$work/batched" <<'PY'
import json, os, sys
examples, one, batched = sys.argv[1:]
worst = 0
for t in sorted(os.listdir(examples)):
    a, b = (json.load(open(os.path.join(d, t, t + "_scan", "specification.json")))["pattern"]["panels"] for d in (one, batched))
    assert sorted(a) == sorted(b), t
    worst = max([worst] + [abs(p - q) for n in a for u, v in zip(a[n]["vertices"], b[n]["vertices"]) for p, q in zip(u, v)])
print(f"largest vertex difference, batch 1 against batch 4: {worst:.6f} cm")
assert worst < 1e-3
PY
# The same scan in a scanner's frame: Z up, metres, and off the origin on every
# axis by (2, 3, 0.5) m. pcl.align centres it, so the network sees the same
# cloud; the pattern comes back in the scanner's frame (cm), and the fit check
# drapes it where the scan's surface fits the body, as close as the plain one.
mkdir -p "$work/turned/tee"
python3 - "$src/examples/tee/tee_scan.obj" "$work/turned/tee/tee_scan.obj" <<'PY'
import sys
src, dst = sys.argv[1:]
with open(src) as f, open(dst, "w") as g:
    for line in f:
        if line.startswith("v "):
            x, y, z = map(float, line.split()[1:4])
            # a quarter turn about x takes +y (up) to +z and +z (front) to -y
            g.write(f"v {x / 100 + 2:.7f} {-z / 100 + 3:.7f} {y / 100 + 0.5:.7f}\n")
        else:
            g.write(line)
PY
mkdir -p "$work/plain/tee" && cp "$src/examples/tee/tee_scan.obj" "$work/plain/tee/"
for v in plain turned; do
  "$nt" run "$config" --input "$work/$v" --output "$work/$v.out" --quiet \
    $([ $v = turned ] && echo "--set pcl.align.up=+z --set pcl.align.front=-y")
done
grep -q "metres" "$work/turned.out/tee/tee_scan/summary.json" || { echo "the unit guess was not reported"; exit 1; }
python3 - "$work/plain.out/tee/tee_scan" "$work/turned.out/tee/tee_scan" "$checked" <<'PY'
import json, math, sys
checked = sys.argv[3] == "1"
a, b = (json.load(open(d + "/specification.json"))["pattern"]["panels"] for d in sys.argv[1:3])
assert sorted(a) == sorted(b), (sorted(a), sorted(b))
worst = max(abs(p - q) for name in a for u, v in zip(a[name]["vertices"], b[name]["vertices"]) for p, q in zip(u, v))
print(f"largest vertex difference between the plain and the turned scan: {worst:.4f} cm")
assert worst < 0.5, "pcl.align did not bring the turned scan back"
# Placements in each input's frame (cm): the turned pattern is the plain one
# turned and moved as the scan was.
def rot(deg):
    x, y, z = (math.radians(d) for d in deg)
    rx = [[1, 0, 0], [0, math.cos(x), -math.sin(x)], [0, math.sin(x), math.cos(x)]]
    ry = [[math.cos(y), 0, math.sin(y)], [0, 1, 0], [-math.sin(y), 0, math.cos(y)]]
    rz = [[math.cos(z), -math.sin(z), 0], [math.sin(z), math.cos(z), 0], [0, 0, 1]]
    mul = lambda p, q: [[sum(p[i][k] * q[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    return mul(rz, mul(ry, rx))
def world(panel, v):
    r = rot(panel["rotation"])
    return [sum(r[i][k] * [v[0], v[1], 0][k] for k in range(3)) + panel["translation"][i] for i in range(3)]
gap = 0
for name in a:
    for u, v in zip(a[name]["vertices"], b[name]["vertices"]):
        p, q = world(a[name], u), world(b[name], v)
        expected = [p[0] + 200, -p[2] + 300, p[1] + 50]
        gap = max(gap, max(abs(s - t) for s, t in zip(q, expected)))
print(f"largest 3D vertex difference of the placed panels: {gap:.4f} cm")
assert gap < 0.5, "the pattern did not come back in the scanner's frame"
# panels.obj is in each input's own units too: the turned one in metres, Z up.
def first_vertex(d):
    for line in open(d + "/panels.obj"):
        if line.startswith("v "):
            return list(map(float, line.split()[1:4]))
pa, pb = first_vertex(sys.argv[1]), first_vertex(sys.argv[2])
expected = [pa[0] / 100 + 2, -pa[2] / 100 + 3, pa[1] / 100 + 0.5]
assert max(abs(p - q) for p, q in zip(pb, expected)) < 0.01, (pb, expected)
if not checked:
    sys.exit(0)
sa, sb = (json.load(open(d + "/summary.json")) for d in sys.argv[1:3])
assert sb["metadata"]["refit.placed"].startswith("on the body: "), sb["metadata"]
assert sa["metrics"]["refit.sewn"] == sb["metrics"]["refit.sewn"] == 1, (sa["metadata"], sb["metadata"])
ca, cb = sa["metrics"]["refit.chamfer_cm"], sb["metrics"]["refit.chamfer_cm"]
print(f"fit check: the plain tee drapes {ca:.2f} cm from its scan, the turned one {cb:.2f} cm")
assert abs(ca - cb) < 0.5, (ca, cb)
PY
echo "examples end to end: ok"
