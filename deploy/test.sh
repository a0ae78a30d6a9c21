#!/usr/bin/env bash
# Installs what is missing, builds Augur with warnings as errors and runs every test.
#   deploy/test.sh                              the normal build, in build/
#   deploy/test.sh --sanitize address,undefined the tests under sanitizers, in build-sanitize/
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

sanitize=""
case "${1:-}" in
  --sanitize) sanitize=${2:?"--sanitize needs a list, e.g. address,undefined"} ;;
  "") ;;
  -h|--help) sed -n '2,4p' "$0"; exit 0 ;;
  *) echo "deploy/test.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
esac

"$root/deploy/install-deps.sh"

jobs=$(nproc)
if [ -n "$sanitize" ]; then
  build="$root/build-sanitize"
  # Line tables (-g1) are all a sanitizer's report needs, and build faster than -g.
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Debug -DAUGUR_WERROR=ON \
        -DCMAKE_C_FLAGS_DEBUG="-O0 -g1" -DCMAKE_CXX_FLAGS_DEBUG="-O0 -g1" \
        -DAUGUR_SANITIZE="$sanitize" -DAUGUR_BUILD_BENCHMARKS=OFF
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1
else
  build="$root/build"
  # Release: no debug information, which takes a third of the build's time.
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DAUGUR_WERROR=ON
fi
cmake --build "$build" -j"$jobs"
ctest --test-dir "$build" --output-on-failure -j"$jobs"
