#!/usr/bin/env bash
# Fails (listing the files) when a C++ file of the repository differs from clang-format's layout
# (.clang-format). Fix with: git ls-files '*.cpp' '*.hpp' | xargs clang-format -i
set -euo pipefail
cd "$(dirname "$0")/.."
bad=()
while IFS= read -r f; do
  clang-format --dry-run -Werror "$f" > /dev/null 2>&1 || bad+=("$f")
done < <(git ls-files '*.cpp' '*.hpp')
if [ ${#bad[@]} -gt 0 ]; then
  echo "not clang-formatted (.clang-format): ${bad[*]}"
  exit 1
fi
echo "clang-format: all $(git ls-files '*.cpp' '*.hpp' | wc -l) C++ files formatted"
