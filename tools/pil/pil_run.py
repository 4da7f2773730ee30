#!/usr/bin/env python3
"""pil_run.py BIN ELF STACK_BOUND -- make pil (docs/pil.md).

Starts the firmware ELF under qemu-system-arm (mps2-an385, -icount
shift=5: 32 ns of virtual time per instruction, so that SysTick counts
instructions), UART0 on a Unix socket, UART1 into a record file. For every
abs=on scenario of the default campaign (scenarios/*_on.ini) runs
`skidproof run` twice: the host build (abs_unit = on) and the firmware
(abs_unit = external over the socket, lock-step), and compares trace.csv
byte for byte and summary.json but for its "source" line. Then the
figures: code size (arm-none-eabi-size), the worst-case stack
(tools/pil/stack_depth.py, against STACK_BOUND, and the firmware's own
high-water mark, which may not exceed it), and instructions per
abs_exec_step from the firmware's SysTick counts, calibrated against a
loop of known length. Writes build/reports/pil/pil.json and pil.txt; the
last line is `pil: N/N scenarios identical`. Exit 1 when a scenario
differs, a run fails or the stack is above its bound.
"""
import glob
import json
import os
import re
import shutil
import subprocess
import sys
import time

ICOUNT_SHIFT = 5
DSP_MIPS = 20.0  # TMS320C240 at 20 MHz, one instruction per 50 ns cycle
PERIOD_S = 0.002


def run(cmd, **kw):
    return subprocess.run(cmd, check=True, capture_output=True, text=True, **kw)


def without_source(path):
    with open(path, encoding="utf-8") as fh:
        return [l for l in fh if not l.lstrip().startswith('"source"')]


def external_copy(src, dst, sock):
    with open(src, encoding="utf-8") as fh:
        text = fh.read()
    text, n = re.subn(r"(?m)^abs_unit\s*=\s*on\s*$", "abs_unit = external", text)
    if n != 1:
        sys.exit(f"pil: {src}: no single 'abs_unit = on' line")
    text += f"\n[external]\ntransport = unix\naddress = {sock}\ntimeout_us = 10000000\n"
    with open(dst, "w", encoding="utf-8") as fh:
        fh.write(text)


def sessions(record):
    boot, rows = None, []
    with open(record, encoding="utf-8") as fh:
        for line in fh:
            kv = dict(p.split("=", 1) for p in line.split()[1:])
            if line.startswith("pil-boot"):
                boot = {k: int(v) for k, v in kv.items()}
            elif line.startswith("pil-session"):
                rows.append({k: int(v) for k, v in kv.items()})
    return boot, rows


