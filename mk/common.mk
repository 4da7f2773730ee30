# mk/common.mk -- flags and layout shared by every fragment.
SHELL := /bin/bash
# Fragments (mk/*.mk) append to CHECK_TARGETS the pieces `make check` runs.
BUILD      ?= build
# What make check, make report and the proof, coverage, fuzz and mutation
# targets write: under build/ only. The reviewed records committed under
# reports/ change only through `make records` (mk/records.mk).
LIVE_REPORTS := $(BUILD)/reports
ifeq ($(origin CC),default)
CC         := gcc
endif
CSTD       := -std=c11
WARN       := -Wall -Wextra -Werror -Wshadow -Wconversion -Wno-sign-conversion -Wstrict-prototypes -Wmissing-prototypes
OPT        ?= -O2 -g
CPPFLAGS   += -D_POSIX_C_SOURCE=200809L $(addprefix -I,$(SRC_DIRS))
CFLAGS     += $(CSTD) $(WARN) $(OPT)
LDLIBS     += -linih -lnettle -lm
BOOTSTRAP  := tools/bootstrap.sh

SRC_DIRS   := src/controller src/plant src/sim src/io
CTRL_SRCS  := $(wildcard src/controller/*.c)
LIB_SRCS   := $(CTRL_SRCS) $(wildcard src/plant/*.c src/sim/*.c src/io/*.c)
CLI_SRCS   := $(wildcard src/cli/*.c)
LIB_OBJS   := $(patsubst %.c,$(BUILD)/obj/%.o,$(LIB_SRCS))
CLI_OBJS   := $(patsubst %.c,$(BUILD)/obj/%.o,$(CLI_SRCS))
LIB        := $(BUILD)/libskidproof.a
BIN        := $(BUILD)/skidproof

CHECK_TARGETS :=

# a space-separated list as a comma-separated one: $(call comma_list,a b c)
MK_COMMA := ,
MK_EMPTY :=
MK_SPACE := $(MK_EMPTY) $(MK_EMPTY)
comma_list = $(subst $(MK_SPACE),$(MK_COMMA),$(strip $(1)))
