#!/bin/sh
# property_gate_selftest.sh -- tools/property_gate.py must fail on each kind
# of manifest error and pass on a consistent pair (a gate that cannot fail
# is no gate). Small synthetic WP reports; no Frama-C run.
set -eu
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT INT TERM
gate="$(dirname "$0")/property_gate.py"
cat > "$dir/req.md" <<'MD'
| SR-01 | one | f | p | t |
| SR-02 | two | f | p | t |
MD
cat > "$dir/report.json" <<'JSON'
{ "wp:functions": {
  "f": { "f_ensures_SR_01_a": {"wp:main": {"total": 1, "valid": 1}},
         "f_set_ensures_SR_02_b": {"wp:main": {"total": 2, "valid": 2}},
         "f_assert_rte_mem_access": {"wp:main": {"total": 1, "valid": 1}} },
  "g": { "g_ensures_SR_02_c": {"wp:main": {"total": 1, "valid": 0}} } } }
JSON
t=$(printf '\t')
good="m${t}f${t}SR_01_a${t}SR-01
m${t}f${t}SR_02_b${t}SR-02"
expect() { # expect PASS|FAIL NAME MANIFEST-TEXT [REPORT]
    printf '%s\n' "$3" > "$dir/manifest.tsv"
    rc=0
    "$gate" "$dir/manifest.tsv" "$dir/req.md" m "${4:-$dir/report.json}" > "$dir/out" 2>&1 || rc=$?
    if { [ "$1" = PASS ] && [ $rc -ne 0 ]; } || { [ "$1" = FAIL ] && [ $rc -eq 0 ]; }; then
        echo "property-gate-selftest: $2: expected $1, got exit $rc" >&2
        cat "$dir/out" >&2
        exit 1
    fi
}
# g's SR_02_c is unproved and unlisted: a report without it for the PASS case
sed 's/"g_ensures_SR_02_c"/"g_ensures_plain"/' "$dir/report.json" > "$dir/clean.json"
expect PASS consistent "$good" "$dir/clean.json"
expect FAIL unlisted-tagged-property "$good"
expect FAIL missing-property "$good
m${t}f${t}SR_01_gone${t}SR-01" "$dir/clean.json"
expect FAIL unproved-property "$good
m${t}g${t}SR_02_c${t}SR-02"
expect FAIL wrong-ids "m${t}f${t}SR_01_a${t}SR-02
m${t}f${t}SR_02_b${t}SR-02" "$dir/clean.json"
expect FAIL unknown-requirement "$good
m${t}f${t}SR_01_a${t}SR-09" "$dir/clean.json"
sed 's/"f_set_ensures_SR_02_b"/"f_set_ensures_plain"/' "$dir/clean.json" > "$dir/only1.json"
expect PASS only-SR-01-listed-and-present "m${t}f${t}SR_01_a${t}SR-01
n${t}f${t}x${t}SR-02" "$dir/only1.json"
expect FAIL requirement-without-property "m${t}f${t}SR_01_a${t}SR-01" "$dir/only1.json"
expect FAIL substring-is-not-a-match "m${t}f${t}SR_01${t}SR-01
m${t}f${t}SR_02_b${t}SR-02" "$dir/clean.json"
echo "property-gate-selftest: 9/9 cases as expected"
