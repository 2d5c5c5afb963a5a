# libphf -- plain Makefile.  `make help` lists the targets.
#
# Override capacities with CPPFLAGS, e.g. make CPPFLAGS=-DPHF_MAX_OBSTACLES=128

BUILD      ?= build
PREFIX     ?= /usr/local
DESTDIR    ?=
CC         ?= cc
ARM_CC     ?= arm-none-eabi-gcc
ARM_SIZE   ?= arm-none-eabi-size
ARM_NM     ?= arm-none-eabi-nm
PYTHON     ?= python3
OPT        ?= -O2

ABI        := $(shell sed -n 's/^\#define PHF_ABI_VERSION \([0-9]*\).*/\1/p' include/phf/phf_status.h)
VERSION    := $(shell sed -n 's/^\#define PHF_VERSION_STRING "\(.*\)".*/\1/p' include/phf/phf_status.h)

WARN       := -std=c99 -Wall -Wextra -Wpedantic -Werror -Wdouble-promotion \
              -Wfloat-equal -Wshadow -Wstrict-prototypes
# -ffp-contract=off: no fused multiply-add, so every target rounds alike.
# -fno-math-errno:   sqrt becomes one instruction; results are unchanged.
DETERMINISM:= -ffp-contract=off -fno-math-errno
CORE_FLAGS := $(WARN) $(DETERMINISM) $(OPT) -fvisibility=hidden -DPHF_BUILD -Iinclude
ARM_FLAGS  := -mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard \
              -ffunction-sections -fdata-sections -fstack-usage
TEST_FLAGS := -std=c99 -D_POSIX_C_SOURCE=200809L -Wall -Wextra -Werror -Wshadow \
              $(DETERMINISM) -O2 -g -Iinclude -Itests -I$(BUILD)/gen
CHECK_LIBS := $(shell pkg-config --libs check 2>/dev/null || echo -lcheck -lsubunit -lrt -pthread) -lm

