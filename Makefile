# towadvisor - one plain Makefile.
#   make run      replay the bundled flight log, print the summary, write the plot
#   make test     every test (prints "N passed, N failed" last; non-zero on failure)
#   make tables   regenerate firmware/tow_wire_table.c
#   make bench    instructions per advisory update (callgrind) and ns, table vs exact path
#   make firmware / size / stack   Cortex-M4F build and its memory report
#   make lint     clang-tidy + cppcheck on firmware/ and hal/

CC      ?= gcc
BUILD   := build
FW_STRICT := -std=c99 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror
EXTRA_CFLAGS ?=
CFLAGS_FW := $(FW_STRICT) -O2 -g -fno-math-errno -fno-trapping-math $(EXTRA_CFLAGS)
CFLAGS_HOST := -std=gnu11 -Wall -Wextra -Wshadow -Werror -O2 -g $(EXTRA_CFLAGS)
SAN     := -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
INC     := -Ifirmware -Ihost_sim -Ihal

FW_SRC  := firmware/tow_math.c firmware/tow_config.c firmware/tow_table.c firmware/tow_wire_table.c \
           firmware/tow_chain.c firmware/tow_stability.c firmware/tow_advisor.c \
           firmware/tow_frames.c firmware/tow_app.c
FW_OBJ  := $(FW_SRC:%.c=$(BUILD)/%.o)
FW_LIB  := $(BUILD)/libtowfw.a
EXACT_SRC := host_sim/tx_exact.c host_sim/tx_advise.c
EXACT_OBJ := $(EXACT_SRC:%.c=$(BUILD)/%.o)

TEST_NAMES := test_paper test_table test_advisor test_config test_frames test_contracts test_logfmt test_candump
TEST_BINS  := $(TEST_NAMES:%=$(BUILD)/tests/%)

HOST_LIB_SRC := host_sim/tow_log.c hal/linux/tow_ini.c
HOST_LIB_OBJ := $(HOST_LIB_SRC:%.c=$(BUILD)/%.o)
BINS := $(BUILD)/bin/towgen $(BUILD)/bin/towreplay $(BUILD)/bin/towsim $(BUILD)/bin/towadvd

.PHONY: all test tables check-tables bench bench-replay fuzz lint asan coverage clean purity deps run example-log firmware size stack
all: $(FW_LIB) $(BINS) $(TEST_BINS)

