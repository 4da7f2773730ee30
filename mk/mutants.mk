# mk/mutants.mk -- the controller's mutation gate (issue: green must mean
# correct). tools/mutants/mutants.tsv is the reviewed catalogue; each mutant
# is proved (WP on the changed function, from a scratch copy of the
# committed cache) and then tested, in build/mutants/<id>/. The record,
# build/reports/mutants/mutants.json (make records commits it to reports/mutants/), is evidence: it names the commit and the
# hash of the controller sources it was made from.
#
#   make mutants                   every mutant, two at a time
#   make mutants MUTANTS=M01,M24   a selection (no record written)
#
# Frama-C resolves relative paths against $PWD, which the runner sets to the
# scratch tree (its first trial, without it, proved the unmutated sources).
# Cost: WP schedules the provers as the offline replay does (cvc4, z3, cvc5,
# one at a time), so an unchanged goal costs one cache lookup: the pruned
# cache holds only the entry the replay reads, and racing z3 first (the
# update schedule) re-ran z3 on every goal (unmutated measure_speeds: over
# 8 min, now 14 s). A mutant then costs its failing goals' timeouts and,
# if it survives the proof, one build and test run.

.PHONY: mutants
MUTANTS ?=
mutants: $(WP_POLL_CMXS) | $(BUILD)/.bootstrapped
	@tools/mutants/run_mutants.py --jobs 2 $(if $(MUTANTS),--only $(MUTANTS))

# A make variable as make expands it (the mutation runner reads the WP
# settings from here, so that mutants are proved exactly as the gate proves).
print-%:
	@echo '$($*)'
