# firmware/build.mk -- the core on an emulated Cortex-M7 (included by the
# Makefile before its rules).
#
#   make cross-test   build fw_digest for the host and as a bare-metal
#                     Cortex-M7 image (startup.s, mps2_an500.ld, newlib with
#                     semihosting), run the image under qemu-system-arm -M
#                     mps2-an500, and require the two digests to be
#                     bit-identical (also with the core at -Os); builds
#                     examples/firmware_replan.c for both targets and runs
#                     it under QEMU; checks the core's call graph (no
#                     recursion, every indirect call accounted for).
#   make footprint    core .text/.data/.bss for Cortex-M7 at -O2 and -Os,
#                     worst-case stack of phf_plan from the call graph
#                     (firmware/stack_depth.py), host instruction count of one
#                     plan (callgrind, when valgrind is installed)
#                     -- the numbers of doc/FOOTPRINT.md.
#
# Needs gcc-arm-none-eabi, libnewlib-arm-none-eabi and qemu-system-arm.

QEMU_ARM      ?= qemu-system-arm
FW_TIMEOUT    ?= 180
FW_DIR        := $(BUILD)/fw
FW_MCU        := -mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard
# The programs (not the core) are compiled alike on both targets: strict
# warnings, no contraction, the same optimisation level.
FW_CFLAGS     := $(WARN) $(DETERMINISM) -O2 -D_POSIX_C_SOURCE=200809L -Iinclude -Ifirmware -I$(BUILD)/gen
FW_LDSCRIPT   := firmware/mps2_an500.ld
FW_LDFLAGS    := $(FW_MCU) --specs=rdimon.specs -nostartfiles -T $(FW_LDSCRIPT) -Wl,--gc-sections
FW_LIBS       := -lm -lrdimon
FW_QEMU_RUN    = timeout $(FW_TIMEOUT) $(QEMU_ARM) -M mps2-an500 -nographic -semihosting -kernel

# The planner joins the build when its header exists: then the digest covers
# a full plan of paper pose 1 and the firmware example is built and run.
FW_HAVE_PLAN  := $(if $(wildcard include/phf/phf_plan.h),1)
FW_PLAN_DEFS  := $(if $(FW_HAVE_PLAN),-DFW_HAVE_PLAN=1)
FW_GEN        := $(if $(FW_HAVE_PLAN),$(BUILD)/gen/paper_scenarios.h)
FW_EXAMPLE    := $(if $(FW_HAVE_PLAN),$(FW_DIR)/firmware_replan-host $(FW_DIR)/firmware_replan.elf)
FW_HDRS       := firmware/fw_io.h firmware/fw_target.h $(HDRS)
# Core objects for the call graph and the footprint: the Makefile's
# Cortex-M7 flags plus -fcallgraph-info=su (an X.ci beside each X.o), at
# the Makefile's -O2 and at -Os.
FW_CI_OBJS    := $(SRCS:src/%.c=$(FW_DIR)/ci/%.o)
FW_OS_OBJS    := $(SRCS:src/%.c=$(FW_DIR)/os/%.o)
# Entry points whose worst-case stack is reported.
FW_ROOTS ?= $(if $(FW_HAVE_PLAN),phf_plan phf_plan_sample_uav,phf_opt_run phf_delaunay_build phf_floyd_warshall)

.PHONY: cross-test footprint fw-tools

# A clear message instead of "command not found" half-way through a build.
fw-tools:
	@command -v $(ARM_CC) >/dev/null && command -v $(QEMU_ARM) >/dev/null || { \
	  echo "cross-test needs $(ARM_CC) and $(QEMU_ARM):"; \
	  echo "  apt-get install -y --no-install-recommends gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm"; \
	  exit 1; }

