#!/usr/bin/env bash
# Seed corpora for the fuzz targets (make fuzz): BUILD/fuzz-corpus/seeds/TARGET/.
# From ../shared/data (files of each format up to 512 KiB, read in place, never
# copied into the repository) and small files generated here, in each format's
# ASCII and binary forms, plus requests for handle_api and projects made by
# the femesh of BUILD. Usage: scripts/fuzz-seeds.sh BUILD
set -euo pipefail
build=${1:?usage: fuzz-seeds.sh BUILD}
here=$(cd "$(dirname "$0")/.." && pwd)
seeds=$build/fuzz-corpus/seeds
rm -rf "$seeds"
mkdir -p "$seeds"
python3 "$here/scripts/fuzz_seeds.py" "$seeds" "$here/../shared/data" "$build/femesh"
for d in "$seeds"/*; do echo "fuzz-seeds: $(basename "$d"): $(ls "$d" | wc -l) seeds"; done