$(BUILD)/firmware/%.o: firmware/%.c firmware/*.h
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_FW) -Ifirmware -c $< -o $@

$(FW_LIB): $(FW_OBJ)
	ar rcs $@ $^

$(BUILD)/host_sim/%.o: host_sim/%.c host_sim/*.h firmware/*.h
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_HOST) $(INC) -Ihal/linux -c $< -o $@

$(BUILD)/hal/%.o: hal/%.c hal/*.h hal/linux/*.h firmware/*.h
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_HOST) $(INC) -Ihal/linux -c $< -o $@

$(BUILD)/bin/towreplay: host_sim/towreplay.c host_sim/tow_feed.c $(HOST_LIB_OBJ) $(FW_LIB)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_HOST) $(INC) -Ihal/linux $^ -lm -lpthread -o $@

$(BUILD)/bin/towadvd: hal/linux/towadvd.c hal/linux/hal_socketcan.c hal/tow_loop.c $(BUILD)/hal/linux/tow_ini.o $(FW_LIB)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_HOST) $(INC) -Ihal/linux $^ -lm -o $@

$(BUILD)/bin/towsim: host_sim/towsim.c $(HOST_LIB_OBJ) $(EXACT_OBJ) $(FW_LIB)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_HOST) $(INC) -Ihal/linux $^ -lm -o $@

# The main job on the shipped example: replay the bundled sortie, print the
# summary, write the plot.
run:
	sh tests/install_deps.sh run
	$(MAKE) $(BUILD)/bin/towreplay
	$(BUILD)/bin/towreplay --config examples/sortie.ini -o $(BUILD)/sortie_advisory.csv \
	    --plot $(BUILD)/sortie.png examples/sortie.log
	@echo "advisory CSV: $(BUILD)/sortie_advisory.csv   plot: $(BUILD)/sortie.png"

# The bundled flight log is generated; this remakes it (a test checks it is current).
example-log: $(BUILD)/bin/towsim
	$(BUILD)/bin/towsim examples/sortie.scn --config examples/sortie.ini --candump examples/sortie.log

$(BUILD)/bin/towgen: host_sim/towgen.c $(BUILD)/host_sim/tx_exact.o
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_HOST) $(INC) $^ -lm -o $@

# The committed table is what the firmware builds from; `make tables` rewrites it.
tables: $(BUILD)/bin/towgen
	$(BUILD)/bin/towgen > firmware/tow_wire_table.c

$(BUILD)/tests/%: tests/%.c $(EXACT_OBJ) $(FW_LIB)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_HOST) $(INC) $< $(EXACT_OBJ) $(FW_LIB) -lcmocka -lm -o $@

$(BUILD)/tests/test_logfmt: tests/test_logfmt.c $(BUILD)/host_sim/tow_log.o $(FW_LIB)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_HOST) $(INC) $^ -lcmocka -lm -o $@

$(BUILD)/tests/test_candump: tests/test_candump.c tests/ref_candump.c $(BUILD)/host_sim/tow_log.o $(FW_LIB)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_HOST) $(INC) -Itests $^ -lcmocka -lm -o $@

$(BUILD)/tests/test_frames: tests/test_frames.c hal/fake/hal_fake.c hal/tow_loop.c $(FW_LIB)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_HOST) $(INC) -Ihal/fake $^ -lcmocka -lm -o $@

# Debian packages the tests need (CI and a fresh machine: .ci/run calls this).
deps:
	sh tests/install_deps.sh

# The README's test command: installs what it needs (Debian packages), builds, runs everything.
test:
	sh tests/install_deps.sh
	$(MAKE) all firmware
	sh tests/run_all.sh $(BUILD)

bench: $(BUILD)/bench/bench_update
	sh tests/bench.sh $(BUILD)

bench-replay: $(BUILD)/bin/towreplay $(BUILD)/bin/towsim
	sh tests/bench_replay.sh $(BUILD)

$(BUILD)/bench/bench_update: tests/bench_update.c $(EXACT_OBJ) $(FW_LIB)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_HOST) $(INC) $< $(EXACT_OBJ) $(FW_LIB) -lm -o $@

# ---- Cortex-M4F target (issue 5) ----
ARM_CC  := arm-none-eabi-gcc
ARM_ARCH := -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
ARM_CFLAGS := $(FW_STRICT) $(ARM_ARCH) -O2 -g -ffunction-sections -fdata-sections \
              -fno-math-errno -fno-trapping-math -fstack-usage -fcallgraph-info=su
ARM_LDFLAGS := $(ARM_ARCH) -nostdlib -T linker/cortex_m4f.ld -Wl,--gc-sections -Wl,-Map=$(BUILD)/target/selftest.map
TGT := $(BUILD)/target
ARM_FW_OBJ := $(FW_SRC:firmware/%.c=$(TGT)/fw/%.o)
ARM_HAL_OBJ := $(TGT)/hal/startup.o $(TGT)/hal/semihost.o $(TGT)/hal/selftest.o $(TGT)/hal/libc_min.o \
               $(TGT)/st_vectors.o

$(TGT)/fw/%.o: firmware/%.c firmware/*.h
	@mkdir -p $(dir $@)
	$(ARM_CC) $(ARM_CFLAGS) -Ifirmware -c $< -o $@

$(TGT)/hal/%.o: hal/cortex_m/%.c hal/cortex_m/*.h firmware/*.h
	@mkdir -p $(dir $@)
	$(ARM_CC) $(ARM_CFLAGS) -fno-tree-loop-distribute-patterns -Ifirmware -Ihal/cortex_m -c $< -o $@

$(BUILD)/bin/gen_vectors: tests/gen_vectors.c $(FW_LIB)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_HOST) $(INC) $^ -lm -o $@

$(TGT)/st_vectors.c: $(BUILD)/bin/gen_vectors
	@mkdir -p $(dir $@)
	$(BUILD)/bin/gen_vectors > $@

$(TGT)/st_vectors.o: $(TGT)/st_vectors.c hal/cortex_m/selftest_vectors.h
	$(ARM_CC) $(ARM_CFLAGS) -Ifirmware -Ihal/cortex_m -c $< -o $@

$(TGT)/selftest.elf: $(ARM_FW_OBJ) $(ARM_HAL_OBJ) linker/cortex_m4f.ld
	$(ARM_CC) $(ARM_LDFLAGS) $(ARM_FW_OBJ) $(ARM_HAL_OBJ) -lgcc -o $@

# the build fails when a budget is exceeded: flash by the linker script's
# ASSERT, core RAM and worst-case stack by the report's --check
firmware: $(TGT)/selftest.elf
	arm-none-eabi-size $<
	python3 tests/size_report.py $(TGT) --check > $(TGT)/size.txt || { cat $(TGT)/size.txt; exit 1; }

size stack: $(TGT)/selftest.elf
	python3 tests/size_report.py $(TGT)

# ---- reliability (issue 6) ----
FUZZ_SECONDS ?= 600
FUZZ_NAMES := frames candump csv ini
FUZZ_BINS := $(FUZZ_NAMES:%=$(BUILD)/fuzz/fuzz_%)
FUZZ_CFLAGS := -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all $(INC) -Ihal/linux -Itests
FUZZ_SRC := $(FW_SRC) host_sim/tow_log.c hal/linux/tow_ini.c tests/ref_candump.c

$(BUILD)/fuzz/fuzz_%: tests/fuzz/fuzz_%.c $(FUZZ_SRC) firmware/*.h
	@mkdir -p $(dir $@)
	clang $(FUZZ_CFLAGS) $< $(FUZZ_SRC) -lm -o $@

fuzz: $(FUZZ_BINS)
	sh tests/fuzz/run.sh $(BUILD) $(FUZZ_SECONDS)

lint:
	sh tests/lint.sh

# the whole host suite under AddressSanitizer + UndefinedBehaviorSanitizer
# (the target and the VM run other compilers and kernels: not here)
asan:
	$(MAKE) BUILD=build-asan EXTRA_CFLAGS="$(SAN)" all
	SKIP_TARGET=1 SKIP_VCAN=1 SKIP_RELIABILITY=1 SKIP_PURITY=1 sh tests/run_all.sh build-asan

# gcov line and branch coverage of firmware/ from the unit tests
coverage:
	rm -rf build-cov
	$(MAKE) BUILD=build-cov EXTRA_CFLAGS="--coverage -O0" all
	sh tests/coverage.sh build-cov

clean:
	rm -rf $(BUILD) build-asan build-cov
