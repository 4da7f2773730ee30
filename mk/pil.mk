# mk/pil.mk -- `make pil`: processor-in-the-loop (docs/pil.md).
# The controller (src/controller, the sources of abs_unit = on) with the
# protocol's decoder and unit logic (src/io/hil_codec.c, hil_params_id.c,
# hil_unit.c) and the bare-metal firmware (src/pil) cross-built for the
# Cortex-M3 of the MPS2 AN385, run under qemu-system-arm in lock-step
# against every abs=on scenario of the default campaign; each trace.csv
# compared byte for byte with the host build's. Not part of make check
# (its own toolchain: tools/bootstrap.sh pil).
PIL_DIR      := $(BUILD)/pil
PIL_ELF      := $(PIL_DIR)/skidproof_pil.elf
PIL_CC       := arm-none-eabi-gcc
PIL_CPU      := -mcpu=cortex-m3 -mthumb
# -fstack-usage and -fcallgraph-info=su: each function's frame and calls,
# for tools/pil/stack_depth.py
PIL_CFLAGS   := $(PIL_CPU) $(CSTD) $(WARN) -O2 -g -ffunction-sections -fdata-sections \
                -fstack-usage -fcallgraph-info=su
PIL_LDFLAGS  := $(PIL_CPU) -nostartfiles --specs=nano.specs --specs=nosys.specs \
                -Wl,--gc-sections -T src/pil/mps2_an385.ld
PIL_SRCS     := $(wildcard src/controller/*.c) src/io/hil_codec.c src/io/hil_params_id.c \
                src/io/hil_unit.c $(wildcard src/pil/*.c)
# the worst-case stack of the call graph must stay under this (the linker
# script reserves 8 KiB, PIL_STACK)
PIL_STACK_BOUND := 2048

.PHONY: pil pil-build
$(PIL_DIR)/.bootstrapped: $(BOOTSTRAP) tools/versions.env
	@$(BOOTSTRAP) pil
	@mkdir -p $(dir $@) && touch $@

# One compiler run for the image: the .su and .ci files land beside it,
# named after it.
$(PIL_ELF): $(PIL_SRCS) $(wildcard src/pil/*.h src/pil/*.ld src/controller/*.h) \
            src/io/hil_codec.h src/io/hil_unit.h | $(PIL_DIR)/.bootstrapped
	@mkdir -p $(dir $@) && rm -f $(PIL_DIR)/*.su $(PIL_DIR)/*.ci
	$(PIL_CC) $(PIL_CFLAGS) -Isrc/controller -Isrc/io -Isrc/pil $(PIL_LDFLAGS) -o $@ $(PIL_SRCS)

pil-build: $(PIL_ELF)

pil: $(PIL_ELF) $(BIN)
	@python3 tools/pil/pil_run.py $(BIN) $(PIL_ELF) $(PIL_STACK_BOUND)
