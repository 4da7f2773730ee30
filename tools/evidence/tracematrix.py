#!/usr/bin/env python3
"""tracematrix.py -- the traceability of the requirement tables, resolved exactly.

    tracematrix.py [--root DIR] [--wp DIR] [--junit DIR]

The rows of spec/requirements.md (SR-nn) and spec/plant_requirements.md
(PR-nn) name, in backticks, the code (functions), the ACSL properties
(`function: property`, then more properties of the same function; a `;`
starts the next function) and the tests (cmocka names, `*` allowed) of each
requirement. Text in parentheses is commentary and names nothing. Every
name must resolve exactly, to the right kind of thing:

  - a function: a C function defined under src/ (a file name is an error);
  - a property: a named ACSL property of that function in the WP reports
    (--wp, the *.json of the proof modules), listed under the ID in the
    required-property manifest spec/properties.tsv (which the property gate
    checks against the reports; the matrix shows the manifest's list);
  - a test: a test function of tests/ (and, when --junit is given, a test
    case of the JUnit results);

and, the other way, every item tagged with an ID must be named by that
ID's row: a WP property whose name carries SR_nn_ / PR_nn_, a test whose
name carries SR_nn / PR_nn, a function whose comment carries the ID
(sources.scan_tree). spec/hazards.md section 4 traces each SYS-nn to SR
rows: every SYS-nn must be defined in its section 3, and every SR-nn it
cites must be a row of spec/requirements.md.

Exit 1 and one line per error (file:line: ID: what) when anything does not
resolve. check() returns the rows and the errors to the evidence report.
"""
import argparse
import fnmatch
import json
import pathlib
import re
import sys

import sources

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent))
import property_gate  # noqa: E402 (tools/property_gate.py)

ROW = re.compile(r"^\|\s*((?:SR|PR)-\d\d)\s*\|")
TICK = re.compile(r"`([^`]+)`")
TAG = re.compile(r"(?:^|_)(SR|PR)_(\d\d)(?=_|$)")


def strip_parens(text):
    """Drop (commentary), nested, so that names in it do not count."""
    out, depth = [], 0
    for ch in text:
        if ch == "(":
            depth += 1
        elif ch == ")" and depth:
            depth -= 1
        elif depth == 0:
            out.append(ch)
    return "".join(out)


def split_row(line):
    """The cells of a Markdown table row (an escaped \\| stays in its cell)."""
    cells = re.split(r"(?<!\\)\|", line.strip().strip("|"))
    return [c.strip() for c in cells]


def read_rows(path, code_col, prop_col, test_col):
    """{id: {line, code, props, tests}} from a requirement table."""
    rows = {}
    for lineno, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        m = ROW.match(line)
        if not m:
            continue
        cols = split_row(line)
        need = max(code_col, prop_col, test_col)
        if len(cols) <= need:
            rows[m.group(1)] = {"line": lineno, "code": [], "props": [], "tests": [],
                                "error": f"{len(cols)} columns, expected at least {need + 1}"}
            continue
        code = TICK.findall(strip_parens(cols[code_col]))
        props = []
        for chunk in strip_parens(cols[prop_col]).split(";"):
            fn = None
            for tok in TICK.findall(chunk):
                if ":" in tok:
                    fn, prop = (t.strip() for t in tok.split(":", 1))
                else:
                    prop = tok.strip()
                props.append((fn, prop))
        tests = TICK.findall(strip_parens(cols[test_col]))
        rows[m.group(1)] = {"line": lineno, "code": code, "props": props, "tests": tests}
    return rows


def manifest(root):
    """{id: {(function, property)}} of spec/properties.tsv, the required
    properties of each requirement (tools/property_gate.py)."""
    out = {}
    path = root / "spec/properties.tsv"
    if not path.exists():
        return out
    for line in path.read_text(encoding="utf-8").splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        cols = line.split("\t")
        if len(cols) == 4:
            for rid in cols[3].split(","):
                out.setdefault(rid.strip(), set()).add((cols[1].strip(), cols[2].strip()))
    return out


def c_functions(root):
    """Names of the C functions defined under src/."""
    names = set()
    pat = re.compile(r"^[A-Za-z_][\w \t\*]*?\b([A-Za-z_]\w*)\s*\([^;{}]*\)\s*\{", re.M)
    for path in sorted((root / "src").rglob("*.c")):
        names.update(pat.findall(path.read_text(encoding="utf-8", errors="replace")))
    return names


