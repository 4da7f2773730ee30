#!/bin/bash
# render_check_selftest.sh -- tools/evidence/render_check.py must fail on a
# page with a raw Markdown table (also with smart dashes), a missing image, a file that is not an
# image and a figure without a caption, naming each; and pass on a good page
# (a table, a captioned PNG figure, an inline PNG). Two chromium runs.
set -u
here=$(cd "$(dirname "$0")" && pwd)
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
mkdir -p "$t/good/fig" "$t/bad/fig"
# a valid 1x1 PNG
png='iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mNkYPhfDwAChwGA60e6kgAAAABJRU5ErkJggg=='
echo "$png" | base64 -d > "$t/good/fig/a.png"
echo "$png" | base64 -d > "$t/bad/fig/a.png"
echo 'not a png' > "$t/bad/fig/text.png"
cat > "$t/good/index.html" <<'H'
<!DOCTYPE html><html><head><title>good</title></head><body>
<table><tr><th>a</th><th>b</th></tr><tr><td>1</td><td>2</td></tr></table>
<figure><img src="fig/a.png" alt="a"><figcaption>a</figcaption></figure>
<p><img src="fig/a.png" alt="inline"></p>
<pre><code>| quoted | in code |</code></pre>
</body></html>
H
cat > "$t/bad/evidence.md" <<'M'
text
| a | b |
|---|---|
M
cat > "$t/bad/index.html" <<'H'
<!DOCTYPE html><html><head><title>bad</title></head><body>
<p>text
| a | b |
|---|---|</p>
<p>as pandoc's smart dashes render a rule row: |&mdash;|&mdash;|</p>
<p><img src="fig/missing.png" alt="gone"> <img src="fig/text.png" alt="text"></p>
<figure><img src="fig/a.png" alt=""></figure>
</body></html>
H
fail=0
run() { # run DIR: the check's exit code and output, one chromium run a page
    out=$(python3 "$here/render_check.py" "$t/$1/index.html" 2>&1); rc=$?
}
expect() { # expect RC PATTERN DIR, on the output of the last run
    if [ "$rc" != "$1" ] || ! grep -qF -- "$2" <<<"$out"; then
        echo "render-selftest: FAIL $3: expected exit $1 and '$2', got exit $rc:"; echo "$out"
        fail=1
    fi
}
run good
expect 0 '0 problem(s)' good
run bad
expect 1 'raw Markdown table text (evidence.md:2,3): | a | b | |---|---|' bad
expect 1 'raw Markdown table text: |—|—|' bad
expect 1 "<img src='fig/missing.png'>: missing file" bad
expect 1 "fig/text.png is neither a PNG nor an SVG" bad
expect 1 "<figure> of 'fig/a.png' has no caption" bad
[ "$fail" = 0 ] && echo "render-selftest: render_check.py fails on the broken page and passes the good one"
exit "$fail"
