#!/usr/bin/env bash
# Installs every Debian 12 package femesh needs to build, test and benchmark.
# Idempotent: packages already present are skipped, so `make` can call it each time.
set -euo pipefail

packages=(
  # build
  build-essential cmake ninja-build pkg-config clang-format
  # libraries
  libvtk9-dev libeigen3-dev libtbb-dev nlohmann-json3-dev libcli11-dev libfmt-dev
  libcgal-dev libgtest-dev libgmock-dev libbenchmark-dev
  # CT images: DICOM series through GDCM (compressed transfer syntaxes too)
  libgdcm-dev libvtkgdcm-dev libgdcm-tools  # the tools: GDCM's CMake targets name them
  # `femesh serve`: the editor's HTTP server (cpp-httplib; Debian ships it compiled, found by pkg-config)
  libcpp-httplib-dev
  # real tools used by the tests and benchmarks
  calculix-ccx python3-meshio python3-numpy gmsh hyperfine time
  # headless browser: the HTML quality report is opened in it (tests/cli/quality_report_test.py)
  chromium
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
