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
# Every function of the unit is in the gate (no -wp-fct): the laws
# (abs_law.c), init (abs_init.c) and the step with all its stages
# (abs_step.c).
PROOF_controller_SRCS  := src/controller/abs_law.c src/controller/abs_init.c src/controller/abs_step.c
PROOF_controller_FLAGS := -cpp-extra-args="-Isrc/controller -Ispec"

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
