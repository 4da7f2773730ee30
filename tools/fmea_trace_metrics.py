#!/usr/bin/env python3
"""Closed-loop hazard monitors of one skidproof run (spec/hazards.md, spec/fmea.md).

Usage: tools/fmea_trace_metrics.py SCENARIO.ini RUN_DIR [--md]

RUN_DIR is the --out folder of `./build/skidproof run SCENARIO.ini --out RUN_DIR`
(summary.json and trace.csv). The scenario file is read only for what the trace
does not carry (supply pressure, sensor teeth, control period, antiskid switch,
fault times). The trace should have one row per control period
([sim] trace_decimation = 1): every duration below has the resolution of a row.
Output: one JSON object (or one Markdown table row with --md).

Conventions: "loaded" = main_normal_n > 0 (plant truth, not the WOW discrete);
"spun up" = after main-gear touchdown, slip < 0.2 on a loaded wheel or 3 s after
touchdown (as src/sim/metrics.c); supply = [hydraulics] supply_pressure_pa;
antiskid_inop is not a trace column: it is derived as the unit sets it
(store_state: switch disarmed or WHEEL fault bit; abs=off always 1, abs=ideal 0).

Fields
  stop_m, stopped, stop_time_s, ideal_m, on_ideal, eff, lock_s, peak_p_mpa, td_s
      summary.json: stop_distance_m, stopped, stop_time_s, ideal_stop_distance_m,
      their ratio, antiskid_efficiency, locked_wheel_time_s, peak_pressure_pa,
      touchdown.time_s
  end_speed_mps       ground speed of the last trace row (the speed at max_time_s when not stopped)
  lock03_max_s, lock03_max_at_s, lock03_max_v_mps   longest interval after spin-up with
      wheel < 0.3 x ground speed (main_slip > 0.7), ground speed > 6 m/s, loaded; its
      start time and the ground speed in its first row
  lock03_himu_max_s   the same counting only rows with mu_peak_available >= 0.1 (a lock
      that starts on a low-friction patch counts from the patch exit)
  lock09_max_s, lock09_max_v_mps  longest interval after spin-up with slip > 0.9 at ground
      speed > 5 m/s, loaded (the summary's locked-wheel definition); speed at its start
  still_max_s         longest interval with the braked wheel slower than one sensor pulse
      per control period (a healthy sensor then reads 0 as a dead one does), ground
      speed > 6 m/s, loaded
  nobrake_s           total time braking is withheld: pedal_demand > 0.5, ground speed
      > 6 m/s, loaded, valve_command_pa < 1 MPa
  nobrake_max_s       longest such interval counting only rows with mu_peak_available >= 0.1
  withheld_long       every such interval longer than 1.0 s: [start s, length s, delay s
      from its start to the first row with antiskid_inop or a fault bit, null if none]
  unprot_max_s        longest interval of unprotected, unannunciated braking: abs=on,
      modulating = 0, valve command >= 1 MPa, ground speed > 6 m/s, loaded, inop = 0
  faults              fault bits seen, each with the time of its first row
  inop_first_s, inop_toggles      first row with antiskid_inop = 1; number of changes
  passthrough_after_off_s   delay from abs_switch_off_time_s to the first row in 10E
      with the valve command within 30 kPa of the pedal demand
  p_nodemand_max_mpa, tq_nodemand_max_knm   highest brake_pressure_pa and
      brake_torque_applied_nm with pedal_demand = 0 (below half an ADC count), loaded
  p_air_max_mpa       highest brake pressure while not loaded (airborne)
  cmd_over_demand_max_mpa   highest valve_command_pa - pedal_demand x supply
  p_over_demand_max_mpa     highest brake_pressure_pa - pedal_demand x supply, rows at
      least 0.5 s after the demand last changed
  track1_max_s, track2_max_s   longest interval with |brake_pressure - valve_command|
      > 1 MPa (> 2 MPa)
  patch_recover_s     from the exit of a low-friction patch (mu_peak_available back to
      >= 0.1) until main_mu >= 0.8 x mu_peak_available
  spinup_wow_first_s  first row with weight_on_wheels = 1 and main wheel speed >= 15 m/s
      (the condition from which SR-14 counts)
  wheel_over_max_first_s   first row with the true main wheel speed above [abs]
      sensor_max_mps (default 150 m/s)
  unit_decel_step_mps2   smallest non-zero |unit_decel_mps2| (one pulse of the window
      difference as the unit computes it; abs=on)
  unit_decel_max_mps2, unit_decel_max_at_s   highest unit_decel_mps2 after the spin-up
      of the wheel (rows after spinup_wow_first_s + 0.1 s) and its time
  lowspeed_dev_max_kpa   highest |valve command - pedal demand x supply| at ground speed
      0.5..4 m/s, loaded (abs=on)
"""
import configparser
import csv
import json
import math
import os
import re
import sys