SRCS       := $(sort $(wildcard src/*.c))
HDRS       := $(wildcard include/phf/*.h)
OBJS       := $(SRCS:src/%.c=$(BUILD)/obj/%.o)
ARM_OBJS   := $(SRCS:src/%.c=$(BUILD)/arm/%.o)
TESTS      := $(sort $(wildcard tests/test_*.c))
TEST_BINS  := $(TESTS:tests/%.c=$(BUILD)/tests/%)
# Small C programs the Python tests drive (print triangulations, graphs...).
TOOL_SRCS  := $(sort $(wildcard tests/tools/*.c))
TOOL_BINS  := $(TOOL_SRCS:tests/tools/%.c=$(BUILD)/tests/tools/%)
STATIC     := $(BUILD)/lib/libphf.a
SHARED     := $(BUILD)/lib/libphf.so.$(VERSION)
SONAME     := libphf.so.$(ABI)
CONFIG_H   := $(BUILD)/include/phf/phf_config.h

# ---- Flags stamps: every object depends on the flags it is compiled with.
# $(BUILD)/flags/core holds the core's compile line (CC, CORE_FLAGS with OPT,
# CPPFLAGS), $(BUILD)/flags/arm the Cortex-M7 one.  Each is rewritten only
# when its text changes, so `make CPPFLAGS=-DPHF_MAX_OBSTACLES=128` after a
# default build recompiles (and says why) and a second run compiles nothing.
FLAGS_core  = $(CC) $(CORE_FLAGS) -fPIC $(CPPFLAGS)
FLAGS_arm   = $(ARM_CC) $(CORE_FLAGS) $(ARM_FLAGS) $(CPPFLAGS)
CORE_STAMP := $(BUILD)/flags/core
ARM_STAMP  := $(BUILD)/flags/arm
shell_quote = '$(subst ','\'',$(1))'

$(CORE_STAMP) $(ARM_STAMP): FORCE
	@mkdir -p $(@D); new=$(call shell_quote,$(FLAGS_$(@F))); old=$$(cat $@ 2>/dev/null || :); \
	 if [ "$$old" != "$$new" ]; then \
	   if [ -n "$$old" ]; then printf '%s\n' "$@: the flags changed, rebuilding" "  was: $$old" "  now: $$new"; fi; \
	   printf '%s\n' "$$new" > $@; fi
# (No .PHONY: a target without a file, prerequisites or recipe is always
# remade, and make then sees the stamp's own time.)
FORCE:

# ---- Fragments: tools/<name>/build.mk, plugins/<name>/build.mk and
# firmware/build.mk add binaries to TOOL_TARGETS (built by `make`) and test
# programs to PLUGIN_TESTS (run by `make test`), and what `make install`
# installs beside the core to INSTALL_LIBS (built libraries, into lib/),
# INSTALL_HDRS (into include/phf/) and INSTALL_PCS (pkg-config templates,
# into lib/pkgconfig/ without .in; @PREFIX@, @VERSION@ and PC_SUBST's
# seds applied).
.DEFAULT_GOAL := all
TOOL_TARGETS :=
PLUGIN_TESTS :=
INSTALL_LIBS :=
INSTALL_HDRS :=
INSTALL_PCS  :=
PC_SUBST     :=
include $(wildcard tools/*/build.mk) $(wildcard plugins/*/build.mk) $(wildcard firmware/build.mk)

.PHONY: all lib test test-c test-sanitize test-options test-install test-determinism test-python check-symbols cross size bench bench-optim bench-convergence bench-continuity plots install clean help

all: lib $(TOOL_TARGETS)

help:
	@echo "libphf $(VERSION) -- targets:"
	@echo "  make                 build $(STATIC), $(BUILD)/lib/libphf.so and the tools in $(BUILD)/bin"
	@echo "  make lib             the two libraries only"
	@echo "  make test            build and run every test (Check suites, the same under ASan/UBSan,"
	@echo "                       symbol checks, Cortex-M7 build, pytest)"
	@echo "  make test-c          the Check suites (and the plugins' test programs)"
	@echo "  make test-python     the pytest suites (bindings, CLI, LCM) against $(BUILD)"
	@echo "  make check-symbols   the core objects call no heap, stdio, clock or libm transcendentals;"
	@echo "                       libphf.so exports phf_* only"
	@echo "  make test-sanitize   the Check suites against an ASan/UBSan build of the core"
	@echo "  make test-install    install into a scratch DESTDIR, build and run a pkg-config consumer;"
	@echo "                       the same after a CPPFLAGS change (rebuilt, installed headers follow)"
	@echo "  make test-options    the core rebuilt per option (G1-only, larger capacities) and retested"
	@echo "  make test-determinism  same digest with the core at -O0 and -O2"
	@echo "  make cross-test      the digest on an emulated Cortex-M7 (QEMU mps2-an500) equals the host's"
	@echo "  make fw-tools        check that the cross compiler and QEMU are installed"
	@echo "  make footprint       Cortex-M7 code size, stack depth, instruction counts (doc/FOOTPRINT.md)"
	@echo "  make cross           build the core for Cortex-M7, print its size and largest stack frames"
	@echo "  make size            sizeof of every workspace at the configured capacities"
	@echo "  make bench           planner benchmark on the paper poses"
	@echo "  make bench-convergence  MHPSGA vs HPSGA convergence on paper pose 1 (paper Fig. 6)"
	@echo "  make bench-continuity  G1 vs G2 plans of the paper poses (README table)"
	@echo "  make bench-optim     optimisers on standard test functions (doc/OPTIMIZER.md)"
	@echo "  make bench-optimizers  every optimiser, NLopt's too, at equal evaluations"
	@echo "                       (doc/OPTIMIZERS-COMPARISON.md; BENCH_ARGS=\"plan 11 5100\"; needs libnlopt-dev)"
	@echo "  make plots           paper Figs. 4-6 and per-UAV speed/turn rate as PNGs in $(BUILD)/plots"
	@echo "  make install         install headers, libraries and phf.pc, the NLopt plugin when built"
	@echo "                       (PREFIX=$(PREFIX) DESTDIR=$(DESTDIR)),"
	@echo "                       with the build's CPPFLAGS again (other flags rebuild); its phf_config.h carries them"
	@echo "  make clean           remove $(BUILD)/"
	@echo "  make help            this list"
	@echo "Variables: CC, OPT (default -O2), CPPFLAGS (-DPHF_MAX_...=N), PREFIX, DESTDIR"
	@echo "  (objects are rebuilt when CC, OPT or CPPFLAGS change: $(BUILD)/flags/)"

lib: $(STATIC) $(BUILD)/lib/libphf.so $(CONFIG_H)

# phf_config.h with the values this build's CPPFLAGS give every option baked
# in (a different -D in a consumer is an #error): the one `make install`
# installs, so that the installed headers describe the installed library.
$(CONFIG_H): include/phf/phf_config.h tools/phf_config_gen.sh $(CORE_STAMP)
	@mkdir -p $(@D)
	sh tools/phf_config_gen.sh include/phf/phf_config.h $(CC) $(CPPFLAGS) > $@.tmp && mv $@.tmp $@

$(BUILD)/obj/%.o: src/%.c $(HDRS) $(wildcard src/*.h) $(CORE_STAMP) | $(BUILD)/obj
	$(CC) $(CORE_FLAGS) -fPIC $(CPPFLAGS) -c $< -o $@

$(STATIC): $(OBJS) | $(BUILD)/lib
	rm -f $@ && ar rcs $@ $^

$(SHARED): $(OBJS) | $(BUILD)/lib
	$(CC) -shared -Wl,-soname,$(SONAME) -o $@ $^ -lm

$(BUILD)/lib/libphf.so: $(SHARED)
	ln -sf libphf.so.$(VERSION) $(BUILD)/lib/$(SONAME)
	ln -sf $(SONAME) $@

$(BUILD)/obj $(BUILD)/lib $(BUILD)/tests $(BUILD)/arm $(BUILD)/bin:
	mkdir -p $@

# ---- Tests ------------------------------------------------------------------
# The paper scenarios as C data, for tests and firmware images (no JSON in C).
PAPER_JSON := $(sort $(wildcard examples/scenarios/paper-pose*.json))
$(BUILD)/gen/paper_scenarios.h: tools/scenario2c.py $(PAPER_JSON)
	@mkdir -p $(dir $@)
	$(PYTHON) tools/scenario2c.py $@ paper_pose_ $(PAPER_JSON)

$(BUILD)/tests/%: tests/%.c tests/check_util.h $(STATIC) $(BUILD)/gen/paper_scenarios.h | $(BUILD)/tests
	$(CC) $(TEST_FLAGS) $(CPPFLAGS) $< -o $@ $(STATIC) $(CHECK_LIBS)

test: test-c test-sanitize test-options check-symbols test-install test-determinism cross-test test-python

# make install into a scratch DESTDIR, then a consumer built with the
# installed phf.pc, against the shared and the static library; a build dir
# rebuilt after a CPPFLAGS change, installed, its consumers (tests/install/).
test-install: lib
	@sh tests/install/test_install.sh "$(MAKE)" $(BUILD) "$(CC)" "$(PYTHON)" "$(NLOPT_FOUND)"

# The core rebuilt per build option (phf_config.h), each with the suites
# the option touches: a G1-only core (PHF_WITH_G2 0) and non-default
# capacities.
test-options:
	@$(MAKE) -s BUILD=$(BUILD)/opt-nog2 CPPFLAGS="$(CPPFLAGS) -DPHF_WITH_G2=0" \
	  $(BUILD)/opt-nog2/tests/test_g2 $(BUILD)/opt-nog2/tests/test_plan $(BUILD)/opt-nog2/tests/test_plan_errors >/dev/null
	@echo "== PHF_WITH_G2=0"; $(BUILD)/opt-nog2/tests/test_g2 && $(BUILD)/opt-nog2/tests/test_plan && \
	  $(BUILD)/opt-nog2/tests/test_plan_errors
	@$(MAKE) -s BUILD=$(BUILD)/opt-caps CPPFLAGS="$(CPPFLAGS) -DPHF_MAX_GRAPH_VERTICES=256 -DPHF_MAX_WAYPOINTS=24 -DPHF_MAX_SLOTS=12" \
	  $(BUILD)/opt-caps/tests/test_graph $(BUILD)/opt-caps/tests/test_plan $(BUILD)/opt-caps/tests/test_core >/dev/null
	@echo "== PHF_MAX_GRAPH_VERTICES=256 PHF_MAX_WAYPOINTS=24 PHF_MAX_SLOTS=12"; \
	  $(BUILD)/opt-caps/tests/test_core && $(BUILD)/opt-caps/tests/test_graph && $(BUILD)/opt-caps/tests/test_plan

# Same bits at -O0 and -O2: the firmware digest program (every module, a
# whole plan, a replan) against a core built each way.
test-determinism: $(BUILD)/fw/fw_digest-host
	@$(MAKE) -s BUILD=$(BUILD)/O0 OPT=-O0 $(BUILD)/O0/fw/fw_digest-host >/dev/null
	@$(BUILD)/fw/fw_digest-host > $(BUILD)/digest-O2.txt
	@$(BUILD)/O0/fw/fw_digest-host > $(BUILD)/digest-O0.txt
	@if cmp -s $(BUILD)/digest-O0.txt $(BUILD)/digest-O2.txt; then \
	  echo "determinism: core at -O0 and -O2 give the same digest ($$(wc -l < $(BUILD)/digest-O2.txt) lines)"; \
	  echo "determinism: 1 passed, 0 failed"; \
	else diff $(BUILD)/digest-O0.txt $(BUILD)/digest-O2.txt | head -20; echo "determinism: 0 passed, 1 failed"; exit 1; fi

# The same Check suites against a core built with AddressSanitizer and
# UndefinedBehaviorSanitizer: any write past a capacity, any out-of-bounds
# read or undefined arithmetic fails the run.
SAN_FLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
test-sanitize:
	@$(MAKE) -s BUILD=$(BUILD)/sanitize OPT="-O1 -g $(SAN_FLAGS)" \
	  CHECK_LIBS="$(SAN_FLAGS) $(CHECK_LIBS)" TEST_FLAGS="$(TEST_FLAGS) $(SAN_FLAGS)" test-c

test-c: $(TEST_BINS) $(PLUGIN_TESTS)
	@fail=0; for t in $(TEST_BINS) $(PLUGIN_TESTS); do echo "== $$t"; $$t || fail=1; done; exit $$fail

check-symbols: lib
	@sh tests/check_symbols.sh $(BUILD) $(if $(shell command -v $(ARM_CC)),cross,host-only)

$(BUILD)/tests/tools/%: tests/tools/%.c $(STATIC) $(BUILD)/gen/paper_scenarios.h
	@mkdir -p $(dir $@)
	$(CC) $(TEST_FLAGS) $(CPPFLAGS) $< -o $@ $(STATIC) -lm

test-python: lib $(TOOL_BINS)
	@if [ -d tests/python ] && ls tests/python/test_*.py >/dev/null 2>&1; then \
	  PHF_LIBRARY=$(abspath $(BUILD))/lib/libphf.so PHF_TEST_TOOLS=$(abspath $(BUILD))/tests/tools PHF_BIN_DIR=$(abspath $(BUILD))/bin \
	  PYTHONPATH=$(CURDIR)/bindings/python \
	  $(PYTHON) -m pytest -q tests/python; \
	else echo "no Python tests yet"; fi

# ---- Cortex-M7 cross build --------------------------------------------------
$(BUILD)/arm/%.o: src/%.c $(HDRS) $(wildcard src/*.h) $(ARM_STAMP) | $(BUILD)/arm
	$(ARM_CC) $(CORE_FLAGS) $(ARM_FLAGS) $(CPPFLAGS) -c $< -o $@

$(BUILD)/arm/libphf.a: $(ARM_OBJS)
	rm -f $@ && arm-none-eabi-ar rcs $@ $^

cross: $(BUILD)/arm/libphf.a
	@echo "== libphf core for Cortex-M7 ($(OPT)): size per object"
	@$(ARM_SIZE) -t $(ARM_OBJS)
	@echo "== largest stack frames (bytes, from -fstack-usage)"
	@cat $(ARM_OBJS:.o=.su) | sort -t'	' -k2 -n -r | head -10

# ---- Sizes, benchmarks ------------------------------------------------------
size: $(BUILD)/bin/phf-size
	@$(BUILD)/bin/phf-size

$(BUILD)/bin/phf-size: tools/phf_size.c $(STATIC) | $(BUILD)/bin
	$(CC) $(TEST_FLAGS) $(CPPFLAGS) $< -o $@ $(STATIC) -lm

bench: $(BUILD)/bin/phf-bench
	@$(BUILD)/bin/phf-bench

bench-convergence: $(BUILD)/bin/phf-convergence
	@$(BUILD)/bin/phf-convergence

$(BUILD)/bin/phf-convergence: tools/phf_convergence.c $(STATIC) $(BUILD)/gen/paper_scenarios.h | $(BUILD)/bin
	$(CC) $(TEST_FLAGS) $(CPPFLAGS) $< -o $@ $(STATIC) -lm

bench-optim: $(BUILD)/bin/phf-bench-optim
	@$(BUILD)/bin/phf-bench-optim

bench-continuity: all
	@$(PYTHON) tools/compare_continuity.py $(BUILD)/bin/phf-plan

$(BUILD)/bin/phf-bench-optim: tools/phf_bench_optim.c tests/optim_functions.h $(STATIC) | $(BUILD)/bin
	$(CC) $(TEST_FLAGS) $(CPPFLAGS) $< -o $@ $(STATIC) -lm

$(BUILD)/bin/phf-bench: tools/phf_bench.c $(STATIC) $(BUILD)/gen/paper_scenarios.h | $(BUILD)/bin
	$(CC) $(TEST_FLAGS) -O2 $(CPPFLAGS) $< -o $@ $(STATIC) -lm

# ---- Plots (paper Figs. 4-6, per-UAV limits) as PNGs in $(BUILD)/plots ----
plots: lib
	PHF_LIBRARY=$(abspath $(BUILD))/lib/libphf.so PYTHONPATH=$(CURDIR)/bindings/python \
	  $(PYTHON) examples/plots.py $(BUILD)/plots

# ---- Install ----------------------------------------------------------------
# The core's headers (phf_config.h as generated for this build), libraries
# and phf.pc; and the fragments' INSTALL_* (the NLopt plugin when NLopt is
# there: libphf_nlopt.{a,so}, phf_nlopt.h, phf-nlopt.pc).
install: lib $(INSTALL_LIBS)
	install -d $(DESTDIR)$(PREFIX)/include/phf $(DESTDIR)$(PREFIX)/lib/pkgconfig
	install -m 644 $(filter-out include/phf/phf_config.h,$(HDRS)) $(INSTALL_HDRS) $(DESTDIR)$(PREFIX)/include/phf/
	install -m 644 $(CONFIG_H) $(DESTDIR)$(PREFIX)/include/phf/phf_config.h
	install -m 644 $(STATIC) $(filter %.a,$(INSTALL_LIBS)) $(DESTDIR)$(PREFIX)/lib/
	install -m 755 $(SHARED) $(filter %.so,$(INSTALL_LIBS)) $(DESTDIR)$(PREFIX)/lib/
	ln -sf libphf.so.$(VERSION) $(DESTDIR)$(PREFIX)/lib/$(SONAME)
	ln -sf $(SONAME) $(DESTDIR)$(PREFIX)/lib/libphf.so
	for pc in phf.pc.in $(INSTALL_PCS); do \
	  sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@VERSION@|$(VERSION)|' $(PC_SUBST) $$pc \
	    > $(DESTDIR)$(PREFIX)/lib/pkgconfig/$$(basename $$pc .in) || exit 1; done

clean:
	rm -rf $(BUILD)
