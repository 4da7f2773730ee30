# mk/coverage.mk -- line/branch coverage (gcc --coverage, lcov + gcovr) of
# what make check runs dynamically: the unit and scenario tests and the
# replay of the committed fuzz corpora (fuzz-replay-plain, mk/fuzz.mk).
# `make coverage` builds into $(BUILD)/cov, runs every test there and writes
# reports/coverage/html/index.html (lcov, not committed), cobertura.xml,
# summary.json (whole src/, per file) and controller.json (gcovr JSON
# summaries), plus uncovered.txt (files, lines and branches not covered).
# `make coverage-gate` fails below the gates (gcovr's own --fail-under-line
# and --fail-under-branch, on the full JSON tracefile of the run).
# MC/DC of the controller (clang-19): mk/mcdc.mk.
#
# Defensive code that cannot be reached is marked the SQLite way, in the
# owner's source: `if (NEVER(x))` / `if (ALWAYS(x))` macros that are plain
# (x) in every build but constant (0 / 1) when SKIDPROOF_COVERAGE is
# defined, so the impossible branch does not exist in the measured build;
# each use carries a comment saying why it cannot happen. The coverage
# build defines SKIDPROOF_COVERAGE (COV_DEFS).
COV_BUILD   := $(BUILD)/cov
COV_REPORT  := $(LIVE_REPORTS)/coverage
COV_GATE_CTRL_LINE   ?= 100
COV_GATE_CTRL_BRANCH ?= 100
COV_GATE_SRC_LINE    ?= 95
COV_GATE_SRC_BRANCH  ?= 90
COV_DEFS    := -DSKIDPROOF_COVERAGE=1
GCOVR_OPTS  := --root . --exclude-unreachable-branches --exclude-throw-branches \
               --object-directory $(COV_BUILD)/obj

.PHONY: coverage coverage-run coverage-gate mcdc mcdc-gate
coverage-run: | $(BUILD)/.bootstrapped
	@rm -rf $(COV_BUILD)/obj $(COV_BUILD)/tests
	@find $(COV_BUILD) -name '*.gcda' -delete 2>/dev/null || true
	$(MAKE) --no-print-directory BUILD=$(COV_BUILD) OPT="-O0 -g --coverage $(COV_DEFS)" \
	  LDFLAGS=--coverage test fuzz-replay-plain

coverage: coverage-run
	@mkdir -p $(COV_REPORT)/html
	lcov --quiet --capture --rc lcov_branch_coverage=1 --directory $(COV_BUILD)/obj \
	  --output-file $(COV_BUILD)/lcov.info --exclude '/usr/*'
	genhtml --quiet --branch-coverage --output-directory $(COV_REPORT)/html $(COV_BUILD)/lcov.info
	gcovr $(GCOVR_OPTS) --filter 'src/' --json $(COV_BUILD)/coverage.json \
	  --xml $(COV_REPORT)/cobertura.xml --json-summary $(COV_REPORT)/summary.json \
	  --json-summary-pretty --print-summary $(COV_BUILD)/obj
	gcovr $(GCOVR_OPTS) --filter 'src/controller/' --json-summary $(COV_REPORT)/controller.json \
	  --json-summary-pretty --print-summary $(COV_BUILD)/obj
	@{ echo "# lines not covered (make coverage)"; \
	   gcovr $(GCOVR_OPTS) --filter 'src/' $(COV_BUILD)/obj; \
	   echo "# branches not covered (line numbers)"; \
	   gcovr $(GCOVR_OPTS) --filter 'src/' --branches $(COV_BUILD)/obj; } > $(COV_REPORT)/uncovered.txt
	@echo "coverage: HTML in $(COV_REPORT)/html/index.html, gaps in $(COV_REPORT)/uncovered.txt"

# $(call cov_gate,FILTER,LINE%,BRANCH%): gcovr's gates on the run's tracefile
cov_gate = echo "coverage gate $(1): lines >= $(2) %, branches >= $(3) %"; \
	gcovr --add-tracefile $(COV_BUILD)/coverage.json --root . --filter '$(1)' --print-summary \
	  --fail-under-line $(2) --fail-under-branch $(3)
coverage-gate: coverage
	@rc=0; \
	$(call cov_gate,src/controller/,$(COV_GATE_CTRL_LINE),$(COV_GATE_CTRL_BRANCH)) || rc=1; \
	$(call cov_gate,src/,$(COV_GATE_SRC_LINE),$(COV_GATE_SRC_BRANCH)) || rc=1; \
	[ $$rc -eq 0 ] || echo "coverage-gate: FAILED (files and lines: $(COV_REPORT)/uncovered.txt)" >&2; \
	exit $$rc

# The two halves separately (both in make check through coverage-gate).
# The controller gate holds at 100 % lines and branches since 2026-12-13:
# the unreachable scaling checks of abs_init are NEVER() (abs_defensive.h,
# each justified at the use) and the since_wow saturation has its test.
.PHONY: coverage-gate-src coverage-gate-controller
coverage-gate-src: coverage
	@$(call cov_gate,src/,$(COV_GATE_SRC_LINE),$(COV_GATE_SRC_BRANCH))
coverage-gate-controller: coverage
	@$(call cov_gate,src/controller/,$(COV_GATE_CTRL_LINE),$(COV_GATE_CTRL_BRANCH))

