# mk/mc.mk -- the Monte-Carlo command on the shipped landing dispersion
# (docs/scenarios.md "Monte-Carlo"). Not in make check: too slow for a
# gate; tests/unit/test_io_mc_cli.c runs a tiny one in make test.
#
#   make mc         MC_SAMPLES (200) samples of MC_SPEC into MC_OUT
#   make bench-mc   mc_samples_per_s on BENCH_MC_SAMPLES (1000) samples
MC_SPEC     ?= mc/landing_dispersion.ini
MC_SAMPLES  ?= 200
MC_SEED     ?= 1
MC_RUNWAY_M ?= 950
MC_OUT      ?= $(BUILD)/mc
BENCH_MC_SAMPLES ?= 1000

.PHONY: mc bench-mc
mc: $(BIN)
	./$(BIN) mc $(MC_SPEC) --samples $(MC_SAMPLES) --seed $(MC_SEED) \
	  --runway-m $(MC_RUNWAY_M) --out $(MC_OUT)
	@echo "make mc: $(MC_OUT)/samples.csv (a row per sample), $(MC_OUT)/stats.json" \
	  "(statistics); one sample again: ./$(BIN) mc $(MC_SPEC) --seed $(MC_SEED)" \
	  "--sample K --out $(MC_OUT)"

bench-mc: $(BIN)
	@tools/bench/mc_rate.sh $(BIN) $(BENCH_MC_SAMPLES) $(BENCH_MC_JOBS)
