#!/bin/sh
# Makes the corpus of the telemetry fuzz target (corpus/telemetry/) with the real
# augur-plant: streams of samples as CSV rows "aircraft,t_s,pde,...,range_ft" (the
# plant's recording with the aircraft id in front), from real flights and from hostile
# ones made of them.
#   tests/fuzz/make_telemetry_corpus.sh build/bin/augur-plant
set -eu
plant=$(realpath "$1")
out=$(dirname "$0")/corpus/telemetry
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# ID FILE: the recording's rows with the aircraft id in front, without the header.
tag() { awk -v id="$1" 'NR > 1 { print id "," $0 }' "$2"; }

"$plant" simulate --inpt 4 --cint 1 --tmx 240 --seed 555 --output "$work/cruise.csv"
tag 1 "$work/cruise.csv" > "$out/b4-cruise.csv"
"$plant" simulate --inpt 4 --cint 1 --tmx 400 --seed 9 --broken B747 --tbreak 120 --output "$work/b747.csv"
tag 2 "$work/b747.csv" > "$out/b747-accident.csv"
"$plant" simulate --inpt 4 --cint 1 --tmx 120 --seed 7 --output "$work/other.csv"
tag 3 "$work/cruise.csv" | head -n 121 > "$work/three"
tag 4 "$work/other.csv" > "$work/four"
paste -d '\n' "$work/three" "$work/four" > "$out/two-aircraft.csv"
"$plant" simulate --inpt 4 --cint 0.01 --tmx 5 --output "$work/fast.csv"
tag 5 "$work/fast.csv" > "$out/fast.csv"

# Aircraft 6: times far ahead, out of range and not finite, a time going back and
# repeating, a level that is no level, then its clock restarting at 0.
tag 6 "$work/cruise.csv" | head -n 40 > "$work/six"
{
  head -n 20 "$work/six"
  sed -n 21p "$work/six" | awk -F, -v OFS=, '{ $2 = "1e300"; print }'
  sed -n 22p "$work/six" | awk -F, -v OFS=, '{ $2 = "2.4e11"; print }'
  sed -n 23p "$work/six" | awk -F, -v OFS=, '{ $2 = "-1e300"; print }'
  sed -n 24p "$work/six" | awk -F, -v OFS=, '{ $2 = "nan"; print }'
  sed -n 25p "$work/six" | awk -F, -v OFS=, '{ $9 = "inf"; print }'
  sed -n 26p "$work/six" | awk -F, -v OFS=, '{ $3 = "2.5"; print }'
  sed -n 10p "$work/six"
  sed -n 27,30p "$work/six"
  sed -n 30p "$work/six"
  sed -n 31p "$work/six" | awk -F, -v OFS=, '{ $2 = $2 + 3601; print }'
  sed -n 32,35p "$work/six"
  head -n 8 "$work/six"
} > "$out/hostile.csv"
