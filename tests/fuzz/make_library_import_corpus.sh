#!/bin/sh
# Makes the corpus of the library import fuzz target (corpus/library_import/) with the
# real augur-library: three valid exchange files (text and binary: a small model with a
# rule, a small model after the B747 accident, the thesis's B747), and malformed ones
# derived from them, each broken in one way the import must refuse.
#   tests/fuzz/make_library_import_corpus.sh build/bin/augur-library
set -eu
tool=$(realpath "$1")
out=$(dirname "$0")/corpus/library_import
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
small="--levels 2 --max-complexity 3 --depth 1"   # few behaviours: a short file
"$tool" learn small --aircraft B4 $small --db "$work/small.db" 2>/dev/null
"$tool" rules add slow --when 'mean_airspeed_ft_s<350' --target model:small --effect first --db "$work/small.db" >/dev/null
"$tool" export --output "$out/small-with-rule.txtpb" --db "$work/small.db" 2>/dev/null
"$tool" learn small-b747 --aircraft B4 --broken B747 $small --db "$work/b747.db" 2>/dev/null
"$tool" export small-b747 --output "$out/small-b747.binpb" --db "$work/b747.db" 2>/dev/null
"$tool" bootstrap --db "$work/thesis.db" >/dev/null 2>&1
"$tool" export B747 --output "$out/thesis-b747.binpb" --db "$work/thesis.db" 2>/dev/null

text="$out/small-with-rule.txtpb"
head -c 700 "$out/thesis-b747.binpb" > "$out/truncated.binpb"
: > "$out/empty.binpb"
sed '0,/  name: "small"/s//  nmae: "small"/' "$text" > "$out/unknown-field.txtpb"
sed 's/sampling_interval_s: 6/sampling_interval_s: 1e-300/' "$text" > "$out/interval-1e-300.txtpb"
sed 's/mean_airspeed_ft_s/mean_airsped_ft_s/' "$text" > "$out/misspelt-feature.txtpb"
sed 's/telemetry_field: "lift_lbf"/telemetry_field: "lift_newtons"/' "$text" > "$out/unknown-channel.txtpb"
sed '0,/    count: [0-9]*/s//    count: 999999/' "$text" > "$out/counts-of-another-flight.txtpb"
