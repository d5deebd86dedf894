# driver/module.mk: ppcz-run, its library, its tests and its benchmark.
# Included by the root Makefile, which provides BUILD, OBJ, UEL_A, COMMON_A,
# TEST_REPORT_OBJ and the system libraries' flags.

DRIVER_CPPFLAGS := -Iuel -Idriver $(HDF5_CFLAGS) $(SUITESPARSE_CFLAGS)
DRIVER_LIBS     := $(HDF5_LIBS) $(UMFPACK_LIBS) -lmetis -lpthread -ldl -lm

# PETSc (and the MPI it was built with) when pkg-config finds them: the
# "petsc" solver backend and runs under mpirun (driver/parallel/).  Without
# them, or with `make PETSC=0`, ppcz-run is built for one process and says so
# when asked for --solver petsc.
PETSC ?= $(shell pkg-config --exists PETSc 2>/dev/null && echo 1 || echo 0)
ifeq ($(PETSC),1)
PETSC_CFLAGS    := $(call pkg,--cflags,PETSc) $(call pkg,--cflags,mpi-c) -DPPCZ_HAVE_PETSC
PETSC_LIBS      := $(call pkg,--libs,PETSc) $(call pkg,--libs,mpi-c)
DRIVER_CPPFLAGS += $(PETSC_CFLAGS)
DRIVER_LIBS     += $(PETSC_LIBS)
endif
# The driver's tests and the benchmarks built on it see its headers too.
DRIVER_TEST_CPPFLAGS := $(DRIVER_CPPFLAGS) -Itests/driver
$(OBJ)/driver/%.o: CPPFLAGS += $(DRIVER_CPPFLAGS)
$(OBJ)/tests/driver/%.o: CPPFLAGS += $(DRIVER_TEST_CPPFLAGS)

