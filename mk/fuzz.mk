# mk/fuzz.mk -- libFuzzer harnesses (fuzz/NAME/NAME.c), their corpus replay
# under gcc ASan+UBSan, time-bounded campaigns and the exec/s benchmark.
#
#   make fuzz FUZZ_SECONDS=N   campaign: each harness N s, one at a time; per
#                              harness exec/s, features, corpus, crashes;
#                              build/reports/fuzz/last_campaign.json (+ history.jsonl);
#                              `make records` commits it to reports/fuzz/
#   make fuzz-merge            minimize the work corpora into fuzz/corpus/NAME (-merge=1)
#   make fuzz-replay           every committed corpus file through a plain gcc
#                              driver (fuzz/replay_main.c) with ASan+UBSan (make check)
#   make bench-fuzz            exec/s per harness (FUZZ_BENCH_SECONDS each, one core),
#                              campaign build (ASan+UBSan) and a -O2 build without
#                              sanitizers, wall-clock and per CPU second, with the
#                              build and the command; build/reports/fuzz/bench{,-fast}.json;
#                              measured, never asserted (targets: abs_step 100k/s,
#                              scenario_ini 20k/s)
# Crashes land in fuzz/crashes/NAME/ (artifact prefix, not committed); curated
# reproducers of open defects are kept in fuzz/repro/NAME/ (see its README).
FUZZ_NAMES    := scenario_ini abs_step abs_exec plant_step writers hil_codec
FUZZ_CC       ?= clang-19
FUZZ_BUILD    := $(BUILD)/fuzz
FUZZ_WORK     := $(BUILD)/fuzz-work
FUZZ_SECONDS  ?= 60
FUZZ_BENCH_SECONDS ?= 10
FUZZ_SAN      := -fsanitize=address,undefined -fno-sanitize-recover=all
# SKIDPROOF_DEBUG: NEVER()/ALWAYS() abort on the impossible (abs_defensive.h)
FUZZ_CFLAGS   := $(CSTD) -g -O1 -fno-omit-frame-pointer $(FUZZ_SAN) -DSKIDPROOF_DEBUG
# Other modules' code is compiled as it is (their -Werror gate is `make`);
# the harnesses themselves get the project's warnings as errors.
FUZZ_LIB_OBJS := $(patsubst %.c,$(FUZZ_BUILD)/obj/%.o,$(LIB_SRCS))
FUZZ_LIB      := $(FUZZ_BUILD)/libskidproof_fuzz.a
FUZZ_BINS     := $(addprefix $(FUZZ_BUILD)/,$(FUZZ_NAMES))
FUZZ_HDRS     := $(wildcard fuzz/common/*.h)
# -ldl: scenario_ini's fopen hands other paths on with dlsym(RTLD_NEXT)
# (in libc itself from glibc 2.34; older ones need the library).
FUZZ_LDLIBS   := $(LDLIBS) -ldl

REPLAY_CC     ?= gcc
REPLAY_BUILD  := $(BUILD)/fuzz-replay
REPLAY_LIB_OBJS := $(patsubst %.c,$(REPLAY_BUILD)/obj/%.o,$(LIB_SRCS))
REPLAY_LIB    := $(REPLAY_BUILD)/libskidproof_replay.a
REPLAY_BINS   := $(addprefix $(REPLAY_BUILD)/,$(FUZZ_NAMES))
REPLAY_CFLAGS := $(CSTD) -g -O1 -fno-omit-frame-pointer $(FUZZ_SAN) -DSKIDPROOF_DEBUG

# The controller is built without comparison tracing. abs_step runs it up
# to 128 times per input, and tracing its compares (plus the UBSan
# pointer-overflow checks in its ring loop, which sancov traces as well)
# halved the campaign build's rate (45k-53k -> 90k-119k exec/s without it,
# same harness, load ~3.8); from an empty corpus, with 3 seeds of 45-60 s
# each, both builds reached the same edges and features (250-254 edges), so
# the tracing bought no measurable guidance here (libFuzzer uses 1- and
# 2-byte compares only with -use_value_profile=1, which the campaigns do not
# set).
# ASan, UBSan and edge counters stay. FUZZ_CTRL_COV= restores the default.
FUZZ_CTRL_COV ?= -fno-sanitize-coverage=trace-cmp
$(patsubst %.c,$(FUZZ_BUILD)/obj/%.o,$(CTRL_SRCS)) $(patsubst %.c,$(BUILD)/fuzz-fast/obj/%.o,$(CTRL_SRCS)): \
  FUZZ_OBJ_COV = $(FUZZ_CTRL_COV)
# Flags live here: a change of them must rebuild the fuzz libraries.
$(FUZZ_BUILD)/obj/%.o: %.c mk/fuzz.mk | $(BUILD)/.bootstrapped
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(CPPFLAGS) $(FUZZ_CFLAGS) -fsanitize=fuzzer-no-link $(FUZZ_OBJ_COV) -MMD -MP -c $< -o $@

$(FUZZ_LIB): $(FUZZ_LIB_OBJS)
	rm -f $@ && ar rcs $@ $^

define fuzz_bin_rules
$(FUZZ_BUILD)/$(1): fuzz/$(1)/$(1).c $(FUZZ_HDRS) $(FUZZ_LIB)
	$(FUZZ_CC) $(CPPFLAGS) $(FUZZ_CFLAGS) $(WARN) -fsanitize=fuzzer -o $$@ $$< $(FUZZ_LIB) $(FUZZ_LDLIBS)
$(REPLAY_BUILD)/$(1): fuzz/$(1)/$(1).c fuzz/replay_main.c $(FUZZ_HDRS) $(REPLAY_LIB)
	$(REPLAY_CC) $(CPPFLAGS) $(REPLAY_CFLAGS) $(WARN) -o $$@ $$< fuzz/replay_main.c $(REPLAY_LIB) $(FUZZ_LDLIBS)
endef

$(REPLAY_BUILD)/obj/%.o: %.c | $(BUILD)/.bootstrapped
	@mkdir -p $(dir $@)
	$(REPLAY_CC) $(CPPFLAGS) $(REPLAY_CFLAGS) -MMD -MP -c $< -o $@

$(REPLAY_LIB): $(REPLAY_LIB_OBJS)
	rm -f $@ && ar rcs $@ $^

$(foreach n,$(FUZZ_NAMES),$(eval $(call fuzz_bin_rules,$(n))))

# Throughput build for bench-fuzz only: libFuzzer without ASan/UBSan, -O2
# (what a coverage-guided run without sanitizers, e.g. a second job, gets).
FUZZ_FAST_BUILD    := $(BUILD)/fuzz-fast
FUZZ_FAST_LIB_OBJS := $(patsubst %.c,$(FUZZ_FAST_BUILD)/obj/%.o,$(LIB_SRCS))
FUZZ_FAST_LIB      := $(FUZZ_FAST_BUILD)/libskidproof_fast.a
FUZZ_FAST_BINS     := $(addprefix $(FUZZ_FAST_BUILD)/,$(FUZZ_NAMES))
$(FUZZ_FAST_BUILD)/obj/%.o: %.c mk/fuzz.mk | $(BUILD)/.bootstrapped
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(CPPFLAGS) $(CSTD) -O2 -g -fsanitize=fuzzer-no-link $(FUZZ_OBJ_COV) -MMD -MP -c $< -o $@
$(FUZZ_FAST_LIB): $(FUZZ_FAST_LIB_OBJS)
	rm -f $@ && ar rcs $@ $^
define fuzz_fast_rules
$(FUZZ_FAST_BUILD)/$(1): fuzz/$(1)/$(1).c $(FUZZ_HDRS) $(FUZZ_FAST_LIB)
	$(FUZZ_CC) $(CPPFLAGS) $(CSTD) -O2 -g $(WARN) -fsanitize=fuzzer -o $$@ $$< $(FUZZ_FAST_LIB) $(FUZZ_LDLIBS)
endef
$(foreach n,$(FUZZ_NAMES),$(eval $(call fuzz_fast_rules,$(n))))
-include $(FUZZ_FAST_LIB_OBJS:.o=.d)

-include $(FUZZ_LIB_OBJS:.o=.d) $(REPLAY_LIB_OBJS:.o=.d)

.PHONY: fuzz fuzz-build fuzz-merge fuzz-replay bench-fuzz
fuzz-build: $(FUZZ_BINS)

# The campaign runs a copy of the script: editing it meanwhile is safe.
FUZZ_RUN = cp fuzz/run_campaign.sh $(FUZZ_BUILD)/run_campaign.sh && \
           FUZZ_REPORT_DIR=$(LIVE_REPORTS)/fuzz $(FUZZ_BUILD)/run_campaign.sh

fuzz: $(FUZZ_BINS)
	$(FUZZ_RUN) campaign $(FUZZ_SECONDS) $(FUZZ_BUILD) $(FUZZ_WORK) $(FUZZ_NAMES)

fuzz-merge: $(FUZZ_BINS)
	$(FUZZ_RUN) merge 0 $(FUZZ_BUILD) $(FUZZ_WORK) $(FUZZ_NAMES)

fuzz-replay: $(REPLAY_BINS)
	@fail=0; for n in $(FUZZ_NAMES); do \
	  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	    $(REPLAY_BUILD)/$$n fuzz/corpus/$$n || { echo "fuzz-replay: $$n FAILED"; fail=1; }; \
	done; exit $$fail

bench-fuzz: $(FUZZ_BINS) $(FUZZ_FAST_BINS)
	cp fuzz/run_campaign.sh $(FUZZ_BUILD)/run_campaign.sh
	FUZZ_REPORT_DIR=$(LIVE_REPORTS)/fuzz BENCH_BUILD="asan+ubsan: $(FUZZ_CC) -O1 -fsanitize=fuzzer,address,undefined (the campaign build)" \
	  $(FUZZ_BUILD)/run_campaign.sh bench $(FUZZ_BENCH_SECONDS) $(FUZZ_BUILD) $(FUZZ_WORK) $(FUZZ_NAMES)
	FUZZ_REPORT_DIR=$(LIVE_REPORTS)/fuzz BENCH_TAG=fast BENCH_BUILD="plain: $(FUZZ_CC) -O2 -fsanitize=fuzzer, no ASan/UBSan" \
	  $(FUZZ_BUILD)/run_campaign.sh bench $(FUZZ_BENCH_SECONDS) $(FUZZ_FAST_BUILD) $(FUZZ_WORK) $(FUZZ_NAMES)

ifdef BENCH_TARGETS
BENCH_TARGETS += bench-fuzz
endif


# Curated reproducers of open defects (fuzz/repro/*/bug-*): each must still
# abort its harness; prints which are fixed (then move them into the corpus).
.PHONY: fuzz-repro
fuzz-repro: $(REPLAY_BINS)
	@for n in $(FUZZ_NAMES); do for f in fuzz/repro/$$n/bug-*; do \
	  case $$f in *'*'|*.ini) continue ;; esac; \
	  if ( $(REPLAY_BUILD)/$$n "$$f" ) >/dev/null 2>&1; then echo "FIXED (no abort): $$f"; \
	  else echo "still fails:       $$f"; fi; done; done

# Corpus replay without sanitizers, linked with $(LIB) of the current BUILD:
# `make coverage` runs it inside the --coverage build so that the committed
# corpora count as the tests they are in make check.
FUZZ_PLAIN_BINS := $(addprefix $(BUILD)/fuzz-plain/,$(FUZZ_NAMES))
define fuzz_plain_rules
$(BUILD)/fuzz-plain/$(1): fuzz/$(1)/$(1).c fuzz/replay_main.c $(FUZZ_HDRS) $(LIB)
	@mkdir -p $$(dir $$@)
	$(CC) $(CPPFLAGS) $(CFLAGS) $(LDFLAGS) -o $$@ $$< fuzz/replay_main.c $(LIB) $(FUZZ_LDLIBS)
endef
$(foreach n,$(FUZZ_NAMES),$(eval $(call fuzz_plain_rules,$(n))))

.PHONY: fuzz-replay-plain
fuzz-replay-plain: $(FUZZ_PLAIN_BINS)
	@for n in $(FUZZ_NAMES); do $(BUILD)/fuzz-plain/$$n fuzz/corpus/$$n || exit 1; done
