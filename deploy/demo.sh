#!/usr/bin/env bash
# The main job: installs what is missing, builds Augur and shows the whole system at
# work over DDS on this machine (the loopback-only Cyclone configuration):
#   the mask library (thesis 5.5) is learned from the plant if there is none;
#   augur-service starts and listens;
#   augur-plant publishes a B4 cruise in normal flight (INPT=4, CINT=1 s), accelerated,
#   that suffers the B747 accident at 6000 s;
#   the operator console (augur-console --follow) shows the alarm, the ranked
#   hypotheses and the state changes as they happen, then its fleet view;
#   a summary: detection time, top hypothesis, score margin.
#   deploy/demo.sh [--broken B747|B5|B13|B14|ICING|...[,MORE]] [--aircraft N] [--seed N]
#                  [--speed X] [--domain N]
# Several aircraft fly at once with --aircraft N (ids 1..N, seeds N, N+1, ...), their
# accidents taken in turn from the --broken list. The default seed, 559, is not one the
# library learned from (555); seed 558, for one, shows a false alarm at 1266 s and the
# return to B4 before the accident (augur-eval campaign measures how often that happens).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

broken=B747
aircraft=1
seed=559
speed=500
domain=$((1 + $$ % 230))
while [ $# -gt 0 ]; do
  case "$1" in
    --broken) broken=${2:?"--broken needs a model or a list"}; shift 2 ;;
    --aircraft) aircraft=${2:?"--aircraft needs a number"}; shift 2 ;;
    --seed) seed=${2:?"--seed needs a number"}; shift 2 ;;
    --speed) speed=${2:?"--speed needs a number"}; shift 2 ;;
    --domain) domain=${2:?"--domain needs a number"}; shift 2 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) echo "deploy/demo.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
case "$aircraft" in ''|*[!0-9]*) echo "deploy/demo.sh: --aircraft must be a number 1..50" >&2; exit 2 ;; esac
[ "$aircraft" -ge 1 ] && [ "$aircraft" -le 50 ] || { echo "deploy/demo.sh: --aircraft must be 1..50" >&2; exit 2; }

"$root/deploy/install-deps.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DAUGUR_WERROR=ON > /dev/null
cmake --build "$root/build" -j"$(nproc)" --target augur-plant augur-library augur-service augur-console

bin="$root/build/bin"
out="$root/build/demo"
mkdir -p "$out"
library="$out/library.db"
export CYCLONEDDS_URI="file://$root/deploy/cyclonedds-loopback.xml"

echo "== The mask library (thesis 5.5)"
if ! "$bin/augur-library" verify --db "$library" > /dev/null 2>&1; then
  rm -f "$library" "$library-wal" "$library-shm"
  echo "learning it from the plant into $library"
  "$bin/augur-library" bootstrap --db "$library" 2>/dev/null
fi
"$bin/augur-library" list --db "$library"
echo

pids=()
cleanup() { for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; }
trap cleanup EXIT

echo "== augur-service on DDS domain $domain (log: $out/service.log)"
"$bin/augur-service" --library "$library" --domain "$domain" > "$out/service.log" 2>&1 &
pids+=($!)
console="$out/console.txt"
"$bin/augur-console" --follow --domain "$domain" > "$console" 2>&1 &
pids+=($!)
tail -f "$console" --pid=$$ 2>/dev/null | grep --line-buffered -E '^[^ ]+ (alarm|hypotheses|status)' &
pids+=($!)

IFS=, read -r -a accidents <<< "$broken"
fleet=()
for ((k = 1; k <= aircraft; ++k)); do
  fleet+=(--fleet "$k:broken=${accidents[$(((k - 1) % ${#accidents[@]}))]},seed=$((seed + k - 1))")
done
echo "== augur-plant publishes $aircraft B4 flight(s) at ${speed}x: the accident at 6000 s"
"$bin/augur-plant" publish "${fleet[@]}" --inpt 4 --cint 1 --tbreak 6000 --tmx 12000 --speed "$speed" \
  --domain "$domain" --linger 2 > "$out/publisher.log" 2>&1 &
publisher=$!
pids+=($publisher)
# Until every aircraft has a decision (or the flight ends).
while kill -0 "$publisher" 2>/dev/null; do
  decided=$(grep -E '^[^ ]+ alarm .*state=(recognised|unrecognised)' "$console" |
            grep -oE 'aircraft=[0-9]+' | sort -u | wc -l || true)
  [ "$decided" -ge "$aircraft" ] && break
  sleep 0.5
done
kill -INT "$publisher" 2>/dev/null || true
wait "$publisher" 2>/dev/null || true
sleep 1
echo
echo "== The console's fleet view"
"$bin/augur-console" --once --domain "$domain" --wait 2
echo
echo "== Summary"
awk -v accident=6000 '
  function value(key,   i, pair) {
    for (i = 3; i <= NF; ++i) { split($i, pair, "="); if (pair[1] == key) return substr($i, length(key) + 2) }
    return ""
  }
  $2 == "alarm" {
    a = value("aircraft"); s = value("state")
    if (s == "raised" && !(a in raised)) raised[a] = value("raised_s")
    if ((s == "recognised" || s == "unrecognised") && !(a in decided)) { decided[a] = s; decided_s[a] = value("since_s") }
    seen[a] = 1
  }
  $2 == "hypotheses" && value("recognised") != "" && value("recognised") != "\"\"" {
    a = value("aircraft"); split(value("ranked"), ranks, ",")
    split(ranks[1], first, ":"); split(ranks[2], second, ":")
    top[a] = first[1]; margin[a] = second[2] - first[2]
  }
  END {
    for (a in seen) {
      if ((a in raised) && raised[a] + 0 < accident)
        printf "aircraft %s: alarm at %s s, %d s before the accident (a false alarm)", a, raised[a], accident - raised[a]
      else if (a in raised) printf "aircraft %s: detected at %s s, %d s after the accident", a, raised[a], raised[a] - accident
      else printf "aircraft %s: not detected", a
      if (decided[a] == "recognised")
        printf "; recognised %s at %d s (%.1f min after the accident); score margin over the runner-up %.2f bits/row\n",
               top[a], decided_s[a], (decided_s[a] - accident) / 60, margin[a]
      else if (decided[a] == "unrecognised") printf "; unrecognised condition at %d s\n", decided_s[a]
      else printf "; no decision yet\n"
    }
  }' "$console" | sort -n -k2
