# preprocessor/module.mk: ppcz-prep, its library and its tests (tests/prep/tNN-*.c).
PREP_CPPFLAGS := -Iuel -Ipreprocessor
PREP_LIBS     := -lgmsh -lmetis $(INIH_LIBS) -lm
$(OBJ)/preprocessor/%.o: CPPFLAGS += $(PREP_CPPFLAGS)
$(OBJ)/tests/prep/%.o: CPPFLAGS += $(PREP_CPPFLAGS)

PREP_SRC  := $(filter-out preprocessor/ppcz_prep_main.c,$(wildcard preprocessor/*.c))
PREP_OBJ  := $(PREP_SRC:%.c=$(OBJ)/%.o)
PREP_A    := $(BUILD)/lib/libppcz_prep.a
PREP_BIN  := $(BUILD)/bin/ppcz-prep
PROGRAMS  += $(PREP_BIN)

$(PREP_A): $(PREP_OBJ)
	@mkdir -p $(@D)
	$(Q)ar rcs $@ $^

$(PREP_BIN): $(OBJ)/preprocessor/ppcz_prep_main.o $(PREP_A) $(COMMON_A)
	@mkdir -p $(@D)
	$(Q)$(CC) $(LDFLAGS) -o $@ $^ $(PREP_LIBS)

PREP_TEST_SRC := $(wildcard tests/prep/t[0-9][0-9]-*.c)
PREP_TESTS    := $(PREP_TEST_SRC:tests/prep/%.c=$(BUILD)/tests/prep/%)
TESTS         += $(PREP_TESTS)
# Tests that run the program need it built first.
TEST_HELPERS  += $(PREP_BIN)
# The tests that run the program run the one of this build (ASAN=1 or not).
$(OBJ)/tests/prep/%.o: CPPFLAGS += -DPPCZ_PREP_BIN='"$(PREP_BIN)"' -DPPCZ_TEST_DIR='"$(BUILD)/tests/prep/"'
$(BUILD)/tests/prep/%: $(OBJ)/tests/prep/%.o $(TEST_REPORT_OBJ) $(PREP_A) $(COMMON_A)
	@mkdir -p $(@D)
	$(Q)$(CC) $(LDFLAGS) -o $@ $^ $(PREP_LIBS)

# t10 counts the blocks the preprocessor holds through wrapped allocators.
$(BUILD)/tests/prep/t10-error-paths: LDFLAGS += -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free

check-prep: $(PREP_TESTS) $(PREP_BIN)
	$(Q)scripts/run-tests $(PREP_TESTS)
.PHONY: check-prep
