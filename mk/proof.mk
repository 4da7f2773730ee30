# mk/proof.mk -- Frama-C WP proofs, one target per module.
#
#   make proof            all modules from scratch (prover runs; refreshes the cache)
#   make proof-controller one module
#   make proof-replay     every module from the committed cache only
#                         (-wp-cache offline: no prover runs, any goal that is
#                         not cached as proved fails); part of make check.
# Per-goal results: reports/proofs/<module>.{json,csv}, summary line
# "N/N goals proved" in reports/proofs/<module>.summary.
#
# Adding a module (plant, eva...): define PROOF_<m>_SRCS and PROOF_<m>_FLAGS
# and add <m> to PROOF_MODULES (from another fragment, e.g. mk/proof-plant.mk).

FRAMAC        ?= frama-c
PROOF_DIR     := proofs
PROOF_REPORTS := reports/proofs
PROOF_CACHE   := $(PROOF_DIR)/cache
export WHY3CONFIG := $(CURDIR)/$(PROOF_DIR)/why3.conf

# Fixed settings: the same for update and replay so cache keys match.
WP_PROVERS    ?= z3,cvc4,cvc5
WP_TIMEOUT    ?= 10
WP_PAR        ?= 2
WP_COMMON     := -wp -wp-rte -warn-signed-overflow -warn-signed-downcast \
                 -warn-unsigned-overflow -warn-unsigned-downcast \
                 -wp-smoke-tests -wp-prover $(WP_PROVERS) -wp-timeout $(WP_TIMEOUT) \
                 -wp-par $(WP_PAR) -wp-no-dynamic

PROOF_MODULES += controller
# abs_law.c: the pure laws. abs_init.c / abs_step.c: only the functions
# listed in PROOF_controller_FCTS are in the gate (all their goals proved);
# the compositions abs_init, derive_scaling, update_speeds and abs_step
# carry full contracts but still have open goals (docs/controller.md
# "Proofs": frame reasoning over the non-linear state invariant).
PROOF_controller_SRCS  := src/controller/abs_law.c src/controller/abs_init.c src/controller/abs_step.c
PROOF_controller_FCTS  := abs_pedal_to_dac,abs_slip_q10,abs_hysteresis,abs_lock_flag,abs_classify
PROOF_controller_FCTS  := $(PROOF_controller_FCTS),abs_release_q8,abs_apply_q8,abs_scale_q10
PROOF_controller_FCTS  := $(PROOF_controller_FCTS),abs_param_error_text,in_range_u32,check_io
PROOF_controller_FCTS  := $(PROOF_controller_FCTS),check_thresholds,check_params,max_pulses
PROOF_controller_FCTS  := $(PROOF_controller_FCTS),speed_scale_q8,rate_q8,decel_k,press_scale
PROOF_controller_FCTS  := $(PROOF_controller_FCTS),scaling_fits,periods_of_ms,ramp_per_period
PROOF_controller_FCTS  := $(PROOF_controller_FCTS),derive_rates,reset_dynamic
PROOF_controller_FCTS  := $(PROOF_controller_FCTS),validate_inputs,windowed_speed,window_decel
PROOF_controller_FCTS  := $(PROOF_controller_FCTS),reference_speed,next_since_wow,spinup_latch
PROOF_controller_FCTS  := $(PROOF_controller_FCTS),onset_pressure,command_law,clamp_to_demand
PROOF_controller_FLAGS := -cpp-extra-args="-Isrc/controller -Ispec" -wp-fct $(PROOF_controller_FCTS)

# $(1) module, $(2) cache mode (update | offline)
define proof_run
	@mkdir -p $(PROOF_REPORTS) $(PROOF_CACHE)/$(1)
	@start=$$(date +%s); \
	$(FRAMAC) $(PROOF_$(1)_FLAGS) $(PROOF_$(1)_SRCS) $(WP_COMMON) \
	  -wp-cache $(2) -wp-cache-dir $(PROOF_CACHE)/$(1) \
	  -wp-report-json $(PROOF_REPORTS)/$(1).json \
	  -then -report-csv $(PROOF_REPORTS)/$(1).tsv -report-proven \
	  -then -report-classify -report-unclassified-unknown ERROR \
	        -report-output $(PROOF_REPORTS)/$(1).classify.json \
	  > $(PROOF_REPORTS)/$(1).$(2).log 2>&1; rc=$$?; \
	end=$$(date +%s); \
	$(PROOF_DIR)/wp-summary $(1) $(PROOF_REPORTS) $$((end - start)) $(2) $$rc
endef

.PHONY: proof proof-replay $(addprefix proof-,$(PROOF_MODULES)) $(addprefix proof-replay-,$(PROOF_MODULES))
proof: $(addprefix proof-,$(PROOF_MODULES))
proof-replay: $(addprefix proof-replay-,$(PROOF_MODULES))

proof-controller:
	$(call proof_run,controller,update)

proof-replay-controller:
	$(call proof_run,controller,offline)

# make check replays the modules two at a time (2 cores): its wall time is
# then about the slowest module's (plant-real), not the sum of all four.
.PHONY: proof-replay-check
proof-replay-check:
	@$(MAKE) --no-print-directory -j2 proof-replay

CHECK_TARGETS += proof-replay-check
