# mk/layers.mk -- the layering of mk/common.mk, checked (make check).
#
#   make layers-check   for every pair of layers, a probe that includes the
#                       first header of the other layer is compiled with this
#                       layer's flags: it must compile for a layer below
#                       (or itself) and fail for a layer above.
# The order: controller < plant < sim < io < cli (the plant does not use the
# controller either: the two meet only in sim).
.PHONY: layers-check
LAYER_ORDER := controller plant sim io cli
layer_probe_header = $(notdir $(firstword $(sort $(wildcard src/$(1)/*.h))))

layers-check: | $(BUILD)/.bootstrapped
	@fail=0; \
	for from in $(LAYER_ORDER); do \
	  for to in $(LAYER_ORDER); do \
	    case "$$from" in \
	      controller) flags="$(call layer_cppflags,src/controller/x.c)";; \
	      plant) flags="$(call layer_cppflags,src/plant/x.c)";; \
	      sim) flags="$(call layer_cppflags,src/sim/x.c)";; \
	      io) flags="$(call layer_cppflags,src/io/x.c)";; \
	      cli) flags="$(call layer_cppflags,src/cli/x.c)";; \
	    esac; \
	    case "$$to" in \
	      controller) h=$(call layer_probe_header,controller);; \
	      plant) h=$(call layer_probe_header,plant);; \
	      sim) h=$(call layer_probe_header,sim);; \
	      io) h=$(call layer_probe_header,io);; \
	      cli) h=$(call layer_probe_header,cli);; \
	    esac; \
	    [ -n "$$h" ] || continue; \
	    allowed=$$(case "$$from:$$to" in \
	      controller:controller|plant:plant) echo 1;; \
	      sim:controller|sim:plant|sim:sim) echo 1;; \
	      io:controller|io:plant|io:sim|io:io) echo 1;; \
	      cli:*) echo 1;; \
	      *) echo 0;; esac); \
	    if printf '#include "%s"\n' "$$h" | $(CC) $$flags $(CSTD) -fsyntax-only -x c - 2>/dev/null; \
	    then got=1; else got=0; fi; \
	    if [ "$$got" != "$$allowed" ]; then \
	      echo "layers-check: src/$$from including $$h (src/$$to): compiles=$$got, expected $$allowed" >&2; \
	      fail=1; \
	    fi; \
	  done; \
	done; \
	[ $$fail -eq 0 ] && echo "layers-check: every wrong-way include fails to compile (controller < plant < sim < io < cli)"; \
	exit $$fail

