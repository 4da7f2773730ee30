#!/bin/bash
# run_campaign.sh MODE SECONDS BUILD_DIR WORK_DIR NAME...
#   campaign: fuzz each harness SECONDS (one job at a time, 2 shared cores),
#             new inputs into WORK_DIR/NAME (committed corpus read too),
#             crashes into fuzz/crashes/NAME/; appends one JSON line per
#             harness to $FUZZ_REPORT_DIR/history.jsonl and rewrites
#             $FUZZ_REPORT_DIR/last_campaign.json (this run + session totals).
#   merge:    minimize fuzz/corpus/NAME + WORK_DIR/NAME with -merge=1 into
#             fuzz/corpus/NAME (files named regress-* are always kept).
#   bench:    exec/s of each harness over its committed corpus (no new
#             inputs kept), $FUZZ_REPORT_DIR/bench.json. Measured, not asserted.
# Per-harness libFuzzer options: fuzz/NAME/NAME.options ([libfuzzer] key =
# value lines, the OSS-Fuzz format), dictionary fuzz/dict/NAME.dict if any.
# FUZZ_REPORT_DIR: where the records go (default build/reports/fuzz; the
# committed reports/fuzz/ changes only through make records).
set -u
mode=$1 secs=$2 bin_dir=$3 work=$4
shift 4
report_dir=${FUZZ_REPORT_DIR:-build/reports/fuzz}
mkdir -p "$report_dir" "$work"
clang_version=$(${FUZZ_CC:-clang-19} --version | head -1)

fuzz_opts() { # NAME -> libFuzzer flags from the options file and dictionary
    local n=$1 f=fuzz/$1/$1.options
    if [ -f "$f" ]; then
        sed -n 's/^[[:space:]]*\([a-z_]*\)[[:space:]]*=[[:space:]]*\([^[:space:]]*\).*/-\1=\2/p' "$f"
    fi
    if [ -f "fuzz/dict/$n.dict" ]; then echo "-dict=fuzz/dict/$n.dict"; fi
}

stat_of() { # KEY LOG
    sed -n "s/^stat::$1:[[:space:]]*\([0-9]*\).*/\1/p" "$2" | tail -1
}

last_status() { # FIELD LOG  (cov / ft from the last status line)
    grep -E '^#[0-9]+' "$2" | tail -1 | sed -n "s/.* $1: \([0-9]*\).*/\1/p"
}

last_execs() { # LOG: total executions (fork mode has no stat:: lines)
    local e; e=$(stat_of number_of_executed_units "$1")
    [ -n "$e" ] || e=$(grep -E '^#[0-9]+' "$1" | tail -1 | sed -n 's/^#\([0-9]*\).*/\1/p')
    echo "${e:-0}"
}

count_crashes() { # DIR
    find "$1" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' \
        -o -name 'oom-*' -o -name 'slow-unit-*' \) 2>/dev/null | wc -l
}

