# mk/test.mk -- cmocka unit tests (tests/unit) and closed-loop scenario
# tests (tests/scenario). One binary per test_*.c; JUnit XML per group goes
# to $(BUILD)/junit/ for the evidence report.
UNIT_TEST_SRCS := $(wildcard tests/unit/test_*.c)
SCEN_TEST_SRCS := $(wildcard tests/scenario/test_*.c)
TEST_SUPPORT   := $(wildcard tests/support/*.c)
TEST_BINS      := $(patsubst tests/%.c,$(BUILD)/tests/%,$(UNIT_TEST_SRCS) $(SCEN_TEST_SRCS))
# -lz: the HIL codec tests check its CRC-32 against zlib's crc32()
TEST_LDLIBS    := -lcmocka $(LDLIBS) -lz

# the shared helpers compiled once, not once per test binary
TEST_SUPPORT_OBJS := $(patsubst tests/support/%.c,$(BUILD)/obj/tests/support/%.o,$(TEST_SUPPORT))
$(BUILD)/obj/tests/support/%.o: tests/support/%.c | $(BUILD)/.bootstrapped
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) -Itests/support $(CFLAGS) -MMD -MP -c $< -o $@
-include $(TEST_SUPPORT_OBJS:.o=.d)

$(BUILD)/tests/%: tests/%.c $(TEST_SUPPORT_OBJS) $(LIB) | $(BUILD)/.bootstrapped
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) -Itests/support $(CFLAGS) -o $@ $< $(TEST_SUPPORT_OBJS) $(LIB) $(TEST_LDLIBS)

.PHONY: test unit-test scenario-test
test: $(TEST_BINS) $(BIN)
	@rm -rf $(BUILD)/junit && mkdir -p $(BUILD)/junit
	@fail=0; for t in $(TEST_BINS); do \
	  echo "== $$t"; \
	  CMOCKA_MESSAGE_OUTPUT=xml CMOCKA_XML_FILE=$(BUILD)/junit/$$(basename $$t).xml $$t >/dev/null 2>&1; rc=$$?; \
	  if [ $$rc -ne 0 ]; then $$t || true; echo "FAILED: $$t ($$rc)"; fail=1; else echo "   passed"; fi; \
	done; exit $$fail

