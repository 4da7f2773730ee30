#!/bin/sh
# mc_rate.sh BIN [SAMPLES] [JOBS] -- make bench-mc.
# Wall time of `skidproof mc mc/landing_dispersion.ini --samples SAMPLES`
# (default 1000) with JOBS workers (default: the command's own default, the
# online cores), each sample a full landing with its ideal reference run.
# Prints mc_samples_per_s and the figures it comes from; measured, never
# asserted (another job on the machine lowers it).
set -eu
bin=${1:?usage: mc_rate.sh BIN [SAMPLES] [JOBS]}
samples=${2:-1000}
jobs=${3:-}
work=$(mktemp -d "${TMPDIR:-/tmp}/skidproof-bench-mc.XXXXXX")
trap 'rm -rf "$work"' EXIT INT TERM
now() { date +%s.%N; }
t0=$(now)
if [ -n "$jobs" ]; then
    "$bin" mc mc/landing_dispersion.ini --samples "$samples" --seed 1 --quiet -j "$jobs" \
        --out "$work/out" > /dev/null
else
    "$bin" mc mc/landing_dispersion.ini --samples "$samples" --seed 1 --quiet \
        --out "$work/out" > /dev/null
fi
t1=$(now)
wall=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }')
printf 'mc_samples: %d (mc/landing_dispersion.ini, seed 1)\n' "$samples"
printf 'mc_jobs: %s\n' "${jobs:-default ($(getconf _NPROCESSORS_ONLN) online cores)}"
printf 'mc_wall_s: %s\n' "$wall"
printf 'mc_samples_per_s: %s\n' "$(awk -v n="$samples" -v w="$wall" 'BEGIN { printf "%.1f", n / w }')"
