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

PROOF_DIR     := proofs
PROOF_REPORTS := $(LIVE_REPORTS)/proofs
PROOF_CACHE   := $(PROOF_DIR)/cache
export WHY3CONFIG := $(CURDIR)/$(PROOF_DIR)/why3.conf

# Fixed settings: the same for update and replay so cache keys match.
WP_COMMON     := -wp -wp-rte -warn-signed-overflow -warn-signed-downcast \
                 -warn-unsigned-overflow -warn-unsigned-downcast \
                 -wp-smoke-tests -wp-timeout $(WP_TIMEOUT) -wp-no-dynamic

# Scheduling: which provers in which order, how many at a time. A cache key
# is one prover's task, whatever the order or -wp-par, so update and replay
# may schedule differently (measured in docs/proofs.md "Replay time and proof time"):
# - update: two provers at a time, WP then races z3 against cvc4 on a goal
#   (one at a time tries z3 first, and z3 needs 4-8 s on goals cvc4 proves
#   in 0.1 s);
# - replay: one lookup at a time, the prover that proved most goals first,
#   so a goal costs one lookup (each builds and hashes a Why3 task) instead
#   of one per racing prover;
# - replay looks smoke tests up against cvc4 and z3 only: every prover in
#   the list must have its failure cached, and cvc5 proves no goal of the
#   controller, so its lookups only re-read the update run's cvc5 failures
#   on the 740 smoke tests (9 % of the replay's CPU). make proof still runs
#   cvc5 on every goal and smoke test; a goal whose only proof were cvc5's
#   would fail the replay, so the shorter list cannot hide a needed prover.
WP_PROVERS    ?= z3,cvc4,cvc5
WP_PAR        ?= 2
PROOF_controller_update_SCHED  := -wp-prover $(WP_PROVERS) -wp-par $(WP_PAR)
PROOF_controller_offline_SCHED := -wp-prover cvc4,z3 -wp-par 1

PROOF_MODULES += controller
# Every function of the unit is in the gate: the laws (abs_law.c), init
# (abs_init.c), the warm restart (abs_restart.c), the step with all its
# stages (abs_step.c) and the defaults
# (abs_params.c: they satisfy the ranges, SR_11_defaults_in_range).
PROOF_controller_SRCS  := src/controller/abs_law.c src/controller/abs_init.c src/controller/abs_step.c \
                          src/controller/abs_restart.c src/controller/abs_exec.c \
                          src/controller/abs_params.c
PROOF_controller_FLAGS := -cpp-extra-args="-Isrc/controller -Ispec"
# Parts: Frama-C runs that `make -j2` puts on both cores. WP's simplifier
# (Qed) is single-threaded per run: per function, measured with -wp-prover
# qed (docs/controller.md "Proofs"), variable elimination (-wp-let, the
# default) costs 3-7x more than it saves on the big decision stages, whose
# goals the provers then discharge without it ("stages"); abs_step's
# composition and measure_speeds' loops need it, and store_state's ring
# invariant (one slot written at a variable index) is not proved without it.
# "state" takes the four functions that cost most to replay after the stages
# (store_state 28 s, abs_step 18 s, measure_speeds 13 s, nose_monitor 11 s
# of a 152 s replay of the other functions), "rest" is the complement of
# both lists (-wp-skip-fct): every function is in exactly one part. Moving a
# function between parts with the same settings leaves its goals, hence its
# cache entries, unchanged. "lemmas" proves the lemmas, which a function
# selection leaves out.
# "init" takes abs_init.c's functions out of "rest": with the FMEA monitors
# (SR-17..SR-19) "rest" alone took 284 s of a 410 s replay, after the 126 s
# of "stages" on the same core; split, 358 s (stages 107 s, then init 100 s;
# state 200 s, then rest 158 s). abs_param_error_text stays in "rest": its
# goal's cache key changes with the function selection (its string table is
# a global that the selection keeps or drops). With the monitors in "init"
# as well, that lane took 379 s.
# Order = start order under make -j2, after the plant modules' parts: the
# longest part (state) first; the other lane takes stages, init and rest.
# Measured in a fresh clone (make check, make -j2 proof-replay): with the
# SR-14 rolled-nose rule state alone took 451 s of a 546 s replay, and with
# init after state (the order "state stages rest init") that lane ended 46 s
# after the other; init before rest puts the two lanes within about 20 s.
# (Before that rule, state took 200 s and init after state was the better
# order: 400 s against 505 s.)
# "monitors" (pressure_monitor, 73 of the 830 goals of "rest") runs
# after state, on state's lane (an order-only prerequisite below: make -j2
# otherwise gave that lane's slot to lemmas): with SR-17's frozen reading
# and SR-22 the lanes were state + lemmas 365 s against stages + init +
# rest 440 s.
PROOF_controller_PARTS := state stages init rest monitors exec lemmas
PROOF_controller_NOLET := decide_command decide_mode validate_inputs decide_recovery
PROOF_controller_STATE := store_state abs_step measure_speeds nose_monitor
PROOF_controller_MONITORS := pressure_monitor
PROOF_controller_EXEC   := abs_exec_step abs_exec_init run_core core_state_folded params_same frame_late demand_of \
                           latches_next wrap_mismatch output_without_core output_with_core \
                           abs_params_check