run_campaign() {
    local date; date=$(date -u +%Y-%m-%dT%H:%M:%SZ)
    # The tree the binaries were just built from (make runs us right after):
    # HEAD and the paths under src/ and fuzz/ that differ from it.
    local commit dirty
    commit=$(git rev-parse --short HEAD 2>/dev/null)
    dirty=$(git status --porcelain -- src fuzz 2>/dev/null | awk '{print $2}' | tr '\n' ' ')
    local n
    for n in "$@"; do
        local crash_dir=fuzz/crashes/$n log=$work/$n.log
        mkdir -p "$work/$n" "$crash_dir"
        local before; before=$(count_crashes "$crash_dir")
        local t0; t0=$(date +%s)
        # -fork=1 -ignore_crashes=1: one job (the cores are shared); a crash
        # is saved and counted, and the campaign goes on past it.
        # shellcheck disable=SC2046
        "$bin_dir/$n" $(fuzz_opts "$n") -max_total_time="$secs" -print_final_stats=1 \
            -fork=1 -ignore_crashes=1 -ignore_ooms=0 -ignore_timeouts=0 \
            -artifact_prefix="$crash_dir/" "$work/$n" "fuzz/corpus/$n" > "$log" 2>&1
        local rc=$?
        local t1; t1=$(date +%s)
        local after; after=$(count_crashes "$crash_dir")
        local execs; execs=$(last_execs "$log")
        local span=$((t1 - t0 > 0 ? t1 - t0 : 1))
        jq -cn --arg h "$n" --arg date "$date" --arg clang "$clang_version" \
            --arg commit "$commit" --arg dirty "$dirty" \
            --argjson seconds $((t1 - t0)) --argjson rc $rc \
            --argjson execs "$execs" --argjson eps $((execs / span)) \
            --argjson cov "$(last_status cov "$log")0" --argjson ft "$(last_status ft "$log")0" \
            --argjson corp "$(find "$work/$n" "fuzz/corpus/$n" -type f | wc -l)" \
            --argjson crashes $((after - before)) \
            '{harness:$h, date:$date, clang:$clang, commit:$commit, uncommitted:$dirty,
              seconds:$seconds, execs:$execs,
              exec_per_s:$eps, coverage_edges:($cov/10|floor),
              features:($ft/10|floor), corpus_files:$corp, crashes:$crashes, exit_status:$rc}' \
            >> "$report_dir/history.jsonl"
    done
    # The record covers every harness in the history, not only this run's:
    # a one-harness campaign must not drop the others' totals.
    local all
    all=$(printf '%s\n' "$@" | cat - <(jq -r .harness "$report_dir/history.jsonl") | awk '!seen[$0]++')
    # shellcheck disable=SC2086
    summarize $all
}

