#!/usr/bin/env python3
"""wp_merge_parts.py MODULE REPORT_DIR MODE PART...

A WP module may be proved by several Frama-C runs ("parts", each over a
subset of its functions, with the simplifier settings that are fastest for
them) so that `make -j2` runs them on both cores. Each part leaves
REPORT_DIR/MODULE.PART.json (WP's JSON report), MODULE.PART.MODE.log (its
console) and MODULE.PART.MODE.rc (Frama-C's exit code). This merges them
into the files a single run would have left: MODULE.json, MODULE.MODE.log
(the parts' logs, one after the other) and MODULE.MODE.rc (the worst exit
code); the summary tools then read those.

Exit 1 if a part left no report, or if two parts report the same goal (the
parts must split the functions, not share them)."""
import json
import os
import sys


def add_counts(dst, src):
    """Sums WP's per-prover counters ({"total": n, "valid": n, ...})."""
    for prover, counts in src.items():
        if not isinstance(counts, dict):
            continue
        slot = dst.setdefault(prover, {})
        for key, val in counts.items():
            if key == "rank":
                slot[key] = max(slot.get(key, 0), val)
            elif isinstance(val, (int, float)):
                slot[key] = slot.get(key, 0) + val


def merge_goals(dst, src, where, part):
    """Unions {section: {goal: result}} maps; a goal in two parts is an error."""
    for section, goals in src.items():
        mine = dst.setdefault(section, {})
        for goal, res in goals.items():
            if goal in mine and goal != "wp:section":
                sys.exit(f"wp_merge_parts: goal {goal} ({where} {section}) is in two parts "
                         f"(second: {part})")
            mine[goal] = res


def main(argv):
    if len(argv) < 5:
        sys.exit(__doc__)
    module, rdir, mode, parts = argv[1], argv[2], argv[3], argv[4:]
    merged = {"wp:global": {}, "wp:axiomatics": {}, "wp:functions": {}}
    logs, worst_rc = [], 0
    for part in parts:
        stem = f"{rdir}/{module}.{part}"
        try:
            rc = int(open(f"{stem}.{mode}.rc").read().split()[0])
        except (OSError, ValueError, IndexError):
            rc = 1
        worst_rc = max(worst_rc, rc)
        try:
            logs.append(open(f"{stem}.{mode}.log", encoding="utf-8", errors="replace").read())
        except OSError:
            logs.append(f"[{module}.{part}] no log\n")
        try:
            rep = json.load(open(f"{stem}.json"))
        except (OSError, ValueError):
            print(f"proof-{module}: part {part} left no WP report (frama-c exit {rc}); "
                  f"see {stem}.{mode}.log", file=sys.stderr)
            worst_rc = max(worst_rc, 1)
            continue
        add_counts(merged["wp:global"], rep.get("wp:global", {}))
        merge_goals(merged["wp:axiomatics"], rep.get("wp:axiomatics", {}), "axiomatic", part)
        merge_goals(merged["wp:functions"], rep.get("wp:functions", {}), "function", part)
    # written to temporary files first: a reader never sees half a report
    out = f"{rdir}/{module}.json"
    with open(out + ".tmp", "w") as fh:
        json.dump(merged, fh, indent=1)
    os.replace(out + ".tmp", out)
    log = f"{rdir}/{module}.{mode}.log"
    with open(log + ".tmp", "w") as fh:
        fh.write("".join(logs))
    os.replace(log + ".tmp", log)
    with open(f"{rdir}/{module}.{mode}.rc", "w") as fh:
        fh.write(f"{worst_rc}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
