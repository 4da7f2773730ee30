# mk/search.mk -- the worst-case search on the shipped wet landing
# (docs/scenarios.md "Worst-case search"). Not in make check: a search
# is a study, not a gate; tests/unit/test_io_search_cli.c runs tiny ones
# in make test.
#
#   make search   SEARCH_SPEC's [search] (800 evaluations in 4 starts)
#                 into SEARCH_OUT, SEARCH_EVALS overriding its max_evals
SEARCH_SPEC  ?= search/worst_wet_landing.ini
SEARCH_SEED  ?= 1
SEARCH_OUT   ?= $(BUILD)/search
SEARCH_EVALS ?=

.PHONY: search
search: $(BIN)
	./$(BIN) search $(SEARCH_SPEC) --seed $(SEARCH_SEED) --out $(SEARCH_OUT) \
	  $(if $(SEARCH_EVALS),--evals $(SEARCH_EVALS))
	@echo "make search: $(SEARCH_OUT)/evals.csv (a row per evaluation)," \
	  "$(SEARCH_OUT)/search.json, $(SEARCH_OUT)/worst.ini; the worst case again:" \
	  "./$(BIN) run $(SEARCH_OUT)/worst.ini"