PROOF_controller_INIT  := abs_init check_params derive_constants reset_dynamic \
                          check_io speed_params_ok check_thresholds in_range_u32 max_pulses \
                          speed_scale_q8 rate_q8 decel_k press_scale scaling_fits quant_fits \
                          periods_of_ms ramp_per_period drop_speed jerk_pulses jerk_fault_level \
                          derive_pedal pedal_tolerance derive_nose_drop abs_restart abs_retain latch_of \
                          abs_params_default
PROOF_controller_stages_FLAGS := -wp-fct $(call comma_list,$(PROOF_controller_NOLET)) -wp-no-let
PROOF_controller_state_FLAGS  := -wp-fct $(call comma_list,$(PROOF_controller_STATE))
PROOF_controller_init_FLAGS   := -wp-fct $(call comma_list,$(PROOF_controller_INIT))
PROOF_controller_monitors_FLAGS := -wp-fct $(call comma_list,$(PROOF_controller_MONITORS))
PROOF_controller_exec_FLAGS  := -wp-fct $(call comma_list,$(PROOF_controller_EXEC))
PROOF_controller_rest_FLAGS   := -wp-skip-fct $(call comma_list,$(PROOF_controller_NOLET) \
                                 $(PROOF_controller_STATE) $(PROOF_controller_INIT) \
                                 $(PROOF_controller_MONITORS) $(PROOF_controller_EXEC))
# a function selection (-wp-fct or -wp-skip-fct) leaves the lemmas out
PROOF_controller_lemmas_FLAGS := -wp-prop=@lemma

PROOF_controller_COMMON := $(WP_COMMON)
# one gate for every module (tools/proof_report_module): per-goal tables,
# summary line, exit 1 on an unproved goal or a failed smoke test
PROOF_controller_GATE   := tools/proof_report_module
PROOF_controller_GATE_ARGS := "IEEE float (default) / integers"
PROOF_SPLIT_MODULES     += controller

# A module split into parts (PROOF_SPLIT_MODULES) defines PROOF_<m>_PARTS,
# PROOF_<m>_<part>_FLAGS, PROOF_<m>_FLAGS / _SRCS / _COMMON, its gate
# PROOF_<m>_GATE (+ _GATE_ARGS), PROOF_<m>_update_SCHED / _offline_SCHED
# (-wp-prover and -wp-par of each cache mode) and optionally PROOF_<m>_ENV (environment of
# the Frama-C runs); proof_split_rules then makes its targets.

# $(1) module, $(2) part, $(3) cache mode (update | offline): one Frama-C
# run, scheduled by PROOF_<m>_<mode>_SCHED; its exit code is kept for the merge (proof_merge), which gates.
define proof_part_run
	@mkdir -p $(PROOF_REPORTS) $(PROOF_CACHE)/$(1)
	@rm -f $(PROOF_REPORTS)/$(1).$(2).json
	@$(PROOF_$(1)_ENV) $(FRAMAC) $(WP_LOAD) $(PROOF_$(1)_FLAGS) $(PROOF_$(1)_$(2)_FLAGS) $(PROOF_$(1)_SRCS) \
	  $(PROOF_$(1)_COMMON) $(PROOF_$(1)_$(3)_SCHED) -wp-cache $(3) -wp-cache-dir $(PROOF_CACHE)/$(1) \
	  -wp-report-json $(PROOF_REPORTS)/$(1).$(2).json \
	  > $(PROOF_REPORTS)/$(1).$(2).$(3).log 2>&1; echo $$? > $(PROOF_REPORTS)/$(1).$(2).$(3).rc; \
	  date +%s > $(PROOF_REPORTS)/$(1).$(2).$(3).end
