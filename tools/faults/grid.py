#!/usr/bin/env python3
"""grid.py [--reduced] [--out DIR] [--check FILE] [--jobs N] -- the FMEA fault grid (make faults).

Every injectable fault of sim_faults_t (its fields are read from
src/sim/scenario.h, so a new fault joins the grid by itself) is injected
into the abs=on base scenarios of the grid, at each injection phase, and run
in closed loop with `skidproof campaign`; so is each combination of COMBOS
(a latent failure with the failure or crew action it matters for, a row
named by its faults joined with "+"). Per run the grid records the stop
distance against the same scenario without the fault, the locked-wheel
time, whether and when the fault was annunciated (a fault discrete or
antiskid inop at or after the onset), the closed-loop requirement monitors'
violations and a verdict against the row's safe state (verdict() below).
Written to DIR/faults.csv (default build/faults); tools/faults/table.py
turns it into DIR/faults.md.

Phases are physical events of the fault-free run of the same runway (its
summary.json and a trace with one row per control period), not fixed times:

  before_touchdown  main-gear touchdown - 0.1 s (gear extended, in the air)
  spin_up           main-gear touchdown + 0.1 s (the wheel spinning up, 2E)
  modulation        the first skid detected at full pedal (the first trace
                    row at or after the pedal reaches its fraction with
                    situation 4E..7E: the unit is cycling the pressure)
  low_speed         the ground speed falls to 10 m/s (interpolated)

  full grid:    dry, damp, wet, snow x the four phases
  --reduced:    wet x the four phases (make check)

--check FILE compares each run with the reviewed expectation of
tools/faults/expected.tsv (fault, runway, phase, annunciated yes/no, the
largest stop-distance ratio to the fault-free run, or "no-stop" where the
aircraft is expected not to stop, and the reviewed state: safe, or open
for a missed safe state that spec/fmea.md lists as an open hazard): exit 1
on any difference or missing row, so that a change in how the unit
handles a failure mode, above all a newly missed safe state, is seen and
reviewed.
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
BASES = {"dry": "dry_on.ini", "damp": "damp_on.ini", "wet": "wet_on.ini", "snow": "snow_on.ini"}
PHASES = ["before_touchdown", "spin_up", "modulation", "low_speed"]
PHASE_DT_S = 0.1          # before/after main-gear touchdown
LOW_SPEED_MPS = 10.0      # "at low speed"
SKID_SITUATIONS = (4, 5, 6, 7)  # 4E/5E skid onset, 6E/7E release
# A fault whose run stops within this factor of the fault-free run, with no
# violation and no annunciation, had no effect worth a safe state; the same
# factor as SYS-01's bound on the nominal stop (spec/hazards.md).
NO_EFFECT_RATIO = 1.10
SYS02_ANNUNCIATE_S = 2.5  # SYS-02: withheld braking annunciated within 2.5 s
# A crew that switches antiskid off 1 s after a failure: faster than any
# annunciation the unit gives for it, so the combinations below measure the
# most that the crew's selection can recover, and so the most that a switch
# stuck armed can take away.
CREW_SWITCH_OFF_S = 1.0
# Combinations with a latent failure (a row of the grid each, named by its
# faults joined with "+"): (name, FM rows, ((sim_faults_t field, delay after
# the phase's onset in s), ...)). A switch stuck armed has no effect while
# the crew selects armed, so injecting it at the phase's onset is the same
# as a latent failure present since before the flight.
COMBOS = [
    # the crew's selection of off is lost
    ("abs_switch_stuck_armed+abs_switch_off", "FM-22+FM-21",
     (("abs_switch_stuck_armed_time_s", 0.0), ("abs_switch_off_time_s", 0.0))),
    # the crew's recovery from a dead wheel sensor, and the same with the
    # switch stuck armed: the difference is what FM-22 takes away
    ("main_sensor_fail+abs_switch_off", "FM-01+FM-21",
     (("main_sensor_fail_time_s", 0.0), ("abs_switch_off_time_s", CREW_SWITCH_OFF_S))),
    ("main_sensor_fail+abs_switch_stuck_armed+abs_switch_off", "FM-01+FM-22",
     (("main_sensor_fail_time_s", 0.0), ("abs_switch_stuck_armed_time_s", 0.0),
      ("abs_switch_off_time_s", CREW_SWITCH_OFF_S))),
    # lost fault discretes hid what the unit annunciates by its fault word
    # alone (a valve stuck closed: BRAKE_PRESSURE, antiskid still armed)
    # until SR-25 drove inop for it; not what it also annunciates by
    # antiskid inop (a dead wheel sensor)
    ("valve_closed+fault_discretes_lost", "FM-26+FM-41",
     (("valve_closed_time_s", 0.0), ("fault_discretes_lost_time_s", 0.0))),
    ("main_sensor_fail+fault_discretes_lost", "FM-01+FM-41",
     (("main_sensor_fail_time_s", 0.0), ("fault_discretes_lost_time_s", 0.0))),
    # the inop line stuck off hides what the unit annunciates by inop alone
    # (a dead wheel sensor also sets WHEEL; SR-25 adds UNIT on the fault word)
    ("main_sensor_fail+inop_stuck_off", "FM-01+FM-39",
     (("main_sensor_fail_time_s", 0.0), ("inop_stuck_off_time_s", 0.0))),
]


def fault_fields():
    """(field, FM row) of sim_faults_t, in declaration order."""
    with open(os.path.join(ROOT, "src", "sim", "scenario.h"), encoding="utf-8") as fp:
        text = fp.read()
    body = re.search(r"typedef struct sim_faults \{(.*?)\} sim_faults_t;", text, re.S).group(1)
    out = []
    for m in re.finditer(r"double (\w+_time_s);\s*/\*(.*?)\*/", body, re.S):
        fm = re.search(r"\b(FM-\d+)\b", m.group(2))
        out.append((m.group(1), fm.group(1) if fm else ""))
    return out


def write_scenario(path, base, name, keys=(), extra=""):
    """keys: ((sim_faults_t field, run time in s), ...) for [faults]."""
    with open(os.path.join(ROOT, "scenarios", base), encoding="utf-8") as fp:
        text = fp.read()
    text = re.sub(r"(?m)^name\s*=.*\n", "", text)
    text = text.replace("[scenario]\n", f"[scenario]\nname = {name}\n", 1)
    text += extra
    if keys:
        text += "\n[faults]\n" + "".join(f"{k} = {round(t, 6)}\n" for k, t in keys)
    with open(path, "w", encoding="utf-8") as fp:
        fp.write(text)


def campaign(scen_dir, out_dir, jobs):
    cmd = [BIN, "campaign", scen_dir, "--out", out_dir, "--quiet"]
    if jobs:
        cmd += ["--jobs", str(jobs)]  # the results do not depend on it
    res = subprocess.run(cmd,
                         capture_output=True, text=True)
    if res.returncode not in (0, 1):  # 1: some run reported a failure (shown in the grid)
        sys.exit(f"faults: campaign {scen_dir} failed ({res.returncode}): {res.stderr[-400:]}")


def read_summary(run_dir):
    with open(os.path.join(run_dir, "summary.json"), encoding="utf-8") as fp:
        return json.load(fp)


def read_trace(run_dir, columns=None):
    """Rows of trace.csv as dicts keyed by the column name without its unit
    (only the named columns, when given: the grid reads many traces)."""
    with open(os.path.join(run_dir, "trace.csv"), encoding="utf-8") as fp:
        rd = csv.reader(fp)
        head = [h.split(" ")[0] for h in next(rd)]
        idx = [(i, h) for i, h in enumerate(head) if columns is None or h in columns]
        return [{h: float(r[i]) for i, h in idx} for r in rd]


LOSS_COLUMNS = ("time_s", "pedal_demand", "main_normal_n", "ground_speed_mps",
                "mu_peak_available", "brake_pressure_pa")


def phase_onsets(summary, trace, pedal_fraction):
    """Onset time of each phase in the fault-free run (s, to the ms)."""
    td = summary["touchdown"]["time_s"]
    onsets = {"before_touchdown": max(0.0, td - PHASE_DT_S), "spin_up": td + PHASE_DT_S}
    for r in trace:
        if r["pedal_demand"] >= pedal_fraction - 1e-9 and int(r["situation"]) in SKID_SITUATIONS:
            onsets["modulation"] = r["time_s"]
            break
    prev = None
    for r in trace:
        if r["ground_speed_mps"] <= LOW_SPEED_MPS and r["time_s"] > td:
            if prev is None:
                onsets["low_speed"] = r["time_s"]
            else:
                w = (prev["ground_speed_mps"] - LOW_SPEED_MPS) / (
                    prev["ground_speed_mps"] - r["ground_speed_mps"])
                onsets["low_speed"] = prev["time_s"] + w * (r["time_s"] - prev["time_s"])
            break
        prev = r
    missing = [p for p in PHASES if p not in onsets]
    if missing:
        sys.exit(f"faults: the fault-free run never reaches phase(s) {', '.join(missing)}")
    return {p: round(onsets[p], 3) for p in PHASES}


def loss_start_s(trace):
    """Start of the first interval of braking withheld for longer than 1 s,
    as SYS-02 states it (src/sim/sys_monitor.c: pedal > 0.5, main gear
    loaded, ground speed > 6 m/s, mu_peak >= 0.1), with the brake pressure
    below 1 MPa (what the brake gets, whatever withheld it); None if none."""
    start = None
    for r in trace:
        w = (r["pedal_demand"] > 0.5 and r["main_normal_n"] > 0.0 and r["ground_speed_mps"] > 6.0
             and r["mu_peak_available"] >= 0.1 and r["brake_pressure_pa"] < 1.0e6)
        if not w:
            start = None
        elif start is None:
            start = r["time_s"]
        elif r["time_s"] - start > 1.0:
            return start
    return None


def verdict(annunciated, latency_s, stopped, ratio, violations):
    """The run against the safe state of its FMEA row (spec/fmea.md). The
    safe states of the rows are all annunciated states (a fault discrete or
    antiskid inop, with manual braking, the antiskid continuing on a fault
    ramp, or an annunciated loss of braking), so a run meets its row when
    the failure has no effect worth one, or is annunciated:
      "no effect"        not annunciated, stopped within NO_EFFECT_RATIO of
                         the fault-free run, no system monitor violated;
      "annunciated"      annunciated, no system monitor violated;
      "annunciated loss" braking lost (SYS-02) and annunciated within
                         SYS-02's 2.5 s of the start of the loss (latency_s
                         is counted from there, see loss_start_s): the stated
                         safe state
                         of the loss rows (FC-02; the model has no alternate
                         brake, so the aircraft may not stop);
      "MISSED"           an effect (no stop, a longer stop, a violation)
                         without annunciation, or a loss annunciated later
                         than 2.5 s.
    Other violations of an annunciated run are appended ("annunciated +
    SYS-05"): hazards the annunciation did not cover."""
    effect = (not stopped) or ratio > NO_EFFECT_RATIO or bool(violations)
    if not annunciated:
        return "MISSED" if effect else "no effect"
    lost = "SYS-02" in violations or not stopped
    if lost and latency_s > SYS02_ANNUNCIATE_S:
        return f"MISSED (loss annunciated {latency_s:.1f} s after it began)"
    rest = [v for v in violations if v != "SYS-02"] if lost else list(violations)
    head = "annunciated loss" if lost else "annunciated"
    return head + (" + " + " ".join(rest) if rest else "")


def pedal_fraction(base):
    with open(os.path.join(ROOT, "scenarios", base), encoding="utf-8") as fp:
        m = re.search(r"(?ms)^\[pedal\].*?^fraction\s*=\s*([0-9.eE+-]+)", fp.read())
    return float(m.group(1)) if m else 1.0  # scenario_default's full pedal


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--reduced", action="store_true")
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "faults"))
    ap.add_argument("--check", default="")
    ap.add_argument("--jobs", type=int, default=0, help="campaign -j (default: its own)")
    args = ap.parse_args()
    runways = ["wet"] if args.reduced else list(BASES)
    # (row name, FM rows, ((field, delay after the onset), ...)): each fault
    # alone, then the combinations
    faults = [(f[:-len("_time_s")], fm, ((f, 0.0),)) for f, fm in fault_fields()] + COMBOS
    shutil.rmtree(args.out, ignore_errors=True)
    free_scen = os.path.join(args.out, "nofault")
    scen = os.path.join(args.out, "scenarios")
    os.makedirs(free_scen)
    os.makedirs(scen)
    # the fault-free runs, with a trace row per period for the phase times
    for rw in runways:
        write_scenario(os.path.join(free_scen, f"{rw}_nofault.ini"), BASES[rw], f"{rw}_nofault",
                       extra="\n[sim]\ntrace_decimation = 1\n")
    campaign(free_scen, os.path.join(args.out, "nofault_runs"), args.jobs)
    free = {}
    onsets = {}
    for rw in runways:
        d = os.path.join(args.out, "nofault_runs", f"{rw}_nofault")
        free[rw] = read_summary(d)
        onsets[rw] = phase_onsets(free[rw], read_trace(d), pedal_fraction(BASES[rw]))
    # one campaign per runway: a campaign takes at most 256 scenario files
    runs = []
    for rw in runways:
        os.makedirs(os.path.join(scen, rw))
        for k, (fault, fm, keys) in enumerate(faults):
            for ph in PHASES:
                # a combination's name would pass the 63 characters of a
                # scenario name: its runs are numbered
                name = f"{rw}_{fault}_{ph}" if len(keys) == 1 else f"{rw}_combo{k}_{ph}"
                write_scenario(os.path.join(scen, rw, name + ".ini"), BASES[rw], name,
                               [(k, onsets[rw][ph] + d) for k, d in keys])
                runs.append((rw, fault, fm, ph, name))
        campaign(os.path.join(scen, rw), os.path.join(args.out, "runs", rw), args.jobs)

    rows = []
    for rw, fault, fm, ph, name in runs:
        base = free[rw]
        s = read_summary(os.path.join(args.out, "runs", rw, name))
        a = s["annunciation"]
        stopped = bool(s["stopped"])
        ratio = s["stop_distance_m"] / base["stop_distance_m"] if stopped else None
        viol = [v["id"] if isinstance(v, dict) else str(v) for v in s["violations"]]
        ann = a["latency_s"] >= 0
        # a loss of braking is annunciated in time when it is within 2.5 s
        # of the loss itself, which may come long after the onset (a leak
        # runs the reservoir dry): measured on the run's trace
        loss_latency = a["latency_s"]
        if ann and ("SYS-02" in viol or not stopped):
            t_loss = loss_start_s(read_trace(os.path.join(args.out, "runs", rw, name),
                                             LOSS_COLUMNS))
            if t_loss is not None:
                loss_latency = max(0.0, a["fault_onset_time_s"] + a["latency_s"] - t_loss)
        rows.append({"fault": fault, "fmea": fm, "runway": rw, "phase": ph,
                     "onset_s": onsets[rw][ph], "stopped": int(stopped),
                     "stop_distance_m": round(s["stop_distance_m"], 1),
                     "nofault_stop_m": round(base["stop_distance_m"], 1),
                     "ratio_to_nofault": "" if ratio is None else round(ratio, 3),
                     "annunciated": int(ann),
                     "latency_s": round(a["latency_s"], 3) if ann else -1,
                     "faults_seen": a["faults_seen"],
                     "loss_latency_s": round(loss_latency, 3) if ann and loss_latency != a["latency_s"] else "",
                     "locked_wheel_time_s": round(s["locked_wheel_time_s"], 3),
                     "violations": " ".join(viol),
                     "verdict": verdict(ann, loss_latency, stopped, ratio or 0.0, viol)})
    out_csv = os.path.join(args.out, "faults.csv")
    with open(out_csv + ".tmp", "w", newline="", encoding="utf-8") as fp:
        w = csv.DictWriter(fp, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    os.replace(out_csv + ".tmp", out_csv)
    print(f"faults: {len(rows)} runs ({len(faults)} faults x {len(runways)} runways x "
          f"{len(PHASES)} phases) -> {out_csv}")
    for rw in runways:
        print(f"faults: {rw} phases " + ", ".join(f"{p} {onsets[rw][p]} s" for p in PHASES))
    if not args.check:
        return 0
    return check(rows, args.check)


def check(rows, path):
    want = {}
    with open(path, encoding="utf-8") as fp:
        for lineno, line in enumerate(fp, 1):
            if line.startswith("#") or not line.strip():
                continue
            c = line.rstrip("\n").split("\t")
            if len(c) != 6:
                sys.exit(f"{path}:{lineno}: expected 6 tab-separated columns, got {len(c)}")
            if c[2] not in PHASES:
                sys.exit(f"{path}:{lineno}: phase {c[2]!r} is not one of {', '.join(PHASES)}")
            if c[3] not in ("yes", "no"):
                sys.exit(f"{path}:{lineno}: annunciated must be yes or no, got {c[3]!r}")
            if c[4] != "no-stop":
                try:
                    float(c[4])
                except ValueError:
                    sys.exit(f"{path}:{lineno}: bound must be a ratio or no-stop, got {c[4]!r}")
            if c[5] not in ("safe", "open"):
                sys.exit(f"{path}:{lineno}: state must be safe or open, got {c[5]!r}")
            want[(c[0], c[1], c[2])] = (c[3], c[4], c[5], lineno)
    bad = 0
    for r in rows:
        key = (r["fault"], r["runway"], r["phase"])
        if key not in want:
            print(f"faults: {' '.join(key)}: no reviewed expectation in {path}", file=sys.stderr)
            bad += 1
            continue
        ann, limit, state, lineno = want[key]
        got_state = "open" if r["verdict"].startswith("MISSED") else "safe"
        if state != got_state:
            print(f"{path}:{lineno}: {' '.join(key)}: {got_state} (verdict {r['verdict']}), "
                  f"reviewed as {state}", file=sys.stderr)
            bad += 1
        got_ann = "yes" if r["annunciated"] else "no"
        if ann != got_ann:
            print(f"{path}:{lineno}: {' '.join(key)}: annunciated {got_ann}, expected {ann} "
                  f"(verdict {r['verdict']})", file=sys.stderr)
            bad += 1
        if limit == "no-stop":
            if r["stopped"]:
                print(f"{path}:{lineno}: {' '.join(key)}: stopped, expected no stop",
                      file=sys.stderr)
                bad += 1
        elif not r["stopped"] or r["ratio_to_nofault"] > float(limit):
            print(f"{path}:{lineno}: {' '.join(key)}: ratio {r['ratio_to_nofault'] or 'no stop'}, "
                  f"expected at most {limit} (verdict {r['verdict']})", file=sys.stderr)
            bad += 1
    print(f"faults: {len(rows) - bad}/{len(rows)} runs as reviewed ({path})")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
