#!/usr/bin/env bash
# Writes deep_chain/link_01.yaml ... link_40.yaml: each extends the next, the last is a
# valid scenario. extends_too_deep.yaml extends link_01, 40 levels; the loader allows 32
# (kMaxExtendsDepth in src/scenario/scenario_loader.cc), so link_32's extends is the error.
# The files are committed; run this again only to change the chain.
set -euo pipefail
cd "$(dirname "$0")"
n=40
rm -rf deep_chain
mkdir deep_chain
for i in $(seq 1 $((n - 1))); do
  printf '# link %d of %d, made by ../make_deep_chain.sh\nextends: link_%02d.yaml\n' \
    "$i" "$n" "$((i + 1))" > "$(printf 'deep_chain/link_%02d.yaml' "$i")"
done
printf '# link %d of %d, the end of the chain, made by ../make_deep_chain.sh\nduration_s: 10\n' \
  "$n" "$n" > "$(printf 'deep_chain/link_%02d.yaml' "$n")"
