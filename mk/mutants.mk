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
# KNOWN DEFECT, not yet evidence: in its first trial (M24, M34, M40) the
# runner's WP step reported the mutated functions proved, although the same
# Frama-C command run from a shell leaves the mutated goal unproved (M24:
# measure_speeds' SR_16_decel, "Failed" in the shell, "Qed: Valid" under the
# runner). All three were killed by the tests. Until that difference is
# understood, no record is committed and "killed by proof" is not claimed.
.PHONY: mutants
MUTANTS ?=
mutants: $(WP_POLL_CMXS) | $(BUILD)/.bootstrapped
	@tools/mutants/run_mutants.py --jobs 2 $(if $(MUTANTS),--only $(MUTANTS))

# A make variable as make expands it (the mutation runner reads the WP
# settings from here, so that mutants are proved exactly as the gate proves).
print-%:
	@echo '$($*)'
