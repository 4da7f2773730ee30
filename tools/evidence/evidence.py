#!/usr/bin/env python3
"""Build the certification-style evidence package under build/reports/evidence/.

Usage: evidence.py [--root DIR] [--out DIR] [--build DIR] [--campaign DIR]
                   [--cflags FLAGS] [--check]

Everything in the package is generated from the tree and from the results
the other make targets leave (proof reports, JUnit XML, coverage, fuzz
record, campaign CSV and traces): nothing is written by hand. With --check
the exit status is 1 when any requirement has a missing link (a gap) or an
unproved goal / failed test, so `make report-check` can gate on it.
"""
import argparse
import csv
import datetime
import html
import pathlib
import subprocess
import sys

import figures
import results
import sources

COLUMNS = ["code", "acsl", "wp", "tests", "closed_loop", "coverage"]


def sh(cmd, cwd=None):
    try:
        r = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired):
        return "not found"
    out = (r.stdout or r.stderr).strip().splitlines()
    return out[0].strip() if out else "not found"


def configuration(root, cflags):
    dirty = subprocess.run(["git", "status", "--porcelain"], cwd=root,
                           capture_output=True, text=True).stdout.strip()
    return [
        ("git commit", sh(["git", "rev-parse", "HEAD"], cwd=root)),
        ("working tree", "dirty (uncommitted changes)" if dirty else "clean"),
        ("date (UTC)", datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M:%S")),
        ("gcc", sh(["gcc", "--version"])),
        ("clang", sh(["clang-19", "--version"])),
        ("build flags", cflags or "(see mk/common.mk)"),
        ("Frama-C", sh(["frama-c", "-version"])),
        ("Why3", sh(["why3", "--version"])),
        ("z3", sh(["z3", "--version"])),
        ("cvc4", sh(["cvc4", "--version"])),
        ("cvc5", sh(["cvc5", "--version"])),
        ("gappa", sh(["gappa", "--version"])),
        ("cmocka", sh(["dpkg-query", "-W", "-f=${Version}", "libcmocka-dev"])),
        ("libinih", sh(["dpkg-query", "-W", "-f=${Version}", "libinih-dev"])),
        ("GSL", sh(["dpkg-query", "-W", "-f=${Version}", "libgsl-dev"])),
        ("NLopt", sh(["dpkg-query", "-W", "-f=${Version}", "libnlopt-dev"])),
        ("lcov", sh(["lcov", "--version"])),
        ("gcovr", sh(["gcovr", "--version"])),
        ("gnuplot", sh(["gnuplot", "--version"])),
        ("pandoc", sh(["pandoc", "--version"])),
    ]


def json_compact(obj):
    if isinstance(obj, dict):
        return ", ".join("%s %s" % (k, json_compact(v)) for k, v in obj.items())
    if isinstance(obj, list):
        return ", ".join(json_compact(v) for v in obj)
    return str(obj)


def md_table(header, rows):
    # starts with a blank line: pandoc reads a pipe table straight after a
    # paragraph line as more of the paragraph (render_check.py catches it)
    out = ["", "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in rows:
        out.append("| " + " | ".join(str(c).replace("|", "\\|").replace("\n", " ") for c in r) + " |")
    return "\n".join(out)


class Evidence:
    def __init__(self, args):
        self.root = pathlib.Path(args.root).resolve()
        self.out = pathlib.Path(args.out)
        self.build = pathlib.Path(args.build)
        self.campaign = pathlib.Path(args.campaign)
        self.faults_md = pathlib.Path(args.faults)
        self.cflags = args.cflags
        self.reports = pathlib.Path(args.reports)
        self.open_items = []
        self.gaps = 0
        self.failures = 0

    # ---- gathering -------------------------------------------------------
    def gather(self):
        r = self.root
        self.reqs = sources.read_requirements(r / "spec")
        self.impl, self.acsl = sources.scan_tree(r, ["src"])
        _, spec_acsl = sources.scan_tree(r, ["spec"], (".h", ".acsl"))
        self.acsl += spec_acsl
        self.unit_tests = sources.scan_tests(r, "tests/unit")
        self.loop_tests = sources.scan_tests(r, "tests/scenario")
        self.scen_tags = sources.scan_scenarios(r)
        # this run's results (build/reports); the fuzz campaign, which make
        # check does not run, falls back to its committed record
        self.live = self.reports.resolve()
        lv = self.live
        self.goals = results.wp_goals(lv / "proofs")
        self.proof_lines = results.proof_summaries(lv / "proofs")
        self.junit = results.junit(self.build / "junit")
        self.lcov = results.lcov_functions(self.build / "cov/lcov.info")
        self.cov_src = results.json_file(lv / "coverage/summary.json")
        self.cov_ctrl = results.json_file(lv / "coverage/controller.json")
        self.mcdc = results.json_file(lv / "coverage/mcdc.json")
        fuzz_live = lv / "fuzz/last_campaign.json"
        self.fuzz = results.json_file(fuzz_live if fuzz_live.exists() else r / "reports/fuzz/last_campaign.json")
        self.eva = results.json_file(lv / "proofs/eva.json")
        pil_live = lv / "pil/pil.json"
        self.pil = results.json_file(pil_live if pil_live.exists() else r / "reports/pil/pil.json")
        self.rows = results.campaign_rows(self.campaign / "campaign.csv")

    # ---- traceability ----------------------------------------------------
    def _goals_for(self, props):
        names = {p for p in props}
        return [g for g in self.goals if any(n in g["goal"] for n in names)]

    def _coverage_for(self, funcs):
        cells = []
        for file, fn in sorted(funcs):
            # a tag at a declaration in a header is covered by the definition
            # of the same function in the sources
            same = (lambda k: k[0].endswith(file)) if file.endswith(".c") else (lambda k: "/src/" in k[0])
            hit = [(v, k) for k, v in self.lcov.items() if k[1] == fn and same(k)]
            if not hit:
                cells.append((fn, None))
                continue
            (hits, found, covered), _ = hit[0]
            cells.append((fn, 100.0 * covered / found if found else 100.0))
        return cells

    def matrix(self):
        """One row per requirement row of the tables (SR and PR), with the
        names the row (and the property manifest) give, resolved exactly
        (tracematrix.py); every name that does not resolve is a gap."""
        import fnmatch
        import tracematrix as trace
        trows, errors = trace.check(self.root, self.live / "proofs", self.build / "junit")
        for e in errors:
            self.gaps += 1
            self.open_items.append(("traceability", e))
        by_key = {}
        for g in self.goals:
            p = trace.property_of(g["function"], g["goal"])
            if p:
                by_key.setdefault((g["function"], p), []).append(g)
        rows = []
        for rid, row in trows.items():
            if "error" in row:
                continue
            title = self.reqs.get(rid, "")
            props = row.get("required", []) + [fp for fp in row.get("props", []) if fp[0]]
            props = sorted(set(props))
            goals = [g for fp in props for g in by_key.get(fp, [])]
            tests = sorted({t for pat in row["tests"] for t in self.junit if fnmatch.fnmatchcase(t, pat)})
            bad_goals = [g["goal"] for g in goals if g["status"] != "proved"]
            bad_tests = [t for t in tests if self.junit[t][0] != "passed"]
            if bad_goals:
                self.failures += 1
                self.open_items.append((rid, "unproved goals: " + ", ".join(bad_goals)))
            if bad_tests:
                self.failures += 1
                self.open_items.append((rid, "tests not passed: " + ", ".join(bad_tests)))
            cov = self._coverage_for(sorted({("src", fn) for fn in row["code"]}))
            n_ok = sum(1 for g in goals if g["status"] == "proved")
            rows.append([
                rid, title,
                "<br>".join("`%s`" % fn for fn in row["code"]) or "**GAP**",
                "<br>".join("`%s: %s`" % fp for fp in props) or "**GAP**",
                ("%d/%d proved" % (n_ok, len(goals))) if goals else "**GAP**",
                "<br>".join("`%s` %s" % (t, self.junit[t][0]) for t in tests) or "**GAP**",
                "<br>".join("`%s` %s" % (fn, "%.0f %%" % c if c is not None else "n/a") for fn, c in cov) or "**GAP**",
            ])
        return rows

    # ---- sections --------------------------------------------------------
    def section_config(self):
        return "## 1. Configuration identification\n\n" + md_table(["item", "value"], configuration(self.root, self.cflags))

    def section_requirements(self):
        if not self.reqs:
            self.open_items.append(("spec", "no requirements found in spec/requirements*.md"))
            self.gaps += 1
        return ("## 2. Safety requirements\n\nSource: `spec/requirements.md`.\n\n"
                + md_table(["ID", "requirement"], self.reqs.items()))

    def section_matrix(self):
        rows = self.matrix()
        head = ["ID", "requirement", "implementing functions", "ACSL properties", "WP goals",
                "tests (unit and closed loop)", "coverage of implementing code"]
        return ("## 3. Traceability matrix\n\nFrom the rows of `spec/requirements.md` and "
                "`spec/plant_requirements.md` and the property manifest `spec/properties.tsv`, every "
                "name resolved exactly (`tools/evidence/tracematrix.py`): functions against the code's "
                "definitions, properties and goals against the WP reports, tests against the JUnit "
                "results; an item tagged with an ID that its row does not name is a gap too. "
                "**GAP** marks a missing link.\n\n" + md_table(head, rows))

    def section_proofs(self):
        parts = ["## 4. Formal proofs\n"]
        if not self.goals:
            self.open_items.append(("proofs", "no WP report found under %s/proofs/" % self.live))
            self.failures += 1
        for mod, line in self.proof_lines.items():
            parts.append("- `%s`: %s" % (mod, line))
        merged = results.json_file(self.live / "proofs/all.json")
        if isinstance(merged, dict) and isinstance(merged.get("goals"), list):
            # the merged report knows the model, the prover and whether each
            # goal was replayed from the cache or proved afresh
            by = {}
            for g in merged["goals"]:
                key = (g.get("module"), g.get("model"), g.get("kind"), g.get("prover"), g.get("mode"))
                n, ok, t = by.get(key, (0, 0, 0.0))
                by[key] = (n + 1, ok + (g.get("status") in ("valid", "passed")), t + (g.get("time_s") or 0.0))
            parts.append("")
            parts.append(md_table(["module", "model", "kind", "prover", "mode", "goals", "proved", "time [s]"],
                                  [k + (n, ok, "%.1f" % t) for k, (n, ok, t) in sorted(by.items(), key=str)]))
            timing = merged.get("timing", {})
            def secs(v):
                return "not measured" if v is None else "%s s" % v
            targets = timing.get("targets") or {}
            parts.append("\nTiming: from scratch %s (target %s), replay %s (target %s)."
                         % (secs(timing.get("proof_from_scratch_s")), secs(targets.get("proof_from_scratch_s")),
                            secs(timing.get("replay_s")), secs(targets.get("replay_s"))))
            versions = merged.get("versions")
            if isinstance(versions, list) and versions and isinstance(versions[0], dict):
                keys = list(versions[0].keys())
                parts.append("\nTool versions of the proofs (`tools/versions.env`):\n")
                parts.append(md_table(keys, [[v.get(k) for k in keys] for v in versions]))
            elif versions:
                parts.append("\nTool versions of the proofs: %s." % json_compact(versions))
        else:
            by = {}
            for g in self.goals:
                key = (g["module"], ",".join(g["provers"]) or "-")
                n, ok, t = by.get(key, (0, 0, 0.0))
                by[key] = (n + 1, ok + (g["status"] == "proved"), t + g["time_s"])
            parts.append("")
            parts.append(md_table(["module", "prover(s)", "goals", "proved", "prover time [s]"],
                                  [(m, p, n, ok, "%.1f" % t) for (m, p), (n, ok, t) in sorted(by.items())]))
        unproved = [g for g in self.goals if g["status"] != "proved"]
        per_module = {}
        for g in unproved:
            per_module.setdefault(g["module"], []).append(g["goal"])
        for mod, names in sorted(per_module.items()):
            shown = ", ".join(names[:8]) + (" and %d more" % (len(names) - 8) if len(names) > 8 else "")
            self.open_items.append(("proof", "%s: %d unproved goal(s): %s" % (mod, len(names), shown)))
        if unproved:
            self.failures += 1
        parts.append("\n### Eva (floating-point runtime errors)\n")
        if self.eva is None:
            parts.append("No Eva report (`reports/proofs/eva.json`) was found.")
            self.open_items.append(("eva", "Eva analysis of the plant not run / no report"))
        else:
            alarms = self.eva.get("alarms", [])
            parts.append("%d alarm(s)." % len(alarms))
            if alarms:
                parts.append(md_table(["location", "alarm", "justification"],
                                      [(a.get("location", ""), a.get("alarm", ""), a.get("justification", "**none**"))
                                       for a in alarms]))
                for a in alarms:
                    if not a.get("justification"):
                        self.open_items.append(("eva", "unjustified alarm at %s" % a.get("location")))
                        self.failures += 1
        return "\n".join(parts)

    def section_tests(self):
        parts = ["## 5. Tests and coverage\n"]
        suites = {}
        for name, (st, suite) in self.junit.items():
            s = suites.setdefault(suite, {"passed": 0, "failed": 0, "skipped": 0, "not run": 0})
            s[st] = s.get(st, 0) + 1
        if not suites:
            self.open_items.append(("tests", "no JUnit results found (run make test)"))
            self.failures += 1
        parts.append(md_table(["suite", "passed", "failed", "skipped"],
                              [(k, v["passed"], v["failed"], v["skipped"]) for k, v in sorted(suites.items())]))
        failed = [n for n, (st, _) in self.junit.items() if st == "failed"]
        if failed:
            self.failures += 1
            self.open_items.append(("tests", "failed: " + ", ".join(failed)))
        parts.append("\nTotal: %d test cases, %d failed.\n" % (len(self.junit), len(failed)))
        cov_rows = []
        for name, data, gl, gb in (("controller", self.cov_ctrl, 100, 100), ("src/", self.cov_src, 95, 90)):
            if data is None:
                cov_rows.append((name, "n/a", gl, "n/a", gb, "not measured"))
                self.open_items.append(("coverage", "%s coverage not measured" % name))
                continue
            l, b = data.get("line_percent", 0), data.get("branch_percent", 0)
            ok = l >= gl and b >= gb
            if not ok:
                self.open_items.append(("coverage", "%s below gate: lines %.1f %%, branches %.1f %%" % (name, l, b)))
            cov_rows.append((name, "%.1f" % l, gl, "%.1f" % b, gb, "met" if ok else "**below gate**"))
        if self.mcdc is None:
            cov_rows.append(("controller MC/DC", "n/a", "", "n/a", 100, "not measured"))
            self.open_items.append(("coverage", "MC/DC not measured"))
        else:
            m = self.mcdc.get("data", [{}])[0].get("totals", {}).get("mcdc", self.mcdc.get("totals", {}).get("mcdc", {}))
            pct = m.get("percent", 0)
            cov_rows.append(("controller MC/DC", "", "", "%.1f (%s/%s pairs)" % (pct, m.get("covered"), m.get("count")),
                             100, "met" if pct >= 100 else "**below gate**"))
            if pct < 100:
                self.open_items.append(("coverage", "MC/DC below gate: %.1f %%" % pct))
        parts.append(md_table(["scope", "lines %", "gate", "branches / MC/DC %", "gate", "verdict"], cov_rows))
        return "\n".join(parts)

    def section_fuzz(self):
        parts = ["## 6. Fuzzing\n"]
        if not self.fuzz:
            parts.append("No fuzz campaign record (`reports/fuzz/last_campaign.json`).")
            self.open_items.append(("fuzz", "no fuzz campaign record"))
            return "\n".join(parts)
        harnesses = self.fuzz.get("harnesses", self.fuzz if isinstance(self.fuzz, list) else [])
        rows = []
        for h in harnesses:
            name = h.get("harness", h.get("name"))
            rows.append((name, h.get("session_total_seconds", h.get("seconds")),
                         h.get("session_total_execs", h.get("execs")), h.get("exec_per_s"),
                         h.get("features"), h.get("corpus_files", h.get("corpus_size")),
                         h.get("crashes"), h.get("date")))
            if h.get("crashes"):
                self.open_items.append(("fuzz", "%s: %s crash(es) in the last run" % (name, h.get("crashes"))))
            if (h.get("session_total_seconds") or h.get("seconds") or 0) < 600:
                self.open_items.append(("fuzz", "%s: under 10 minutes of fuzzing recorded" % name))
        parts.append(md_table(["harness", "total seconds", "total execs", "exec/s (last run)", "features",
                               "corpus files", "crashes (last run)", "last run"], rows))
        if self.fuzz.get("generated"):
            parts.append("\nRecord generated %s with %s." % (self.fuzz.get("generated"), self.fuzz.get("clang", "")))
        return "\n".join(parts)

    def section_pil(self):
        parts = ["## 6a. Processor in the loop\n"]
        p = self.pil
        if not p:
            parts.append("No processor-in-the-loop record (`make pil`, `reports/pil/pil.json`).")
            self.open_items.append(("pil", "no processor-in-the-loop record"))
            return "\n".join(parts)
        if p.get("identical") != p.get("scenarios"):
            self.open_items.append(("pil", "%s of %s scenarios differ from the host build" % (
                p.get("scenarios", 0) - p.get("identical", 0), p.get("scenarios"))))
        size, stack, step, budget = p["size_bytes"], p["stack_bytes"], p["abs_exec_step"], p["budget"]
        parts.append("The controller cross-built for %s, in lock-step against every abs=on "
                     "scenario of the default campaign (docs/pil.md).\n" % p["target"])
        parts.append(md_table(["figure", "value"], [
            ("scenarios with trace.csv byte-identical to the host build", "%s/%s" % (p["identical"], p["scenarios"])),
            ("code size text / data / bss (bytes)", "%s / %s / %s" % (size["text"], size["data"], size["bss"])),
            ("stack: call-graph worst case / bound / measured high-water (bytes)",
             "%s / %s / %s" % (stack["static_worst"], stack["bound"], stack["measured_high_water"])),
            ("abs_exec_step instructions min / mean / max", "%s / %s / %s over %s calls" % (
                step["instructions_min"], step["instructions_mean"], step["instructions_max"], step["calls"])),
            ("worst step against %g ms at %g MIPS" % (budget["period_s"] * 1e3, budget["dsp_mips"]),
             "%.1f %% of %s instructions" % (100 * budget["max_share_of_period"],
                                            budget["dsp_instructions_per_period"])),
        ]))
        return "\n".join(parts)

    def section_braking(self):
        parts = ["## 7. Closed-loop braking results\n"]
        if not self.rows:
            self.open_items.append(("campaign", "no campaign results (%s/campaign.csv)" % self.campaign))
            self.failures += 1
            return "\n".join(parts)
        def col(r, prefix):
            for k, v in r.items():
                if k.split(" ")[0] == prefix:
                    return v
            return ""
        rows = []
        for r in self.rows:
            def f(name, fmt="%.1f"):
                v = col(r, name)
                try:
                    return fmt % float(v)
                except ValueError:
                    return v
            # a run that reached max_time_s has covered a distance, not
            # stopped in it: marked, as in the campaign's own tables
            stopped = r.get("stopped") == "1"
            stop = f("stop_distance_m") if stopped else ">" + f("stop_distance_m")
            status = r.get("status") if stopped else "%s (not stopped)" % r.get("status")
            rows.append((r.get("scenario"), r.get("abs_unit"), f("runway_mu_max", "%.2f"), stop,
                         f("ideal_stop_distance_m"), f("antiskid_efficiency", "%.3f"),
                         f("spinup_slip_peak", "%.3f"), f("max_slip_after_spinup", "%.3f"),
                         f("locked_wheel_time_s", "%.2f"), f("brake_energy_j", "%.3g"), status))
            if r.get("status") != "ok" or not stopped:
                self.open_items.append(("campaign", "scenario %s: %s" % (r.get("scenario"), status)))
        parts.append(md_table(["scenario", "unit", "mu_max", "stop [m]", "ideal [m]", "efficiency",
                               "spin-up peak slip", "max slip after spin-up", "locked [s]",
                               "brake energy [J]", "status"], rows))
        parts.append("\nMax slip after spin-up counts from the end of the spin-up transient "
                     "(the wheel has caught up with the runway, docs/model.md \"Metrics\"); "
                     "the transient's own peak is 1 for a wheel at rest at touchdown. "
                     "A stop distance `>m` is the distance covered by a run that never stopped.\n")
        parts.append("\n### Figures (after the paper's Fig. 14)\n")
        figdir = self.out / "fig"
        figdir.mkdir(parents=True, exist_ok=True)
        groups = {}
        for r in self.rows:
            groups.setdefault(r.get("group") or r.get("scenario"), {})[r.get("abs_unit")] = r.get("scenario")
        for group, units in sorted(groups.items()):
            cells = []
            for unit in ("on", "off", "ideal"):
                name = units.get(unit)
                trace = self.campaign / str(name) / "trace.csv"
                if not name or not trace.exists():
                    continue
                png = figdir / ("%s.png" % name)
                try:
                    figures.plot(str(trace), str(png), "%s (abs=%s)" % (name, unit))
                except Exception as exc:  # noqa: BLE001 - a figure must not hide the rest
                    self.open_items.append(("figures", "%s: %s" % (name, exc)))
                    continue
                cells.append("![%s](fig/%s.png){width=32%%}" % (name, name))
            if cells:
                parts.append("**%s**\n\n%s\n" % (group, " ".join(cells)))
        return "\n".join(parts)

    def section_faults(self):
        """The fault grid's results table (tools/faults/table.py, make
        faults), included as generated with its headings moved one level
        down; a missing table is a failure of the package."""
        parts = ["## 8. Fault injection grid\n"]
        try:
            text = self.faults_md.read_text(encoding="utf-8")
        except OSError:
            self.open_items.append(("faults", "no fault grid table (%s: make faults)" % self.faults_md))
            self.failures += 1
            return "\n".join(parts)
        lines = text.splitlines()
        if lines and lines[0].startswith("# "):
            lines = lines[1:]  # the section heading above replaces the page title
        for line in lines:
            parts.append("#" + line if line.startswith("#") else line)
        try:
            with open(self.faults_md.with_name("faults.csv"), encoding="utf-8", newline="") as fp:
                missed = sum(1 for r in csv.DictReader(fp) if r["verdict"].startswith("MISSED"))
        except (OSError, KeyError):
            missed = 0
        if missed:
            self.open_items.append(("faults", "%d grid run(s) miss their safe state (open hazards "
                                    "of spec/fmea.md, reviewed in tools/faults/expected.tsv)" % missed))
        return "\n".join(parts)

    def section_records(self):
        """The committed records (reports/records.json, make records): each
        one's commit and whether it still describes the sources."""
        sys.path.insert(0, str(self.root / "tools"))
        import records  # noqa: E402 (tools/records.py)
        rows = records.status()
        for name, _commit, state in rows:
            if not state.startswith("current"):
                self.open_items.append(("record " + name, state))
        return ("## 9. Committed records\n\nThe reviewed records under `reports/` "
                "(written only by `make records`), the commit each was made at and whether "
                "its sources are unchanged since.\n\n" + md_table(["record", "commit", "state"], rows))

    def section_open(self):
        parts = ["## 10. Open items\n"]
        if not self.open_items:
            parts.append("None.")
        else:
            parts.append(md_table(["item", "reason"], self.open_items))
        return "\n".join(parts)

    def write(self):
        self.out.mkdir(parents=True, exist_ok=True)
        self.gather()
        body = [
            "% skidproof verification evidence",
            "",
            "Generated by `make report` (tools/evidence/evidence.py); do not edit.",
            "",
            self.section_config(), "",
            self.section_requirements(), "",
            self.section_matrix(), "",
            self.section_proofs(), "",
            self.section_tests(), "",
            self.section_fuzz(), "",
            self.section_pil(), "",
            self.section_braking(), "",
            self.section_faults(), "",
            self.section_records(), "",
        ]
        body.append(self.section_open())
        text = "\n".join(body) + "\n"
        md = self.out / "evidence.md"
        tmp = md.with_suffix(".md.tmp")
        tmp.write_text(text)
        tmp.replace(md)
        html_tmp = self.out / "index.html.tmp"
        r = subprocess.run(["pandoc", "--standalone", "--from", "markdown", "--to", "html5",
                            "--metadata", "title=skidproof verification evidence",
                            "-o", str(html_tmp), str(md)], capture_output=True, text=True)
        if r.returncode != 0:
            html_tmp.write_text("<pre>%s</pre>" % html.escape(text))
        html_tmp.replace(self.out / "index.html")
        return md


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--root", default=".")
    ap.add_argument("--out", default="build/reports/evidence")
    ap.add_argument("--reports", default="build/reports")
    ap.add_argument("--build", default="build")
    ap.add_argument("--campaign", default="build/campaign")
    ap.add_argument("--faults", default="build/faults/faults.md",
                    help="the fault grid's results table (tools/faults/table.py)")
    ap.add_argument("--cflags", default="")
    ap.add_argument("--check", action="store_true")
    args = ap.parse_args(argv)
    ev = Evidence(args)
    md = ev.write()
    print("evidence: %s (%d requirement(s), %d gap(s), %d failure(s), %d open item(s))"
          % (md, len(ev.reqs), ev.gaps, ev.failures, len(ev.open_items)))
    if args.check and (ev.gaps or ev.failures):
        for item, why in ev.open_items:
            print("  open: %s: %s" % (item, why))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
