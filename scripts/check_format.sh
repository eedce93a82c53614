#!/usr/bin/env bash
# Checks that every C++ file is formatted by .clang-format; lists the ones that are not and exits
# 1. Without clang-format it says so and exits 0. To fix: clang-format -i $(git ls-files '*.h' '*.cc')
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
if ! command -v clang-format >/dev/null; then
  echo "check_format.sh: clang-format not installed; formatting not checked"
  exit 0
fi
bad=()
while IFS= read -r f; do
  clang-format --dry-run -Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done < <(git ls-files '*.h' '*.cc')
if ((${#bad[@]})); then
  echo "check_format.sh: ${#bad[@]} files differ from .clang-format:"
  printf '  %s\n' "${bad[@]}"
  echo "fix with: clang-format -i \$(git ls-files '*.h' '*.cc')"
  exit 1
fi
echo "check_format.sh: every C++ file is formatted"
