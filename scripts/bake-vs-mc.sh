#!/usr/bin/env bash
# The default bake (cascade) against mc:256 and raa on every classic shader at 128^2 and 512^2,
# as BENCHMARKS.md quotes it: one line per bake with the bake's own seconds (stats file) and
# within_5 / within_1. Usage: scripts/bake-vs-mc.sh [BINARY] > results.txt
set -euo pipefail
bin=${1:-target/release/affine-shaders}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for size in 128 512; do
  for sh in screen wood bluemarble bump eroded matte metal plastic checker brick granite stripes; do
    for m in cascade mc:256 raa; do
      d=$out/${size}_${sh}_${m/:/}
      "$bin" bake "$sh" --size "$size" --method "$m" --check 0 --out "$d" >/dev/null
      python3 -c "
import json; d = json.load(open('$d/${sh}_stats.json'))
print('$size $sh $m %.3f w5 %.4f w1 %.4f fallback %d' % (d['seconds'], d['within_5'], d['within_1'], d['fallback_evaluations']))"
    done
  done
done
