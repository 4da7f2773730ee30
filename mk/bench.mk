# mk/bench.mk -- `make bench`: real-time factor of the default dry landing
# (tests/bench/bench_landing.c), one core. Measured, never asserted.
BENCH_BIN := $(BUILD)/bench/bench_landing

$(BENCH_BIN): tests/bench/bench_landing.c $(LIB) | $(BUILD)/.bootstrapped
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) -o $@ $< $(LIB) $(LDLIBS)

bench: $(BENCH_BIN)
	@if command -v taskset >/dev/null; then taskset -c 0 $(BENCH_BIN); else $(BENCH_BIN); fi

# `make bench-campaign`: campaign_speedup_j2 = wall time of -j 1 over -j 2 on
# the default campaign repeated to at least BENCH_CAMPAIGN_S seconds (the
# two outputs must be identical). Needs a quiet machine to mean anything.
BENCH_CAMPAIGN_S ?= 20
.PHONY: bench-campaign
bench-campaign: $(BIN)
	@tools/bench/campaign_speedup.sh $(BIN) $(BENCH_CAMPAIGN_S)

# `make bench-hil`: 60 s of real time of an external unit over each
# transport (unix, tcp, serial), tools/bench/hil_bench.sh; per transport
# `jitter_p99_us: X` and `response_p99_us: Y` (docs/protocol.md "Real
# time"). BENCH_HIL_S shortens it. Measured, never asserted.
BENCH_HIL_S ?= 60
.PHONY: bench-hil
bench-hil: $(BIN)
	@tools/bench/hil_bench.sh $(BIN) $(BENCH_HIL_S)
