#!/usr/bin/env bash
# Peak memory (RSS, /usr/bin/time -f %M) of a sweep of 200 runs against one of 20,000 (issue 18:
# within 1.5 times), with the Pareto step and without. Needs the release binary:
#   cargo build --release -p hydrostrut-cli && scripts/sweep_memory.sh
set -euo pipefail
bin="$(cd "$(dirname "$0")/.." && pwd)/target/release/hydrostrut"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
cd "$dir"
for n in 200 20000; do
  printf 'metrics = ["weighted_rms_m_s2", "dynamic_tyre_load_ratio", "travel_m.rms"]\n[run]\nduration_s = 0.01\nroads = ["iso:C"]\nspeeds_kmh = [36.0]\n[[factor]]\nname = "controller.sky_n_s_m"\nrange = [0.0, 8000.0]\nsteps = %d\n' "$n" > "s$n.toml"
  /usr/bin/time -f "$n runs: %M kB peak, %e s" "$bin" sweep --spec "s$n.toml" --out "r$n.csv" 2>&1 >/dev/null | tail -1
  /usr/bin/time -f "$n runs, --no-pareto: %M kB peak, %e s" "$bin" sweep --spec "s$n.toml" --out "q$n.csv" --no-pareto 2>&1 >/dev/null | tail -1
done
