# mk/faults.mk -- the FMEA fault grid (spec/fmea.md, issue: hazards first).
#
#   make faults         every injectable fault (sim_faults_t) x dry, damp, wet,
#                       snow x the four injection phases (before touchdown,
#                       spin-up, modulation, low speed: events of each runway's
#                       fault-free run), closed loop: build/faults/faults.csv
#                       and its results table build/faults/faults.md (in the
#                       evidence report); a few minutes
#   make faults-check   the reduced grid (wet x the four phases: four runs per
#                       fault, about 10 s) against the reviewed outcomes of
#                       tools/faults/expected.tsv; fails on any difference, a
#                       missed safe state on a row reviewed as safe included;
#                       part of make check
#   make faults-sweep   the speed-sensor faults of SR-20 at other magnitudes
#                       (noise 300-6000 Hz, drop-outs 0.1-2 ms every 5-500 ms;
#                       dry, wet, snow; two onsets, two seeds: 576 runs, about
#                       20 s): build/faults-sweep/sweep.csv; fails on a run
#                       that is neither declared nor within 1.35 x ideal
.PHONY: faults faults-check faults-sweep
faults: $(BIN)
	@tools/faults/grid.py --out $(BUILD)/faults
	@tools/faults/table.py --csv $(BUILD)/faults/faults.csv

faults-check: $(BIN)
	@tools/faults/grid.py --reduced --out $(BUILD)/faults-check --check tools/faults/expected.tsv
	@tools/faults/table.py --csv $(BUILD)/faults-check/faults.csv

faults-sweep: $(BIN)
	@tools/faults/sweep.py --out $(BUILD)/faults-sweep
