#!/usr/bin/env bash
# Runs each fuzz target for SECONDS on its corpus (BUILD/fuzz-corpus/TARGET,
# grown from the seeds of scripts/fuzz-seeds.sh) and prints one line each:
# runs, exec/s, new corpus size, and findings (crash-*, leak-*, oom-*,
# timeout-* files in BUILD/fuzz-findings/). Exits non-zero on any finding.
# Usage: scripts/fuzz-run.sh BUILD [SECONDS] [TARGET...]
set -uo pipefail
build=${1:?usage: fuzz-run.sh BUILD [SECONDS] [TARGET...]}
seconds=${2:-60}
shift $(($# >= 2 ? 2 : $#))
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(stl obj ply vtk vtp mesh_vtk vtu nii mha nrrd dicom project_json handle_api)
fi
findings=$build/fuzz-findings
mkdir -p "$findings"
status=0
printf '%-14s %8s %10s %8s %7s  %s\n' target seconds runs exec/s corpus findings
for t in "${targets[@]}"; do
  exe=$build/fuzz/fuzz_$t
  corpus=$build/fuzz-corpus/$t
  mkdir -p "$corpus"
  log=$build/fuzz-corpus/$t.log
  before=$(ls "$findings" | grep -c "^$t-" || true)
  nice "$exe" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2560 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$findings/$t-" "$corpus" "$build/fuzz-corpus/seeds/$t" \
    >"$log" 2>&1
  after=$(ls "$findings" | grep -c "^$t-" || true)
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  took=$(sed -n 's/.*Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)
  printf '%-14s %8s %10s %8s %7s  %s\n' "$t" "${took:-?}" "${runs:-?}" "${rate:-?}" \
    "$(ls "$corpus" | wc -l)" "$((after - before))"
  if [ "$after" -gt "$before" ]; then
    status=1
    grep -m3 -E "ERROR|SUMMARY|runtime error|internal error" "$log" | sed 's/^/    /'
  fi
done
exit $status
