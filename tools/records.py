#!/usr/bin/env python3
"""records.py update|check [--live DIR] [--only NAME,...] -- the reviewed records under reports/.

make check, make report and the proof, coverage, fuzz, E-ACSL and mutation
targets write their results under build/reports/ (LIVE_REPORTS) only. The
records committed under reports/ change only through `make records`
(`records.py update`), which copies the live results that exist into
reports/ and writes reports/records.json: per record, its files with their
SHA-256, the commit, whether the sources were modified, and the SHA-256 of
the sources the record describes (the tracked files under its source paths,
as they are in the working tree).

`records.py check` (make report-check) recomputes each record's sources
hash and fails (exit 1) when a record is stale (its sources changed since),
missing, or its files differ from the hashes in records.json (edited by
hand). status() gives the same per-record table to the evidence report.
"""
import hashlib
import json
import os
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MANIFEST = os.path.join(ROOT, "reports", "records.json")

# name: (live subdirectory, files, committed directory, sources it describes)
RECORDS = {
    "proofs": ("proofs", ["controller.json", "controller.csv", "controller.summary", "all.json",
                          "all.csv", "summary.md", "eva.json"], "reports/proofs",
               # what the proofs read: the sources WP and Eva analyse (Eva's closed
               # loop runs src/sim), the shared ACSL and the manifest and
               # requirement tables the property gate reads; not the prose of
               # spec/ (hazards, FMEA), which no proof reads
               ["src/controller", "src/plant", "src/sim", "spec/*.h", "spec/properties.tsv",
                "spec/requirements.md", "spec/plant_requirements.md", "proofs",
                "mk/proof.mk", "mk/proof-plant.mk", "mk/proof-common.mk"]),
    "coverage": ("coverage", ["summary.json", "controller.json", "uncovered.txt", "mcdc.json",
                              "mcdc.txt", "mcdc-uncovered.txt"], "reports/coverage",
                 ["src", "tests", "mk/coverage.mk", "mk/mcdc.mk"]),
    "fuzz": ("fuzz", ["last_campaign.json", "history.jsonl", "bench.json", "bench-fast.json"],
             "reports/fuzz", ["src", "fuzz"]),
    "eacsl": ("eacsl", ["summary.json", "summary.md"], "reports/eacsl", ["src", "proofs/plant/eacsl"]),
    "mutants": ("mutants", ["mutants.json"], "reports/mutants",
                ["src/controller", "spec/*.h", "tools/mutants/mutants.tsv"]),
    # make pil: the firmware's sources, the host side it is compared with
    # (the simulator, the client) and the scenarios it runs
    "pil": ("pil", ["pil.json", "pil.txt"], "reports/pil",
            ["src", "tools/pil", "mk/pil.mk", "scenarios"]),
}


def git(*args):
    return subprocess.run(["git", "-C", ROOT, *args], capture_output=True, text=True,
                          check=True).stdout


def sources_hash(paths):
    """SHA-256 over the tracked files under paths (working-tree content)."""
    h = hashlib.sha256()
    for rel in sorted(git("ls-files", "-z", "--", *paths).split("\0")):
        if not rel:
            continue
        full = os.path.join(ROOT, rel)
        if not os.path.isfile(full):
            continue
        with open(full, "rb") as fp:
            h.update(rel.encode() + b"\0" + hashlib.sha256(fp.read()).digest())
    return h.hexdigest()


def file_hash(path):
    with open(path, "rb") as fp:
        return hashlib.sha256(fp.read()).hexdigest()


def load():
    try:
        with open(MANIFEST, encoding="utf-8") as fp:
            return json.load(fp)
    except (OSError, ValueError):
        return {}


def update(live, only=None):
    manifest = load()
    commit = git("rev-parse", "HEAD").strip()
    for name, (sub, files, dest, srcs) in RECORDS.items():
        if only and name not in only:
            continue
        present = [f for f in files if os.path.isfile(os.path.join(live, sub, f))]
        if not present:
            print(f"records: {name}: no live result under {os.path.join(live, sub)}; kept as committed")
            continue
        os.makedirs(os.path.join(ROOT, dest), exist_ok=True)
        for f in present:
            tmp = os.path.join(ROOT, dest, f + ".tmp")
            shutil.copyfile(os.path.join(live, sub, f), tmp)
            os.replace(tmp, os.path.join(ROOT, dest, f))
        kept = [f for f in files if f not in present and os.path.isfile(os.path.join(ROOT, dest, f))]
        dirty = bool(git("status", "--porcelain", "--", *srcs).strip())
        manifest[name] = {"commit": commit, "sources_modified": dirty, "sources": srcs,
                          "sources_sha256": sources_hash(srcs),
                          "files": {f"{dest}/{f}": file_hash(os.path.join(ROOT, dest, f))
                                    for f in present + kept}}
        print(f"records: {name}: {', '.join(present)} -> {dest}/ (commit {commit[:12]}"
              f"{', sources modified' if dirty else ''})")
    tmp = MANIFEST + ".tmp"
    with open(tmp, "w", encoding="utf-8") as fp:
        json.dump(manifest, fp, indent=1, sort_keys=True)
        fp.write("\n")
    os.replace(tmp, MANIFEST)


def status():
    """Per record: (name, commit, state) with state current / stale / edited / missing."""
    manifest = load()
    head = git("rev-parse", "HEAD").strip()
    rows = []
    for name, (_sub, _files, _dest, srcs) in RECORDS.items():
        rec = manifest.get(name)
        if rec is None:
            rows.append((name, "-", "missing (never recorded by make records)"))
            continue
        edited = [f for f, h in rec["files"].items()
                  if not os.path.isfile(os.path.join(ROOT, f)) or file_hash(os.path.join(ROOT, f)) != h]
        if edited:
            state = "edited: " + ", ".join(edited)
        elif rec["sources_sha256"] != sources_hash(srcs):
            state = "stale: " + ", ".join(srcs) + " changed since"
        else:
            state = "current" + (" (sources were modified when recorded)" if rec["sources_modified"] else "")
        commit = rec["commit"][:12] + (" (HEAD)" if rec["commit"] == head else "")
        rows.append((name, commit, state))
    return rows


def main():
    if len(sys.argv) < 2 or sys.argv[1] not in ("update", "check"):
        sys.exit(__doc__)
    live = os.path.join(ROOT, "build", "reports")
    if "--live" in sys.argv:
        live = sys.argv[sys.argv.index("--live") + 1]
    if sys.argv[1] == "update":
        only = sys.argv[sys.argv.index("--only") + 1].split(",") if "--only" in sys.argv else None
        update(live, only)
        return 0
    bad = 0
    for name, commit, state in status():
        print(f"records: {name:9} {commit:20} {state}")
        bad += not state.startswith("current")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
