#!/usr/bin/env bash
# Instructions per step of the strut alone (test and full layouts), of the quarter car, of the
# full vehicle's bare step and of its whole
# lane-change run (driver, controllers, every account), counted by callgrind (a
# shared machine cannot blur them): the difference of two run lengths, so that the setup
# (levelling, tables) cancels. Needs valgrind:
#   scripts/instructions.sh            # 1000 and 3000 steps of each
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
cargo build --release -q -p hydrostrut-vehicle --example step_count
bin="${CARGO_TARGET_DIR:-$root/target}/release/examples/step_count"
count() {
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$bin" "$1" "$2" 2>&1 \
    | sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
for model in single strut quarter full dlc; do
  a=$(count "$model" 1000)
  b=$(count "$model" 3000)
  echo "$model: $(( (b - a) / 2000 )) instructions per step"
done
