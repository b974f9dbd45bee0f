#!/usr/bin/env bash
# Fetches three.js from the npm registry into DEST/node_modules/three, for the browser test of
# cell.glb (tests/apps/browser_glb_test.cc): nothing of it is committed.
#
#   scripts/fetch-three.sh DEST
#
# The version is pinned and the tarball checked against the registry's sha512 integrity before
# it is unpacked; a DEST that already holds that version is left as it is. Needs curl (scripts/
# install-deps.sh --browser). Exits 1 with a message when the download or the check fails.
set -euo pipefail
version=0.187.0
integrity=Qiu7R+Cmh8CstZsY1uJOSWnVlfo7ZtNLV7mF8Jltk3LB3AtDu9cRZlcnRKkAk8Y4z6KKw35z7Y7Urd7jWY8etA==
url=https://registry.npmjs.org/three/-/three-$version.tgz
usage() { echo "usage: scripts/fetch-three.sh DEST" >&2; }
case ${1:-} in
  -h|--help) usage; exit 0 ;;
  "") usage; exit 2 ;;
esac
dest=$1/node_modules/three
if [ -f "$dest/package.json" ] && grep -q "\"version\": \"$version\"" "$dest/package.json"; then
  exit 0
fi
command -v curl > /dev/null || { echo "fetch-three: curl not found (scripts/install-deps.sh --browser)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if ! curl -fsSL --retry 3 -o "$tmp/three.tgz" "$url"; then
  echo "fetch-three: cannot download $url" >&2
  exit 1
fi
# npm's integrity: the base64 of the tarball's SHA-512.
want=$(printf '%s' "$integrity" | base64 -d | od -An -v -tx1 | tr -d ' \n')
got=$(sha512sum "$tmp/three.tgz" | cut -d' ' -f1)
if [ "$want" != "$got" ]; then
  echo "fetch-three: $url: sha512 $got, expected $want (npm integrity sha512-$integrity)" >&2
  exit 1
fi
mkdir -p "$tmp/unpacked"
tar -xzf "$tmp/three.tgz" -C "$tmp/unpacked"
rm -rf "$dest"
mkdir -p "$(dirname "$dest")"
mv "$tmp/unpacked/package" "$dest"
echo "fetch-three: three $version in $dest"
