#!/bin/bash
# tracematrix_selftest.sh -- tools/evidence/tracematrix.py must fail on a requirement row
# that names a missing function, a file as a function, a missing property or
# test, and on a tagged test that no row names; and pass on a correct row.
set -u
here=$(cd "$(dirname "$0")" && pwd)
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
mkdir -p "$t/spec" "$t/src" "$t/tests/unit" "$t/wp"
git -C "$t" init -q
cat > "$t/src/a.c" <<'C'
/* The limiter. [SR-01] */
int limit(int x)
{
    return x > 3 ? 3 : x;
}
C
cat > "$t/tests/unit/test_a.c" <<'C'
static void test_SR_01_limit(void **state) { (void)state; }
static void test_SR_01_untraced(void **state) { (void)state; }
C
printf '# m\tf\tp\tids\nctl\tlimit\tSR_01_bound\tSR-01\n' > "$t/spec/properties.tsv"
echo '{"wp:functions": {"limit": {"limit_ensures_SR_01_bound": {"wp:main": {"total": 1, "valid": 1}}}}}' \
  > "$t/wp/ctl.json"
row() {
    printf '| ID | R | Code | ACSL | Tests |\n|---|---|---|---|---|\n| SR-01 | limit | %s | %s | %s |\n' \
      "$1" "$2" "$3" > "$t/spec/requirements.md"
}
fail=0
expect() { # expect RC PATTERN: run tracematrix.py, check its exit code and output
    out=$(python3 "$here/tracematrix.py" --root "$t" --wp "$t/wp" 2>&1); rc=$?
    if [ "$rc" != "$1" ] || ! grep -q -- "$2" <<<"$out"; then
        echo "trace selftest FAILED: wanted exit $1 and '$2', got $rc:"; echo "$out"; fail=1
    fi
}
row '`limit`' '`limit: SR_01_bound`' '`test_SR_01_limit`, `test_SR_01_untraced`'
expect 0 "0 error(s)"
row '`limit`, `lmit`' '`limit: SR_01_bound`' '`test_SR_01_limit`, `test_SR_01_untraced`'
expect 1 "code \`lmit\`: no such function"
row '`a.c`, `limit`' '`limit: SR_01_bound`' '`test_SR_01_limit`, `test_SR_01_untraced`'
expect 1 "code \`a.c\` is a file, not a function"
row '`limit`' '`limit: SR_01_bond`' '`test_SR_01_limit`, `test_SR_01_untraced`'
expect 1 "property \`limit: SR_01_bond\`: no such property"
row '`limit`' '`limit: SR_01_bound`' '`test_SR_01_limit`'
expect 1 "does not name the test \`test_SR_01_untraced\`"
row '' '`limit: SR_01_bound`' '`test_SR_01_limit`, `test_SR_01_untraced`'
expect 1 "does not name the function \`limit\` whose comment carries SR-01"
row '`limit`' '' '`test_SR_01_limit`, `test_SR_01_nope`, `test_SR_01_untraced`'
expect 1 "test \`test_SR_01_nope\`: no such test function"
[ $fail = 0 ] && echo "trace selftest: 7 cases as expected"
exit $fail