DRIVER_SRC  := $(wildcard driver/*/*.c)
DRIVER_OBJ  := $(DRIVER_SRC:%.c=$(OBJ)/%.o)
DRIVER_A    := $(BUILD)/lib/libppcz_driver.a
PPCZ_RUN    := $(BUILD)/bin/ppcz-run

PROGRAMS    += $(PPCZ_RUN)

# The element loop is threaded with OpenMP (assembly.c); whatever links the
# driver's library links libgomp too.
$(DRIVER_OBJ): CFLAGS += -fopenmp
DRIVER_LIBS += -fopenmp

# The commit a build is of, for --version: the header is rewritten only when
# the commit (or its being modified) changes, so main.o is rebuilt then.
PPCZ_COMMIT_H := $(BUILD)/include/ppcz_commit.h
$(PPCZ_COMMIT_H): FORCE
	@mkdir -p $(@D)
	$(Q)c=$$(git describe --always --dirty 2>/dev/null || echo unknown); \
	  printf '#define PPCZ_COMMIT "%s"\n' "$$c" > $@.tmp; \
	  if cmp -s $@.tmp $@; then rm -f $@.tmp; else mv $@.tmp $@; fi
$(OBJ)/driver/main.o: $(PPCZ_COMMIT_H)
$(OBJ)/driver/main.o: CPPFLAGS += -I$(BUILD)/include
.PHONY: FORCE
FORCE:

$(DRIVER_A): $(DRIVER_OBJ)
	@mkdir -p $(@D)
	$(Q)ar rcs $@ $^

$(PPCZ_RUN): $(OBJ)/driver/main.o $(DRIVER_A) $(UEL_A) $(COMMON_A)
	@mkdir -p $(@D)
	$(Q)$(CC) $(LDFLAGS) -o $@ $^ $(DRIVER_LIBS)

# Tests: tests/driver/tNN-*.c, one program each, sharing the deck-writing helper.
DRIVER_TEST_SRC  := $(wildcard tests/driver/t[0-9][0-9]-*.c)
DRIVER_TESTS     := $(DRIVER_TEST_SRC:tests/driver/%.c=$(BUILD)/tests/driver/%)
# KGD (t10, about 1.5 min) is in make check; `make check-kgd` runs it alone.
KGD_TEST         := $(BUILD)/tests/driver/t10-kgd
DRIVER_TEST_HELP := $(OBJ)/tests/driver/test_decks.o $(OBJ)/tests/driver/kgd_case.o \
                    $(OBJ)/tests/driver/results_compare.o
TESTS            += $(DRIVER_TESTS)

$(BUILD)/tests/driver/%: $(OBJ)/tests/driver/%.o $(DRIVER_TEST_HELP) $(TEST_REPORT_OBJ) \
                         $(DRIVER_A) $(UEL_A) $(COMMON_A) | $(PPCZ_RUN)
	@mkdir -p $(@D)
	$(Q)$(CC) $(LDFLAGS) -o $@ $(filter %.o %.a,$^) $(DRIVER_LIBS)

# ParaView's readers on the demo result: a script run by pvpython, installed
# like the tree checks with the build and source folders filled in (it runs
# the programs `all` builds).
# --help against the sources (t25), the same way.
PARAVIEW_TEST := $(BUILD)/tests/driver/t24-paraview
TESTS         += $(PARAVIEW_TEST) $(BUILD)/tests/driver/t25-help
$(PARAVIEW_TEST): tests/driver/paraview_check.py
$(PARAVIEW_TEST) $(BUILD)/tests/driver/t25-help: $(BUILD)/tests/driver/%: tests/driver/%.sh
	@mkdir -p $(@D)
	$(Q)sed -e 's|@BUILD@|$(abspath $(BUILD))|g' -e 's|@SRCDIR@|$(CURDIR)|g' $< > $@.tmp
	$(Q)chmod +x $@.tmp && mv $@.tmp $@

# Benchmark: KGD viscosity-dominated at several meshes (make bench), then the
# observed orders and the error-against-time picture of its CSV.
BENCHES += $(BUILD)/bench/kgd-bench scripts/kgd-orders
$(BUILD)/bench/kgd-bench: $(OBJ)/tests/driver/bench_kgd.o $(DRIVER_TEST_HELP) $(TEST_REPORT_OBJ) \
                          $(DRIVER_A) $(UEL_A) $(COMMON_A)
	@mkdir -p $(@D)
	$(Q)$(CC) $(LDFLAGS) -o $@ $^ $(DRIVER_LIBS)

driver-tests: $(DRIVER_TESTS) $(PPCZ_RUN)
check-driver: driver-tests
	$(Q)scripts/run-tests $(DRIVER_TESTS)
check-kgd: $(KGD_TEST)
	$(Q)scripts/run-tests $(KGD_TEST)
.PHONY: driver-tests check-driver check-kgd

# Tests find the program and their scratch folder of this build (plain or ASAN).
$(OBJ)/tests/driver/%.o: CPPFLAGS += -DPPCZ_RUN_PATH=\"$(PPCZ_RUN)\" -DPPCZ_TEST_TMP=\"$(BUILD)/tmp/driver\"
$(OBJ)/tests/driver/t14-user-element.o: CPPFLAGS += -DPPCZ_UEL_SO=\"$(UEL_SO)\"
$(BUILD)/tests/driver/t14-user-element: | $(UEL_SO)
# The PETSc tests rerun decks the verification tests write, and the demo's.
$(OBJ)/tests/driver/t3%.o: CPPFLAGS += -DPPCZ_TEST_BIN=\"$(BUILD)/tests/driver\" \
                                      -DPPCZ_PREP_PATH=\"$(BUILD)/bin/ppcz-prep\"
# t31 runs ppcz-prep's native and user-element decks of the demo; t41 two meshes of it; t42 its faces.
$(BUILD)/tests/driver/t31-prep-native: | $(BUILD)/bin/ppcz-prep
$(OBJ)/tests/driver/t41-cohesive-zone.o: CPPFLAGS += -DPPCZ_PREP_PATH=\"$(BUILD)/bin/ppcz-prep\"
$(BUILD)/tests/driver/t41-cohesive-zone: | $(BUILD)/bin/ppcz-prep
$(OBJ)/tests/driver/t42-traction-boundary.o: CPPFLAGS += -DPPCZ_PREP_PATH=\"$(BUILD)/bin/ppcz-prep\"
$(BUILD)/tests/driver/t42-traction-boundary: | $(BUILD)/bin/ppcz-prep
$(BUILD)/tests/driver/t30-petsc-decks: | $(BUILD)/tests/driver/t04-patch \
    $(BUILD)/tests/driver/t06-terzaghi $(BUILD)/tests/driver/t07-mandel \
    $(BUILD)/tests/driver/t09-sneddon $(BUILD)/bin/ppcz-prep
