#!/usr/bin/env bash
# Runs the editor page's end-to-end tests against a femesh binary, the same
# way ctest does (web/CMakeLists.txt), without CMake:
#   web/run-tests.sh [--femesh BIN] [--web DIR] [--artifacts DIR] [TEST...]
# Defaults: build/femesh (else /work/bin/femesh), the page built now into
# build/web (npm ci first when node_modules is missing or older than the lockfile),
# screenshots in build/web-artifacts. `node web/e2e/run.mjs --list` lists the tests.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
femesh=""; web=""; artifacts=""; tests=()
while [ $# -gt 0 ]; do
  case "$1" in
    --femesh) femesh=$2; shift 2 ;;
    --web) web=$2; shift 2 ;;
    --artifacts) artifacts=$2; shift 2 ;;
    *) tests+=("$1"); shift ;;
  esac
done
if [ -z "$femesh" ]; then
  if [ -x "$root/build/femesh" ]; then femesh=$root/build/femesh; else femesh=/work/bin/femesh; fi
fi
[ -n "$artifacts" ] || artifacts=$root/build/web-artifacts
if [ -z "$web" ]; then
  web=$root/build/web
  cd "$here"
  if [ ! -d node_modules ] || [ package-lock.json -nt node_modules ]; then npm ci --no-audit --no-fund --loglevel=error; touch node_modules; fi
  npm run --silent build -- --outDir "$web" --logLevel warn
fi
exec node "$here/e2e/run.mjs" --femesh "$femesh" --web "$web" --artifacts "$artifacts" "${tests[@]}"
