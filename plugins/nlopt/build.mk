# plugins/nlopt/build.mk -- the NLopt optimiser plugin (outside the core).
# Builds $(BUILD)/lib/libphf_nlopt.{a,so} when pkg-config finds nlopt, its
# Check suite (run by `make test`) and `make bench-optimizers`, and `make
# install` installs the plugin; otherwise says so once and skips them all.
NLOPT_FOUND := $(shell pkg-config --exists nlopt 2>/dev/null && echo yes)

.PHONY: bench-optimizers

ifeq ($(NLOPT_FOUND),yes)
NLOPT_CFLAGS  := $(shell pkg-config --cflags nlopt)
NLOPT_LIBS    := $(shell pkg-config --libs nlopt) -lm
NLOPT_PLUGIN_OBJ := $(BUILD)/plugins/nlopt/phf_nlopt.o
NLOPT_PLUGIN_A   := $(BUILD)/lib/libphf_nlopt.a
NLOPT_PLUGIN_SO  := $(BUILD)/lib/libphf_nlopt.so
NLOPT_PLUGIN_TEST := $(BUILD)/tests/plugins/test_nlopt
NLOPT_BENCH   := $(BUILD)/bin/phf-bench-optimizers
# The planner benchmark needs phf_plan.h; until it exists the benchmark
# runs on the standard test functions only.
NLOPT_HAVE_PLAN := $(if $(wildcard include/phf/phf_plan.h),-DPHF_HAVE_PLAN,)

TOOL_TARGETS += $(NLOPT_PLUGIN_A) $(NLOPT_PLUGIN_SO)
# make install: the plugin beside libphf (the Python bindings load it from
# there), its header as <phf/phf_nlopt.h>, and phf-nlopt.pc.
INSTALL_LIBS += $(NLOPT_PLUGIN_A) $(NLOPT_PLUGIN_SO)
INSTALL_HDRS += plugins/nlopt/phf_nlopt.h
INSTALL_PCS  += plugins/nlopt/phf-nlopt.pc.in
PC_SUBST     += -e 's|@NLOPT_LIBS@|$(NLOPT_LIBS)|'
PLUGIN_TESTS += $(NLOPT_PLUGIN_TEST)
# The Python bindings load the plugin from beside libphf.so.
test-python: $(NLOPT_PLUGIN_SO)

$(NLOPT_PLUGIN_OBJ): plugins/nlopt/phf_nlopt.c plugins/nlopt/phf_nlopt.h $(HDRS) $(CORE_STAMP)
	@mkdir -p $(dir $@)
	$(CC) $(CORE_FLAGS) -fPIC -Iplugins/nlopt $(NLOPT_CFLAGS) $(CPPFLAGS) -c $< -o $@

$(NLOPT_PLUGIN_A): $(NLOPT_PLUGIN_OBJ) | $(BUILD)/lib
	rm -f $@ && ar rcs $@ $^

$(NLOPT_PLUGIN_SO): $(NLOPT_PLUGIN_OBJ) $(BUILD)/lib/libphf.so | $(BUILD)/lib
	$(CC) -shared -Wl,-soname,libphf_nlopt.so -o $@ $(NLOPT_PLUGIN_OBJ) -L$(BUILD)/lib -lphf $(NLOPT_LIBS)

$(NLOPT_PLUGIN_TEST): tests/plugins/test_nlopt.c tests/check_util.h tests/optim_functions.h \
                      $(NLOPT_PLUGIN_A) $(STATIC) $(BUILD)/gen/paper_scenarios.h
	@mkdir -p $(dir $@)
	$(CC) $(TEST_FLAGS) $(NLOPT_HAVE_PLAN) -Iplugins/nlopt $(NLOPT_CFLAGS) $(CPPFLAGS) $< -o $@ \
	  $(NLOPT_PLUGIN_A) $(STATIC) $(NLOPT_LIBS) $(CHECK_LIBS)

$(NLOPT_BENCH): tools/phf_bench_optimizers.c tests/optim_functions.h $(NLOPT_PLUGIN_A) $(STATIC) \
                $(BUILD)/gen/paper_scenarios.h | $(BUILD)/bin
	$(CC) $(TEST_FLAGS) $(NLOPT_HAVE_PLAN) -Iplugins/nlopt $(NLOPT_CFLAGS) $(CPPFLAGS) $< -o $@ \
	  $(NLOPT_PLUGIN_A) $(STATIC) $(NLOPT_LIBS)

# For other programs that want the plugin (the phf-plan CLI): compile with
# $(PHF_NLOPT_CPPFLAGS) (defines PHF_HAVE_NLOPT), link with
# $(PHF_NLOPT_LDLIBS) placed before $(STATIC).  Both are empty without NLopt.
# (Recipes expand them late, so a fragment included before this one may use
# them; the prerequisite is added here.)
PHF_NLOPT_CPPFLAGS := -DPHF_HAVE_NLOPT -Iplugins/nlopt $(NLOPT_CFLAGS)
PHF_NLOPT_LDLIBS   := $(NLOPT_PLUGIN_A) $(STATIC) $(NLOPT_LIBS)
ifdef PHF_PLAN_BIN
$(PHF_PLAN_BIN): $(NLOPT_PLUGIN_A)
endif

# BENCH_ARGS: see tools/phf_bench_optimizers.c (seeds, budget, which part).
bench-optimizers: $(NLOPT_BENCH)
	@$(NLOPT_BENCH) $(BENCH_ARGS)
else
PHF_NLOPT_CPPFLAGS :=
PHF_NLOPT_LDLIBS   :=
$(info plugins/nlopt: NLopt not found by pkg-config: skipping libphf_nlopt, its tests and bench-optimizers (apt-get install libnlopt-dev))
bench-optimizers:
	@echo "bench-optimizers: NLopt not found by pkg-config (apt-get install libnlopt-dev)"; exit 1
endif
