#!/usr/bin/env bash
# Every C++ file the repository tracks is formatted as .clang-format says
# (clang-format 14, Debian 12's, which scripts/setup.sh installs): prints
# each difference and exits 1 if there is one (generated/ is the emitter's
# output, compared byte for byte, not formatted). ctest runs it (clang_format).
# To apply: git ls-files -z -- '*.cpp' '*.h' '*.hpp' ':!generated/' | xargs -0 clang-format -i
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"
git ls-files -z -- '*.cpp' '*.h' '*.hpp' ':!generated/' | xargs -0 clang-format --dry-run --Werror
echo "clang-format: every tracked C++ file as .clang-format says"
