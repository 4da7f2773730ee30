#!/bin/sh
# campaign_speedup.sh BIN [MIN_SECONDS] -- make bench-campaign.
# Wall time of `campaign -j 1` over `campaign -j 2` on the default campaign
# (scenarios/*.ini), repeated until one -j 1 pass lasts at least MIN_SECONDS
# (default 20 s) so that start-up and the last straggler do not dominate.
# Prints campaign_speedup_j2 and both wall times; measured, never asserted.
set -eu
bin=${1:?usage: campaign_speedup.sh BIN [MIN_SECONDS]}
min_s=${2:-20}
work=$(mktemp -d "${TMPDIR:-/tmp}/skidproof-bench.XXXXXX")
trap 'rm -rf "$work"' EXIT INT TERM
now() { date +%s.%N; }
copies=1
while :; do
    rm -rf "$work/in" "$work/j1" && mkdir -p "$work/in"
    k=1
    while [ "$k" -le "$copies" ]; do
        for f in scenarios/*.ini; do cp "$f" "$work/in/r${k}_$(basename "$f")"; done
        k=$((k + 1))
    done
    t0=$(now)
    "$bin" campaign "$work/in" -j 1 --quiet --out "$work/j1" > /dev/null || true
    t1=$(now)
    j1=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }')
    if awk -v j="$j1" -v m="$min_s" 'BEGIN { exit !(j >= m) }'; then
        break
    fi
    # scale up from the measured pass (at least double), then measure again
    copies=$(awk -v c="$copies" -v j="$j1" -v m="$min_s" \
        'BEGIN { n = int(c * m * 1.2 / (j + 0.001)) + 1; if (n < 2 * c) n = 2 * c; print n }')
done
runs=$(ls "$work/in" | wc -l)
t0=$(now)
"$bin" campaign "$work/in" -j 2 --quiet --out "$work/j2" > /dev/null || true
t1=$(now)
j2=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }')
if ! cmp -s "$work/j1/campaign.csv" "$work/j2/campaign.csv"; then
    echo "bench-campaign: -j 2 and -j 1 results differ" >&2
    exit 1
fi
printf 'campaign_runs: %d (%d copies of scenarios/)\n' "$runs" "$copies"
printf 'campaign_wall_j1_s: %.2f\n' "$j1"
printf 'campaign_wall_j2_s: %.2f\n' "$j2"
printf 'campaign_speedup_j2: %s\n' "$(awk -v a="$j1" -v b="$j2" 'BEGIN { printf "%.2f", a / b }')"
printf 'online_cores: %s\n' "$(getconf _NPROCESSORS_ONLN)"