# The two QEMU runs go in parallel (CI has two cores); each is bounded by
# `timeout`.  Output lines "D ..." are compared, "# ..." are information.
cross-test: fw-tools $(FW_DIR)/fw_digest-host $(FW_DIR)/fw_digest.elf $(FW_DIR)/os/fw_digest.elf $(FW_EXAMPLE) $(FW_CI_OBJS)
	@echo "== host and Cortex-M7 ($(QEMU_ARM) -M mps2-an500, timeout $(FW_TIMEOUT) s) runs"
	@$(FW_DIR)/fw_digest-host > $(FW_DIR)/digest-host.txt; echo $$? > $(FW_DIR)/digest-host.rc
	@( $(FW_QEMU_RUN) $(FW_DIR)/fw_digest.elf < /dev/null > $(FW_DIR)/digest-arm.txt; echo $$? > $(FW_DIR)/digest-arm.rc; \
	   $(FW_QEMU_RUN) $(FW_DIR)/os/fw_digest.elf < /dev/null > $(FW_DIR)/digest-arm-Os.txt; echo $$? > $(FW_DIR)/digest-arm-Os.rc ) & \
	 if [ -n "$(FW_HAVE_PLAN)" ]; then \
	   $(FW_DIR)/firmware_replan-host > $(FW_DIR)/replan-host.txt; echo $$? > $(FW_DIR)/replan-host.rc; \
	   $(FW_QEMU_RUN) $(FW_DIR)/firmware_replan.elf < /dev/null > $(FW_DIR)/replan-arm.txt; echo $$? > $(FW_DIR)/replan-arm.rc; \
	 fi; wait
	@echo "== fw_digest (exit: host $$(cat $(FW_DIR)/digest-host.rc), Cortex-M7 $$(cat $(FW_DIR)/digest-arm.rc), Cortex-M7 -Os $$(cat $(FW_DIR)/digest-arm-Os.rc))"
	@grep '^#' $(FW_DIR)/digest-arm.txt | grep -v 'timer ticks' | sed 's/^/   /' || true
	@grep '^D' $(FW_DIR)/digest-host.txt > $(FW_DIR)/digest-host.D || true
	@grep '^D' $(FW_DIR)/digest-arm.txt > $(FW_DIR)/digest-arm.D || true
	@grep '^D' $(FW_DIR)/digest-arm-Os.txt > $(FW_DIR)/digest-arm-Os.D || true
	@fail=0; \
	 for t in host arm arm-Os; do \
	   if [ "$$(cat $(FW_DIR)/digest-$$t.rc)" != 0 ] || ! grep -q '^D failures 0$$' $(FW_DIR)/digest-$$t.D; then \
	     echo "FAIL: fw_digest ($$t) reported failures, crashed or timed out"; grep FAIL $(FW_DIR)/digest-$$t.txt; fail=1; fi; \
	 done; \
	 for t in arm arm-Os; do \
	   if cmp -s $(FW_DIR)/digest-host.D $(FW_DIR)/digest-$$t.D; then \
	     echo "   $$(wc -l < $(FW_DIR)/digest-host.D) digest lines bit-identical: host (core $(OPT)) and Cortex-M7 (core $$([ $$t = arm ] && echo '$(OPT)' || echo -Os))"; \
	   else echo "FAIL: host and Cortex-M7 ($$t) digests differ:"; diff $(FW_DIR)/digest-host.D $(FW_DIR)/digest-$$t.D | head -40; fail=1; fi; \
	 done; \
	 if [ -n "$(FW_HAVE_PLAN)" ]; then \
	   echo "== firmware_replan (exit: host $$(cat $(FW_DIR)/replan-host.rc), Cortex-M7 $$(cat $(FW_DIR)/replan-arm.rc))"; \
	   sed 's/^/   /' $(FW_DIR)/replan-arm.txt; \
	   [ "$$(cat $(FW_DIR)/replan-host.rc)" = 0 ] && [ "$$(cat $(FW_DIR)/replan-arm.rc)" = 0 ] || { echo "FAIL: firmware_replan"; fail=1; }; \
	   if cmp -s $(FW_DIR)/replan-host.txt $(FW_DIR)/replan-arm.txt; then echo "   replan output identical on host and Cortex-M7"; \
	   else echo "FAIL: firmware_replan output differs:"; diff $(FW_DIR)/replan-host.txt $(FW_DIR)/replan-arm.txt | head -20; fail=1; fi; \
	 else echo "   (phf_plan.h not in the tree yet: no plan digest, no firmware_replan)"; fi; \
	 echo "== call graph of the core (firmware/stack_depth.py): recursion, indirect calls, dynamic frames"; \
	 $(PYTHON) firmware/stack_depth.py --indirect firmware/indirect_calls.txt $(FW_DIR)/ci $(FW_ROOTS) > $(FW_DIR)/stack.txt \
	   || { cat $(FW_DIR)/stack.txt; echo "FAIL: call-graph check"; fail=1; }; \
	 grep -E 'worst-case|^no recursion' $(FW_DIR)/stack.txt | sed 's/^/   /'; \
	 if [ $$fail -eq 0 ]; then echo "cross-test: PASS"; else echo "cross-test: FAIL"; fi; exit $$fail

