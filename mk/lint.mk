# mk/lint.mk -- static analysis: cppcheck and clang-tidy over src/, both
# must be clean (warnings are errors).
LINT_SRCS := $(LIB_SRCS) $(CLI_SRCS)

.PHONY: lint cppcheck clang-tidy
lint: cppcheck clang-tidy

cppcheck: | $(BUILD)/.bootstrapped
	cppcheck --quiet --error-exitcode=1 --std=c11 --enable=warning,performance,portability \
	  --inline-suppr --suppress=missingIncludeSystem $(addprefix -I,$(SRC_DIRS)) $(LINT_SRCS)

clang-tidy: | $(BUILD)/.bootstrapped
	clang-tidy --quiet $(LINT_SRCS) -- $(CSTD) $(CPPFLAGS) 2>&1 | grep -v '^[0-9]* warnings\? generated' ; \
	  exit $${PIPESTATUS[0]}

