#!/usr/bin/env bash
# Whole `heavesim render`s (what a user runs: reading the run, drawing, encoding) of two
# builds, alternately, the best of N of each: Case 1 (60 s, the regular sea) and the
# shipped irregular sea (jonswap_hs2, 64 x 8 components, 20 s), 1280x720 at 30 fps. Each
# run is simulated once, by the new build. Prints the wall times, the clip / wall ratios,
# old / new, and whether a frame from each build is byte-identical.
# Usage: bench/renders_before_after.sh OLD_HEAVESIM NEW_HEAVESIM [N]   (N default 3)
set -euo pipefail
. "$(dirname "$0")/before_after.sh"

# render_case BIN WHICH RUN_DIR
render_case() { "$1" render "$3" --out "$tmp/$2.mp4" > /dev/null 2>&1; }

# row LABEL CLIP_S SCENARIO
row() {
  local label=$1 clip=$2 scenario=$3
  local run="$tmp/run_$(basename "$scenario" .yaml)"
  "$new" run "$scenario" --set duration_s="$clip" --out "$run" --force > /dev/null 2>&1
  best_of_both render_case "$run"
  # one frame, a third of the way in, from each build
  local at
  at=$(echo "$clip / 3" | bc -l)
  for which in old new; do
    local bin=$old; [ "$which" = new ] && bin=$new
    rm -rf "$tmp/frames_$which"
    "$bin" render "$run" --frames "$tmp/frames_$which" --from "$at" --to "$at" > /dev/null 2>&1
  done
  local same=differ
  cmp -s "$tmp/frames_old/frame_00000.png" "$tmp/frames_new/frame_00000.png" && same=identical
  printf '| %s | %.2f s (%.2fx) | %.2f s (%.2fx) | %.2f | %s |\n' "$label" \
    "$best_old" "$(echo "$clip / $best_old" | bc -l)" "$best_new" "$(echo "$clip / $best_new" | bc -l)" \
    "$(echo "$best_old / $best_new" | bc -l)" "$same"
}

echo "| render | old: wall (clip / wall) | new: wall (clip / wall) | old / new | a frame |"
echo "|---|---|---|---|---|"
row "Case 1, 60 s" 60 scenarios/paper/case1.yaml
row "jonswap_hs2, 20 s" 20 scenarios/irregular/jonswap_hs2.yaml
