#!/usr/bin/env bash
# The editor page builds with Debian 12's own Node 18 and npm 9, with no word
# from npm or Vite that they do not support it (issue 21 item 6):
#   tests/web/node18_build_test.sh WEB_SOURCE NODE18_DIR
# NODE18_DIR holds bin/node and bin/npm (scripts/debian-node18.sh makes it);
# when the node on PATH is already 18 (a stock Debian 12), that one is used.
# Copies the page's sources to a temporary folder, `npm ci`, `npm run build`.
# Exit 77 (ctest: skipped) when no Node 18 can be had.
set -euo pipefail
web=${1:?usage: node18_build_test.sh WEB_SOURCE NODE18_DIR}
node18=${2:?usage: node18_build_test.sh WEB_SOURCE NODE18_DIR}
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$(dirname "$here")")

if node -e 'process.exit(process.versions.node.split(".")[0] === "18" ? 0 : 1)' 2>/dev/null; then
  bin=$(dirname "$(command -v node)")
else
  status=0
  "$root/scripts/debian-node18.sh" "$node18" >/dev/null || status=$?
  if [ $status -eq 77 ]; then echo "SKIP: no Debian 12 Node 18 could be unpacked (see above)"; exit 77; fi
  [ $status -eq 0 ] || exit $status
  bin=$node18/bin
fi
export PATH=$bin:$PATH
v=$(node --version)
case "$v" in v18.*) ;; *) echo "FAIL: expected Node 18, got $v from $bin"; exit 1 ;; esac
echo "node $v, npm $(npm --version) from $bin"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/femesh-node18-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
cp -r "$web/package.json" "$web/package-lock.json" "$web/index.html" "$web/tsconfig.json" "$web/vite.config.ts" "$web/src" "$tmp/"
cd "$tmp"
# npm prints EBADENGINE for every package whose `engines` excludes this Node;
# Vite prints "You are using Node.js 18 ... Vite requires Node.js version ...".
npm ci --no-audit --no-fund >ci.log 2>&1 || { cat ci.log; echo "FAIL: npm ci with Node $v"; exit 1; }
npm run build -- --outDir "$tmp/out" >build.log 2>&1 || { cat build.log; echo "FAIL: npm run build with Node $v"; exit 1; }
cat ci.log build.log
pattern='EBADENGINE|unsupported engine|not support|requires node|node\.js version|please upgrade'
if grep -Eiq "$pattern" ci.log build.log; then
  echo "FAIL: npm or Vite warned about Node $v:"
  grep -Ei "$pattern" ci.log build.log
  exit 1
fi
[ -s out/index.html ] || { echo "FAIL: no out/index.html"; exit 1; }
js=$(find out -name '*.js' | head -1)
[ -n "$js" ] && [ "$(stat -c %s "$js")" -gt 100000 ] || { echo "FAIL: no page bundle in out/"; exit 1; }
grep -q "$(basename "$js")" out/index.html || { echo "FAIL: index.html does not load $js"; exit 1; }
echo "PASS: the page builds with Node $v ($(stat -c %s "$js") bytes of script), no engine warnings"