endef

# $(1) module, $(2) cache mode: the parts' reports merged into the module's
# (tools/wp_merge_parts.py), then its gate (per-goal tables, summary line).
# The time is the module's wall time: from the first part's start (stamp) to
# the last part's end (not to the merge, which may wait for a make job slot).
define proof_merge
	@tools/wp_merge_parts.py $(1) $(PROOF_REPORTS) $(2) $(PROOF_$(1)_PARTS)
	@start=$$(cat $(PROOF_REPORTS)/$(1).$(2).start); \
	end=$$(cat $(foreach p,$(PROOF_$(1)_PARTS),$(PROOF_REPORTS)/$(1).$(p).$(2).end) | sort -n | tail -1); \
	$(PROOF_$(1)_GATE) $(1) $(PROOF_REPORTS) $$((end - start)) $(2) \
	  $$(cat $(PROOF_REPORTS)/$(1).$(2).rc) $(PROOF_$(1)_GATE_ARGS)
	$(if $(PROOF_$(1)_REQUIREMENTS),@tools/property_gate.py $(PROPERTY_MANIFEST) \
	  $(PROOF_$(1)_REQUIREMENTS) $(1) $(PROOF_REPORTS)/$(1).json $(PROOF_$(1)_REQUIREMENTS_ARGS))
endef

# The required-property manifest (spec/properties.tsv): every requirement's
# properties must exist under their exact names and be proved, and every
# requirement-tagged property must be listed (tools/property_gate.py). A
# module that names its requirements table is checked after its gate.
PROPERTY_MANIFEST := spec/properties.tsv
PROOF_controller_REQUIREMENTS := spec/requirements.md

.PHONY: property-gate-selftest
# the gate must fail on a manifest that lists a property the report lacks,
# and on a report property that the manifest leaves out
property-gate-selftest:
	@tools/property_gate_selftest.sh

# $(1) module: proof-<m>-<part> / proof-replay-<m>-<part> (one run each, so
# that make -j2 runs them side by side) and proof-<m> / proof-replay-<m>.
define proof_split_rules
.PHONY: $(addprefix proof-$(1)-,$(PROOF_$(1)_PARTS)) $(addprefix proof-replay-$(1)-,$(PROOF_$(1)_PARTS)) \
        proof-$(1)-start proof-replay-$(1)-start
proof-$(1)-start:
	@mkdir -p $(PROOF_REPORTS) && date +%s > $(PROOF_REPORTS)/$(1).update.start
proof-replay-$(1)-start:
	@mkdir -p $(PROOF_REPORTS) && date +%s > $(PROOF_REPORTS)/$(1).offline.start
$(addprefix proof-$(1)-,$(PROOF_$(1)_PARTS)): proof-$(1)-%: proof-$(1)-start $(WP_POLL_CMXS)
	$$(call proof_part_run,$(1),$$*,update)
$(addprefix proof-replay-$(1)-,$(PROOF_$(1)_PARTS)): proof-replay-$(1)-%: proof-replay-$(1)-start $(WP_POLL_CMXS)
	$$(call proof_part_run,$(1),$$*,offline)
proof-$(1): $(addprefix proof-$(1)-,$(PROOF_$(1)_PARTS))
	$$(call proof_merge,$(1),update)
proof-replay-$(1): $(addprefix proof-replay-$(1)-,$(PROOF_$(1)_PARTS))
	$$(call proof_merge,$(1),offline)
endef
$(foreach m,$(PROOF_SPLIT_MODULES),$(eval $(call proof_split_rules,$(m))))
proof-controller-monitors: | proof-controller-state
proof-replay-controller-monitors: | proof-replay-controller-state

.PHONY: proof proof-replay $(addprefix proof-,$(PROOF_MODULES)) $(addprefix proof-replay-,$(PROOF_MODULES))
proof: $(addprefix proof-,$(PROOF_MODULES))
proof-replay: $(addprefix proof-replay-,$(PROOF_MODULES))

# The replay on its own, its parts two at a time (2 cores). make check
# runs proof-replay itself, under its own make -j2 (Makefile).
.PHONY: proof-replay-check
proof-replay-check:
	@$(MAKE) --no-print-directory -j2 proof-replay

