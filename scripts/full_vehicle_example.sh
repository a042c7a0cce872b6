#!/usr/bin/env bash
# The README's worked example of the whole vehicle: the Defender 110 on four 4S4CVD struts, ride
# on ISO 8608 class C at 50 km/h and the ISO 3888-1 lane change at 60 km/h, each on the soft
# ride setting (both accumulators, 0 A), the 4S4's handling setting (accumulator 1 alone,
# 1.2 A), the 4S4 switch and the modal skyhook; the plots are copied into docs/full/
# (committed, so that the README shows them). The README's tables are what these runs give
# (crates/hydrostrut-cli/tests/readme.rs checks them). Run from a release build:
#   cargo build --release -p hydrostrut-cli && bash scripts/full_vehicle_example.sh
set -euo pipefail
cd "$(dirname "$0")/.."
hydrostrut=${HYDROSTRUT:-target/release/hydrostrut}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
stiff=(--set controller.spring_state=accumulator1 --set controller.low_current_a=1.2)
ride() { "$hydrostrut" vehicle run --model full --road iso:C:1 --speed-kmh 50 --duration 30 "$@"; }
dlc() { "$hydrostrut" vehicle run --model full --road flat --manoeuvre dlc --speed-kmh 60 --duration 10 "$@"; }
for setting in soft stiff switch modal; do
    case $setting in
        soft) extra=() ;;
        stiff) extra=("${stiff[@]}") ;;
        switch) extra=(--controller switch) ;;
        modal) extra=(--controller modal_skyhook) ;;
    esac
    echo "== $setting: ride, class C, 50 km/h"
    ride "${extra[@]+"${extra[@]}"}" --out "$out/ride_$setting"
    echo "== $setting: lane change, 60 km/h"
    dlc "${extra[@]+"${extra[@]}"}" --out "$out/dlc_$setting"
done
rm -rf docs/full
mkdir -p docs/full
for setting in soft stiff switch modal; do
    cp "$out/dlc_$setting/plan.png" "docs/full/dlc_${setting}_plan.png"
done
for setting in soft stiff; do
    cp "$out/dlc_$setting/roll_pitch.png" "docs/full/dlc_${setting}_roll.png"
    cp "$out/ride_$setting/seat_psd.png" "docs/full/ride_${setting}_seat_psd.png"
done
cp "$out/dlc_soft/lateral.png" docs/full/dlc_soft_lateral.png
cp "$out/ride_soft/strut_force.png" docs/full/ride_soft_strut_force.png
cp "$out/ride_soft/travel.png" docs/full/ride_soft_travel.png
echo "wrote docs/full/"
