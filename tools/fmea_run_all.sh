#!/bin/sh
# Runs every scenario of scenarios/fmea/ one at a time and evaluates the hazard
# monitors of spec/hazards.md on each trace (tools/fmea_trace_metrics.py).
# Usage: tools/fmea_run_all.sh OUTDIR   (after make all)
# Writes OUTDIR/<name>/{summary.json,trace.csv}, OUTDIR/metrics.jsonl (one JSON
# object per scenario) and OUTDIR/table.md (the table of spec/fmea.md, appendix A).
set -eu
out=${1:?usage: tools/fmea_run_all.sh OUTDIR}
mkdir -p "$out"
: > "$out/metrics.jsonl"
for f in scenarios/fmea/*.ini; do
    n=$(basename "$f" .ini)
    # a parameter set the unit refuses at load (SR-11, exit 2) is a row of
    # its own: the refusal is the measured outcome
    rc=0
    ./build/skidproof run "$f" --out "$out/$n" > /dev/null 2> "$out/$n.err" || rc=$?
    if [ "$rc" -eq 2 ]; then
        python3 -c 'import json, sys; print(json.dumps({"scenario": sys.argv[1], "refused": open(sys.argv[2]).read().strip()}))' \
            "$n" "$out/$n.err" >> "$out/metrics.jsonl"
        continue
    fi
    [ "$rc" -eq 0 ] || { cat "$out/$n.err" >&2; exit "$rc"; }
    python3 tools/fmea_trace_metrics.py "$f" "$out/$n" >> "$out/metrics.jsonl"
done
python3 - "$out/metrics.jsonl" > "$out/table.md" <<'PY'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1], encoding="utf-8")]
print("| scenario file (scenarios/fmea/) | abs | stop m | stopped | / ideal | lock s | lock hi-mu max s | faults (first row, s) | inop from s | withheld max s | withheld total s |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for r in rows:
    if "refused" in r:
        print("| `%s.ini` | on | refused at load (SR-11) | - | - | - | - | - | - | - | - |" % r["scenario"])
        continue
    stopped = "yes" if r["stopped"] else "no (%.1f m/s at %.0f s)" % (r["end_speed_mps"], r["stop_time_s"] + r["td_s"])
    print("| `%s.ini` | %s | %.1f | %s | %s | %s | %s | %s | %s | %s | %s |" % (
        r["scenario"], r["abs"], r["stop_m"], stopped, "%.3f" % r["on_ideal"] if r["on_ideal"] else "-",
        r["lock_s"], r["lock03_himu_max_s"], r["faults"].replace("+", ", ").replace("@", " "),
        r["inop_first_s"] if r["inop_first_s"] is not None else "-",
        r["nobrake_max_s"] if r["abs"] != "ideal" else "n/a", r["nobrake_s"] if r["abs"] != "ideal" else "n/a"))
PY
