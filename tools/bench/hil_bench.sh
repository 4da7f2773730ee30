#!/bin/sh
# hil_bench.sh BIN [SECONDS] -- make bench-hil.
# Runs tests/bench/hil_60s.ini in real-time mode (pace 1, 2 ms periods)
# against `skidproof unit` over each transport: a Unix socket, TCP on
# loopback, and a serial line (a pty pair at 921600 baud, each frame held
# for its line time). Prints per transport the period jitter and the unit
# response time (p50, p99, max, us) and the missed deadlines from the
# run's summary.json, with `jitter_p99_us: X` and `response_p99_us: Y`
# lines; the same text goes to build/reports/bench-hil.txt. SECONDS (the
# scenario's max_time_s, default 60) shortens it for a smoke run.
# Measured, never asserted: a loaded machine shows in the figures.
set -eu
bin=${1:?usage: hil_bench.sh BIN [SECONDS]}
secs=${2:-60}
out=build/reports/bench-hil.txt
work=$(mktemp -d "${TMPDIR:-/tmp}/skidproof-hil.XXXXXX")
unit_pid=
cleanup() {
    if [ -n "$unit_pid" ]; then kill "$unit_pid" 2>/dev/null || true; fi
    rm -rf "$work"
}
trap cleanup EXIT INT TERM
mkdir -p "$(dirname "$out")"
port=$((30000 + $$ % 20000))
{
    echo "bench-hil: $(date -u +%Y-%m-%dT%H:%M:%SZ), $(git rev-parse --short HEAD 2>/dev/null || echo '?'), $(nproc) cores, ${secs} s of real time per transport"
} > "$work/report"
for t in unix tcp serial; do
    case $t in
        unix) listen="unix:$work/unit.sock"; addr="$work/unit.sock"; extra="" ;;
        tcp) listen="tcp:127.0.0.1:$port"; addr="127.0.0.1:$port"; extra="" ;;
        serial) listen="serial:$work/unit.tty"; addr="$work/unit.tty"; extra="baud = 921600" ;;
    esac
    sed "s/^max_time_s = .*/max_time_s = $secs/" tests/bench/hil_60s.ini > "$work/$t.ini"
    # lost_after at its maximum: the bench measures the whole minute, a
    # run of missed deadlines shows in the counts instead of ending it
    printf '\n[external]\ntransport = %s\naddress = %s\nmode = realtime\nlost_after = 1000\n%s\n' \
        "$t" "$addr" "$extra" >> "$work/$t.ini"
    if [ "$t" = serial ]; then
        "$bin" unit --listen "$listen" --baud 921600 --sessions 1 2> "$work/unit-$t.log" &
    else
        "$bin" unit --listen "$listen" --sessions 1 2> "$work/unit-$t.log" &
    fi
    unit_pid=$!
    "$bin" run "$work/$t.ini" > "$work/$t.json"
    wait "$unit_pid" || true
    unit_pid=
    jq -r --arg t "$t" '.external as $x |
        "\($t): periods \($x.periods), missed_deadlines \($x.missed_deadlines), max_consecutive_misses \($x.max_consecutive_misses), bench_overruns \($x.bench_overruns), unit_lost \($x.unit_lost)",
        "\($t): jitter_us p50 \($x.jitter_us.p50) p99 \($x.jitter_us.p99) max \($x.jitter_us.max)",
        "\($t): response_us p50 \($x.response_us.p50) p99 \($x.response_us.p99) max \($x.response_us.max)",
        "\($t) jitter_p99_us: \($x.jitter_us.p99)",
        "\($t) response_p99_us: \($x.response_us.p99)"' "$work/$t.json" >> "$work/report"
done
cat "$work/report"
cp "$work/report" "$out.tmp" && mv "$out.tmp" "$out"
