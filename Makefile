# ppcz: one GNU Makefile for the whole tree.
#   make            build libraries and programs
#   make check      build and run every test (installs missing packages first)
#   make demo       build, generate the demo deck, run it, post-process it
#   make bench      benchmarks (run time against error; never part of check)
#   make ASAN=1 ... the same with address and undefined-behaviour sanitizers
#   make V=1 ...    show the commands
.SUFFIXES:
.DEFAULT_GOAL := all

BUILD    := build
OPTFLAGS := -O2
ifeq ($(ASAN),1)
BUILD    := build/asan
OPTFLAGS := -O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
LDFLAGS  += -fsanitize=address,undefined
endif
Q := @
ifeq ($(V),1)
Q :=
endif

CC      := gcc
FC      := gfortran
CFLAGS  := -std=c11 -D_DEFAULT_SOURCE -g $(OPTFLAGS) -Wall -Wextra -fPIC -MMD -MP
FFLAGS  := -g $(OPTFLAGS) -Wall -std=legacy
CPPFLAGS := -Icommon -Iuel -Idriver -Ipreprocessor -Itests -I/usr/include/suitesparse -I/usr/include/hdf5/serial
OBJ     := $(BUILD)/obj

# Everything a test or program links from the system, per module.
UEL_LIBS    := -lm
COMMON_LIBS :=
DRIVER_LIBS := -L/usr/lib/x86_64-linux-gnu/hdf5/serial -lhdf5 -lumfpack -lamd -lcholmod -lcolamd \
               -lsuitesparseconfig -lopenblas -lpthread -ldl -lm
PREP_LIBS   := -lgmsh -lmetis -linih -lm

