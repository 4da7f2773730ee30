# mk/mutants.mk -- the controller's mutation gate (issue: green must mean
# correct). tools/mutants/mutants.tsv is the reviewed catalogue; each mutant
# is proved (WP on the changed function, from a scratch copy of the
# committed cache) and then tested, in build/mutants/<id>/. The record,
# reports/mutants/mutants.json, is evidence: it names the commit and the
# hash of the controller sources it was made from.
#
#   make mutants                   every mutant, two at a time
#   make mutants MUTANTS=M01,M24   a selection (no record written)
#
# Frama-C resolves relative paths against $PWD, which the runner sets to the
# scratch tree (its first trial, without it, proved the unmutated sources).
# Cost: a mutant takes about 10 min (M24: 630 s, killed by proof), because
# the scratch tree's paths change the Why3 tasks and so miss the copied
# cache; the full catalogue is an overnight run, not part of make check.

.PHONY: mutants
MUTANTS ?=
mutants: $(WP_POLL_CMXS) | $(BUILD)/.bootstrapped
	@tools/mutants/run_mutants.py --jobs 2 $(if $(MUTANTS),--only $(MUTANTS))

# A make variable as make expands it (the mutation runner reads the WP
# settings from here, so that mutants are proved exactly as the gate proves).
print-%:
	@echo '$($*)'
