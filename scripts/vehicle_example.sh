#!/usr/bin/env bash
# The README's worked example of the quarter car: the Defender 110 corner on the 4S4CVD strut
# over an ISO 8608 class D road at 40 km/h, passive at the softest current and under skyhook,
# and the transmissibility sweep; the plots of the skyhook run and of the sweep are copied into
# docs/vehicle/ (committed, so that the README shows them). Run from a release build:
#   cargo build --release -p hydrostrut-cli && bash scripts/vehicle_example.sh
set -euo pipefail
cd "$(dirname "$0")/.."
hydrostrut=${HYDROSTRUT:-target/release/hydrostrut}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() { "$hydrostrut" vehicle run --road iso:D:7 --speed-kmh 40 --duration 30 "$@"; }
echo "== passive, 0 A"
run --out "$out/passive" --plots none
echo "== skyhook"
run --controller skyhook --out "$out/skyhook"
echo "== transmissibility"
"$hydrostrut" vehicle transmissibility --out "$out/sweep"
mkdir -p docs/vehicle
for p in body_acceleration travel tyre_force currents weighted_psd; do
    cp "$out/skyhook/$p.png" "docs/vehicle/skyhook_$p.png"
done
cp "$out/sweep/transmissibility.png" docs/vehicle/transmissibility.png
echo "wrote docs/vehicle/"