# --- user element library (also the object a user drops into Abaqus) ---
UEL_SRC := $(wildcard uel/*.c)
UEL_OBJ := $(UEL_SRC:%.c=$(OBJ)/%.o)
UEL_A   := $(BUILD)/lib/libppcz_uel.a
UEL_SO  := $(BUILD)/lib/libppcz_uel.so

# --- shared error convention and small utilities of the programs ---
COMMON_SRC := $(wildcard common/*.c)
COMMON_OBJ := $(COMMON_SRC:%.c=$(OBJ)/%.o)
COMMON_A   := $(BUILD)/lib/libppcz_common.a

TEST_REPORT_OBJ := $(OBJ)/tests/test_report.o

PROGRAMS :=
TESTS    :=
BENCHES  :=

all: $(UEL_A) $(UEL_SO) $(COMMON_A)

$(UEL_A): $(UEL_OBJ)
	@mkdir -p $(@D)
	$(Q)ar rcs $@ $^
$(UEL_SO): $(UEL_OBJ)
	@mkdir -p $(@D)
	$(Q)$(CC) -shared $(LDFLAGS) -o $@ $^ $(UEL_LIBS)
# The same sources built for Abaqus: fatal errors go to STDB_ABQERR + XIT.
# One relocatable object to pass as `abaqus job=... user=ppcz_uel_abaqus.o`.
UEL_ABAQUS_OBJ := $(UEL_SRC:%.c=$(OBJ)/abaqus/%.o)
UEL_ABAQUS     := $(BUILD)/lib/ppcz_uel_abaqus.o
$(OBJ)/abaqus/%.o: %.c
	@mkdir -p $(@D)
	@echo "  CC    $< (Abaqus)"
	$(Q)$(CC) $(CPPFLAGS) $(CFLAGS) -DPPCZ_ABAQUS -c -o $@ $<
$(UEL_ABAQUS): $(UEL_ABAQUS_OBJ)
	@mkdir -p $(@D)
	$(Q)ld -r -o $@ $^
abaqus-object: $(UEL_ABAQUS)

$(COMMON_A): $(COMMON_OBJ)
	@mkdir -p $(@D)
	$(Q)ar rcs $@ $^

$(OBJ)/%.o: %.c
	@mkdir -p $(@D)
	@echo "  CC    $<"
	$(Q)$(CC) $(CPPFLAGS) $(CFLAGS) -c -o $@ $<
$(OBJ)/%.o: %.f
	@mkdir -p $(@D)
	@echo "  FC    $<"
	$(Q)$(FC) $(FFLAGS) -c -o $@ $<

# --- unit tests of the user element: tests/uel/tNN-*.c, one program each ---
UEL_TEST_SRC := $(wildcard tests/uel/t[0-9][0-9]-*.c)
UEL_TESTS    := $(UEL_TEST_SRC:tests/uel/%.c=$(BUILD)/tests/uel/%)
TESTS        += $(UEL_TESTS)
UEL_HARNESS_OBJ := $(OBJ)/tests/uel/uel_harness.o
$(BUILD)/tests/uel/%: $(OBJ)/tests/uel/%.o $(UEL_HARNESS_OBJ) $(TEST_REPORT_OBJ) $(UEL_A)
	@mkdir -p $(@D)
	$(Q)$(CC) $(LDFLAGS) -o $@ $^ $(UEL_LIBS)

# The Fortran host: an Abaqus-style caller of uel_, declared as Abaqus declares UEL.
FORTRAN_HOST := $(BUILD)/tests/uel/fortran-host
TEST_HELPERS += $(FORTRAN_HOST)
$(FORTRAN_HOST): $(OBJ)/tests/uel/fortran_host.o $(UEL_A)
	@mkdir -p $(@D)
	$(Q)$(FC) $(LDFLAGS) -o $@ $^ $(UEL_LIBS)

# The Abaqus error path, with stand-ins for STDB_ABQERR and XIT.
ABAQUS_ERROR_HOST := $(BUILD)/tests/uel/abaqus-error-host
TEST_HELPERS += $(ABAQUS_ERROR_HOST)
$(ABAQUS_ERROR_HOST): $(OBJ)/tests/uel/abaqus_error_host.o $(OBJ)/tests/uel/abaqus_stand_ins.o $(UEL_ABAQUS)
	@mkdir -p $(@D)
	$(Q)$(FC) $(LDFLAGS) -o $@ $^ $(UEL_LIBS)

BENCHES += $(BUILD)/bench/uel-bench
$(BUILD)/bench/uel-bench: $(OBJ)/tests/bench/uel_bench.o $(UEL_A)
	@mkdir -p $(@D)
	$(Q)$(CC) $(LDFLAGS) -o $@ $^ $(UEL_LIBS)

# Each further module owns its build rules in its own fragment.
-include driver/module.mk preprocessor/module.mk postprocessor/module.mk

all: $(PROGRAMS)

deps:
	$(Q)scripts/install-deps

test-programs: all $(TESTS) $(TEST_HELPERS)

check: deps
	$(Q)$(MAKE) --no-print-directory test-programs
	$(Q)scripts/run-tests $(TESTS)

uel-test-programs: $(UEL_A) $(UEL_TESTS) $(FORTRAN_HOST) $(ABAQUS_ERROR_HOST)

# The element's unit tests alone: what CI also runs under ASAN=1.
check-uel: deps
	$(Q)$(MAKE) --no-print-directory uel-test-programs
	$(Q)scripts/run-tests $(UEL_TESTS)

bench-programs: all $(BENCHES)

bench: deps
	$(Q)$(MAKE) --no-print-directory bench-programs
	$(Q)scripts/run-benches $(BENCHES)

demo: deps
	$(Q)$(MAKE) --no-print-directory all
	$(Q)scripts/demo

clean:
	rm -rf build

.PHONY: abaqus-object all check check-uel test-programs uel-test-programs bench-programs bench demo clean deps
.SECONDARY:

-include $(shell find $(BUILD)/obj -name '*.d' 2>/dev/null)

# The field and validation specimens end to end at the paper's meshes
# (scripts: prep, run, post; about 12 and 10 minutes).
BENCHES += scripts/bench-field scripts/bench-validation

# Studies that need the driver (its library and test deck writers).
BENCHES += $(BUILD)/bench/crack-integration
$(BUILD)/bench/crack-integration: $(OBJ)/tests/bench/crack_integration.o $(OBJ)/tests/driver/test_decks.o \
                                  $(DRIVER_A) $(UEL_A) $(COMMON_A)
	@mkdir -p $(@D)
	$(Q)$(CC) $(LDFLAGS) -o $@ $^ $(DRIVER_LIBS)
