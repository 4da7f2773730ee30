# mk/mcdc.mk -- MC/DC of the controller (clang-19 source-based coverage).
#
#   make mcdc       build src/controller/*.c with -fcoverage-mcdc, run the
#                   controller unit tests (tests/unit/test_abs_*.c) and the
#                   replay of the committed abs_step fuzz corpus (both part of
#                   make check) against it, merge the profiles, print the
#                   per-function table (reports/coverage/mcdc.txt), the
#                   per-condition detail of anything not covered
#                   (reports/coverage/mcdc-uncovered.txt), and the JSON summary
#                   (llvm-cov export -summary-only: reports/coverage/mcdc.json)
#   make mcdc-gate  fail unless every MC/DC condition pair is covered
#                   (totals.mcdc.percent == MCDC_GATE)
MCDC_CC       ?= clang-19
MCDC_PROFDATA ?= llvm-profdata-19
MCDC_COV      ?= llvm-cov-19
MCDC_GATE     ?= 100
MCDC_BUILD    := $(BUILD)/mcdc
MCDC_REPORT   := $(LIVE_REPORTS)/coverage
MCDC_FLAGS    := -fprofile-instr-generate -fcoverage-mapping -fcoverage-mcdc
MCDC_CFLAGS   := $(CSTD) -O0 -g -DSKIDPROOF_COVERAGE=1 # NEVER()/ALWAYS() as in mk/coverage.mk
MCDC_OBJS     := $(patsubst %.c,$(MCDC_BUILD)/obj/%.o,$(CTRL_SRCS))
MCDC_TESTS    := $(wildcard tests/unit/test_abs_*.c)
MCDC_BINS     := $(patsubst tests/unit/%.c,$(MCDC_BUILD)/%,$(MCDC_TESTS)) $(MCDC_BUILD)/abs_step_replay

$(MCDC_BUILD)/obj/%.o: %.c | $(BUILD)/.bootstrapped
	@mkdir -p $(dir $@)
	$(MCDC_CC) $(CPPFLAGS) $(MCDC_CFLAGS) $(MCDC_FLAGS) -MMD -MP -c $< -o $@

# Test drivers themselves are not instrumented: only the controller counts.
# The rest of the library (e.g. src/io/abs_config.c for test_abs_config)
# comes from the plain $(LIB); the instrumented controller objects go first,
# so the archive's copies of them are never linked.
$(MCDC_BUILD)/test_abs_%: tests/unit/test_abs_%.c $(MCDC_OBJS) $(LIB) $(TEST_SUPPORT)
	$(MCDC_CC) $(CPPFLAGS) -Itests/support $(MCDC_CFLAGS) -fprofile-instr-generate -o $@ $< \
	  $(TEST_SUPPORT) $(MCDC_OBJS) $(LIB) -lcmocka $(LDLIBS)

$(MCDC_BUILD)/abs_step_replay: fuzz/abs_step/abs_step.c fuzz/replay_main.c $(FUZZ_HDRS) $(MCDC_OBJS)
	$(MCDC_CC) $(CPPFLAGS) $(MCDC_CFLAGS) -fprofile-instr-generate -o $@ fuzz/abs_step/abs_step.c \
	  fuzz/replay_main.c $(MCDC_OBJS)

-include $(MCDC_OBJS:.o=.d)

.PHONY: mcdc mcdc-gate
mcdc: $(MCDC_BINS)
	@rm -rf $(MCDC_BUILD)/prof && mkdir -p $(MCDC_BUILD)/prof $(MCDC_REPORT)
	@test -n "$(MCDC_TESTS)" || { echo "mcdc: no tests/unit/test_abs_*.c" >&2; exit 1; }
	@for t in $(filter $(MCDC_BUILD)/test_abs_%,$(MCDC_BINS)); do \
	  LLVM_PROFILE_FILE=$(MCDC_BUILD)/prof/$$(basename $$t).profraw $$t >/dev/null 2>&1 \
	    || { echo "mcdc: $$t failed"; exit 1; }; done
	@LLVM_PROFILE_FILE=$(MCDC_BUILD)/prof/abs_step_replay.profraw \
	  $(MCDC_BUILD)/abs_step_replay fuzz/corpus/abs_step
	$(MCDC_PROFDATA) merge -sparse -o $(MCDC_BUILD)/mcdc.profdata $(MCDC_BUILD)/prof/*.profraw
	@$(MCDC_COV) report $(firstword $(MCDC_BINS)) $(addprefix -object ,$(wordlist 2,99,$(MCDC_BINS))) \
	  -instr-profile=$(MCDC_BUILD)/mcdc.profdata --show-mcdc-summary --show-functions \
	  $(CTRL_SRCS) > $(MCDC_REPORT)/mcdc.txt
	@$(MCDC_COV) export $(firstword $(MCDC_BINS)) $(addprefix -object ,$(wordlist 2,99,$(MCDC_BINS))) \
	  -instr-profile=$(MCDC_BUILD)/mcdc.profdata -summary-only $(CTRL_SRCS) > $(MCDC_REPORT)/mcdc.json
	@$(MCDC_COV) show $(firstword $(MCDC_BINS)) $(addprefix -object ,$(wordlist 2,99,$(MCDC_BINS))) \
	  -instr-profile=$(MCDC_BUILD)/mcdc.profdata --show-mcdc --show-line-counts=false \
	  --show-regions=false $(CTRL_SRCS) \
	  | awk '/^\/.*\.c:$$/ {file=$$0} /^ *[0-9]+\|/ {src=$$0} \
	         /MC\/DC Decision Region/ {blk=file "\n" src "\n"; inblk=1; keep=0} \
	         inblk {blk = blk $$0 "\n"} /not covered/ {keep=1} \
	         /MC\/DC Coverage for Decision/ {if (keep) printf "%s\n", blk; inblk=0}' \
	  > $(MCDC_REPORT)/mcdc-uncovered.txt
	@sed -n '/^File /,$$p' $(MCDC_REPORT)/mcdc.txt | grep -E "^File|^Name|^[a-zA-Z_.:0-9]+ " | \
	  awk '{ if ($$1=="Name") printf "%-34s %12s %8s %8s\n", "function", "MC/DC conds", "missed", "cover"; \
	         else if ($$1=="File") print $$0; \
	         else if ($$1 != "TOTAL") printf "%-34s %12s %8s %8s\n", $$1, $$(NF-2), $$(NF-1), \
	           ($$(NF-2) == 0 ? "-" : $$NF) }'
	@jq -r '.data[0].totals.mcdc | "mcdc: controller \(.covered)/\(.count) condition pairs covered (\(.percent) %)"' \
	  $(MCDC_REPORT)/mcdc.json

mcdc-gate: mcdc
	@jq -e --argjson g $(MCDC_GATE) '.data[0].totals.mcdc.percent >= $$g' $(MCDC_REPORT)/mcdc.json >/dev/null \
	  || { echo "mcdc gate FAILED (< $(MCDC_GATE) %): see $(MCDC_REPORT)/mcdc-uncovered.txt" >&2; exit 1; }
	@echo "mcdc gate passed ($(MCDC_GATE) %)"

# MC/DC gate of the controller (100 % of condition pairs) in make check.
