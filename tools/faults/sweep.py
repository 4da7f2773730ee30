#!/usr/bin/env python3
"""sweep.py [--out DIR] [--jobs N] -- speed-sensor faults outside the grid (make faults-sweep).

The fault grid (grid.py) injects each fault with its default magnitude. This
sweep varies the magnitude of the speed-sensor faults that SR-20 detects, to
find rates at which a fault harms the stop and is not declared:

  noise      300 .. 6000 Hz of spurious pulses on the main or the nose sensor
  drop-outs  0.1 .. 2 ms lost every 5 .. 500 ms (mean gap) on the main sensor

on dry, wet and snow (scenarios/{dry,wet,snow}_on.ini), from 0.5 s (before
modulation) and 10 s (during it), fault_seed 1 and 2: 576 runs. Each run's
stop distance is taken over the ideal stop of its own summary.json
(ideal_stop_distance_m), and a run counts as declared when a fault discrete
or antiskid inop was raised (annunciation.first_fault_time_s >= 0).

Written: DIR/sweep.csv (default build/faults-sweep), one row per run.
Printed: the number of runs, how many were declared, the worst undeclared
run, and every undeclared run beyond HAZARD_RATIO x ideal (spec/hazards.md
FC-03: unannunciated beyond 1.35 x ideal is Hazardous). Exit 1 if there is
any such run.
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BIN = os.path.join(ROOT, "build", "skidproof")
HAZARD_RATIO = 1.35
RUNWAYS = ("dry", "wet", "snow")
ONSETS_S = (0.5, 10.0)
SEEDS = (1, 2)
NOISE_HZ = (300, 400, 450, 500, 700, 1000, 1500, 3000, 6000)
DROP_S = (0.0001, 0.0003, 0.0005, 0.001, 0.002)
GAP_S = (0.005, 0.02, 0.05, 0.1, 0.2, 0.5)


def cases():
    """(name, runway, fault description, [faults] lines) of every run."""
    for rw in RUNWAYS:
        for onset in ONSETS_S:
            for seed in SEEDS:
                tail = f"_t{onset:g}_s{seed}".replace(".", "p")
                for rate in NOISE_HZ:
                    for sensor in ("main", "nose"):
                        yield (f"{rw}_{sensor}noise{rate}{tail}", rw, f"{sensor} noise {rate} Hz",
                               onset, seed,
                               [f"{sensor}_sensor_noise_time_s = {onset}",
                                f"{sensor}_sensor_noise_rate_hz = {rate}"])
                for dur in DROP_S:
                    for gap in GAP_S:
                        yield (f"{rw}_drop{dur * 1e4:g}x{gap * 1e3:g}{tail}".replace(".", "p"), rw,
                               f"main drop-outs {dur * 1e3:g} ms every {gap * 1e3:g} ms", onset, seed,
                               [f"main_sensor_dropout_time_s = {onset}",
                                f"main_sensor_dropout_s = {dur}",
                                f"main_sensor_dropout_gap_s = {gap}"])


def run(case, scratch):
    name, rw, what, onset, seed, lines = case
    with open(os.path.join(ROOT, "scenarios", f"{rw}_on.ini"), encoding="utf-8") as fp:
        text = fp.read()
    text = text.replace("[scenario]", f"[scenario]\nname = {name}", 1)
    text += "\n[faults]\n" + "\n".join(lines + [f"fault_seed = {seed}"]) + "\n"
    path = os.path.join(scratch, name + ".ini")
    with open(path, "w", encoding="utf-8") as fp:
        fp.write(text)
    out = os.path.join(scratch, name)
    proc = subprocess.run([BIN, "run", path, "--out", out], capture_output=True, text=True,
                          check=False)
    if proc.returncode != 0:
        raise SystemExit(f"sweep: {name}: skidproof run failed: {proc.stderr.strip()}")
    with open(os.path.join(out, "summary.json"), encoding="utf-8") as fp:
        s = json.load(fp)
    stopped = bool(s["stopped"])
    ratio = s["stop_distance_m"] / s["ideal_stop_distance_m"] if stopped else float("inf")
    declared = s["annunciation"]["first_fault_time_s"] >= 0.0
    return {"run": name, "runway": rw, "fault": what, "onset_s": onset, "fault_seed": seed,
            "stopped": int(stopped), "stop_distance_m": round(s["stop_distance_m"], 1),
            "ratio_to_ideal": round(ratio, 4) if stopped else "inf",
            "declared": int(declared),
            "first_fault_time_s": round(s["annunciation"]["first_fault_time_s"], 3)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "faults-sweep"))
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    all_cases = list(cases())
    with tempfile.TemporaryDirectory(dir=a.out) as scratch:
        with ThreadPoolExecutor(max_workers=a.jobs) as pool:
            rows = list(pool.map(lambda c: run(c, scratch), all_cases))
    tmp = os.path.join(a.out, "sweep.csv.tmp")
    with open(tmp, "w", newline="", encoding="utf-8") as fp:
        w = csv.DictWriter(fp, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, os.path.join(a.out, "sweep.csv"))
    undeclared = [r for r in rows if not r["declared"]]
    worst = max(undeclared, key=lambda r: float(r["ratio_to_ideal"]), default=None)
    print(f"sweep: {len(rows)} runs, {len(rows) - len(undeclared)} declared -> {a.out}/sweep.csv")
    if worst is not None:
        print(f"sweep: worst undeclared {worst['run']} ({worst['fault']}, {worst['runway']}, "
              f"from {worst['onset_s']:g} s): {worst['ratio_to_ideal']} x ideal")
    bad = [r for r in undeclared if float(r["ratio_to_ideal"]) > HAZARD_RATIO]
    for r in bad:
        print(f"sweep: HAZARD {r['run']}: undeclared at {r['ratio_to_ideal']} x ideal")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
