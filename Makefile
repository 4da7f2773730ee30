# skidproof -- top-level Makefile. See README.md for the two main commands.
include mk/common.mk

.PHONY: all bootstrap run check test clean bench proof report lint
.DEFAULT_GOAL := all

all: $(BIN)

bootstrap:
	@./$(BOOTSTRAP)

$(BUILD)/.bootstrapped: $(BOOTSTRAP) tools/versions.env
	@./$(BOOTSTRAP)
	@mkdir -p $(BUILD) && touch $@

$(BUILD)/obj/%.o: %.c | $(BUILD)/.bootstrapped
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) -MMD -MP -c $< -o $@

$(LIB): $(LIB_OBJS)
	@mkdir -p $(dir $@)
	rm -f $@ && ar rcs $@ $^

$(BIN): $(CLI_OBJS) $(LIB)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $(CLI_OBJS) $(LIB) $(LDLIBS)

-include $(LIB_OBJS:.o=.d) $(CLI_OBJS:.o=.d)

# Fragments: tests, proofs, fuzzing, coverage, reports, benchmarks.
include $(sort $(filter-out mk/common.mk,$(wildcard mk/*.mk)))

clean:
	rm -rf $(BUILD)

# The main job: the default braking campaign and its results table.
run: $(BIN)
	./$(BIN) campaign scenarios --out $(BUILD)/campaign
	@echo "make run: campaign table $(BUILD)/campaign/campaign.csv; per scenario" \
	  "$(BUILD)/campaign/<name>/summary.json and trace.csv"

# Every test. Fragments add their pieces to CHECK_TARGETS.
check: $(CHECK_TARGETS)
	@echo "make check: all of [$(CHECK_TARGETS)] passed"