$(FW_DIR) $(FW_DIR)/os $(FW_DIR)/ci:
	mkdir -p $@

# ---- Host builds ----------------------------------------------------------
$(FW_DIR)/fw_digest-host: firmware/fw_digest.c $(FW_HDRS) $(STATIC) $(FW_GEN) | $(FW_DIR)
	$(CC) $(FW_CFLAGS) $(FW_PLAN_DEFS) $(CPPFLAGS) $< -o $@ $(STATIC) -lm

$(FW_DIR)/firmware_replan-host: examples/firmware_replan.c $(FW_HDRS) $(STATIC) $(FW_GEN) | $(FW_DIR)
	$(CC) $(FW_CFLAGS) $(CPPFLAGS) $< -o $@ $(STATIC) -lm

# ---- Cortex-M7 images -----------------------------------------------------
$(FW_DIR)/startup.o: firmware/startup.s | $(FW_DIR)
	$(ARM_CC) $(FW_MCU) -c $< -o $@

$(FW_DIR)/%.arm.o: firmware/%.c $(FW_HDRS) $(FW_GEN) $(ARM_STAMP) | $(FW_DIR)
	$(ARM_CC) $(FW_MCU) $(FW_CFLAGS) $(FW_PLAN_DEFS) -ffunction-sections -fdata-sections $(CPPFLAGS) -c $< -o $@

$(FW_DIR)/firmware_replan.arm.o: examples/firmware_replan.c $(FW_HDRS) $(FW_GEN) $(ARM_STAMP) | $(FW_DIR)
	$(ARM_CC) $(FW_MCU) $(FW_CFLAGS) -ffunction-sections -fdata-sections $(CPPFLAGS) -c $< -o $@

$(FW_DIR)/%.elf: $(FW_DIR)/startup.o $(FW_DIR)/%.arm.o $(BUILD)/arm/libphf.a $(FW_LDSCRIPT)
	$(ARM_CC) $(FW_LDFLAGS) -Wl,-Map=$(@:.elf=.map) $(FW_DIR)/startup.o $(FW_DIR)/$*.arm.o \
	  $(BUILD)/arm/libphf.a $(FW_LIBS) -o $@
	$(ARM_SIZE) $@

# ---- Footprint --------------------------------------------------------------

