#!/usr/bin/env python3
"""staleness.py [RECORD] -- make report-check's gate on the mutation record.

Fails (exit 1) when the record (default reports/mutants/mutants.json) is
missing, was made from other controller sources than the working tree's
(the SHA-256 of src/controller and spec/*.h that run_mutants.py stores), or
records a non-equivalent mutant that survived. Run `make mutants` (about
an hour on two cores) and commit the record after changing the unit.
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import run_mutants  # noqa: E402


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(run_mutants.ROOT, "reports", "mutants",
                                                              "mutants.json")
    try:
        with open(path, encoding="utf-8") as fp:
            rec = json.load(fp)
    except (OSError, ValueError) as e:
        print(f"mutants: {path}: no usable record ({e}); run make mutants", file=sys.stderr)
        return 1
    now = run_mutants.sources_hash(run_mutants.ROOT)
    if rec.get("controller_sources_sha256") != now:
        print(f"mutants: {path} is stale: made at {rec.get('commit', '?')[:12]} from other controller "
              f"sources (src/controller, spec/*.h changed since); run make mutants", file=sys.stderr)
        return 1
    survived = [r["id"] for r in rec.get("results", []) if r.get("verdict") not in ("killed", "equivalent")]
    if survived:
        print(f"mutants: {path}: not killed: {', '.join(survived)}", file=sys.stderr)
        return 1
    print(f"mutants: record current ({rec['killed']}/{rec['mutants'] - rec['equivalent']} non-equivalent "
          f"killed, {rec['killed_by_proof']} by proof, {rec['equivalent']} equivalent)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
