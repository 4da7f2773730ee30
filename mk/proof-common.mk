# mk/proof-common.mk -- what every proof fragment uses (this file sorts
# before mk/proof-plant.mk and mk/proof.mk, whose rules name it as a
# prerequisite: a variable in a prerequisite list is expanded when make
# reads the rule).

FRAMAC        ?= frama-c

# Prover time limit of the WP modules (plant-ieee keeps its own 5 s).
# Timeout 20 s: the slowest goals take cvc4 5-7 s of CPU on a quiet machine
# (store_state's invariant posts) and timed out at 10 s in a from-scratch
# `make -j2 proof`, both cores busy with four provers. A cache entry holds
# the verdict, not the limit: a proof found within 10 s replays at 20 s.
WP_TIMEOUT    ?= 20

# Every WP run loads proofs/plugins/task_poll.ml: Frama-C's scheduler polls
# every 1 ms instead of sleeping 50 ms per round (why: the file's comment).
WP_POLL_CMXS  := $(BUILD)/proofs/task_poll.cmxs
WP_LOAD       := -load-module $(CURDIR)/$(WP_POLL_CMXS)
FRAMAC_LIBDIR  = $(shell $(FRAMAC) -print-lib-path)
$(WP_POLL_CMXS): proofs/plugins/task_poll.ml | $(BUILD)/.bootstrapped
	@mkdir -p $(dir $@)
	@cp $< $(dir $@)
	@cd $(dir $@) && ocamlopt -shared -w +a-70 -warn-error +a -I $(FRAMAC_LIBDIR) -o $(notdir $@) $(notdir $<)
