#!/usr/bin/env bash
# Unpacks Debian 12's own Node.js 18 (and an npm 9, as Debian ships it) into a
# folder, without touching the installed Node:
#   scripts/debian-node18.sh DIR     # then DIR/bin/node, DIR/bin/npm
# The page's toolchain must build with it (tests/web/node18_build_test.sh).
# Debian's libnode108 loads acorn, cjs-module-lexer and undici from
# /usr/share/nodejs: they are copied there (where a Debian nodejs puts them).
# npm 9.2.0 (Debian 12's npm version) comes from the npm registry through npm
# pack, as Debian's npm needs some hundred node-* packages of its own.
# Idempotent: nothing is fetched when DIR is complete. Exit 77 when it cannot
# be fetched (no apt source for Debian 12's nodejs, no network).
set -euo pipefail
dir=${1:?usage: debian-node18.sh DIR}
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
version=18.20.4+dfsg-1~deb12u3
if [ -x "$dir/bin/node" ] && [ -x "$dir/bin/npm" ] && [ -f /usr/share/nodejs/undici/package.json ] &&
   "$dir/bin/node" --version >/dev/null 2>&1; then
  exit 0
fi
debs=$dir/debs
mkdir -p "$debs"
cd "$debs"
# The exact version: a newer nodejs (NodeSource's) may be the candidate here.
want=$(apt-cache madison nodejs 2>/dev/null | awk -F'|' '{gsub(/ /,"",$2)} $2 ~ /^18\./ {print $2; exit}')
[ -n "$want" ] || want=$version
if ! apt-get download "nodejs=$want" libnode108 node-acorn node-cjs-module-lexer node-undici >download.log 2>&1; then
  echo "debian-node18: apt-get download of Debian 12's nodejs $want failed (see $debs/download.log)" >&2
  exit 77
fi
rm -rf "$dir/root"
for d in ./*.deb; do dpkg -x "$d" "$dir/root"; done
if ! mkdir -p /usr/share/nodejs 2>/dev/null || ! cp -a "$dir/root/usr/share/nodejs/." /usr/share/nodejs/ 2>/dev/null; then
  echo "debian-node18: cannot write /usr/share/nodejs (libnode108 loads acorn, cjs-module-lexer, undici from there)" >&2
  exit 77
fi
if [ ! -f "$dir/npm/bin/npm-cli.js" ]; then
  (cd "$debs" && npm pack npm@9.2.0 --silent >/dev/null 2>>download.log) || {
    echo "debian-node18: npm pack npm@9.2.0 failed (see $debs/download.log)" >&2; exit 77; }
  rm -rf "$dir/npm" && mkdir -p "$dir/npm" && tar xzf "$debs/npm-9.2.0.tgz" -C "$dir/npm" --strip-components=1
fi
mkdir -p "$dir/bin"
lib=$dir/root/usr/lib/x86_64-linux-gnu
cat >"$dir/bin/node" <<WRAP
#!/bin/sh
LD_LIBRARY_PATH=$lib\${LD_LIBRARY_PATH:+:\$LD_LIBRARY_PATH} exec $dir/root/usr/bin/node "\$@"
WRAP
cat >"$dir/bin/npm" <<WRAP
#!/bin/sh
exec $dir/bin/node $dir/npm/bin/npm-cli.js "\$@"
WRAP
cat >"$dir/bin/npx" <<WRAP
#!/bin/sh
exec $dir/bin/node $dir/npm/bin/npx-cli.js "\$@"
WRAP
chmod +x "$dir/bin/node" "$dir/bin/npm" "$dir/bin/npx"
"$dir/bin/node" --version
