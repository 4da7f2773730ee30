# mk/common.mk -- flags and layout shared by every fragment.
SHELL := /bin/bash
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
BASE_CPPFLAGS := -D_POSIX_C_SOURCE=200809L
# Tests, fuzz harnesses and tools see every layer's headers.
CPPFLAGS   += $(BASE_CPPFLAGS) $(addprefix -I,$(SRC_DIRS))
CFLAGS     += $(CSTD) $(WARN) $(OPT)
# GSL: the Monte-Carlo command's generator, distributions and statistics;
# NLopt: the worst-case search's optimisers (src/cli/search_opt.c only)
LDLIBS     += -linih -lnettle -lgsl -lgslcblas -lnlopt -lm
BOOTSTRAP  := tools/bootstrap.sh

SRC_DIRS   := src/controller src/plant src/sim src/io
# Layers, bottom up. A layer's sources are compiled with its own headers and
# those of the layers below only, so a wrong-way include does not compile,
# and each layer is its own archive, linked top-down (LIB), so a wrong-way
# call does not link. The controller sees nothing but itself (and spec/ by
# relative path, as WP does); the plant nothing of the simulator; the
# simulator nothing of the I/O (file formats, INI, JSON); cli is on top.
LAYERS            := controller plant sim io
LAYER_INC_controller := src/controller
LAYER_INC_plant      := src/plant
LAYER_INC_sim        := src/sim src/plant src/controller
LAYER_INC_io         := src/io src/sim src/plant src/controller
LAYER_INC_cli        := src/cli src/io src/sim src/plant src/controller
# -I flags of source file $(1): its layer's, or every layer's outside src/
layer_cppflags = $(BASE_CPPFLAGS) $(addprefix -I,$(or $(LAYER_INC_$(word 2,$(subst /, ,$(1)))),$(SRC_DIRS)))
CTRL_SRCS  := $(wildcard src/controller/*.c)
LIB_SRCS   := $(foreach l,$(LAYERS),$(wildcard src/$(l)/*.c))
CLI_SRCS   := $(wildcard src/cli/*.c)
LIB_OBJS   := $(patsubst %.c,$(BUILD)/obj/%.o,$(LIB_SRCS))
CLI_OBJS   := $(patsubst %.c,$(BUILD)/obj/%.o,$(CLI_SRCS))
layer_archive = $(BUILD)/lib/libskidproof_$(1).a
# top layer first: a static archive resolves only what the ones before it need
LIB        := $(foreach l,io sim plant controller,$(call layer_archive,$(l)))
BIN        := $(BUILD)/skidproof

# a space-separated list as a comma-separated one: $(call comma_list,a b c)
MK_COMMA := ,
MK_EMPTY :=
MK_SPACE := $(MK_EMPTY) $(MK_EMPTY)
comma_list = $(subst $(MK_SPACE),$(MK_COMMA),$(strip $(1)))