DECL = re.compile(r"^[A-Za-z_][\w \t\*]*?\b([A-Za-z_]\w*)\s*\([^;{}()]*(?:\([^;{}()]*\)[^;{}()]*)*\)\s*([;{])", re.M)
ID_TEXT = re.compile(r"\b((?:SR|PR)-\d\d)\b")


def code_tags(root):
    """[(id, function, file, line)] for each SR-nn / PR-nn in the C comments
    under src/ (outside ACSL): the function whose body holds the comment, or
    else the next function declared or defined after it (a comment above a
    prototype or a definition)."""
    out = []
    for path in sorted((root / "src").rglob("*")):
        if path.suffix not in (".c", ".h") or not path.is_file():
            continue
        text = path.read_text(encoding="utf-8", errors="replace")
        plain = re.sub(r"/\*@.*?\*/|//@[^\n]*", lambda m: re.sub(r"[^\n]", " ", m.group(0)), text, flags=re.S)
        spans = []  # (name, first line, last line of body or the declaration line)
        for m in DECL.finditer(plain):
            if m.group(1) in ("if", "while", "for", "switch", "return", "sizeof"):
                continue
            first = plain.count("\n", 0, m.start()) + 1
            last = first + plain.count("\n", m.start(), m.end())
            if m.group(2) == "{":
                depth, i = 1, m.end()
                while i < len(plain) and depth:
                    depth += {"{": 1, "}": -1}.get(plain[i], 0)
                    i += 1
                last = plain.count("\n", 0, i) + 1
            spans.append((m.group(1), first, last))
        # lines with code outside comments (ACSL is blanked above)
        nocomment = re.sub(r"/\*.*?\*/|//[^\n]*", lambda m: re.sub(r"[^\n]", " ", m.group(0)), plain,
                           flags=re.S)
        is_code = [bool(ln.strip()) for ln in nocomment.splitlines()]
        starts = {a: n for n, a, _b in spans}
        for lineno, line in enumerate(plain.splitlines(), 1):
            ids = ID_TEXT.findall(line)
            if not ids:
                continue
            inside = [n for n, a, b in spans if a <= lineno <= b]
            owner = inside[-1] if inside else None
            if owner is None and not is_code[lineno - 1]:
                # a comment directly above a declaration (nothing but comments,
                # ACSL or blank lines between): that declaration's function
                j = lineno
                while j < len(is_code) and not is_code[j]:
                    j += 1
                owner = starts.get(j + 1)
            if owner:
                for rid in ids:
                    out.append((rid, owner, str(path.relative_to(root)), lineno))
    return out


def property_of(fn, key):
    """The NAME of a goal key of function fn (tools/property_gate.py's rule:
    FN_[BEHAVIOR_][check_](ensures|assert)_NAME), or None."""
    prop = property_gate.property_of(fn, key)
    return prop[1] if prop else None


def wp_properties(wp_dir):
    """{(function, property)} of the named properties in the WP reports."""
    props = set()
    for path in sorted(pathlib.Path(wp_dir).glob("*.json")):
        try:
            funcs = json.loads(path.read_text()).get("wp:functions", {})
        except (OSError, ValueError, AttributeError):
            continue
        for fn, goals in funcs.items():
            for key in goals:
                p = property_of(fn, key)
                if p:
                    props.add((fn, p))
    return props


def test_names(root, junit_dir):
    names = set()
    for sub in ("tests/unit", "tests/scenario"):
        for _tag, name, _f in sources.scan_tests(root, sub):
            names.add(name)
        for path in sorted((root / sub).glob("*.c")):
            names.update(re.findall(r"^static void (test_\w+)\s*\(", path.read_text(), re.M))
    junit = set()
    if junit_dir and pathlib.Path(junit_dir).is_dir():
        import results
        junit = set(results.junit(pathlib.Path(junit_dir)).keys())
    return names, junit


def tags(name):
    return {f"{m.group(1)}-{m.group(2)}" for m in TAG.finditer(name)}


