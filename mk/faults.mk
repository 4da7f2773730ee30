# mk/faults.mk -- the FMEA fault grid (spec/fmea.md, issue: hazards first).
#
#   make faults         every injectable fault (sim_faults_t) x dry, wet, snow
#                       x onsets 0.5 s and 5 s, closed loop: build/faults/faults.csv
#   make faults-check   the reduced grid (wet, 5 s: one run per fault, ~2 s)
#                       against the reviewed outcomes of tools/faults/expected.tsv;
#                       part of make check
.PHONY: faults faults-check
faults: $(BIN)
	@tools/faults/grid.py --out $(BUILD)/faults

faults-check: $(BIN)
	@tools/faults/grid.py --reduced --out $(BUILD)/faults-check --check tools/faults/expected.tsv
