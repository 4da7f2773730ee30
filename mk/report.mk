# mk/report.mk -- the certification-style evidence package.
#   make report        regenerate reports/evidence/ (index.html, evidence.md, fig/)
#   make report-check  the same, and fail on any traceability gap, unproved
#                      goal or failed test, or on a page that does not render
#                      (raw Markdown table text, a missing figure) in chromium;
#                      prints the page to report.pdf
# Both re-run what the package is drawn from: tests (JUnit XML), proof
# replay, coverage, the braking campaign (traces for the figures) and the
# fault grid (its results table, build/faults/faults.md).
EVIDENCE_DIR := $(LIVE_REPORTS)/evidence
EVIDENCE     := python3 tools/evidence/evidence.py --out $(EVIDENCE_DIR) --build $(BUILD) --reports $(LIVE_REPORTS) \
                --campaign $(BUILD)/campaign --faults $(BUILD)/faults/faults.md --cflags "$(CFLAGS)"

.PHONY: report report-check report-inputs report-campaign
report-campaign: $(BIN)
	./$(BIN) campaign scenarios --out $(BUILD)/campaign > $(BUILD)/campaign.txt || \
	  echo "report: the campaign reported failures (shown in the package)"

# Inputs are gathered even when one of them fails: the package shows it.
report-inputs: $(BIN)
	-$(MAKE) --no-print-directory test
	-$(MAKE) --no-print-directory proof-replay
	-$(MAKE) --no-print-directory coverage
	-$(MAKE) --no-print-directory mcdc
	-$(MAKE) --no-print-directory faults
	$(MAKE) --no-print-directory report-campaign

report: report-inputs
	$(EVIDENCE)

# every committed record must describe the current sources (make records),
# and the mutation record must kill every non-equivalent mutant; last, the
# page as a reader sees it (tools/evidence/render_check.py)
report-check: report-inputs
	$(EVIDENCE) --check
	tools/records.py check
	tools/mutants/staleness.py
	$(MAKE) --no-print-directory report-render-check

# The generated page rendered in Debian's headless chromium, offline: no raw
# Markdown table text, every image loads, every <figure> has a caption; also
# printed to report.pdf. On the page as it is (make report first); the
# selftest feeds the checker a broken and a good page (two chromium runs).
.PHONY: report-render-check report-render-selftest
report-render-check: | $(BUILD)/.bootstrapped
	python3 tools/evidence/render_check.py --pdf $(EVIDENCE_DIR)/report.pdf $(EVIDENCE_DIR)/index.html
report-render-selftest: | $(BUILD)/.bootstrapped
	@tools/evidence/render_check_selftest.sh

# Exact traceability (tools/evidence/tracematrix.py): every name a
# requirement row gives must resolve (functions, WP properties, tests) and
# every tagged item must be named; after the proof replay, whose reports it
# reads. The selftest feeds it wrong rows.
.PHONY: trace-check trace-selftest
trace-check: proof-replay
	@python3 tools/evidence/tracematrix.py --wp $(PROOF_REPORTS)
trace-selftest:
	@tools/evidence/tracematrix_selftest.sh
