#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Nothing lost, nothing half-written: a run killed with SIGKILL at random
# points resumes, when started again, to outputs byte-identical to an
# uninterrupted run's; of two runs started together on one output folder, one
# is turned away and the other's outputs are those of a run alone.
set -euo pipefail
nt=$1 work=$2 src=$3
rm -rf "$work" && mkdir -p "$work/in"
for i in 1 2 3 4 5 6; do cp -r "$src/examples" "$work/in/copy$i"; done
config="$src/configs/neuraltailor_fast.yaml"
"$nt" run "$config" --input "$work/in" --output "$work/reference" --quiet
same_as_reference() {  # OUT WHAT: every file of the reference, byte for byte, and nothing else
  diff -r -x run_report.json "$work/reference" "$1" > "$work/diff.txt" || { echo "$2"; head -20 "$work/diff.txt"; exit 1; }
}
for seed in 1 2 3 4; do
  out="$work/killed_$seed"
  delay=$(python3 -c "import random; random.seed($seed); print(f'{random.uniform(0.5, 3.0):.2f}')")
  "$nt" run "$config" --input "$work/in" --output "$out" --quiet --threads 2 & pid=$!
  sleep "$delay"
  kill -9 "$pid" 2> /dev/null || true
  wait "$pid" 2> /dev/null || true
  # Whatever the kill left: every folder it published is complete.
  for spec in $(find "$out" -name pattern.svg 2> /dev/null); do
    [ -s "$(dirname "$spec")/specification.json" ] || { echo "published without specification.json: $spec"; exit 1; }
  done
  "$nt" run "$config" --input "$work/in" --output "$out" --quiet
  same_as_reference "$out" "killed after ${delay} s: the resumed outputs differ from an uninterrupted run's"
done
out="$work/together"
"$nt" run "$config" --input "$work/in" --output "$out" --quiet 2> "$work/a.log" & a=$!
"$nt" run "$config" --input "$work/in" --output "$out" --quiet --threads 2 2> "$work/b.log" & b=$!
ra=0; rb=0
wait "$a" || ra=$?
wait "$b" || rb=$?
turned_away=$(grep -l "is in use by another run (process " "$work/a.log" "$work/b.log" | wc -l)
[ "$turned_away" -eq 1 ] && [ $((ra + rb)) -eq 2 ] \
  || { echo "two runs on one output: exit $ra and $rb"; cat "$work/a.log" "$work/b.log"; exit 1; }
same_as_reference "$out" "two runs on one output: the outputs differ from a run alone"
echo "fault resume: ok (4 kills, 1 pair of runs)"
