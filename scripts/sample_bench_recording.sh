#!/usr/bin/env bash
# The sample bench recording in examples/bench/ (SYNTHETIC, not a measurement): the test layout
# driven by a 40 mm, 1.5 Hz sine at 0.6 A for three cycles, simulated with 20 % more charge
# volume and twice the thermal time constant of the defaults (so that `hydrostrut compare` on the defaults
# shows a real deviation), and recorded as a bench logs it: time, displacement (with 10 um of
# transducer noise), current, force (with 5 N of load-cell noise) and the strut pressure; no
# velocity column. Needs the release binary: cargo build --release -p hydrostrut-cli
set -euo pipefail
cd "$(dirname "$0")/.."
bin=target/release/hydrostrut
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin" input sine --amplitude 0.04 --frequency 1.5 --cycles 3 --current 0.6 --output "$tmp/in.csv"
"$bin" config > "$tmp/rig.toml"
python3 - "$tmp/rig.toml" <<'PY'
import re, sys
p = sys.argv[1]
s = open(p).read()
s = re.sub(r"(?m)^charge_volume_m3 = ([0-9.e-]+)", lambda m: f"charge_volume_m3 = {float(m.group(1)) * 1.2!r}", s, count=1)
s = re.sub(r"(?m)^thermal_time_constant_s = ([0-9.e-]+)", lambda m: f"thermal_time_constant_s = {float(m.group(1)) * 2.0!r}", s, count=1)
open(p, "w").write(s)
PY
"$bin" simulate --config "$tmp/rig.toml" --input "$tmp/in.csv" --output "$tmp/out.csv"
python3 - "$tmp/out.csv" examples/bench/sine_40mm_1.5hz_0.6a.csv <<'PY'
import csv, random, sys
rng = random.Random(2631)
rows = list(csv.DictReader(open(sys.argv[1])))
with open(sys.argv[2], "w", newline="") as f:
    f.write("# SYNTHETIC bench recording (not measured): the test layout, 40 mm 1.5 Hz sine at 0.6 A, simulated with\n")
    f.write("# 20 % more charge volume and twice the thermal time constant of the defaults, 10 um and 5 N of noise.\n")
    f.write("# Made by scripts/sample_bench_recording.sh.\n")
    w = csv.writer(f, lineterminator="\n")
    w.writerow(["time_s", "displacement_m", "current_1_a", "force_n", "p_strut_pa"])
    for r in rows:
        w.writerow([r["time_s"], f"{float(r['displacement_m']) + rng.gauss(0, 1e-5):.7f}", r["current_cmd_1_a"],
                    f"{float(r['force_n']) + rng.gauss(0, 5.0):.2f}", f"{float(r['p_strut_pa']):.0f}"])
print("wrote", sys.argv[2])
PY
