# postprocessor/module.mk: ppcz-post (fracture morphology of a ppcz-run result)
# and its tests tests/post/tNN-*.c.  Included by the root Makefile.

POST_CPPFLAGS := -Iuel -Ipostprocessor $(HDF5_CFLAGS)
$(OBJ)/postprocessor/%.o: CPPFLAGS += $(POST_CPPFLAGS)
$(OBJ)/tests/post/%.o: CPPFLAGS += $(POST_CPPFLAGS)

POST_SRC  := $(filter-out postprocessor/ppcz_post_main.c,$(wildcard postprocessor/*.c))
POST_OBJ  := $(POST_SRC:%.c=$(OBJ)/%.o)
POST_A    := $(BUILD)/lib/libppcz_post.a
POST_BIN  := $(BUILD)/bin/ppcz-post
POST_LIBS := $(HDF5_LIBS) -lm

PROGRAMS += $(POST_BIN)

$(POST_A): $(POST_OBJ)
	@mkdir -p $(@D)
	$(Q)ar rcs $@ $^

$(POST_BIN): $(OBJ)/postprocessor/ppcz_post_main.o $(POST_A) $(COMMON_A)
	@mkdir -p $(@D)
	$(Q)$(CC) $(LDFLAGS) -o $@ $^ $(POST_LIBS)

# Tests: one program each; the fixture writer makes result files in the driver's layout.
POST_TEST_SRC := $(wildcard tests/post/t[0-9][0-9]-*.c)
POST_TESTS    := $(POST_TEST_SRC:tests/post/%.c=$(BUILD)/tests/post/%)
POST_FIXTURE  := $(OBJ)/tests/post/result_fixture.o $(OBJ)/tests/post/program_runs.o
TESTS         += $(POST_TESTS)

# The command-line tests run the programs next to them: build them first
# (t05 runs ppcz-prep and ppcz-run with the user element plugin).
$(BUILD)/tests/post/%: $(OBJ)/tests/post/%.o $(POST_FIXTURE) $(TEST_REPORT_OBJ) $(POST_A) $(COMMON_A) \
                       | $(POST_BIN) $(PPCZ_RUN) $(PREP_BIN) $(UEL_SO)
	@mkdir -p $(@D)
	$(Q)$(CC) $(LDFLAGS) -o $@ $(filter %.o %.a,$^) $(POST_LIBS)