summarize() {
    local names; names=$(printf '%s\n' "$@" | jq -R . | jq -sc .)
    local n committed='{}'
    for n in "$@"; do # the committed corpus as it is now (after a merge: minimized)
        committed=$(jq -c --arg n "$n" --argjson f "$(find "fuzz/corpus/$n" -type f 2>/dev/null | wc -l)" \
            --argjson b "$(find "fuzz/corpus/$n" -type f -exec cat {} + 2>/dev/null | wc -c)" \
            '. + {($n): {files: $f, bytes: $b}}' <<< "$committed")
    done
    jq -s --argjson names "$names" --argjson committed "$committed" '
      [ .[] | select(.harness as $h | $names | index($h)) ] as $runs
      | { generated: (now | todate), clang: ($runs[-1].clang),
          harnesses: [ $names[] as $n
            | ($runs | map(select(.harness == $n))) as $r
            | select(($r | length) > 0)
            | ($r[-1]) + { session_total_seconds: ($r | map(.seconds) | add),
                           session_total_execs: ($r | map(.execs) | add),
                           session_total_crashes: ($r | map(.crashes) | add),
                           crash_free_seconds: ($r | map(select(.crashes == 0) | .seconds) | add // 0),
                           crash_free_execs: ($r | map(select(.crashes == 0) | .execs) | add // 0),
                           notes: ($r | map(.note // empty)),
                           committed_corpus: $committed[$n],
                           session_runs: ($r | length) } ] }' \
        "$report_dir/history.jsonl" > "$report_dir/last_campaign.json"
    jq -r '["harness","secs","execs","exec/s","cov","features","corpus","crashes","total_s","total_execs","total_crashes","crash_free_s","crash_free_execs"],
           (.harnesses[] | [.harness, .seconds, .execs, .exec_per_s, .coverage_edges, .features,
                            .corpus_files, .crashes, .session_total_seconds, .session_total_execs,
                            .session_total_crashes, .crash_free_seconds, .crash_free_execs])
           | @tsv' "$report_dir/last_campaign.json" | column -t
    echo "fuzz: $report_dir/last_campaign.json; crashes (if any) in fuzz/crashes/NAME/"
}

run_merge() {
    local n
    for n in "$@"; do
        local out=$work/$n.merged
        rm -rf "$out" && mkdir -p "$out" "$work/$n" "fuzz/corpus/$n"
        # shellcheck disable=SC2046
        "$bin_dir/$n" $(fuzz_opts "$n") -merge=1 "$out" "fuzz/corpus/$n" "$work/$n" \
            > "$work/$n.merge.log" 2>&1 || { echo "merge $n failed (see $work/$n.merge.log)"; return 1; }
        # named regression inputs (regress-*) stay whatever their features
        find "fuzz/corpus/$n" -type f ! -name 'regress-*' -delete
        cp "$out"/* "fuzz/corpus/$n/" 2>/dev/null || true
        echo "merge $n: $(find "fuzz/corpus/$n" -type f | wc -l) files," \
             "$(du -sk "fuzz/corpus/$n" | cut -f1) KiB"
    done
}

run_bench() {
    local n rows=() out=$report_dir/bench${BENCH_TAG:+-$BENCH_TAG}.json
    local build=${BENCH_BUILD:-${BENCH_TAG:-asan+ubsan}}
    for n in "$@"; do
        local tmp=$work/$n.bench log=$work/$n.bench.log
        rm -rf "$tmp" && mkdir -p "$tmp" && cp "fuzz/corpus/$n"/* "$tmp/" 2>/dev/null
        local cmd; cmd="taskset -c 0 $bin_dir/$n $(fuzz_opts "$n" | tr '\n' ' ')-max_total_time=$secs -print_final_stats=1 -artifact_prefix=$work/ $tmp"
        # CPU time too: the cores are shared, and exec per CPU second is the
        # figure that does not depend on what else runs.
        # shellcheck disable=SC2086
        /usr/bin/time -f '%U %S' -o "$work/$n.time" $cmd > "$log" 2>&1
        local cpu; cpu=$(awk '{printf "%.2f", $1 + $2}' "$work/$n.time")
        rows+=("$(jq -cn --arg h "$n" --argjson e "$(stat_of number_of_executed_units "$log")0" \
                 --argjson s "$(stat_of average_exec_per_sec "$log")0" --argjson t "$secs" \
                 --argjson cpu "$cpu" --arg cmd "$cmd" \
                 '{harness:$h, seconds:$t, execs:($e/10|floor), exec_per_s:($s/10|floor),
                   cpu_seconds:$cpu, exec_per_cpu_s:(if $cpu > 0 then ($e/10/$cpu|floor) else null end),
                   command:$cmd}')")
        rm -rf "$tmp"
    done
    printf '%s\n' "${rows[@]}" | jq -s --arg clang "$clang_version" --arg date "$(date -u +%FT%TZ)" \
        --arg build "$build" --arg bin "$bin_dir" \
        '{date:$date, clang:$clang, build:$build, binaries:$bin,
          load_average:"'"$(cut -d' ' -f1-3 /proc/loadavg)"'", note:"one core (taskset -c 0), committed corpus as the start (a copy), no inputs kept; the cores may be shared (see load_average): exec_per_s is wall-clock (libFuzzer), exec_per_cpu_s per CPU second of the fuzzer process; targets abs_step >= 100000, scenario_ini >= 20000 exec/s",
          harnesses:.}' > "$out"
    echo "bench-fuzz ($out); build $build; load average $(cut -d' ' -f1-3 /proc/loadavg):"
    jq -r '["harness","seconds","execs","exec/s","cpu_s","exec/cpu_s"],
           (.harnesses[] | [.harness,.seconds,.execs,.exec_per_s,.cpu_seconds,.exec_per_cpu_s]) | @tsv' \
        "$out" | column -t
    jq -r '.harnesses[] | "  \(.harness): \(.command)"' "$out"
}

case $mode in
    campaign) run_campaign "$@" ;;
    merge) run_merge "$@" ;;
    bench) run_bench "$@" ;;
    summary) summarize "$@" ;;
    *) echo "usage: $0 campaign|merge|bench|summary SECONDS BUILD WORK NAME..." >&2; exit 2 ;;
esac
