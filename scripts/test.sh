#!/usr/bin/env bash
# Every test of hydrostrut: the Rust workspace (core, CLI, FMU library), then the Python package
# and the FMU through FMPy (pytest). Installs the Python tools it needs from PyPI.
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== Rust tests"
cargo test --release

echo "== build the CLI and the FMU library"
cargo build --release -p hydrostrut-cli -p hydrostrut-fmu

echo "== Python tools (maturin, numpy, pytest, fmpy)"
python3 -m pip install --quiet --disable-pip-version-check "maturin>=1.5,<2" numpy pytest fmpy 2>&1 | grep -v "Running pip as the 'root' user" || true

echo "== build and install the Python package"
rm -rf target/wheels
python3 -m maturin build --release -m crates/hydrostrut-py/Cargo.toml -o target/wheels
python3 -m pip install --quiet --disable-pip-version-check --force-reinstall --no-deps target/wheels/hydrostrut-*.whl 2>&1 | grep -v "Running pip as the 'root' user" || true

echo "== Python and FMU tests"
HYDROSTRUT_BIN="$PWD/target/release/hydrostrut" python3 -m pytest -q crates/hydrostrut-py/tests crates/hydrostrut-fmu/tests
