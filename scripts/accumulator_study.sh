#!/usr/bin/env bash
# The accumulator-volume study of the README: runs examples/accumulator_volume_study.toml on
# every core and copies its Pareto plots and tables into docs/study/ (committed, so that the
# README shows them). Run from a release build:
#   cargo build --release -p hydrostrut-cli && bash scripts/accumulator_study.sh
set -euo pipefail
cd "$(dirname "$0")/.."
hydrostrut=${HYDROSTRUT:-target/release/hydrostrut}
out=${STUDY_OUT:-target/study}
mkdir -p "$out" docs/study
rm -f "$out/results.csv.journal"
"$hydrostrut" sweep --spec examples/accumulator_volume_study.toml --out "$out/results.csv"
for f in results_pareto_tyre results_pareto_travel; do
    cp "$out/$f.png" "$out/$f.csv" docs/study/
done
echo "wrote docs/study/"