DEFAULT_SUPPLY_PA = 20684271.0
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def fault_names():
    """{bit: name} of the unit's fault word, from src/controller/abs_frame.h
    (the one definition; ABS_FAULT_ALL is a mask, not a bit)."""
    names = {}
    with open(os.path.join(ROOT, "src", "controller", "abs_frame.h"), encoding="utf-8") as fp:
        for line in fp:
            m = re.match(r"#define ABS_FAULT_(\w+) 0x([0-9A-Fa-f]+)u", line)
            if m and m.group(1) != "ALL":
                names[int(m.group(2), 16)] = m.group(1)
    return names


FAULT_NAMES = fault_names()


def read_ini(path):
    cp = configparser.ConfigParser(inline_comment_prefixes=(";", "#"), interpolation=None)
    with open(path, encoding="utf-8") as f:
        cp.read_file(f)
    return cp


def get(cp, sec, key, default):
    if cp.has_section(sec) and cp.has_option(sec, key):
        return cp.get(sec, key).strip()
    return default


def truthy(v):
    return str(v).lower() in ("1", "true", "yes", "on")


class Interval:
    """Longest run of consecutive rows for which a condition holds."""

    def __init__(self):
        self.start = None
        self.best = 0.0
        self.best_start = None

    def step(self, cond, t, dt):
        if cond:
            if self.start is None:
                self.start = t - dt
            if t - self.start > self.best:
                self.best = t - self.start
                self.best_start = self.start
        else:
            self.start = None


def rnd(x, n):
    return round(x, n) if x is not None else None


