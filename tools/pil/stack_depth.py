#!/usr/bin/env python3
"""stack_depth.py -- worst-case stack depth of the PIL firmware.

From gcc's -fcallgraph-info=su files (one .ci per translation unit: each
function's own frame, static or dynamic, and its calls), the deepest path
from the reset handler, with each frame's bytes summed. Functions that
have no .ci (the C library's memset and memcpy) are measured from the
ELF's disassembly: the bytes of every push and sp decrement in their body
(conservative: all of them counted as if on one path). Indirect calls
resolve to the targets named with --indirect (the firmware has one: the
SysTick clock of hil_unit). Recursion, a dynamic frame or an unresolved
call fails the analysis.

Usage: stack_depth.py ELF ROOT BOUND [--indirect F ...] CI_FILES...
Prints the path and `stack_worst_bytes: N`; exits 1 when N > BOUND or the
graph cannot be bounded.
"""
import re
import subprocess
import sys

NODE = re.compile(r'node: \{ title: "([^"]+)" label: "([^"]*)"')
EDGE = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
FRAME = re.compile(r'\\n(\d+) bytes \(([a-z,]+)\)')


def read_graph(files):
    frames, calls, names = {}, {}, {}
    for path in files:
        with open(path, encoding="utf-8") as fh:
            text = fh.read()
        for title, label in NODE.findall(text):
            names[title] = label.split("\\n")[0]
            m = FRAME.search(label)
            if m:
                if m.group(2) != "static":
                    sys.exit(f"stack_depth: {names[title]}: {m.group(2)} frame, not boundable")
                frames[title] = int(m.group(1))
        for src, dst in EDGE.findall(text):
            calls.setdefault(src, set()).add(dst)
    return frames, calls, names


_DISASM = {}


def asm_frame(elf, symbol):
    """Bytes pushed or reserved anywhere in the symbol's disassembly, and
    the functions it calls (bl); None when the symbol was not linked (a
    call the compiler recorded and the linker found unreachable: the
    image cannot make it)."""
    if elf not in _DISASM:
        _DISASM[elf] = subprocess.run(["arm-none-eabi-objdump", "-d", elf], check=True,
                                      capture_output=True, text=True).stdout
    body = re.search(r"<%s>:\n(.*?)(?:\n\n|\Z)" % re.escape(symbol), _DISASM[elf], re.S)
    if body is None:
        return None
    total, callees = 0, set()
    for line in body.group(1).splitlines():
        m = re.search(r"\bbl\s+[0-9a-f]+ <([^>+]+)>", line)
        if m and m.group(1) != symbol:
            callees.add(m.group(1))
        m = re.search(r"\bpush(?:\.w)?\s+\{([^}]*)\}", line)
        if m:
            total += 4 * len(m.group(1).split(","))
        m = re.search(r"\bsub(?:\.w)?\s+sp,\s*(?:sp,\s*)?#(\d+)", line)
        if m:
            total += int(m.group(1))
    return total, callees


def main(argv):
    args = argv[1:]
    indirect = []
    while "--indirect" in args:
        i = args.index("--indirect")
        indirect.append(args[i + 1])
        del args[i:i + 2]
    elf, root, bound, files = args[0], args[1], int(args[2]), args[3:]
    frames, calls, names = read_graph(files)
    memo, stack = {}, []

    def depth(fn):
        if fn in memo:
            return memo[fn]
        if fn in stack:
            sys.exit("stack_depth: recursion: " + " -> ".join(stack + [fn]))
        if fn == "__indirect_call":
            if not indirect:
                sys.exit("stack_depth: an indirect call and no --indirect target")
            targets = indirect
            own = 0
        else:
            if fn not in frames:
                got = asm_frame(elf, names.get(fn, fn).replace("__builtin_", ""))
                if got is None:
                    print(f"  (not linked: {names.get(fn, fn)}, no path through it)")
                    memo[fn] = (0, [])
                    return memo[fn]
                frames[fn], extra = got
                calls.setdefault(fn, set()).update(extra)
            own = frames[fn]
            targets = sorted(calls.get(fn, ()))
        stack.append(fn)
        best, path = 0, []
        for t in targets:
            d, p = depth(t)
            if d > best:
                best, path = d, p
        stack.pop()
        memo[fn] = (own + best, [(fn, own)] + path)
        return memo[fn]

    total, path = depth(root)
    for fn, own in path:
        print(f"  {own:5d} B  {names.get(fn, fn)}")
    print(f"stack_worst_bytes: {total}")
    print(f"stack_bound_bytes: {bound}")
    if total > bound:
        print(f"stack_depth: FAILED: {total} B above the bound {bound} B", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
