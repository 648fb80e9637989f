#!/usr/bin/env bash
# The shipped model on the shipped examples, through the default pipeline:
# the panel count is right on at least 80 % of them; a scan turned to Z-up, in
# metres and moved gives the same pattern once pcl.align is told its axes.
set -euo pipefail
nt=$1 work=$2 src=$3
rm -rf "$work" && mkdir -p "$work"
"$nt" run "$src/configs/neuraltailor.yaml" --input "$src/examples" --output "$work/out" --quiet
python3 - "$src/examples" "$work/out" <<'PY'
import json, os, sys
examples, out = sys.argv[1:]
right, rows = 0, []
for t in sorted(os.listdir(examples)):
    truth = json.load(open(os.path.join(examples, t, "specification.json")))
    folder = os.path.join(out, t, t + "_scan")
    for f in ("specification.json", "pattern.svg", "panels.obj", "summary.json", "attention.ply"):
        assert os.path.getsize(os.path.join(folder, f)) > 0, (t, f)
    pred = json.load(open(os.path.join(folder, "specification.json")))
    n_true, n_pred = len(truth["pattern"]["panels"]), len(pred["pattern"]["panels"])
    right += n_true == n_pred
    rows.append(f"{t}: {n_pred} panels predicted, {n_true} true")
print("\n".join(rows))
share = right / len(rows)
print(f"panel count right on {right} of {len(rows)} examples ({100 * share:.0f} %)")
assert share >= 0.8, "fewer than 80 % of the examples have the right panel count"
PY
# Batched through the stages (--batch 4), the patterns are the same.
"$nt" run "$src/configs/neuraltailor.yaml" --input "$src/examples" --output "$work/batched" --batch 4 --quiet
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
# The same scan in a scanner's frame: Z up, metres, 1.5 m off the origin
# sideways and 0.4 m in depth (not in height: pcl.align keeps the height, as
# the network reads it).
mkdir -p "$work/turned/tee"
python3 - "$src/examples/tee/tee_scan.obj" "$work/turned/tee/tee_scan.obj" <<'PY'
import sys
src, dst = sys.argv[1:]
with open(src) as f, open(dst, "w") as g:
    for line in f:
        if line.startswith("v "):
            x, y, z = map(float, line.split()[1:4])
            # a quarter turn about x takes +y (up) to +z and +z (front) to -y
            g.write(f"v {x / 100 + 1.5:.7f} {-z / 100 - 0.4:.7f} {y / 100:.7f}\n")
        else:
            g.write(line)
PY
mkdir -p "$work/plain/tee" && cp "$src/examples/tee/tee_scan.obj" "$work/plain/tee/"
for v in plain turned; do
  "$nt" run "$src/configs/neuraltailor.yaml" --input "$work/$v" --output "$work/$v.out" --quiet \
    $([ $v = turned ] && echo "--set pcl.align.up=+z --set pcl.align.front=-y")
done
grep -q "metres" "$work/turned.out/tee/tee_scan/summary.json" || { echo "the unit guess was not reported"; exit 1; }
python3 - "$work/plain.out/tee/tee_scan" "$work/turned.out/tee/tee_scan" <<'PY'
import json, sys
a, b = (json.load(open(d + "/specification.json"))["pattern"]["panels"] for d in sys.argv[1:])
assert sorted(a) == sorted(b), (sorted(a), sorted(b))
worst = max(abs(p - q) for name in a for u, v in zip(a[name]["vertices"], b[name]["vertices"]) for p, q in zip(u, v))
print(f"largest vertex difference between the plain and the turned scan: {worst:.4f} cm")
assert worst < 0.5, "pcl.align did not bring the turned scan back"
# panels.obj is in each input's own frame: the turned one is in metres, Z up.
def first_vertex(d):
    for line in open(d + "/panels.obj"):
        if line.startswith("v "):
            return list(map(float, line.split()[1:4]))
pa, pb = first_vertex(sys.argv[1]), first_vertex(sys.argv[2])
expected = [pa[0] / 100 + 1.5, -pa[2] / 100 - 0.4, pa[1] / 100]
assert max(abs(p - q) for p, q in zip(pb, expected)) < 0.01, (pb, expected)
PY
echo "examples end to end: ok"