$(FW_DIR)/ci/%.o: src/%.c $(HDRS) $(wildcard src/*.h) $(ARM_STAMP) | $(FW_DIR)/ci
	$(ARM_CC) $(CORE_FLAGS) $(ARM_FLAGS) -fcallgraph-info=su $(CPPFLAGS) -c $< -o $@

$(FW_DIR)/os/%.o: src/%.c $(HDRS) $(wildcard src/*.h) $(ARM_STAMP) | $(FW_DIR)/os
	$(ARM_CC) $(filter-out $(OPT),$(CORE_FLAGS)) -Os $(ARM_FLAGS) -fcallgraph-info=su $(CPPFLAGS) -c $< -o $@

$(FW_DIR)/os/libphf.a: $(FW_OS_OBJS)
	rm -f $@ && arm-none-eabi-ar rcs $@ $^

# The same programs linked against the -Os core.
$(FW_DIR)/os/%.elf: $(FW_DIR)/startup.o $(FW_DIR)/%.arm.o $(FW_DIR)/os/libphf.a $(FW_LDSCRIPT)
	$(ARM_CC) $(FW_LDFLAGS) -Wl,-Map=$(@:.elf=.map) $(FW_DIR)/startup.o $(FW_DIR)/$*.arm.o \
	  $(FW_DIR)/os/libphf.a $(FW_LIBS) -o $@

.PRECIOUS: $(FW_DIR)/%.arm.o


footprint: $(FW_CI_OBJS) $(FW_OS_OBJS) $(BUILD)/bin/phf-size \
           $(if $(FW_HAVE_PLAN),$(FW_DIR)/fw_digest-host $(FW_DIR)/fw_digest.elf $(FW_DIR)/firmware_replan.elf $(FW_DIR)/os/firmware_replan.elf)
	@echo "== core for Cortex-M7, -O2 (sum over src/*.c objects; a linked image keeps only what it calls)"
	@$(ARM_SIZE) -t $(FW_CI_OBJS) | tail -1
	@echo "== core for Cortex-M7, -Os"
	@$(ARM_SIZE) -t $(FW_OS_OBJS) | tail -1
	@echo "== workspaces at the configured capacities (make size)"
	@$(BUILD)/bin/phf-size
	@echo "== worst-case stack, -O2"
	@$(PYTHON) firmware/stack_depth.py --indirect firmware/indirect_calls.txt $(FW_DIR)/ci $(FW_ROOTS)
	@echo "== worst-case stack, -Os"
	@$(PYTHON) firmware/stack_depth.py --indirect firmware/indirect_calls.txt $(FW_DIR)/os $(FW_ROOTS)
	@if [ -n "$(FW_HAVE_PLAN)" ]; then \
	  echo "== libphf linked into examples/firmware_replan.c (--gc-sections; what a firmware pays)"; \
	  $(PYTHON) firmware/map_size.py $(FW_DIR)/firmware_replan.map libphf.a | sed 's/^/   -O2: /'; \
	  $(PYTHON) firmware/map_size.py $(FW_DIR)/os/firmware_replan.map libphf.a | sed 's/^/   -Os: /'; \
	  echo "== one plan of paper pose 1, and one budgeted replan, on the Cortex-M7 ($(QEMU_ARM) -icount shift=0: 1 timer tick = 40 instructions)"; \
	  $(FW_QEMU_RUN) $(FW_DIR)/fw_digest.elf -icount shift=0 < /dev/null > $(FW_DIR)/digest-icount.txt; \
	  grep '^# .*plan:' $(FW_DIR)/digest-icount.txt | sed 's/^/   /'; \
	  awk '/timer ticks/ { n = $$NF * 40; \
	    printf "   %s %.0f Thumb-2 instructions: %.2f s at 480 MHz and 1 instruction per cycle (%.2f s at 0.5 per cycle)\n", $$2, n, n / 480e6, n / 240e6 }' \
	    $(FW_DIR)/digest-icount.txt; \
	fi
	@if [ -n "$(FW_HAVE_PLAN)" ] && command -v valgrind >/dev/null; then \
	  echo "== host x86-64 instructions (valgrind --tool=callgrind, fw_digest: inclusive cost of phf_plan)"; \
	  valgrind --tool=callgrind --callgrind-out-file=$(FW_DIR)/callgrind.out $(FW_DIR)/fw_digest-host >/dev/null 2>$(FW_DIR)/callgrind.log; \
	  callgrind_annotate --inclusive=yes $(FW_DIR)/callgrind.out 2>/dev/null | grep -E 'PROGRAM TOTALS|[:]phf_plan |[:]phf_(graph_build|opt_run|ph5_bending_energy|ph5_max_curvature|verify_uav|bezier_clearance) ' | head -12; \
	else echo "(callgrind: needs valgrind and phf_plan)"; fi
