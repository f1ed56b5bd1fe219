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
  # headless browser: the HTML quality report is opened in it (tests/cli/quality_report_test.py)
  chromium
)

# The editor page (web/, issue 7) is built with Node.js >= 20.19 and npm (Vite 7
# needs it). Debian 12's own nodejs is 18, too old: use NodeSource's or
# Debian backports' nodejs (it bundles npm). Without it the page is skipped
# (femesh serve then shows its built-in page) and the web tests are not registered.
node_ok() {
  command -v node >/dev/null 2>&1 && command -v npm >/dev/null 2>&1 &&
    node -e 'const [a,b]=process.versions.node.split(".").map(Number); process.exit(a>20||(a===20&&b>=19)?0:1)'
}
node_candidate_ok() {
  local v
  v=$(apt-cache policy nodejs 2>/dev/null | sed -n 's/^ *Candidate: *\([0-9]*:\)\?\([0-9][0-9.]*\).*/\2/p')
  [ -n "$v" ] && [ "$(printf '%s\n' 20.19 "$v" | sort -V | head -1)" = 20.19 ]
}

missing=()
if ! node_ok; then
  if node_candidate_ok; then
    packages+=(nodejs)
    # Debian's split packaging has npm apart; NodeSource's nodejs contains it.
    if apt-cache show npm >/dev/null 2>&1 && ! apt-cache show nodejs 2>/dev/null | grep -q nodesource; then packages+=(npm); fi
  else
    echo "install-deps: Node.js >= 20.19 with npm is needed for the editor page (web/);" \
         "apt offers no such nodejs: install it from NodeSource (https://github.com/nodesource/distributions)" \
         "or Debian backports, else the page is not built" >&2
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
