# mk/proof-plant.mk -- plant proofs (WP) and Eva, added to mk/proof.mk's
# pipeline (this fragment sorts before mk/proof.mk, so PROOF_MODULES below is
# seen by its `proof:` and `proof-replay:` rules).
#
#   make proof-plant-ieee   WP, IEEE double model (the default), Gappa + cvc5:
#                           every floating-point operation of the small plant
#                           functions finite under their preconditions
#   make proof-plant-real   WP, typed+real model (FALLBACK: doubles as reals,
#                           no rounding): the functional contracts (mu shape,
#                           slip, pressure, torque, strut, hysteresis, memory,
#                           assigns, loops) that Gappa/cvc5 cannot discharge
#   make proof-eva          Eva: no NaN/inf/overflow over the declared ranges
#                           for one plant step and one closed-loop period
#   make proof-replay-*     the same from the committed cache (no prover runs)
#   make proof-report       merged reports/proofs/all.{json,csv}, summary.md
# Settings are fixed here: update and replay must use the same ones so that
# the cache keys match (Gappa's keys also depend on scheduling: -wp-par 1).

PLANT_WHY3CONFIG := $(CURDIR)/proofs/why3.conf
PLANT_CPP        := -cpp-extra-args="-Isrc/plant"
PLANT_WP_BASE    := -wp -wp-no-dynamic -warn-signed-overflow -warn-signed-downcast \
                    -warn-unsigned-overflow -warn-unsigned-downcast

PLANT_PROOF_SRCS := src/plant/friction.c src/plant/brake.c src/plant/strut.c \
                    src/plant/range_check.c src/plant/rpcs.c src/plant/linsolve.c \
                    src/plant/wheel.c src/plant/aero.c src/plant/state_check.c

PROOF_MODULES += plant-ieee plant-real eva

PROOF_plant-ieee_SRCS  := $(PLANT_PROOF_SRCS)
PROOF_plant-ieee_FLAGS := $(PLANT_CPP) $(PLANT_WP_BASE) -wp-rte -rte-no-mem \
                          -wp-prover gappa,cvc5 -wp-timeout 5 -wp-par 1 -wp-split
PROOF_plant-ieee_MODEL := IEEE float (default)
# Functions whose floating-point goals Gappa/cvc5 discharge. Not here, and
# covered by Eva (0 alarms) plus the typed+real functional proofs instead:
# table_ratio, table_slope (quotients of table entries: the spacing bound is
# a quantified fact Gappa cannot use),
# shape_pos_slope (the slope quotient: Gappa lacks u <= 1, a relation),
# strut_damping_force (a rebound factor chosen by the sign of the rate),
# strut_geometry (the stroke is a path-dependent quotient Gappa cannot
# bound), strut_spring_force / strut_force (libm pow: its contract only
# promises a finite result when the real pow is finite),
# thrust_forces (tried: 5 of 29 goals fail, the cos/sin of the thrust angle
# merged from two paths and the engine count's int-to-double product),
# and, not tried because they share those obstacles (quotients bounded only
# by relations, sqrt/atan2, the unbounded table slope): orifice,
# valve_flow_d, valve_flow, rpcs_rhs, rpcs_step, linsolve (Eva's justified
# alarms), wheel_step, aero_forces, plant_state_first_violation.
PLANT_IEEE_FCTS := clampd slip_of shape_pos mu_shape mu_shape_slope \
                   table_segment mu_ratio_of_slip mu_ratio_slope \
                   mu_of_slip mu_peak_slip mu_max_at brake_stack_force brake_play brake_torque \
                   ranges_ok finite_d is_flag valve_spool_target piston_spring_force rpcs_clamp
PROOF_plant-ieee_FLAGS += -wp-fct $(call comma_list,$(PLANT_IEEE_FCTS))
# Two parts through mk/proof.mk's part rules; the provers and -wp-par are in
# the module's flags (Gappa's cache keys depend on scheduling: the same
# -wp-par 1 for update and replay). "all": the runtime-error asserts and
# finite_d_exact; "smoke": the smoke tests of the same functions (WP drops
# smoke tests under any -wp-prop that selects properties by inclusion, so
# this part excludes every property kind instead).
PROOF_plant-ieee_PARTS      := all smoke
PROOF_plant-ieee_all_FLAGS  := -wp-prop=@assert,finite_d_exact,-den_bounded
PROOF_plant-ieee_smoke_FLAGS := -wp-smoke-tests \
  -wp-prop=-@ensures,-@assigns,-@requires,-@assert,-@check,-@invariant,-@variant,-@complete_behaviors,-@disjoint_behaviors,-@decreases,-@terminates
PROOF_plant-ieee_ENV        := WHY3CONFIG=$(PLANT_WHY3CONFIG)
PROOF_plant-ieee_GATE       := tools/proof_report_module
PROOF_plant-ieee_GATE_ARGS  := "$(PROOF_plant-ieee_MODEL)"
PROOF_SPLIT_MODULES         += plant-ieee