def analyse(ini, run_dir):
    cp = read_ini(ini)
    supply = float(get(cp, "hydraulics", "supply_pressure_pa", DEFAULT_SUPPLY_PA))
    abs_unit = get(cp, "scenario", "abs_unit", "on")
    switch_armed = truthy(get(cp, "io", "abs_switch", "true"))
    switch_off_t = float(get(cp, "faults", "abs_switch_off_time_s", "-1"))
    ppr = float(get(cp, "io", "wheel_pulses_per_rev", "4096"))
    period = float(get(cp, "sim", "control_period_s", "0.002"))
    radius = float(get(cp, "main_wheel", "radius_m", "0.56"))
    one_pulse_mps = 2.0 * math.pi * radius / (ppr * period)
    with open(os.path.join(run_dir, "summary.json"), encoding="utf-8") as f:
        summ = json.load(f)
    td = summ["touchdown"]["time_s"]

    lock03, lock03_hi, lock09, still = Interval(), Interval(), Interval(), Interval()
    nobrake_hi, unprot, track1, track2 = Interval(), Interval(), Interval(), Interval()
    lock09_v = None
    lock03_v = None
    first_bit = {}
    inop_first, inop_prev, inop_toggles = None, None, 0
    p_nodemand = tq_nodemand = p_air = 0.0
    cmd_over = p_over = -math.inf
    nobrake = 0.0
    withheld_long = []
    wl_start, wl_ann, wl_last = None, None, None
    spun_up = False
    patch_in, patch_exit, patch_rec = False, None, None
    pt_after_off = None
    lowdev = 0.0
    prev_t, prev_pedal, demand_change_t = None, None, -1e9
    end_speed = None
    sensor_max = float(get(cp, "abs", "sensor_max_mps", "150"))
    spinup_wow_first = wheel_over_first = None
    decel_step = None
    decel_max, decel_max_t = None, None

    with open(os.path.join(run_dir, "trace.csv"), encoding="utf-8") as f:
        rd = csv.reader(f)
        ix = {h.split(" [")[0]: i for i, h in enumerate(next(rd))}
        for row in rd:
            val = {k: float(row[i]) for k, i in ix.items()}
            t = val["time_s"]
            dt = t - prev_t if prev_t is not None else 0.0
            prev_t = t
            v, slip = val["ground_speed_mps"], val["main_slip"]
            end_speed = v
            loaded = val["main_normal_n"] > 0.0
            pb, cmd, pedal = val["brake_pressure_pa"], val["valve_command_pa"], val["pedal_demand"]
            mu_av = val["mu_peak_available"]
            faults = int(val["faults"])
            if prev_pedal is None or pedal != prev_pedal:
                demand_change_t = t
            prev_pedal = pedal
            for b in FAULT_NAMES:
                if faults & b and b not in first_bit:
                    first_bit[b] = t
            inop = abs_unit == "off" or (abs_unit == "on" and (
                (faults & 1) != 0 or not switch_armed or (0.0 <= switch_off_t <= t)))
            if inop and inop_first is None:
                inop_first = t
            if inop_prev is not None and inop != inop_prev:
                inop_toggles += 1
            inop_prev = inop

            if t >= td and not spun_up and ((loaded and slip < 0.2) or t - td > 3.0):
                spun_up = True
            locked = spun_up and loaded and v > 6.0 and slip > 0.7
            if locked and lock03.start is None:
                l3_v = v
            lock03.step(locked, t, dt)
            if locked and lock03.best_start == lock03.start:
                lock03_v = l3_v
            lock03_hi.step(locked and mu_av >= 0.1, t, dt)
            l9 = spun_up and loaded and v > 5.0 and slip > 0.9
            if l9 and lock09.start is None:
                l9_v = v
            lock09.step(l9, t, dt)
            if l9 and lock09.best_start == lock09.start:
                lock09_v = l9_v
            still.step(t >= td and loaded and v > 6.0 and val["main_wheel_speed_mps"] < one_pulse_mps,
                       t, dt)

            withheld = pedal > 0.5 and v > 6.0 and loaded and cmd < 1e6
            if withheld:
                nobrake += dt
            w_hi = withheld and mu_av >= 0.1
            if w_hi:
                if wl_start is None:
                    wl_start, wl_ann = t - dt, None
                if wl_ann is None and (inop or faults != 0):
                    wl_ann = t - wl_start
                wl_last = t
            elif wl_start is not None:
                if wl_last - wl_start > 1.0:
                    withheld_long.append([rnd(wl_start, 3), rnd(wl_last - wl_start, 3), rnd(wl_ann, 3)])
                wl_start = None
            nobrake_hi.step(w_hi, t, dt)

            unprot.step(abs_unit == "on" and int(val["modulating"]) == 0 and cmd >= 1e6 and v > 6.0
                        and loaded and not inop, t, dt)
            if not loaded:
                p_air = max(p_air, pb)
            elif pedal * 1023.0 < 0.5:
                p_nodemand = max(p_nodemand, pb)
                tq_nodemand = max(tq_nodemand, val["brake_torque_applied_nm"])
            cmd_over = max(cmd_over, cmd - pedal * supply)
            if t - demand_change_t >= 0.5:
                p_over = max(p_over, pb - pedal * supply)
            track1.step(abs(pb - cmd) > 1e6, t, dt)
            track2.step(abs(pb - cmd) > 2e6, t, dt)
            if mu_av < 0.1 and t >= td:
                patch_in = True
            elif patch_in and patch_exit is None:
                patch_exit = t
            if patch_exit is not None and patch_rec is None and val["main_mu"] >= 0.8 * mu_av:
                patch_rec = t - patch_exit
            if (switch_off_t >= 0.0 and pt_after_off is None and t >= switch_off_t
                    and int(val["situation"]) == 10 and abs(cmd - pedal * supply) <= 30e3):
                pt_after_off = t - switch_off_t
            if spinup_wow_first is None and val["weight_on_wheels"] == 1 and val["main_wheel_speed_mps"] >= 15.0:
                spinup_wow_first = t
            if wheel_over_first is None and val["main_wheel_speed_mps"] > sensor_max:
                wheel_over_first = t
            ud = abs(val["unit_decel_mps2"])
            if ud > 0.0 and (decel_step is None or ud < decel_step):
                decel_step = ud
            if (spinup_wow_first is not None and t > spinup_wow_first + 0.1
                    and (decel_max is None or val["unit_decel_mps2"] > decel_max)):
                decel_max, decel_max_t = val["unit_decel_mps2"], t
            if abs_unit == "on" and loaded and 0.5 < v < 4.0:
                lowdev = max(lowdev, abs(cmd - pedal * supply))
    if wl_start is not None and wl_last - wl_start > 1.0:
        withheld_long.append([rnd(wl_start, 3), rnd(wl_last - wl_start, 3), rnd(wl_ann, 3)])

    ideal = summ.get("ideal_stop_distance_m")
    return {
        "scenario": summ["scenario"],
        "abs": summ["abs_unit"],
        "mu_max": summ["runway_mu_max"],
        "stop_m": round(summ["stop_distance_m"], 1),
        "stopped": summ["stopped"],
        "stop_time_s": round(summ["stop_time_s"], 2),
        "end_speed_mps": round(end_speed, 1),
        "ideal_m": rnd(ideal, 1),
        "on_ideal": round(summ["stop_distance_m"] / ideal, 3) if ideal else None,
        "eff": round(summ["antiskid_efficiency"], 3),
        "lock_s": round(summ["locked_wheel_time_s"], 3),
        "lock03_max_s": round(lock03.best, 3),
        "lock03_max_at_s": rnd(lock03.best_start, 3),
        "lock03_max_v_mps": rnd(lock03_v, 1),
        "lock03_himu_max_s": round(lock03_hi.best, 3),
        "lock09_max_s": round(lock09.best, 3),
        "lock09_max_v_mps": rnd(lock09_v, 1),
        "still_max_s": round(still.best, 3),
        "nobrake_s": round(nobrake, 3),
        "nobrake_max_s": round(nobrake_hi.best, 3),
        "withheld_long": withheld_long,
        "unprot_max_s": round(unprot.best, 3),
        "faults": "+".join("%s@%.3f" % (FAULT_NAMES[b], first_bit[b]) for b in sorted(first_bit)) or "none",
        "inop_first_s": rnd(inop_first, 3),
        "inop_toggles": inop_toggles,
        "passthrough_after_off_s": rnd(pt_after_off, 3),
        "p_nodemand_max_mpa": round(p_nodemand / 1e6, 3),
        "tq_nodemand_max_knm": round(tq_nodemand / 1e3, 2),
        "p_air_max_mpa": round(p_air / 1e6, 3),
        "cmd_over_demand_max_mpa": round(cmd_over / 1e6, 3),
        "p_over_demand_max_mpa": round(p_over / 1e6, 3) if p_over > -math.inf else None,
        "track1_max_s": round(track1.best, 3),
        "track2_max_s": round(track2.best, 3),
        "patch_recover_s": rnd(patch_rec, 3),
        "lowspeed_dev_max_kpa": round(lowdev / 1e3, 1),
        "spinup_wow_first_s": rnd(spinup_wow_first, 3),
        "wheel_over_max_first_s": rnd(wheel_over_first, 3),
        "unit_decel_step_mps2": rnd(decel_step, 3),
        "unit_decel_max_mps2": rnd(decel_max, 1),
        "unit_decel_max_at_s": rnd(decel_max_t, 3),
        "peak_p_mpa": round(summ["peak_pressure_pa"] / 1e6, 2),
        "td_s": round(td, 3),
    }


MD_KEYS = ["scenario", "abs", "mu_max", "stop_m", "stopped", "on_ideal", "lock_s", "lock03_himu_max_s",
           "faults", "inop_first_s", "nobrake_max_s", "p_nodemand_max_mpa", "p_air_max_mpa"]


def main(argv):
    if len(argv) < 3:
        sys.stderr.write(__doc__)
        return 2
    out = analyse(argv[1], argv[2])
    if "--md" in argv[3:]:
        print("| " + " | ".join(str(out[k]) for k in MD_KEYS) + " |")
    else:
        print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
