#!/bin/bash
# The Stokes-number rebound study (doc/dem.md section 1.10): builds the driver in build/tests,
# prints the table of e/e_dry against St and draws doc/figures/stokesRebound.png.
#     bash tests/benchmarks/dem/stokesRebound/run.sh          (a second or so)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$here/../../../.."
build="$root/build/tests"
[ -f "$build/CMakeCache.txt" ] || cmake -S "$root/tests" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j 1 --target stokesRebound
csv="$build/benchmarks/dem/stokesRebound/stokesRebound.csv"
"$build/benchmarks/dem/stokesRebound/stokesRebound" "$csv"
/usr/bin/python3 "$here/plotStokesRebound.py" "$csv" "$root/doc/figures/stokesRebound.png"
