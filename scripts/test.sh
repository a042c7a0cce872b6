#!/usr/bin/env bash
# Every test of hydrostrut: the Rust workspace (core, lab, CLI, FMU library), then the Python
# package and the FMU through FMPy (pytest). The Python tools live in a virtual environment
# inside the checkout (.venv, ignored by git): nothing is installed into the user's Python, and
# a failed install stops the run.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)

echo "== build every target once (the CLI, the FMU library, tests, benchmarks, examples)"
# one feature resolution for the build and the tests, so that nothing is compiled twice
cargo build --release --all-targets

echo "== Rust tests"
cargo test --release
for artefact in target/release/hydrostrut target/release/libhydrostrut_fmu.so; do
    [ -e "$artefact" ] || { echo "error: $artefact was not built" >&2; exit 1; }
done

echo "== Python tools in .venv (maturin, numpy, pytest, fmpy; pandas, pyarrow, dask.distributed for the sweeps)"
venv="$PWD/.venv"
if [ ! -x "$venv/bin/python" ]; then
    python3 -m venv "$venv"
fi
py="$venv/bin/python"
"$py" -m pip install --quiet --disable-pip-version-check "maturin>=1.5,<2" numpy pytest fmpy pandas pyarrow "dask[distributed]"

echo "== build and install the Python package into .venv"
rm -rf target/wheels
"$py" -m maturin build --release -m crates/hydrostrut-py/Cargo.toml -o target/wheels
"$py" -m pip install --quiet --disable-pip-version-check --force-reinstall --no-deps target/wheels/hydrostrut-*.whl

echo "== Python and FMU tests"
HYDROSTRUT_BIN="$PWD/target/release/hydrostrut" "$py" -m pytest -q crates/hydrostrut-py/tests crates/hydrostrut-fmu/tests

echo "== scripts/test.sh took $(($(date +%s) - start)) s"
