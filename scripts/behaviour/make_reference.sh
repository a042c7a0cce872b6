#!/usr/bin/env bash
# Makes the fixed scenarios of the behaviour check (crates/hydrostrut/tests/behaviour.rs) with a
# `hydrostrut` binary: the input CSVs and every output column of the model as that binary
# computes it. Run it once with the binary of the commit whose behaviour is to be kept; the test
# then runs the same inputs through the library and compares every column to 1e-12 relative.
#
#   bash scripts/behaviour/make_reference.sh target/release/hydrostrut crates/hydrostrut/tests/data/behaviour
#
# The full layout's Brent scenarios are made with the flow split converged to 1e-8 Pa
# (`flow_split.tolerance_pa`; the default is 0.01 Pa), so that they hold the converged split and
# not the point at which one solver stopped: any solver of the split reproduces them at that
# tolerance, and the test bounds what the default tolerance costs against them.
#
# With a third argument `full`, only the full layout's Brent outputs are remade from the
# committed inputs.
set -euo pipefail
bin=$1
out=$2
only=${3:-}
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

converged() { # the full layout's configuration with the split converged to 1e-8 Pa
    "$bin" config --layout full | sed 's/^tolerance_pa = .*/tolerance_pa = 1e-8/' >"$tmp/full.toml"
    grep -q '^tolerance_pa = 1e-8$' "$tmp/full.toml"
}

if [ "$only" = full ]; then
    converged
    for s in full_sine full_lockup full_road; do
        "$bin" simulate --config "$tmp/full.toml" --input "$out/${s}_input.csv" --output "$out/${s}_output.csv"
    done
    exit 0
fi

# Currents that step through the valve range (each value held for `seg` seconds), written into
# column `col` (4: current_1_a, 5: current_2_a) of a CSV with a header.
steps() { # file col seg values...
    local f=$1 col=$2 seg=$3
    shift 3
    awk -F, -v OFS=, -v col="$col" -v seg="$seg" -v vals="$*" '
        BEGIN { n = split(vals, v, " ") }
        NR == 1 { print; next }
        { k = int($1 / seg) % n + 1; $col = v[k]; print }' "$f" >"$f.tmp"
    mv "$f.tmp" "$f"
}

# single layout: 25 mm, 1.5 Hz sine with the current stepping 0 -> 0.6 -> 0.9 -> 0.3 A
"$bin" input sine --amplitude 0.025 --frequency 1.5 --cycles 2 --output "$out/single_sine_input.csv"
steps "$out/single_sine_input.csv" 4 0.3333 0 0.6 0.9 0.3

# single layout: slow triangle through a lock-up (1.5 A blocks the valve) and back
"$bin" input triangle --amplitude 0.002 --velocity 0.002 --output "$out/single_lockup_input.csv"
steps "$out/single_lockup_input.csv" 4 0.2 0.3 1.5 0.0 1.5

# single layout: ISO 8608 class C road, 40 m at 36 km/h, 0.3 A
"$bin" input road --class C --length 40 --speed-kmh 36 --seed 7 --n-max 3 --scale 0.5 \
    --current 0.3 --output "$out/single_road_input.csv"

# full layout: 40 mm, 1 Hz sine; valve 1 (normally open) and valve 2 (normally closed) step
# through open, soft, hard and blocked
"$bin" input sine --amplitude 0.04 --frequency 1 --cycles 2 --current-2 0 --output "$out/full_sine_input.csv"
steps "$out/full_sine_input.csv" 4 0.25 0 0.3 0.6 1.5 0.0 0.9 0.3 0.0
steps "$out/full_sine_input.csv" 5 0.4 1.5 1.2 0 0.6 1.5

# full layout: slow triangle through every combination of open and blocked valves
"$bin" input triangle --amplitude 0.002 --velocity 0.001 --current-2 1.5 --output "$out/full_lockup_input.csv"
steps "$out/full_lockup_input.csv" 4 0.2 0 1.5 0 1.5 0.6
steps "$out/full_lockup_input.csv" 5 0.3 1.5 1.5 0 0.9

# full layout: the class C road, soft valve 1 and both accumulators
"$bin" input road --class C --length 40 --speed-kmh 36 --seed 7 --n-max 3 --scale 0.5 \
    --current 0.3 --current-2 1.2 --output "$out/full_road_input.csv"

# full layout with the paper's flow-split method, on a short stretch of the sine
"$bin" config --layout full | sed 's/^method = "brent"/method = "paper"/' >"$tmp/full_paper.toml"
head -n 601 "$out/full_sine_input.csv" >"$out/full_paper_input.csv"

converged
for s in single_sine single_lockup single_road; do
    "$bin" simulate --input "$out/${s}_input.csv" --output "$out/${s}_output.csv"
done
for s in full_sine full_lockup full_road; do
    "$bin" simulate --config "$tmp/full.toml" --input "$out/${s}_input.csv" --output "$out/${s}_output.csv"
done
"$bin" simulate --config "$tmp/full_paper.toml" --input "$out/full_paper_input.csv" --output "$out/full_paper_output.csv"
