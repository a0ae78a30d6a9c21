#!/usr/bin/env bash
# The main job: installs what is missing, builds Augur and shows an accident being
# detected and recognised. Until the DDS service and the console exist, the monitor runs
# in-process over the plant's flight (augur-eval trace), in Augur's mode (--mode thesis
# for chapter 5 literally):
#   the mask library (thesis 5.5) is learned from the plant;
#   a B4 cruise in normal flight (INPT=4, CINT=1 s) suffers the B747 accident at 6000 s;
#   the monitor raises the alarm, waits out the transients, collects data, consults the
#   library with the evidence behind every verdict, and adopts the model it accepts.
#   deploy/demo.sh [--broken B747|B5|B13|B14|FILE] [--seed N]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

broken=B747
seed=555
while [ $# -gt 0 ]; do
  case "$1" in
    --broken) broken=${2:?"--broken needs a model"}; shift 2 ;;
    --seed) seed=${2:?"--seed needs a number"}; shift 2 ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    *) echo "deploy/demo.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

"$root/deploy/install-deps.sh"
cmake -S "$root" -B "$root/build" -DAUGUR_WERROR=ON > /dev/null
cmake --build "$root/build" -j"$(nproc)" --target augur-plant augur-library augur-eval

bin="$root/build/bin"
out="$root/build/demo"
mkdir -p "$out"
library="$out/library.db"

echo "== The aircraft before and after the accident (linearized)"
"$bin/augur-plant" linearize | grep -A5 eigenvalues
"$bin/augur-plant" linearize --after-accident "$broken" | grep -A5 eigenvalues
echo
echo "== The mask library, learned from the plant (thesis 5.5)"
rm -f "$library" "$library-wal" "$library-shm"  # learned afresh: 1 s, and always of this build
"$bin/augur-library" bootstrap --db "$library" 2>/dev/null
"$bin/augur-library" list --db "$library"
echo
echo "== The monitor over the flight"
trace="$out/trace-$broken-$seed.txt"
"$bin/augur-eval" trace --true "$broken" --seeds "$seed" --db "$library" --duration 12000 2>/dev/null | tee "$trace"
echo
echo "== Summary"
awk -v accident=6000 '
  /ALARM/ && !alarm && $1 + 0 > accident { alarm = $1 + 0 }
  /HYPOTHESES/ { consultations++; if ($4 == "recognised" && !recognised) { recognised = $5; at = $1 + 0 } }
  END {
    if (alarm) printf "detected at %d s, %d s after the accident\n", alarm, alarm - accident
    else print "not detected"
    if (recognised) printf "recognised %s at %d s, %.1f min after the accident, consultation %d\n", recognised, at, (at - accident) / 60, consultations
    else printf "not recognised in %d consultations\n", consultations
  }' "$trace"
