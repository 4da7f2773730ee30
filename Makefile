# skidproof -- top-level Makefile. See README.md for the two main commands.
include mk/common.mk

.PHONY: all bootstrap run check test clean bench proof report lint
.DEFAULT_GOAL := all

all: $(BIN)

bootstrap:
	@./$(BOOTSTRAP)

$(BUILD)/.bootstrapped: $(BOOTSTRAP) tools/versions.env
	@./$(BOOTSTRAP)
	@mkdir -p $(BUILD) && touch $@

$(BUILD)/obj/%.o: %.c | $(BUILD)/.bootstrapped
	@mkdir -p $(dir $@)
	$(CC) $(call layer_cppflags,$<) $(CFLAGS) -MMD -MP -c $< -o $@

# one archive per layer (mk/common.mk LAYERS)
$(foreach l,$(LAYERS),$(eval $(call layer_archive,$(l)): \
  $(patsubst %.c,$(BUILD)/obj/%.o,$(wildcard src/$(l)/*.c))))
$(BUILD)/lib/libskidproof_%.a:
	@mkdir -p $(dir $@)
	rm -f $@ && ar rcs $@ $^

$(BIN): $(CLI_OBJS) $(LIB)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $(CLI_OBJS) $(LIB) $(LDLIBS)

-include $(LIB_OBJS:.o=.d) $(CLI_OBJS:.o=.d)

# Fragments: tests, proofs, fuzzing, coverage, reports, benchmarks.
include $(sort $(filter-out mk/common.mk,$(wildcard mk/*.mk)))

clean:
	rm -rf $(BUILD)

# The main job: the default braking campaign and its results table.
run: $(BIN)
	./$(BIN) campaign scenarios --out $(BUILD)/campaign
	@echo "make run: campaign table $(BUILD)/campaign/campaign.csv; per scenario" \
	  "$(BUILD)/campaign/<name>/summary.json and trace.csv"

# Every test (each defined in its fragment). make check runs them two at a
# time (make -j2, one jobserver for all, the output of each target kept
# together), the longest jobs first (CHECK_FIRST): the proof replay is most
# of the CPU time, and a long part started last ends the run alone. In the
# module order, the controller's state part started 149 s into the replay
# and ended the critical path at 612 s of a 614 s make check; state first
# and exec last, exec ended it at 618 s of 620 s.
#   proof-replay           the WP proofs replayed offline from the cache, 100 %, and the
#                          required-property gate (mk/proof.mk)
#   lint                   cppcheck and clang-tidy (mk/lint.mk)
#   layers-check           wrong-way includes fail to compile (mk/layers.mk)
#   coverage-gate          every cmocka binary (mk/test.mk) and the corpus replay, built
#                          once with gcov: a failed test fails it; then gcovr's line
#                          and branch gates (mk/coverage.mk)
#   mcdc-gate              the controller's tests again, built with clang's MC/DC
#                          instrumentation, and its gate (mk/mcdc.mk)
#   fuzz-replay            the committed corpora, no crash (mk/fuzz.mk)
#   faults-check           the reduced FMEA fault grid (mk/faults.mk)
#   property-gate-selftest the required-property gate fails on a dropped property (mk/proof.mk)
#   trace-selftest         the traceability check fails on a wrong row (mk/report.mk)
#   trace-check            traceability resolved exactly (mk/report.mk)
#   report-render-selftest the chromium render check fails on a broken page,
#                          passes a good one; about 4 s (mk/report.mk)
CHECK_TARGETS := proof-replay lint layers-check coverage-gate mcdc-gate fuzz-replay faults-check \
                 faults-sweep property-gate-selftest trace-selftest trace-check \
                 report-render-selftest
.PHONY: check-targets
# CHECK_JOBS jobs, one per core: CHECK_FIRST orders the jobs for two
# workers. At load 5-6 (two CPU-bound processes and a third, stray, beside
# it) a fresh make check with 2 jobs ran at 0.8 of a core: 1519 s at
# 8cc771e.
CHECK_JOBS ?= 2
check:
	@start=$$(date +%s); \
	$(MAKE) --no-print-directory -j$(CHECK_JOBS) --output-sync=target check-targets || exit 1; \
	echo "make check: all of [$(CHECK_TARGETS)] passed in $$(( $$(date +%s) - start )) s"
# start order, longest first (wall times in a fresh make check): the
# controller's parts state 330 s, rest, init, stages, exec 100-140 s each,
# then the coverage build and run; monitors waits for state
CHECK_FIRST := $(addprefix proof-replay-controller-,state rest init stages exec) coverage-gate
check-targets: $(CHECK_FIRST) $(CHECK_TARGETS)
