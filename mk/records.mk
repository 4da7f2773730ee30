# mk/records.mk -- the reviewed records committed under reports/.
#
#   make records   replay the proofs, rerun coverage and MC/DC, then copy
#                  every live result under build/reports/ (LIVE_REPORTS) into
#                  reports/ with reports/records.json (commit, sources hash);
#                  fuzz, E-ACSL and mutation results are copied when their own
#                  targets (make fuzz, eacsl, mutants) left one in build/reports
# Nothing else writes under reports/: make check and make report leave the
# tree clean. make report-check fails on a stale record (tools/records.py).
.PHONY: records
records:
	-$(MAKE) --no-print-directory proof-replay
	$(MAKE) --no-print-directory coverage mcdc
	tools/records.py update --live $(LIVE_REPORTS)
