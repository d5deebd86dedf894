# tests/module.mk: the benchmarks and studies that span modules (tests/bench/),
# and the whole-tree checks (tests/tree/).  Included by the root Makefile
# after every module.

# The field and validation specimens end to end at the paper's meshes
# (scripts: prep, run, post; about 12 and 10 minutes).
BENCHES += scripts/bench-field scripts/bench-validation

# Gauss against nodal integration on Sneddon's crack: needs the driver.
BENCHES += $(BUILD)/bench/crack-integration
$(OBJ)/tests/bench/crack_integration.o: CPPFLAGS += $(DRIVER_TEST_CPPFLAGS)
$(BUILD)/bench/crack-integration: $(OBJ)/tests/bench/crack_integration.o $(OBJ)/tests/driver/test_decks.o \
                                  $(DRIVER_A) $(UEL_A) $(COMMON_A)
	@mkdir -p $(@D)
	$(Q)$(CC) $(LDFLAGS) -o $@ $^ $(DRIVER_LIBS)
