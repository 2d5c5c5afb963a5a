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

# ---- Fragments: tools/<name>/build.mk, plugins/<name>/build.mk and
# firmware/build.mk add binaries to TOOL_TARGETS (built by `make`) and test
# programs to PLUGIN_TESTS (run by `make test`).
.DEFAULT_GOAL := all
TOOL_TARGETS :=
PLUGIN_TESTS :=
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
	@echo "  make test-install    install into a scratch DESTDIR, build and run a pkg-config consumer"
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
	@echo "  make install         install headers, libraries and phf.pc (PREFIX=$(PREFIX) DESTDIR=$(DESTDIR))"
	@echo "  make clean           remove $(BUILD)/"
	@echo "  make help            this list"
	@echo "Variables: CC, OPT (default -O2), CPPFLAGS (-DPHF_MAX_...=N), PREFIX, DESTDIR"

lib: $(STATIC) $(BUILD)/lib/libphf.so

$(BUILD)/obj/%.o: src/%.c $(HDRS) $(wildcard src/*.h) | $(BUILD)/obj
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
# installed phf.pc, against the shared and the static library.
test-install: lib
	@rm -rf $(BUILD)/install && $(MAKE) -s BUILD=$(BUILD) install PREFIX=/usr DESTDIR=$(abspath $(BUILD))/install >/dev/null
	@d=$(abspath $(BUILD))/install; pc="env PKG_CONFIG_SYSROOT_DIR=$$d PKG_CONFIG_LIBDIR=$$d/usr/lib/pkgconfig pkg-config"; \
	  $(CC) -std=c99 tests/install/use_phf.c $$($$pc --cflags phf) $$($$pc --libs phf) -lm -o $(BUILD)/install/use_phf_shared && \
	  $(CC) -std=c99 tests/install/use_phf.c $$($$pc --cflags phf) $$d/usr/lib/libphf.a -lm -o $(BUILD)/install/use_phf_static && \
	  LD_LIBRARY_PATH=$$d/usr/lib $(BUILD)/install/use_phf_shared && $(BUILD)/install/use_phf_static && \
	  echo "install: 2 passed, 0 failed"

# The core rebuilt per build option (phf_config.h), each with the suites
# the option touches: a G1-only core (PHF_WITH_G2 0) and non-default
# capacities.
test-options:
	@$(MAKE) -s BUILD=$(BUILD)/opt-nog2 CPPFLAGS="$(CPPFLAGS) -DPHF_WITH_G2=0" \
	  $(BUILD)/opt-nog2/tests/test_g2 $(BUILD)/opt-nog2/tests/test_plan >/dev/null
	@echo "== PHF_WITH_G2=0"; $(BUILD)/opt-nog2/tests/test_g2 && $(BUILD)/opt-nog2/tests/test_plan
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
	  PHF_LIBRARY=$(abspath $(BUILD))/lib/libphf.so PHF_TEST_TOOLS=$(abspath $(BUILD))/tests/tools \
	  PYTHONPATH=$(CURDIR)/bindings/python \
	  $(PYTHON) -m pytest -q tests/python; \
	else echo "no Python tests yet"; fi

# ---- Cortex-M7 cross build --------------------------------------------------
$(BUILD)/arm/%.o: src/%.c $(HDRS) $(wildcard src/*.h) | $(BUILD)/arm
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
install: lib
	install -d $(DESTDIR)$(PREFIX)/include/phf $(DESTDIR)$(PREFIX)/lib/pkgconfig
	install -m 644 $(HDRS) $(DESTDIR)$(PREFIX)/include/phf/
	install -m 644 $(STATIC) $(DESTDIR)$(PREFIX)/lib/
	install -m 755 $(SHARED) $(DESTDIR)$(PREFIX)/lib/
	ln -sf libphf.so.$(VERSION) $(DESTDIR)$(PREFIX)/lib/$(SONAME)
	ln -sf $(SONAME) $(DESTDIR)$(PREFIX)/lib/libphf.so
	sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@VERSION@|$(VERSION)|' phf.pc.in \
	  > $(DESTDIR)$(PREFIX)/lib/pkgconfig/phf.pc

clean:
	rm -rf $(BUILD)
