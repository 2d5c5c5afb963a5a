# tools/phf-lcm-pub/build.mk -- LCM broadcasting of reference paths (included
# by the Makefile; doc/LCM.md).
#
# The message types lcm/phf/*.lcm are compiled by Debian's lcm-gen
# (liblcm-bin) during the build into $(BUILD)/gen/lcm/ (never committed):
# C without the pub/sub wrappers (--c-no-pubsub: only the _encode/_decode
# functions a firmware needs) and Python (package phf_lcm.phf, so as not to
# shadow the bindings' `phf`).  Builds $(BUILD)/bin/phf-lcm-pub and two
# test programs (run by `make test`) when liblcm and lcm-gen are there;
# otherwise says so once and skips them.  The core never links LCM.
LCM_GEN      ?= $(firstword $(wildcard /usr/bin/lcm-gen) lcm-gen)
LCM_TYPES    := $(sort $(wildcard lcm/phf/*.lcm))
LCM_GEN_DIR  := $(BUILD)/gen/lcm
LCM_FOUND    := $(shell command -v $(LCM_GEN) >/dev/null 2>&1 && printf '\043include <lcm/lcm.h>\nint main(void){return lcm_create(0)==0;}\n' \
                  | $(CC) -x c - -o /dev/null -llcm >/dev/null 2>&1 && echo yes)

ifeq ($(LCM_FOUND),yes)
# lcm.pc requires glib's .pc files, which liblcm-dev does not pull in.
LCM_CFLAGS   := $(shell pkg-config --cflags lcm 2>/dev/null)
LCM_LIBS     := $(shell pkg-config --libs lcm 2>/dev/null || echo -llcm)
LCM_CJSON_CFLAGS := $(shell pkg-config --cflags libcjson 2>/dev/null || echo -I/usr/include/cjson)
LCM_CJSON_LIBS   := $(shell pkg-config --libs libcjson 2>/dev/null || echo -lcjson)
LCM_STAMP    := $(LCM_GEN_DIR)/.generated
LCM_GEN_C    := $(LCM_TYPES:lcm/phf/%.lcm=$(LCM_GEN_DIR)/phf_%.c)
LCM_GEN_OBJS := $(LCM_TYPES:lcm/phf/%.lcm=$(LCM_GEN_DIR)/obj/phf_%.o)
# Generated code is not ours to fix: plain C99, the warnings it trips
# (unused parameters, object/function pointer casts under -Wpedantic) off.
LCM_GEN_CFLAGS := -std=c99 -O2 -g -Wall -Wno-unused-parameter -I$(LCM_GEN_DIR)
LCM_PUB_BIN  := $(BUILD)/bin/phf-lcm-pub
LCM_PUB_SRCS := tools/phf-lcm-pub/main.c tools/phf-lcm-pub/lcm_pub.c tools/phf-plan/scenario_json.c \
                tools/phf-plan/cli_args.c
LCM_PUB_HDRS := tools/phf-lcm-pub/lcm_pub.h tools/phf-plan/cli.h
LCM_TOOL_FLAGS := $(TEST_FLAGS) -Wpedantic -Wdouble-promotion -Wstrict-prototypes \
                  -Itools/phf-lcm-pub -Itools/phf-plan -I$(LCM_GEN_DIR) $(LCM_CFLAGS) $(LCM_CJSON_CFLAGS)
LCM_TEST_ENCODE := $(BUILD)/tests/lcm/test_lcm_encode
LCM_TEST_PUBSUB := $(BUILD)/tests/lcm/test_lcm_pubsub

ifneq ($(wildcard include/phf/phf_plan.h),)
TOOL_TARGETS += $(LCM_PUB_BIN)
PLUGIN_TESTS += $(LCM_TEST_ENCODE) $(LCM_TEST_PUBSUB)
# tests/python/test_lcm.py drives the binary and decodes with the generated Python types.
test-python: $(LCM_PUB_BIN) $(LCM_STAMP)
export PHF_LCM_PYTHONPATH ?= $(abspath $(LCM_GEN_DIR))/python
export PHF_LCM_PUB ?= $(abspath $(LCM_PUB_BIN))
endif

$(LCM_STAMP): $(LCM_TYPES)
	@rm -rf $(LCM_GEN_DIR) && mkdir -p $(LCM_GEN_DIR)/python $(LCM_GEN_DIR)/obj
	$(LCM_GEN) -c --c-no-pubsub --c-cpath $(LCM_GEN_DIR) --c-hpath $(LCM_GEN_DIR) $(LCM_TYPES)
	$(LCM_GEN) -p --ppath $(LCM_GEN_DIR)/python --package-prefix phf_lcm $(LCM_TYPES)
	@touch $@

$(LCM_GEN_C): $(LCM_STAMP)
	@test -f $@

$(LCM_GEN_DIR)/obj/%.o: $(LCM_GEN_DIR)/%.c $(LCM_STAMP)
	$(CC) $(LCM_GEN_CFLAGS) $(CPPFLAGS) -c $< -o $@

$(LCM_PUB_BIN): $(LCM_PUB_SRCS) $(LCM_PUB_HDRS) $(LCM_GEN_OBJS) $(STATIC) | $(BUILD)/bin
	$(CC) $(LCM_TOOL_FLAGS) $(CPPFLAGS) $(LCM_PUB_SRCS) $(LCM_GEN_OBJS) -o $@ $(STATIC) \
	  $(LCM_LIBS) $(LCM_CJSON_LIBS) -lm

# Fixed-buffer encoding: the generated code alone, no liblcm (malloc wrapped
# to count the heap calls of encoding: none).
$(LCM_TEST_ENCODE): tests/lcm/test_lcm_encode.c tests/check_util.h $(LCM_GEN_OBJS) $(STATIC)
	@mkdir -p $(dir $@)
	$(CC) $(TEST_FLAGS) -I$(LCM_GEN_DIR) $(CPPFLAGS) $< $(LCM_GEN_OBJS) -o $@ -Wl,--wrap=malloc \
	  $(STATIC) $(CHECK_LIBS)

# memq:// in-process and file:// logs read back with lcm_eventlog.
# The plan-file reader is checked against phf-plan's writer (plan_json.c).
LCM_TEST_SRCS := tools/phf-lcm-pub/lcm_pub.c tools/phf-plan/plan_json.c
$(LCM_TEST_PUBSUB): tests/lcm/test_lcm_pubsub.c tests/check_util.h $(LCM_TEST_SRCS) \
                    $(LCM_PUB_HDRS) $(LCM_GEN_OBJS) $(STATIC) $(BUILD)/gen/paper_scenarios.h
	@mkdir -p $(dir $@)
	$(CC) $(LCM_TOOL_FLAGS) $(CPPFLAGS) $< $(LCM_TEST_SRCS) $(LCM_GEN_OBJS) -o $@ \
	  $(STATIC) $(LCM_LIBS) $(LCM_CJSON_LIBS) $(CHECK_LIBS)
else
$(info tools/phf-lcm-pub: liblcm or lcm-gen not found: skipping phf-lcm-pub and its tests (apt-get install liblcm-dev liblcm-bin))
endif
