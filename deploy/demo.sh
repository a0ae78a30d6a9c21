#!/usr/bin/env bash
# The main job: installs what is missing, builds Augur and runs the demo of an accident.
# Until the monitor and the service exist it shows the plant and the library: the
# thesis's detection flight (B4 cruise in normal flight, INPT=4, that suffers the B747
# accident at 6000 s), the aircraft's modes before and after, what the accident does to
# the outputs, and the mask library learned from the plant (thesis 5.5).
#   deploy/demo.sh [--broken B747|B5|B13|B14|FILE] [--seed N]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

broken=B747
seed=555
while [ $# -gt 0 ]; do
  case "$1" in
    --broken) broken=${2:?"--broken needs a model"}; shift 2 ;;
    --seed) seed=${2:?"--seed needs a number"}; shift 2 ;;
    -h|--help) sed -n '2,6p' "$0"; exit 0 ;;
    *) echo "deploy/demo.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

"$root/deploy/install-deps.sh"
cmake -S "$root" -B "$root/build" -DAUGUR_WERROR=ON > /dev/null
cmake --build "$root/build" -j"$(nproc)" --target augur-plant augur-library

plant="$root/build/bin/augur-plant"
out="$root/build/demo"
mkdir -p "$out"
recording="$out/b4-$broken-accident.csv"

echo "== B4 cruise before the accident"
"$plant" linearize | sed -n '/eigenvalues/,$p'
echo
echo "== $broken after the accident (settled)"
"$plant" linearize --after-accident "$broken" | sed -n '/eigenvalues/,$p'
echo
echo "== The thesis's detection flight: INPT=4, CINT=1 s, accident at TBREAK=6000 s"
"$plant" simulate --inpt 4 --tmx 16100 --cint 1 --seed "$seed" \
  --broken "$broken" --tbreak 6000 --output "$recording"
awk -F, -v name="$broken" '
  NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
  { t = $col["t_s"] }
  t >= 5000 && t < 6000 { n0++; v0 += $col["airspeed_ft_s"]; l0 += $col["lift_lbf"];
                          d0 += $col["drag_lbf"]; g0 += $col["flight_path_rad"] }
  t >= 6600            { n1++; v1 += $col["airspeed_ft_s"]; l1 += $col["lift_lbf"];
                          d1 += $col["drag_lbf"]; g1 += $col["flight_path_rad"] }
  t >= 5994 && t <= 6030 && t % 6 == 0 {
    rows = rows sprintf("  %6d %12.1f %12.1f %10.2f %10.5f\n", t, $col["lift_lbf"],
                        $col["drag_lbf"], $col["airspeed_ft_s"], $col["flight_path_rad"]) }
  END {
    printf "  %6s %12s %12s %10s %10s\n", "t [s]", "lift [lb]", "drag [lb]", "v [ft/s]", "gamma [rad]"
    printf "%s", rows
    printf "\nmeans           %12s %12s %10s %10s\n", "lift [lb]", "drag [lb]", "v [ft/s]", "gamma [rad]"
    printf "  B4 (5000-6000 s) %10.0f %12.0f %10.1f %10.5f\n", l0/n0, d0/n0, v0/n0, g0/n0
    printf "  %s (6600 s-)  %10.0f %12.0f %10.1f %10.5f\n", name, l1/n1, d1/n1, v1/n1, g1/n1
  }' "$recording"
echo
echo "recording: $recording"
echo
echo "== The mask library (thesis 5.5), learned from the plant"
library="$out/library.db"
[ -f "$library" ] || "$root/build/bin/augur-library" bootstrap --db "$library" 2>/dev/null
"$root/build/bin/augur-library" list --db "$library"
echo
"$root/build/bin/augur-library" show B4 --db "$library" | sed -n '/masks/,$p'
echo
echo "(the monitor that detects and recognises the accident arrives with issues 5-7)"
