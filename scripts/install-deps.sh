#!/usr/bin/env bash
# Installs every Debian 12 package femesh needs to build, test and benchmark.
# Idempotent: packages already present are skipped, so `make` can call it each time.
set -euo pipefail

packages=(
  # build
  build-essential cmake ninja-build pkg-config clang-format ccache
  # libraries
  libvtk9-dev libeigen3-dev libtbb-dev nlohmann-json3-dev libcli11-dev libfmt-dev
  libcgal-dev libgtest-dev libgmock-dev libbenchmark-dev
  # CT images: DICOM series through GDCM (compressed transfer syntaxes too)
  libgdcm-dev libvtkgdcm-dev libgdcm-tools  # the tools: GDCM's CMake targets name them
  # `femesh serve`: the editor's HTTP server (cpp-httplib; Debian ships it compiled, found by pkg-config)
  libcpp-httplib-dev
  # the Python module (python/, `import femesh`): pybind11 for Debian's Python 3.11
  pybind11-dev python3-pybind11 python3-dev
  # real tools used by the tests and benchmarks
  calculix-ccx python3-meshio python3-numpy gmsh hyperfine time
  # the peer of bench/stage_profile.py: OpenFOAM's blockMesh (../shared/peers)
  openfoam python3-vtk9
  # headless browser: the HTML quality report is opened in it (tests/cli/quality_report_test.py)
  chromium
  # `femesh batch --slurm`: a real single-node Slurm cluster in the tests (scripts/slurm-local.sh)
  slurm-wlm munge
)

# The editor page (web/) is built with Node.js >= 18 and npm: its toolchain is
# pinned to versions that run on Debian 12's own nodejs 18.20 and npm 9 (Vite
# 5.4, TypeScript 5.9, playwright-core 1.61; `engines` in web/package.json).
# A newer Node already installed (NodeSource's, backports') is used as it is;
# otherwise Debian's nodejs and npm are installed. Without them the page is
# skipped (femesh serve then shows its built-in page) and the web tests are not registered.
node_ok() {
  command -v node >/dev/null 2>&1 && command -v npm >/dev/null 2>&1 &&
    node -e 'process.exit(Number(process.versions.node.split(".")[0]) >= 18 ? 0 : 1)'
}
node_candidate_ok() {
  local v
  v=$(apt-cache policy nodejs 2>/dev/null | sed -n 's/^ *Candidate: *\([0-9]*:\)\?\([0-9][0-9.]*\).*/\2/p')
  [ -n "$v" ] && [ "$(printf '%s\n' 18 "$v" | sort -V | head -1)" = 18 ]
}

missing=()
if ! node_ok; then
  if node_candidate_ok; then
    packages+=(nodejs)
    # Debian's split packaging has npm apart; NodeSource's nodejs contains it.
    if apt-cache show npm >/dev/null 2>&1 && ! apt-cache show nodejs 2>/dev/null | grep -q nodesource; then packages+=(npm); fi
  else
    echo "install-deps: Node.js >= 18 with npm is needed for the editor page (web/);" \
         "apt offers no such nodejs (run apt-get update?), else the page is not built" >&2
  fi
fi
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
