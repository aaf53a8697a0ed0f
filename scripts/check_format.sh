#!/usr/bin/env bash
# Checks that every tracked C++ file is formatted as .clang-format says (clang-format 14, Debian
# 12's, which scripts/setup.sh installs); lists the files that are not and exits 1.
#   scripts/check_format.sh          check
#   scripts/check_format.sh --fix    reformat those files in place
set -euo pipefail
cd "$(dirname "$0")/.."
format="${CLANG_FORMAT:-clang-format}"
command -v "$format" > /dev/null || { echo "check_format: $format not found (scripts/setup.sh installs it)" >&2; exit 2; }
unformatted=()
while IFS= read -r f; do
  if ! "$format" --style=file "$f" | cmp -s "$f" -; then unformatted+=("$f"); fi
done < <(git ls-files '*.cpp' '*.h')
if [ ${#unformatted[@]} -eq 0 ]; then exit 0; fi
if [ "${1:-}" = "--fix" ]; then
  "$format" --style=file -i "${unformatted[@]}"
  echo "reformatted ${#unformatted[@]} files"
  exit 0
fi
echo "not formatted as .clang-format says (scripts/check_format.sh --fix reformats them):" >&2
printf '  %s\n' "${unformatted[@]}" >&2
exit 1
