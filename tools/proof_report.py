#!/usr/bin/env python3
"""proof_report.py REPORT_DIR -- merged proof report of every module.

Reads REPORT_DIR/<module>.goals.json (written by every module's gate,
tools/proof_report_module), eva.json, the run times (time.proof, time.replay) and the
tool versions (tools/proof_versions.sh), and writes all.json, all.csv and
summary.md. Exit 1 if any goal of any module is not proved or an Eva alarm
has no justification."""
import csv, glob, json, os, re, subprocess, sys

d = sys.argv[1]
here = os.path.dirname(os.path.abspath(__file__))

modules, goals = [], []
for f in sorted(glob.glob(f"{d}/*.goals.json")):
    m = json.load(open(f))
    goals += m.pop("goals")
    modules.append(m)

eva = None
try:
    eva = json.load(open(f"{d}/eva.json"))
except (OSError, ValueError):
    pass

def read_int(name):
    try:
        return int(open(f"{d}/{name}").read().split()[0])
    except (OSError, ValueError, IndexError):
        return None

timing = {"proof_from_scratch_s": read_int("time.proof"),
          "replay_s": read_int("time.replay"),
          "targets": {"proof_from_scratch_s": 300, "replay_s": 60}}
vfile = f"{d}/versions.json"
subprocess.run([f"{here}/proof_versions.sh", vfile], stdout=subprocess.DEVNULL)
versions = json.load(open(vfile)) if os.path.exists(vfile) else []

bad = [g for g in goals if g["status"] not in ("valid", "passed")]
unjust = [a for a in (eva or {}).get("alarms", []) if not a.get("justification")]
json.dump({"versions": versions, "timing": timing, "modules": modules, "eva": eva,
           "goals": goals}, open(f"{d}/all.json", "w"), indent=1)
cols = ["module", "model", "function", "property", "id", "kind", "prover", "time_s",
        "status", "mode"]
with open(f"{d}/all.csv", "w", newline="") as fh:
    w = csv.writer(fh)
    w.writerow(cols)
    for g in goals:
        w.writerow([g.get(c, "") for c in cols])

L = ["# Proof summary", ""]
L.append("| module | model | goals proved | smoke tests passed | cache mode | time (s) |")
L.append("|---|---|---|---|---|---|")
for m in modules:
    L.append(f"| {m['module']} | {m['model']} | {m['goals_valid']}/{m['goals_total']} | "
             f"{m['smoke_passed']}/{m['smoke_total']} | {m['cache_mode']} | {m['time_s']} |")
if eva:
    L.append(f"| eva | abstract interpretation (sound for IEEE doubles) | "
             f"{len(eva['alarms'])} alarms, {len(unjust)} unjustified | - | none | {eva['time_s']} |")
L += ["", "Models: *IEEE float (default)* is WP's sound rounding model; "
      "*typed+real (fallback)* treats doubles as reals (no rounding, no overflow): it backs "
      "functional intent only, the floating-point errors are covered by the IEEE module "
      "and by Eva.", ""]
t = timing
L.append(f"Timings: `make -j2 proof` from an empty cache: "
         f"{str(t['proof_from_scratch_s']) + ' s' if t['proof_from_scratch_s'] is not None else 'not measured in this report'} "
         f"(target 300 s); `make proof-replay`: "
         f"{str(t['replay_s']) + ' s' if t['replay_s'] is not None else 'not measured in this report'} (target 60 s).")
L += ["", "| tool | pinned | installed | match |", "|---|---|---|---|"]
for v in versions:
    L.append(f"| {v['tool']} | {v['pinned']} | {v['installed']} | {'yes' if v['match'] else 'NO'} |")
if eva:
    L += ["", "## Eva alarms", "", "| location | alarm | justification |", "|---|---|---|"]
    for a in eva["alarms"]:
        L.append(f"| {a['location']} | `{a['alarm']}` | {a['justification'] or '**none**'} |")
L += ["", "## Goals by function", "", "| module | function | goals | proved | replayed | ids |",
      "|---|---|---|---|---|---|"]
agg = {}
for g in goals:
    k = (g["module"], g["function"])
    a = agg.setdefault(k, [0, 0, 0, set()])
    a[0] += 1
    a[1] += g["status"] in ("valid", "passed")
    a[2] += g["mode"].startswith("replayed")
    if g["id"]:
        a[3].add(g["id"])
for (m, f), a in sorted(agg.items()):
    L.append(f"| {m} | {f} | {a[0]} | {a[1]} | {a[2]} | {' '.join(sorted(a[3]))} |")
if bad:
    L += ["", "## NOT PROVED", ""] + [f"- {g['module']} {g['function']} {g['goal']}" for g in bad]
L.append("")
L.append("Per goal (module, function, property, ID, prover, time, status, mode): all.csv / all.json.")
open(f"{d}/summary.md", "w").write("\n".join(L) + "\n")
print(f"proof report: {len(goals) - len(bad)}/{len(goals)} goals and smoke tests proved "
      f"in {len(modules)} WP modules; eva {len((eva or {}).get('alarms', []))} alarms "
      f"({len(unjust)} unjustified); {d}/summary.md")
sys.exit(1 if bad or unjust else 0)