def check(root, wp_dir, junit_dir=None):
    """(rows, errors): the resolved rows of both tables and the errors."""
    root = pathlib.Path(root)
    errors = []
    tables = [(root / "spec/requirements.md", 2, 3, 4), (root / "spec/plant_requirements.md", 2, 3, 6)]
    rows = {}
    for path, cc, pc, tc in tables:
        if not path.exists():
            continue
        for rid, row in read_rows(path, cc, pc, tc).items():
            row["file"] = path.relative_to(root)
            rows[rid] = row
    funcs = c_functions(root)
    props = wp_properties(wp_dir)
    listed = manifest(root)
    for rid, row in rows.items():
        row["required"] = sorted(listed.get(rid, set()))
    prop_fns = {f for f, _ in props}
    tests, junit = test_names(root, junit_dir)
    for rid, row in rows.items():
        at = f"{row['file']}:{row['line']}: {rid}"
        if "error" in row:
            errors.append(f"{at}: {row['error']}")
            continue
        for name in row["code"]:
            if "." in name or "/" in name:
                errors.append(f"{at}: code `{name}` is a file, not a function")
            elif name not in funcs:
                errors.append(f"{at}: code `{name}`: no such function under src/")
        for fn, prop in row["props"]:
            if fn is None:
                errors.append(f"{at}: property `{prop}` names no function (write `function: {prop}`)")
            elif (fn, prop) not in props:
                why = "no such property" if fn in prop_fns or fn in funcs else "no such function"
                errors.append(f"{at}: property `{fn}: {prop}`: {why} in the WP reports ({wp_dir})")
            elif (fn, prop) not in listed.get(rid, set()):
                errors.append(f"{at}: property `{fn}: {prop}`: not listed under {rid} in spec/properties.tsv")
        for pat in row["tests"]:
            hit = [t for t in tests if fnmatch.fnmatchcase(t, pat)]
            if not hit:
                errors.append(f"{at}: test `{pat}`: no such test function under tests/")
            elif junit and not any(fnmatch.fnmatchcase(t, pat) for t in junit):
                errors.append(f"{at}: test `{pat}`: not in the JUnit results ({junit_dir})")
    # the other way: every tagged item is named by its row
    for fn, prop in sorted(props):
        for rid in sorted(tags(prop)):
            row = rows.get(rid)
            if row is None:
                errors.append(f"property {fn}: {prop}: tagged {rid}, which no table defines")
            elif (fn, prop) not in row.get("props", []) and (fn, prop) not in listed.get(rid, set()):
                errors.append(f"{row['file']}:{row['line']}: {rid}: neither the row nor "
                              f"spec/properties.tsv names the property `{fn}: {prop}` tagged with it")
    for t in sorted(tests):
        for rid in sorted(tags(t)):
            row = rows.get(rid)
            if row is None:
                errors.append(f"test {t}: tagged {rid}, which no table defines")
            elif not any(fnmatch.fnmatchcase(t, p) for p in row.get("tests", [])):
                errors.append(f"{row['file']}:{row['line']}: {rid}: does not name the test `{t}` "
                              f"tagged with it")
    for rid, fn, file, line in sorted(set(code_tags(root))):
        row = rows.get(rid)
        if row is not None and "code" in row and fn not in row["code"]:
            errors.append(f"{row['file']}:{row['line']}: {rid}: does not name the function `{fn}` "
                          f"whose comment carries {rid} ({file}:{line})")
    errors += sys_trace(root, rows)
    return rows, errors


def sys_trace(root, rows):
    path = root / "spec/hazards.md"
    if not path.exists():
        return []
    text = path.read_text(encoding="utf-8")
    defined = set(re.findall(r"\*\*(SYS-\d\d) ", text))
    errors = []
    in_trace = False
    for lineno, line in enumerate(text.splitlines(), 1):
        if line.startswith("## "):
            in_trace = line.startswith("## 4.")
        m = re.match(r"^\|\s*(SYS-\d\d)\s*\|([^|]*)\|", line)
        if not (in_trace and m):
            continue
        if m.group(1) not in defined:
            errors.append(f"{path.relative_to(root)}:{lineno}: {m.group(1)}: not defined in section 3")
        for sr in re.findall(r"SR-\d\d", m.group(2)):
            if sr not in rows:
                errors.append(f"{path.relative_to(root)}:{lineno}: {m.group(1)}: cites {sr}, "
                              f"which spec/requirements.md does not define")
    return errors


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--root", default=".")
    ap.add_argument("--wp", default="build/reports/proofs")
    ap.add_argument("--junit", default="")
    args = ap.parse_args(argv)
    rows, errors = check(args.root, args.wp, args.junit or None)
    for e in errors:
        print(e)
    print(f"trace: {len(rows)} requirement rows, {len(errors)} error(s)")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
    sys.exit(main(sys.argv[1:]))
