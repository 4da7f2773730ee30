#!/usr/bin/env python3
"""grid.py [--reduced] [--out DIR] [--check FILE] -- the FMEA fault grid (make faults).

Every injectable fault of sim_faults_t (its fields are read from
src/sim/scenario.h, so a new fault joins the grid by itself) is injected
into the abs=on base scenarios of the grid, at each onset time, and run in
closed loop with `skidproof campaign`. Per run the grid records the stop
distance against the same scenario without the fault, whether and when the
fault was annunciated (a fault discrete or antiskid inop at or after the
onset) and the closed-loop requirement monitors' violations. Written to
DIR/faults.csv (default build/faults).

  full grid:    dry, wet and snow x onsets 0.5 s (before touchdown) and 5 s
  --reduced:    wet x 5 s (make check: one run per fault)

--check FILE compares each run with the reviewed expectation of
tools/faults/expected.tsv (fault, runway, onset, annunciated yes/no, the
largest stop-distance ratio to the fault-free run, or "no-stop" where the
aircraft is expected not to stop): exit 1 on any difference, so that a
change in how the unit handles a failure mode is seen and reviewed.
"""
import argparse
import csv
import json
import os
import re
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BIN = os.path.join(ROOT, "build", "skidproof")
BASES = {"dry": "dry_on.ini", "wet": "wet_on.ini", "snow": "snow_on.ini"}


def fault_fields():
    """The fields of sim_faults_t, in declaration order."""
    with open(os.path.join(ROOT, "src", "sim", "scenario.h"), encoding="utf-8") as fp:
        text = fp.read()
    body = re.search(r"typedef struct sim_faults \{(.*?)\} sim_faults_t;", text, re.S).group(1)
    return re.findall(r"double (\w+_time_s);", body)


def write_scenario(path, base, name, fault, onset):
    with open(os.path.join(ROOT, "scenarios", base), encoding="utf-8") as fp:
        text = fp.read()
    text = re.sub(r"(?m)^name\s*=.*\n", "", text)
    text = text.replace("[scenario]\n", f"[scenario]\nname = {name}\n", 1)
    if fault:
        text += f"\n[faults]\n{fault} = {onset}\n"
    with open(path, "w", encoding="utf-8") as fp:
        fp.write(text)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--reduced", action="store_true")
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "faults"))
    ap.add_argument("--check", default="")
    args = ap.parse_args()
    runways = ["wet"] if args.reduced else ["dry", "wet", "snow"]
    onsets = [5.0] if args.reduced else [0.5, 5.0]
    scen = os.path.join(args.out, "scenarios")
    shutil.rmtree(args.out, ignore_errors=True)
    os.makedirs(scen)
    runs = []
    for rw in runways:
        write_scenario(os.path.join(scen, f"{rw}_nofault.ini"), BASES[rw], f"{rw}_nofault", None, None)
        for fault in fault_fields():
            for t in onsets:
                name = f"{rw}_{fault[:-len('_time_s')]}_{str(t).replace('.', 'p')}"
                write_scenario(os.path.join(scen, name + ".ini"), BASES[rw], name, fault, t)
                runs.append((rw, fault, t, name))
    res = subprocess.run([BIN, "campaign", scen, "--out", os.path.join(args.out, "runs")],
                         capture_output=True, text=True)
    if res.returncode not in (0, 1):  # 1: some run reported a failure (shown in the grid)
        sys.exit(f"faults: campaign failed ({res.returncode}): {res.stderr[-400:]}")

    def summary(name):
        with open(os.path.join(args.out, "runs", name, "summary.json"), encoding="utf-8") as fp:
            return json.load(fp)

    rows = []
    for rw, fault, t, name in runs:
        base = summary(f"{rw}_nofault")
        s = summary(name)
        a = s["annunciation"]
        ratio = s["stop_distance_m"] / base["stop_distance_m"] if s["stopped"] else None
        rows.append({"fault": fault[:-len("_time_s")], "runway": rw, "onset_s": t,
                     "stopped": int(bool(s["stopped"])), "stop_distance_m": round(s["stop_distance_m"], 1),
                     "ratio_to_nofault": "" if ratio is None else round(ratio, 3),
                     "annunciated": int(a["latency_s"] >= 0),
                     "latency_s": round(a["latency_s"], 3) if a["latency_s"] >= 0 else -1,
                     "faults_seen": a["faults_seen"],
                     "locked_wheel_time_s": round(s["locked_wheel_time_s"], 3),
                     "violations": " ".join(v["id"] if isinstance(v, dict) else str(v)
                                            for v in s["violations"])})
    out_csv = os.path.join(args.out, "faults.csv")
    with open(out_csv + ".tmp", "w", newline="", encoding="utf-8") as fp:
        w = csv.DictWriter(fp, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    os.replace(out_csv + ".tmp", out_csv)
    print(f"faults: {len(rows)} runs ({len(fault_fields())} faults x {len(runways)} runways x "
          f"{len(onsets)} onsets) -> {out_csv}")
    if not args.check:
        return 0
    want = {}
    with open(args.check, encoding="utf-8") as fp:
        for lineno, line in enumerate(fp, 1):
            if line.startswith("#") or not line.strip():
                continue
            c = line.rstrip("\n").split("\t")
            if len(c) != 5:
                sys.exit(f"{args.check}:{lineno}: expected 5 tab-separated columns, got {len(c)}")
            want[(c[0], c[1], float(c[2]))] = (c[3], c[4], lineno)
    bad = 0
    for r in rows:
        key = (r["fault"], r["runway"], r["onset_s"])
        if key not in want:
            print(f"faults: {key}: no reviewed expectation in {args.check}", file=sys.stderr)
            bad += 1
            continue
        ann, limit, lineno = want[key]
        got_ann = "yes" if r["annunciated"] else "no"
        if ann != got_ann:
            print(f"{args.check}:{lineno}: {key}: annunciated {got_ann}, expected {ann}", file=sys.stderr)
            bad += 1
        if limit == "no-stop":
            if r["stopped"]:
                print(f"{args.check}:{lineno}: {key}: stopped, expected no stop", file=sys.stderr)
                bad += 1
        elif not r["stopped"] or r["ratio_to_nofault"] > float(limit):
            print(f"{args.check}:{lineno}: {key}: ratio {r['ratio_to_nofault'] or 'no stop'}, "
                  f"expected at most {limit}", file=sys.stderr)
            bad += 1
    print(f"faults: {len(rows) - bad}/{len(rows)} runs as reviewed ({args.check})")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
