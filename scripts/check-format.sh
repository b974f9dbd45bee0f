#!/usr/bin/env bash
# The C++ sources against .clang-format (clang-format 14, Debian 12's): lists every file whose
# formatting differs and fails if any does. `scripts/check-format.sh --fix` formats them instead.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format > /dev/null || {
  echo "check-format: clang-format is not installed (scripts/install-deps.sh --tests installs it)" >&2
  exit 2
}
mapfile -t files < <(git ls-files '*.cc' '*.h')
if [ "${1:-}" = "--fix" ]; then
  clang-format -i "${files[@]}"
  exit 0
fi
differ=()
for f in "${files[@]}"; do
  clang-format "$f" | cmp -s - "$f" || differ+=("$f")
done
if [ ${#differ[@]} -gt 0 ]; then
  printf 'check-format: %s differs from .clang-format\n' "${differ[@]}" >&2
  echo "check-format: ${#differ[@]} of ${#files[@]} files differ (scripts/check-format.sh --fix formats them)" >&2
  exit 1
fi
echo "check-format: all ${#files[@]} files as .clang-format has them ($(clang-format --version))"