PROOF_plant-real_SRCS  := $(PLANT_PROOF_SRCS)
# PLANT_PROOF_REAL: the real-valued models of friction_real.h / strut_real.h
# and the clauses that say the code computes them (PR-01 shape, PR-04
# stages); true only when doubles are reals, so read by this module alone.
PLANT_REAL_CPP   := -cpp-extra-args="-Isrc/plant -DPLANT_PROOF_REAL"
PROOF_plant-real_FLAGS := $(PLANT_REAL_CPP) $(PLANT_WP_BASE) -wp-rte -wp-smoke-tests \
                          -wp-model typed+real -wp-timeout $(WP_TIMEOUT)
# cvc5 proves 646 of its goals, cvc4 11 (and both run every smoke test)
PROOF_plant-real_update_SCHED  := -wp-prover cvc5,cvc4 -wp-par 2
PROOF_plant-real_offline_SCHED := -wp-prover cvc5,cvc4 -wp-par 1
PROOF_plant-real_MODEL := typed+real (fallback)
# Three parts, one Frama-C run each, that `make -j2` spreads over both cores
# (the replay is WP's own goal simplification, single-threaded per run):
# the two heaviest functions, the next three, and the rest (-wp-skip-fct of
# both lists: every function in exactly one part) and the lemmas, which a
# function selection leaves out.
PROOF_plant-real_PARTS  := solve step rest lemmas
PLANT_REAL_SOLVE := linsolve,rpcs_step
PLANT_REAL_STEP  := rpcs_rhs,wheel_step,plant_state_first_violation
# (finite_d_exact is the IEEE module's property: left out of the functions)
PROOF_plant-real_solve_FLAGS := -wp-fct $(PLANT_REAL_SOLVE) -wp-prop=-finite_d_exact
PROOF_plant-real_step_FLAGS  := -wp-fct $(PLANT_REAL_STEP) -wp-prop=-finite_d_exact
PROOF_plant-real_rest_FLAGS  := -wp-skip-fct $(PLANT_REAL_SOLVE),$(PLANT_REAL_STEP) -wp-prop=-finite_d_exact
PROOF_plant-real_lemmas_FLAGS := -wp-prop=@lemma
PROOF_plant-real_ENV         := WHY3CONFIG=$(PLANT_WHY3CONFIG)
PROOF_plant-real_GATE        := tools/proof_report_module
PROOF_plant-real_GATE_ARGS   := "$(PROOF_plant-real_MODEL)"
PROOF_SPLIT_MODULES          += plant-real
# the plant's PR-tagged properties (spec/properties.tsv) against its table;
# PR-08 (no runtime error over the declared ranges) is Eva's, not WP's
PROOF_plant-real_REQUIREMENTS      := spec/plant_requirements.md
PROOF_plant-real_REQUIREMENTS_ARGS := --outside-wp=PR-08


.PHONY: proof-plant proof-replay-plant proof-plant-ieee proof-plant-real proof-replay-plant-ieee \
        proof-replay-plant-real proof-eva proof-replay-eva proof-report proof-versions

proof-plant: proof-plant-ieee proof-plant-real
proof-replay-plant: proof-replay-plant-ieee proof-replay-plant-real

# Eva's result is cached by the hash of its inputs (proofs/eva/eva-run).
proof-eva:
	@proofs/eva/eva-run $(PROOF_REPORTS) update
proof-replay-eva:
	@proofs/eva/eva-run $(PROOF_REPORTS) offline

proof-versions:
	@tools/proof_versions.sh

# Merged report after any set of module runs (reads what is there).
proof-report:
	@tools/proof_report.py $(PROOF_REPORTS)

# Wall time of the whole `make proof` / `make proof-replay` (from the time
# make read this file), then the merged report; these recipes run after every
# module target that mk/proof.mk lists as prerequisites.
PROOF_T0 := $(shell date +%s)
proof:
	@mkdir -p $(PROOF_REPORTS)
	@echo $$(( $$(date +%s) - $(PROOF_T0) )) > $(PROOF_REPORTS)/time.proof
	@echo "make proof: $$(cat $(PROOF_REPORTS)/time.proof) s wall (target 300 s on 2 cores)"
	@tools/proof_versions.sh
	@tools/proof_report.py $(PROOF_REPORTS)
proof-replay:
	@mkdir -p $(PROOF_REPORTS)
	@echo $$(( $$(date +%s) - $(PROOF_T0) )) > $(PROOF_REPORTS)/time.replay
	@echo "make proof-replay: $$(cat $(PROOF_REPORTS)/time.replay) s wall (target 60 s)"
	@tools/proof_versions.sh
	@tools/proof_report.py $(PROOF_REPORTS)

# E-ACSL: the plant contracts compiled into the closed-loop simulator and run
# over the scenario campaign (what Frama-C 25 can check of them, and why not
# more: proofs/plant/eacsl/eacsl-run, docs/proofs.md).
EACSL_OBJS := $(filter-out $(BUILD)/obj/src/plant/%,$(LIB_OBJS)) $(CLI_OBJS)
.PHONY: eacsl
eacsl: $(EACSL_OBJS)
	@proofs/plant/eacsl/eacsl-run $(BUILD)/eacsl $(LIVE_REPORTS)/eacsl $(EACSL_OBJS)
