#!/usr/bin/env python3
"""run_mutants.py [--only M01,M02] [--jobs N] [--out FILE]

The mutation gate of the controller (make mutants). For each mutant of
tools/mutants/mutants.tsv, in a scratch copy of the tree under
build/mutants/<id>/:

  0. HEAD's tree is extracted once (build/mutants/_head): mutants are made
     from what is committed, never from the working tree;
  1. the mutation is applied (its original text must occur exactly once);
  2. WP proves the changed function, with the settings of the proof part
     that holds it (mk/proof.mk) and the same timeout, in update mode from a
     scratch copy of the committed cache (proofs/cache/controller): the
     mutant is killed by proof when a goal is left unproved;
  3. otherwise the unit and closed-loop tests run (make test): killed by
     test when one fails.

A mutant that survives both is "survived", unless the catalogue marks it
equivalent with its argument ("equivalent"). The record (default
build/reports/mutants/mutants.json) names the commit and the SHA-256 of the
controller sources it was made from, and each mutant's verdict and killer;
make records commits it to reports/mutants/.
Exit 1 if a non-equivalent mutant survived.

Frama-C resolves relative paths against $PWD: the runner sets it to the
scratch tree (a first trial without it proved the unmutated sources).
"""
import argparse
import concurrent.futures
import datetime
import hashlib
import io
import json
import os
import re
import shutil
import subprocess
import sys
import tarfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CATALOGUE = os.path.join(ROOT, "tools", "mutants", "mutants.tsv")
SCRATCH = os.path.join(ROOT, "build", "mutants")


def make_var(name):
    """A variable of the proof makefiles, as make expands it."""
    out = subprocess.run(["make", "--no-print-directory", "-s", "-C", ROOT, f"print-{name}"],
                         capture_output=True, text=True, check=True)
    return out.stdout.strip()


def read_catalogue():
    rows = []
    with open(CATALOGUE, encoding="utf-8") as fp:
        for lineno, line in enumerate(fp, 1):
            if line.startswith("#") or not line.strip():
                continue
            cols = line.rstrip("\n").split("\t")
            if len(cols) != 7:
                sys.exit(f"{CATALOGUE}:{lineno}: expected 7 tab-separated columns, got {len(cols)}")
            mid, fname, fn, cls, orig, repl, equiv = cols
            rows.append({"id": mid, "file": fname, "function": fn, "class": cls,
                         "original": orig.replace("\\n", "\n"),
                         "replacement": repl.replace("\\n", "\n"), "equivalent": equiv.strip()})
    return rows


def sources_hash(top):
    """SHA-256 of what the mutants and their proofs read in the tree at top:
    the controller's C sources and headers and the shared ACSL logic
    (spec/*.h). make report-check recomputes it (tools/mutants/staleness.py)."""
    h = hashlib.sha256()
    for d in ("src/controller", "spec"):
        for name in sorted(n for n in os.listdir(os.path.join(top, d)) if n.endswith((".c", ".h"))):
            with open(os.path.join(top, d, name), "rb") as fp:
                h.update(name.encode() + b"\0" + fp.read())
    return h.hexdigest()


def head_tree():
    """HEAD's tree (git archive) under build/mutants/_head: mutants are made
    from what is committed, so that the record names what it tested."""
    top = os.path.join(SCRATCH, "_head")
    shutil.rmtree(top, ignore_errors=True)
    os.makedirs(top)
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "HEAD"], capture_output=True,
                            text=True, check=True).stdout.strip()
    tar = subprocess.run(["git", "-C", ROOT, "archive", commit], capture_output=True, check=True).stdout
    with tarfile.open(fileobj=io.BytesIO(tar)) as t:
        t.extractall(top)
    return top, commit


def scratch_tree(mid, head):
    """A copy of HEAD's tree, with its committed cache, for one mutant."""
    top = os.path.join(SCRATCH, mid)
    shutil.rmtree(top, ignore_errors=True)
    shutil.copytree(head, top, symlinks=True)
    return top


def apply(top, m):
    path = os.path.join(top, "src", "controller", m["file"])
    with open(path, encoding="utf-8") as fp:
        text = fp.read()
    n = text.count(m["original"])
    if n != 1:
        raise RuntimeError(f"{m['id']}: original text occurs {n} times in {m['file']}")
    with open(path, "w", encoding="utf-8") as fp:
        fp.write(text.replace(m["original"], m["replacement"]))


