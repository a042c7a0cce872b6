#!/usr/bin/env bash
# Regenerates the dependencies of crates/workspace-hack/Cargo.toml: every third-party package
# whose features differ between a build or test of one member (`cargo build/test -p MEMBER`)
# and the whole workspace with its tests (`scripts/test.sh`), with the whole workspace's
# features. Without it each `-p` command of the README compiled the core and everything above
# it again with other features, and the next test run compiled them back.
set -euo pipefail
cd "$(dirname "$0")/.."
hack=crates/workspace-hack/Cargo.toml
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# the hack's own dependencies out of the way while the features are read
sed -i '/^\[dependencies\]$/q' "$hack"
tree() { cargo tree "$@" -f '{p}|{f}' --prefix none | grep -v '(\*)' | grep -v " (/" | sort -u; }
tree --workspace -e normal,build,dev > "$tmp/workspace"
# what is built for the target (not for build scripts and proc-macros, the host)
tree --workspace -e normal,dev,no-proc-macro | cut -d'|' -f1 | sort -u > "$tmp/target"
members=$(cargo metadata --no-deps --format-version 1 |
    python3 -c 'import json,sys; print(" ".join(p["name"] for p in json.load(sys.stdin)["packages"] if p["name"] != "hydrostrut-workspace-hack"))')
for m in $members; do
    tree -p "$m" -e normal,build
    tree -p "$m" -e normal,build,dev
done | sort -u | comm -13 "$tmp/workspace" - | cut -d'|' -f1 | sort -u > "$tmp/differ"
line() {
    local name=$1 version=$2 features list default
    features=$(grep "^$name $version|" "$tmp/workspace" | head -1 | cut -d'|' -f2)
    list=$(echo "$features" | tr ',' '\n' | grep -v '^default$' | grep -v '^$' | sed 's/.*/"&"/' | paste -sd, - | sed 's/,/, /g')
    default=$(echo ",$features," | grep -q ',default,' && echo true || echo false)
    echo "$name = { version = \"${version#v}\", default-features = $default, features = [$list] }"
}
{
    echo
    echo "[dependencies]"
    grep -Fxf "$tmp/target" "$tmp/differ" | while read -r n v; do line "$n" "$v"; done
    echo
    echo "# the host's (proc-macros and build scripts, resolved apart from the target's)"
    echo "[build-dependencies]"
    grep -vFxf "$tmp/target" "$tmp/differ" | while read -r n v; do line "$n" "$v"; done
} > "$tmp/deps"
# everything from the [dependencies] line on is generated
sed -i '/^\[dependencies\]$/,$d' "$hack"
sed -i -e :a -e '/^\n*$/{$d;N;ba' -e '}' "$hack"
cat "$tmp/deps" >> "$hack"
echo "wrote $hack:"
sed -n '/^\[dependencies\]$/,$p' "$hack"