def main(argv):
    binary, elf, bound = argv[1], argv[2], int(argv[3])
    root = os.path.join("build", "pil", "campaign")
    shutil.rmtree(root, ignore_errors=True)
    os.makedirs(root)
    sock = os.path.abspath(os.path.join(root, "uart0.sock"))
    record = os.path.join(root, "uart1.txt")
    qemu = subprocess.Popen(
        ["qemu-system-arm", "-M", "mps2-an385", "-nographic", "-monitor", "none",
         "-icount", f"shift={ICOUNT_SHIFT}", "-kernel", elf,
         "-serial", f"unix:{sock},server=on,wait=off", "-serial", f"file:{record}"],
        stdout=subprocess.DEVNULL, stderr=open(os.path.join(root, "qemu.log"), "w"))
    results, failed = [], 0
    try:
        for _ in range(100):  # qemu makes the socket at start
            if os.path.exists(sock):
                break
            time.sleep(0.05)
        for scen in sorted(glob.glob("scenarios/*_on.ini")):
            name = os.path.splitext(os.path.basename(scen))[0]
            host, target = os.path.join(root, "host", name), os.path.join(root, "target", name)
            ext = os.path.join(root, "ini", name + ".ini")  # the same basename: same labels
            os.makedirs(os.path.dirname(ext), exist_ok=True)
            external_copy(scen, ext, sock)
            t0 = time.monotonic()
            ok = True
            try:
                run([binary, "run", scen, "--out", host])
                run([binary, "run", ext, "--out", target])
            except subprocess.CalledProcessError as e:
                print(f"pil: {name}: run failed: {e.stderr.strip()}", file=sys.stderr)
                ok = False
            if ok:
                with open(os.path.join(host, "trace.csv"), "rb") as a, \
                        open(os.path.join(target, "trace.csv"), "rb") as b:
                    ok = a.read() == b.read()
                ok = ok and without_source(os.path.join(host, "summary.json")) == \
                    without_source(os.path.join(target, "summary.json"))
            failed += not ok
            results.append({"scenario": name, "identical": ok,
                            "wall_s": round(time.monotonic() - t0, 1)})
            print(f"pil: {name}: {'identical' if ok else 'DIFFERS'}", flush=True)
    finally:
        qemu.terminate()
        qemu.wait()
    size = run(["arm-none-eabi-size", "-A", elf]).stdout
    text = sum(int(m.group(2)) for m in re.finditer(r"^(\.isr_vector|\.text|\.ARM\.exidx)\s+(\d+)", size, re.M))
    data = sum(int(m.group(1)) for m in re.finditer(r"^\.data\s+(\d+)", size, re.M))
    bss = sum(int(m.group(1)) for m in re.finditer(r"^\.bss\s+(\d+)", size, re.M))
    stack_sec = sum(int(m.group(1)) for m in re.finditer(r"^\.stack\s+(\d+)", size, re.M))
    sd = subprocess.run([sys.executable, "tools/pil/stack_depth.py", elf, "pil_reset", str(bound),
                         "--indirect", "pil_tick_now"] + sorted(glob.glob(os.path.join(os.path.dirname(elf), "*.ci"))),
                        capture_output=True, text=True)
    worst = int(re.search(r"stack_worst_bytes: (\d+)", sd.stdout).group(1)) if sd.returncode in (0, 1) and "stack_worst_bytes" in sd.stdout else -1
    boot, rows = sessions(record)
    steps = sum(r["steps"] for r in rows)
    per_insn = boot["calib_insns"] / boot["calib_ticks"]  # instructions per tick
    ins = lambda t: round(t * per_insn)
    high_water = max((r["stack_used"] for r in rows), default=0)
    rep = {
        "scenarios": len(results), "identical": len(results) - failed, "runs": results,
        "target": "qemu-system-arm mps2-an385 (Cortex-M3), -icount shift=%d" % ICOUNT_SHIFT,
        "size_bytes": {"text": text, "data": data, "bss": bss, "stack_reserved": stack_sec},
        "stack_bytes": {"static_worst": worst, "bound": bound, "measured_high_water": high_water},
        "calibration": boot,
        "abs_exec_step": {
            "calls": steps,
            "instructions_min": ins(min(r["ticks_min"] for r in rows if r["steps"])),
            "instructions_mean": round(sum(r["ticks_sum"] for r in rows) * per_insn / steps, 1),
            "instructions_max": ins(max(r["ticks_max"] for r in rows)),
        },
    }
    worst_ins = rep["abs_exec_step"]["instructions_max"]
    rep["budget"] = {
        "period_s": PERIOD_S, "dsp_mips": DSP_MIPS,
        "dsp_instructions_per_period": int(PERIOD_S * DSP_MIPS * 1e6),
        "max_share_of_period": round(worst_ins / (PERIOD_S * DSP_MIPS * 1e6), 4),
    }
    lines = [
        f"pil: target {rep['target']}",
        f"pil: size text {text} B, data {data} B, bss {bss} B, stack {stack_sec} B reserved",
        f"pil: stack worst case {worst} B (call graph), bound {bound} B, measured high-water {high_water} B",
        f"pil: calibration {boot['calib_insns']} instructions = {boot['calib_ticks']} SysTick ticks",
        "pil: abs_exec_step instructions min %d mean %.1f max %d over %d calls" % (
            rep["abs_exec_step"]["instructions_min"], rep["abs_exec_step"]["instructions_mean"],
            worst_ins, steps),
        "pil: against a %g ms period at %g MIPS (the paper's TMS320C240): %d instructions, "
        "the worst step %.1f %% of it" % (PERIOD_S * 1e3, DSP_MIPS,
                                         rep["budget"]["dsp_instructions_per_period"],
                                         100 * rep["budget"]["max_share_of_period"]),
        f"pil: {len(results) - failed}/{len(results)} scenarios identical",
    ]
    out = os.path.join("build", "reports", "pil")
    os.makedirs(out, exist_ok=True)
    for fname, body in (("pil.json", json.dumps(rep, indent=2) + "\n"), ("pil.txt", "\n".join(lines) + "\n")):
        with open(os.path.join(out, fname + ".tmp"), "w", encoding="utf-8") as fh:
            fh.write(body)
        os.replace(os.path.join(out, fname + ".tmp"), os.path.join(out, fname))
    print(sd.stdout, end="")
    print("\n".join(lines))
    bad_stack = worst < 0 or sd.returncode != 0 or high_water > worst
    if high_water > worst >= 0:
        print(f"pil: the measured stack {high_water} B exceeds the static worst case {worst} B: "
              "the call graph misses a path", file=sys.stderr)
    return 1 if failed or bad_stack else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