def prove(top, m, settings):
    fn = m["function"]
    extra = ["-wp-no-let"] if fn in settings["nolet"] else []
    report = os.path.join(top, "wp.json")
    cmd = ["frama-c", "-load-module", settings["poll"], "-cpp-extra-args=-Isrc/controller -Ispec",
           "-wp-fct", fn, *extra, *settings["srcs"], *settings["common"],
           *settings["sched"],
           "-wp-cache", "update", "-wp-cache-dir", "proofs/cache/controller",
           "-wp-report-json", report]
    # Frama-C resolves relative file names against $PWD, not the process's
    # working directory: without PWD it proved the unmutated tree
    env = dict(os.environ, WHY3CONFIG=os.path.join(top, "proofs", "why3.conf"), PWD=top)
    run = subprocess.run(cmd, cwd=top, capture_output=True, text=True, env=env)
    if not os.path.exists(report):
        return "error", (run.stdout + run.stderr)[-400:]
    with open(report, encoding="utf-8") as fp:
        data = json.load(fp)
    unproved = []
    for f, goals in data.get("wp:functions", {}).items():
        for g, res in goals.items():
            r = res.get("wp:main", {})
            if r.get("valid", 0) < r.get("total", 0):
                unproved.append(g)
    total = data.get("wp:global", {}).get("wp:main", {})
    if unproved:
        return "killed", f"proof: {len(unproved)} of {total.get('total')} goals unproved, first {sorted(unproved)[0]}"
    return "survived", f"proof: {total.get('valid')}/{total.get('total')} goals proved"


def test(top):
    run = subprocess.run(["make", "-s", "-j2", "test"], cwd=top, capture_output=True, text=True,
                         env=dict(os.environ, PWD=top))
    if run.returncode == 0:
        return "survived", "tests: all passed"
    failed = sorted(set(re.findall(r"\[  FAILED  \] (test_\w+)", run.stdout + run.stderr)))
    return "killed", "test: " + (", ".join(failed[:4]) if failed else (run.stdout + run.stderr)[-300:])


def run_one(m, settings, head):
    start = time.time()
    top = scratch_tree(m["id"], head)
    apply(top, m)
    verdict, proof_note = prove(top, m, settings)
    killer = proof_note
    by = "proof" if verdict == "killed" else None
    if verdict == "survived":
        verdict, killer = test(top)
        by = "test" if verdict == "killed" else None
    if verdict == "survived" and m["equivalent"]:
        verdict = "equivalent"
    shutil.rmtree(top, ignore_errors=True)
    return {"id": m["id"], "file": m["file"], "function": m["function"], "class": m["class"],
            "verdict": verdict, "killed_by": by, "detail": killer, "proof": proof_note,
            "equivalent_argument": m["equivalent"] or None, "seconds": round(time.time() - start, 1)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--only", default="")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "reports", "mutants", "mutants.json"))
    args = ap.parse_args()
    rows = read_catalogue()
    if args.only:
        want = set(args.only.split(","))
        rows = [r for r in rows if r["id"] in want]
    settings = {"common": make_var("WP_COMMON").split(),
                "nolet": set(make_var("PROOF_controller_NOLET").split()),
                "poll": os.path.join(ROOT, make_var("WP_POLL_CMXS")),
                "sched": make_var("PROOF_controller_offline_SCHED").split(),
                "srcs": make_var("PROOF_controller_SRCS").split()}
    head, commit = head_tree()
    results = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futs = {pool.submit(run_one, m, settings, head): m for m in rows}
        for fut in concurrent.futures.as_completed(futs):
            r = fut.result()
            results.append(r)
            print(f"mutant {r['id']} {r['function']} ({r['class']}): {r['verdict']}"
                  f"{' by ' + r['killed_by'] if r['killed_by'] else ''} -- {r['detail']} "
                  f"[{r['seconds']} s]", flush=True)
    results.sort(key=lambda r: r["id"])
    equivalent = sum(r["verdict"] == "equivalent" for r in results)
    killed = sum(r["verdict"] == "killed" for r in results)
    by_proof = sum(r["killed_by"] == "proof" for r in results)
    live = len(results) - equivalent
    record = {"commit": commit, "controller_sources_sha256": sources_hash(head),
              "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
              "mutants": len(results), "equivalent": equivalent, "killed": killed,
              "killed_by_proof": by_proof, "score": (killed / live) if live else 1.0,
              "proof_share": (by_proof / killed) if killed else 0.0, "results": results}
    if not args.only:
        os.makedirs(os.path.dirname(args.out), exist_ok=True)
        tmp = args.out + ".tmp"
        with open(tmp, "w", encoding="utf-8") as fp:
            json.dump(record, fp, indent=1)
            fp.write("\n")
        os.replace(tmp, args.out)
    print(f"mutants: {killed}/{live} non-equivalent killed ({by_proof} by proof), "
          f"{equivalent} equivalent, {sum(r['verdict'] == 'survived' for r in results)} survived")
    return 0 if killed == live else 1


if __name__ == "__main__":
    sys.exit(main())
