#!/bin/sh
# campaign_speedup.sh BIN [MIN_SECONDS] -- make bench-campaign.
# Wall time of `campaign -j 1` over `campaign -j 2` on the default campaign
# (scenarios/*.ini). The set is copied up to the campaign's 256-file limit
# and the campaign repeated until the -j 1 passes last at least MIN_SECONDS
# (default 20 s), so that start-up and the last straggler do not dominate;
# -j 2 then runs the same number of passes. Prints campaign_speedup_j2 and
# both wall times; measured, never asserted.
set -eu
bin=${1:?usage: campaign_speedup.sh BIN [MIN_SECONDS]}
min_s=${2:-20}
work=$(mktemp -d "${TMPDIR:-/tmp}/skidproof-bench.XXXXXX")
trap 'rm -rf "$work"' EXIT INT TERM
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", b - a }'; }
per=$(ls scenarios/*.ini | wc -l)
copies=$((256 / per))
mkdir -p "$work/in"
k=1
while [ "$k" -le "$copies" ]; do
    for f in scenarios/*.ini; do cp "$f" "$work/in/r${k}_$(basename "$f")"; done
    k=$((k + 1))
done
runs=$((copies * per))
# -j 1 passes until MIN_SECONDS; a failed campaign stops the benchmark
passes=0
t0=$(now)
while :; do
    "$bin" campaign "$work/in" -j 1 --quiet --out "$work/j1" > /dev/null
    passes=$((passes + 1))
    j1=$(elapsed "$t0" "$(now)")
    if awk -v j="$j1" -v m="$min_s" 'BEGIN { exit !(j >= m) }'; then
        break
    fi
done
t0=$(now)
k=0
while [ "$k" -lt "$passes" ]; do
    "$bin" campaign "$work/in" -j 2 --quiet --out "$work/j2" > /dev/null
    k=$((k + 1))
done
j2=$(elapsed "$t0" "$(now)")
if ! cmp -s "$work/j1/campaign.csv" "$work/j2/campaign.csv"; then
    echo "bench-campaign: -j 2 and -j 1 results differ" >&2
    exit 1
fi
printf 'campaign_runs: %d per pass (%d copies of scenarios/), %d passes\n' "$runs" "$copies" "$passes"
printf 'campaign_wall_j1_s: %s\n' "$j1"
printf 'campaign_wall_j2_s: %s\n' "$j2"
printf 'campaign_speedup_j2: %s\n' "$(awk -v a="$j1" -v b="$j2" 'BEGIN { printf "%.2f", a / b }')"
printf 'online_cores: %s\n' "$(getconf _NPROCESSORS_ONLN)"
