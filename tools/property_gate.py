#!/usr/bin/env python3
"""property_gate.py -- the required-property manifest against a WP report.

    property_gate.py MANIFEST REQUIREMENTS MODULE REPORT_JSON [--outside-wp=ID,...]

MANIFEST (spec/properties.tsv) lists, per requirement, the ACSL properties
that must exist and be proved: tab-separated `module  function  property
ids`, where ids is a comma-separated list of requirement IDs (SR-nn, PR-nn)
that the property states. The gate fails (exit 1) when, for MODULE:

  - a listed property has no goal in the WP report (missing or renamed);
  - a listed property has a goal that is not proved;
  - a property in the report carries a requirement tag (SR_nn_ / PR_nn_ in
    its name) and is not listed, or is listed under other IDs than its tags;
  - a listed ID is not a requirement of REQUIREMENTS (its table rows), or a
    requirement of REQUIREMENTS has no listed property in any module (except
    the IDs of --outside-wp, which another tool verifies, e.g. Eva for PR-08).

Names are matched exactly: a WP goal key is FUNCTION[_BEHAVIOR]_ensures_NAME
or FUNCTION_assert_NAME, with check_ before ensures / assert for check
clauses (Frama-C 25's JSON report); the property is NAME.
"""
import json
import re
import sys

TAG = re.compile(r"(?:^|_)(SR|PR)_(\d\d)(?=_)")
KINDS = ("ensures", "assert")


def read_manifest(path):
    rows = []
    with open(path, encoding="utf-8") as fp:
        for lineno, line in enumerate(fp, 1):
            line = line.rstrip("\n")
            if not line.strip() or line.startswith("#"):
                continue
            cols = line.split("\t")
            if len(cols) != 4 or not all(c.strip() for c in cols):
                raise SystemExit(f"{path}:{lineno}: expected 4 tab-separated columns "
                                 f"(module, function, property, ids), got {len(cols)}")
            module, fn, prop, ids = (c.strip() for c in cols)
            id_list = [i.strip() for i in ids.split(",")]
            for i in id_list:
                if not re.fullmatch(r"(SR|PR|SYS)-\d\d", i):
                    raise SystemExit(f"{path}:{lineno}: '{i}' is not a requirement ID")
            rows.append((lineno, module, fn, prop, id_list))
    return rows


def read_requirement_ids(path):
    ids = set()
    with open(path, encoding="utf-8") as fp:
        for line in fp:
            m = re.match(r"\|\s*((SR|PR|SYS)-\d\d)\s*\|", line)
            if m:
                ids.add(m.group(1))
    return ids


def property_of(fn, key):
    """(kind, NAME) of a goal key of function fn, or None for other goals.

    Keys: FN_[BEHAVIOR_][check_]ensures_NAME, FN_[check_]assert_NAME."""
    if not key.startswith(fn + "_"):
        return None
    rest = key[len(fn) + 1:]
    for kind in KINDS:
        marker = kind + "_"
        if rest.startswith(marker):
            return kind, rest[len(marker):]
        if rest.startswith("check_" + marker):
            return kind, rest[len("check_" + marker):]
        pos = rest.find("_" + marker)
        if kind == "ensures" and pos > 0:  # a named behavior before "[check_]ensures"
            return kind, rest[pos + 1 + len(marker):]
    return None


def tags_of(name):
    return sorted({f"{m.group(1)}-{m.group(2)}" for m in TAG.finditer(name)})


def main(argv):
    outside = set()
    for a in argv[5:]:
        if not a.startswith("--outside-wp="):
            print(__doc__, file=sys.stderr)
            return 2
        outside |= {i.strip() for i in a.split("=", 1)[1].split(",") if i.strip()}
    if len(argv) < 5:
        print(__doc__, file=sys.stderr)
        return 2
    manifest, requirements, module, report = argv[1:5]
    rows = read_manifest(manifest)
    req_ids = read_requirement_ids(requirements)
    with open(report, encoding="utf-8") as fp:
        functions = json.load(fp).get("wp:functions", {})

    # every named property of the report: (function, name) -> [proved?]
    goals = {}
    for fn, entries in functions.items():
        for key, res in entries.items():
            prop = property_of(fn, key)
            if prop is None:
                continue
            main_res = res.get("wp:main", {})
            proved = main_res.get("total", 0) > 0 and main_res.get("valid", 0) == main_res.get("total", 0)
            goals.setdefault((fn, prop[1]), []).append(proved)

    errors = []
    listed = {}
    for lineno, mod, fn, prop, ids in rows:
        if mod != module:
            continue
        for i in ids:
            if i not in req_ids:
                errors.append(f"{manifest}:{lineno}: {i} is not a requirement of {requirements}")
        if (fn, prop) in listed:
            errors.append(f"{manifest}:{lineno}: {fn}: {prop} listed twice")
        listed[(fn, prop)] = (lineno, ids)
        found = goals.get((fn, prop))
        if not found:
            errors.append(f"{manifest}:{lineno}: {fn}: {prop} ({', '.join(ids)}): "
                          f"no such property in {report} (missing or renamed)")
        elif not all(found):
            errors.append(f"{manifest}:{lineno}: {fn}: {prop} ({', '.join(ids)}): "
                          f"{found.count(False)} of {len(found)} goals not proved")
        elif tags_of(prop) and sorted(ids) != tags_of(prop):
            errors.append(f"{manifest}:{lineno}: {fn}: {prop} is tagged "
                          f"{', '.join(tags_of(prop))} but listed under {', '.join(ids)}")
    for (fn, prop), _ in sorted(goals.items()):
        tags = tags_of(prop)
        if tags and (fn, prop) not in listed:
            errors.append(f"{report}: {fn}: {prop} carries {', '.join(tags)} "
                          f"but is not in {manifest}")
    covered = {i for _, _, _, _, ids in rows for i in ids}
    for rid in sorted(req_ids - outside):
        if rid not in covered:
            errors.append(f"{requirements}: {rid} has no required property in {manifest}")

    n_ok = sum(1 for k in listed if goals.get(k) and all(goals[k]))
    print(f"property-gate {module}: {n_ok}/{len(listed)} required properties present and proved, "
          f"{len(errors)} error(s)")
    for e in errors:
        print("  " + e, file=sys.stderr)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
