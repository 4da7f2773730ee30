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
# together). The proof replay is most of the CPU time and its longest part,
# the controller's "state" (then "monitors", which waits for it), sets the
# wall time, so that part starts first and everything else fills the
# second core around it (started after the other modules' parts, it ended
# 612 s into a 614 s make check; first, the chain is about 370 s).
#   proof-replay-controller-state  that part (mk/proof.mk)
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
CHECK_TARGETS := proof-replay-controller-state proof-replay lint layers-check coverage-gate \
                 mcdc-gate fuzz-replay faults-check \
                 faults-sweep property-gate-selftest trace-selftest trace-check \
                 report-render-selftest
.PHONY: check-targets
check:
	@start=$$(date +%s); \
	$(MAKE) --no-print-directory -j2 --output-sync=target check-targets || exit 1; \
	echo "make check: all of [$(CHECK_TARGETS)] passed in $$(( $$(date +%s) - start )) s"
check-targets: $(CHECK_TARGETS)
