# towadvisor - one Makefile. `make help` lists the targets (the `## `
# comments beside them). Every source is compiled once into $(BUILD) with
# -MMD -MP, so a changed header rebuilds exactly what includes it.

CC      ?= gcc
BUILD   ?= build
MCU     ?= cortex_m4f
# the jobs the long recipes' own builds run (make test, asan, cross-arm64, deb): one a core
JOBS    ?= $(shell nproc 2>/dev/null || echo 1)
include linker/$(MCU).mk

FW_STRICT := -std=c99 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror
EXTRA_CFLAGS ?=
DEPFLAGS := -MMD -MP
# TOW_ASSERT_HOOK: the core's invariants call tow_assert_failed (tow_port.h),
# which each platform provides (host_sim/support/tow_assert.c, the self-test)
FW_DEFS := -DTOW_ASSERT_HOOK
CFLAGS_FW := $(FW_STRICT) -O2 -g -fno-math-errno -fno-trapping-math $(FW_DEFS) $(DEPFLAGS) $(EXTRA_CFLAGS)
CFLAGS_HOST := -std=gnu11 -Wall -Wextra -Wshadow -Werror -O2 -g $(DEPFLAGS) $(EXTRA_CFLAGS)
SAN     := -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all

# ---- the floors: what each folder's sources may include ----
# Each folder is compiled with its own -I list, so an include from a lower
# floor to a higher one fails to build, and tests/host/test_layers.py names it
# (make check). The core sees only itself; the platform layer the core;
# host_sim's libraries the core (models the reference path, planning the
# models and support); the programs everything but tests/; tests/ all.
# docs/design.md draws them. `make -s floors` prints this table.
HOST_LIBDIRS := host_sim/support host_sim/logfmt host_sim/ref host_sim/display host_sim/models host_sim/plan \
                host_sim/ident
SEES_firmware          := firmware
SEES_hal               := firmware hal
SEES_hal/fake          := firmware hal hal/fake
SEES_hal/linux         := firmware hal hal/linux
SEES_hal/cortex_m      := firmware hal hal/cortex_m
SEES_host_sim/support  := firmware host_sim/support
SEES_host_sim/logfmt   := firmware host_sim/logfmt
SEES_host_sim/ref      := firmware host_sim/ref
SEES_host_sim/display  := firmware host_sim/display
SEES_host_sim/models   := firmware host_sim/ref host_sim/models
SEES_host_sim/plan     := firmware host_sim/support host_sim/ref host_sim/models host_sim/plan
SEES_host_sim/ident    := host_sim/ident
SEES_host_sim/programs := firmware hal hal/linux $(HOST_LIBDIRS) host_sim/programs
TEST_SEES              := firmware hal hal/linux hal/fake hal/cortex_m $(HOST_LIBDIRS) tests/unit
SEES_tests/unit        := $(TEST_SEES)
SEES_tests/host        := $(TEST_SEES) tests/host
SEES_tests/target      := $(TEST_SEES) tests/target
SEES_tests/bench       := $(TEST_SEES) tests/bench
SEES_tests/fuzz        := $(TEST_SEES) tests/fuzz
SEES_tests/vm          := tests/vm
FLOORS := firmware hal hal/fake hal/linux hal/cortex_m $(HOST_LIBDIRS) host_sim/programs tests/unit tests/host \
          tests/target tests/bench tests/fuzz tests/vm
# the -I list of the folder of source $(1)
inc_of = $(addprefix -I,$(SEES_$(patsubst %/,%,$(dir $(1)))))
# every folder (the fuzzers build the whole tree with one list)
INC     := $(addprefix -I,$(SEES_tests/fuzz))

# ---- the lists ----
FW_SRC   := $(sort $(wildcard firmware/*.c))
# the Linux programs' shared code: log formats (the replay's feed among
# them), the INI loader and the CLI, the display's data, the ISA and the
# scenarios (libtowhost.a); the host's tow_assert_failed is linked apart
HOST_SRC := $(sort $(wildcard host_sim/logfmt/*.c) $(filter-out %/tow_assert.c,$(wildcard host_sim/support/*.c)) \
            $(wildcard host_sim/display/*.c) host_sim/models/tow_isa.c host_sim/models/tow_scn.c)
# the double-precision reference path (the independent oracle of the core)
REF_SRC  := host_sim/ref/ref_exact.c host_sim/ref/ref_advise.c
# the lumped-mass model of wire and body (towsim --lumped, towplan --lumped)
LUMPED_SRC := host_sim/models/tow_lumped.c
# the model flown in time under turbulence, and the modes named (towsim --fly, towid)
FLY_SRC  := host_sim/models/tow_fly.c host_sim/models/tow_modes.c
PLAN_SRC := host_sim/plan/tow_plan.c host_sim/plan/tow_plan_chart.c
# flight-test identification: SSI-cov, signal conditioning, synthetic records (towid)
IDENT_SRC := $(sort $(wildcard host_sim/ident/*.c))
LAPACK_LIBS := -llapacke -llapack -lblas
PROGRAMS := towgen towreplay towsim towadvd towdbc towview towplan towid
# the unit tests (cmocka), handed to tests/run_all.sh
TEST_NAMES := test_paper test_table test_advisor test_config test_frames test_contracts test_logfmt \
              test_candump test_box test_advisor_edges test_criteria_edges test_ident test_fly test_slcan test_watch \
              test_frf
export TEST_NAMES

obj = $(patsubst %.c,$(BUILD)/%.o,$(1))
FW_LIB   := $(BUILD)/libtowfw.a
HOST_LIB := $(BUILD)/libtowhost.a
REF_OBJ  := $(call obj,$(REF_SRC))
BINS     := $(PROGRAMS:%=$(BUILD)/bin/%)
TEST_BINS := $(TEST_NAMES:%=$(BUILD)/tests/%)
# the host's tow_assert_failed as an object: linked whatever the archives' order
ASSERT_OBJ := $(BUILD)/host_sim/support/tow_assert.o
# the host code's Debian libraries: the log formats' zlib, liblzma and
# libsqlite3, nettle's SHA-256
LOG_LIBS := -lz -llzma -lsqlite3 -lnettle
LIBS     := $(HOST_LIB) $(FW_LIB) -lm $(LOG_LIBS)

.PHONY: install man programs deb cross-arm64 all help run test check tables dbc bench bench-replay bench-formats fuzz lint asan coverage clean \
        deps example-log plan-examples lumped-report lumped-plot bit-builds fuzz-bins mutate firmware target-check size stack screenshots \
        floors config-doc ident-accuracy frf-accuracy watch-accuracy watch-vs-towid watch-detect vm-watch towid-example fly-verdict
.DEFAULT_GOAL := all

all: $(FW_LIB) $(HOST_LIB) $(BINS) $(TEST_BINS) bit-builds $(BUILD)/tests/notify_listen $(BUILD)/tests/lumped_check $(BUILD)/tests/ident_accuracy $(BUILD)/tests/frf_accuracy $(BUILD)/tests/watch_accuracy $(BUILD)/tests/imu_log $(BUILD)/tests/slcan_node ## build the core, every program and every unit test

help: ## this list
	@awk -F':.*## ' '/^[a-zA-Z_][a-zA-Z0-9_ -]*:.*## /{printf "  make %-13s %s\n", $$1, $$2}' $(MAKEFILE_LIST)

# ---- compiling: the core strict C99, everything else gnu11 ----
$(BUILD)/firmware/%.o: firmware/%.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_FW) -Ifirmware -c $< -o $@

$(BUILD)/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_HOST) $(call inc_of,$<) -c $< -o $@

floors: ## print each folder's include list (the floors; tests/host/test_layers.py reads it)
	@$(foreach d,$(FLOORS),echo "$(d): $(SEES_$(d))";)

$(FW_LIB): $(call obj,$(FW_SRC))
	ar rcs $@ $^

$(HOST_LIB): $(call obj,$(HOST_SRC))
	ar rcs $@ $^

.SECONDEXPANSION:
# ---- programs: one file each in host_sim/programs/, named like its binary ----
# PROG_DEPS_x: the objects program x links besides its own and the archives;
# PROG_LIBS_x: its libraries besides the core's and the log formats'. One
# link rule serves every program and the flipped-table builds.
PROG_DEPS_towreplay :=
PROG_LIBS_towreplay := -lpthread
PROG_DEPS_towadvd   := $(call obj,hal/linux/hal_socketcan.c hal/tow_loop.c)
PROG_LIBS_towadvd   := -lsystemd
PROG_DEPS_towview   := $(call obj,hal/linux/hal_socketcan.c)
PROG_LIBS_towview   := -lmicrohttpd -lpthread
PROG_DEPS_towsim    := $(call obj,$(LUMPED_SRC) $(FLY_SRC)) $(REF_OBJ)
PROG_LIBS_towsim    := $(LAPACK_LIBS)
PROG_DEPS_towplan   := $(call obj,$(PLAN_SRC) $(LUMPED_SRC)) $(REF_OBJ)
PROG_LIBS_towplan   := $(LAPACK_LIBS)
PROG_DEPS_towgen    := $(call obj,host_sim/ref/ref_exact.c)
PROG_DEPS_towdbc    :=
PROG_DEPS_towid     := $(call obj,$(IDENT_SRC) $(LUMPED_SRC) host_sim/models/tow_modes.c) $(REF_OBJ)
PROG_LIBS_towid     := $(LAPACK_LIBS)
# the link of program $(1) with the core archive $(2) (empty: the flipped-table
# builds, whose core objects are among the prerequisites)
define link_program
$(CC) $(CFLAGS_HOST) $(filter %.o,$^) $(HOST_LIB) $(2) -lm $(LOG_LIBS) $(PROG_LIBS_$(1)) -o $@
endef
$(BINS): $(BUILD)/bin/%: $(BUILD)/host_sim/programs/%.o $$(PROG_DEPS_$$*) $(ASSERT_OBJ) $(HOST_LIB) $(FW_LIB)
	@mkdir -p $(dir $@)
	$(call link_program,$*,$(FW_LIB))

# ---- the built-in test's corrupted builds (tests/host/test_bit.sh): one bit of the
# wire table flipped, linked in place of the table ----
FW_NOTABLE := $(filter-out $(BUILD)/firmware/tow_wire_table.o,$(call obj,$(FW_SRC)))
$(BUILD)/bit/tow_wire_table_flip.c: firmware/tow_wire_table.c tests/host/flip_table.py
	@mkdir -p $(dir $@)
	python3 tests/host/flip_table.py $< $@
$(BUILD)/bit/tow_wire_table_flip.o: $(BUILD)/bit/tow_wire_table_flip.c
	$(CC) $(CFLAGS_FW) -Ifirmware -c $< -o $@
BIT_BINS := $(BUILD)/bit/towreplay $(BUILD)/bit/towplan $(BUILD)/bit/towadvd
$(BIT_BINS): $(BUILD)/bit/%: $(BUILD)/host_sim/programs/%.o $$(PROG_DEPS_$$*) $(ASSERT_OBJ) $(HOST_LIB) $(FW_NOTABLE) $(BUILD)/bit/tow_wire_table_flip.o
	$(call link_program,$*,)
$(BUILD)/tests/notify_listen: tests/vm/notify_listen.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_HOST) $< -o $@

# the lumped-mass model against the exact path (issue 19; --full: the report)
$(BUILD)/tests/lumped_check: $(call obj,tests/host/lumped_check.c $(LUMPED_SRC)) $(REF_OBJ) $(ASSERT_OBJ) $(HOST_LIB) $(FW_LIB)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_HOST) $(filter %.o,$^) $(LIBS) $(LAPACK_LIBS) -o $@

$(BUILD)/tests/frf_accuracy: $(call obj,tests/host/frf_accuracy.c $(IDENT_SRC) $(FLY_SRC) $(LUMPED_SRC)) $(REF_OBJ) $(ASSERT_OBJ) $(HOST_LIB) $(FW_LIB)
	$(CC) $(CFLAGS_HOST) $(filter %.o,$^) $(LIBS) $(LAPACK_LIBS) -o $@
$(BUILD)/tests/ident_accuracy: $(call obj,tests/host/ident_accuracy.c $(IDENT_SRC))
	$(CC) $(CFLAGS_HOST) $^ -lm $(LAPACK_LIBS) -o $@

$(BUILD)/tests/watch_accuracy: $(call obj,tests/host/watch_accuracy.c host_sim/ident/tow_synth.c) $(FW_LIB)
	$(CC) $(CFLAGS_HOST) $^ -lm $(LAPACK_LIBS) -o $@

$(BUILD)/tests/slcan_node: $(call obj,tests/host/slcan_node.c hal/tow_slcan.c)
	$(CC) $(CFLAGS_HOST) $^ -o $@
$(BUILD)/tests/imu_log: $(call obj,tests/host/imu_log.c $(IDENT_SRC) $(LUMPED_SRC) host_sim/models/tow_modes.c) $(REF_OBJ) $(ASSERT_OBJ) $(HOST_LIB) $(FW_LIB)
	$(CC) $(CFLAGS_HOST) $(filter %.o,$^) $(LIBS) $(LAPACK_LIBS) -o $@

towid-example: $(BUILD)/bin/towid $(BUILD)/tests/imu_log ## a 40-minute log of the quasi-static model's modes, identified: CSV, JSON, plot, diagrams in BUILD/towid/
	@mkdir -p $(BUILD)/towid/stab
	$(BUILD)/tests/imu_log --config examples/sortie.ini --model paper --seed 1 --out $(BUILD)/towid/example.log \
	    --truth $(BUILD)/towid/example.truth 150:50:600 300:50:600 400:50:600 300:70:600
	$(BUILD)/bin/towid --config examples/sortie.ini --json $(BUILD)/towid/example.json --plot $(BUILD)/towid/example.png \
	    --stab-dir $(BUILD)/towid/stab $(BUILD)/towid/example.log > $(BUILD)/towid/example.csv
	@echo "towid: $(BUILD)/towid/example.csv, .json, .png, stab/ (the true modes: $(BUILD)/towid/example.truth)"

watch-vs-towid: $(BUILD)/bin/towsim $(BUILD)/bin/towid $(BUILD)/bin/towreplay ## the damping watch against towid and the truth on 20 flights of 80 min of each drag law (about 16 min)
	sh tests/host/watch_vs_towid.sh $(BUILD) 20

watch-detect: $(BUILD)/bin/towsim $(BUILD)/bin/towreplay ## the damping watch's alarm on 10 flights a turbulence of a low-damping body reeled in towards its limit, and its damping ramped from 0.1 to 0 (about 26 min)
	sh tests/host/watch_detect.sh $(BUILD) 10 light moderate

vm-watch: all ## the damping watch in towadvd on a real kernel's vcan, a low-damping flight played by canplayer (about 5 min)
	sh tests/vm/test_watch.sh $(BUILD)

fly-verdict: $(BUILD)/bin/towsim $(BUILD)/bin/towid ## towid on 20 flights of each drag law flown by towsim --fly, with pulses and with the multisine, with the issue's targets (about 15 min)
	sh tests/host/fly_verdict.sh $(BUILD) 20 --targets; a=$$?; \
	FLY_EXCITE=multisine sh tests/host/fly_verdict.sh $(BUILD) 20 --targets; b=$$?; exit $$((a | b))

frf-accuracy: $(BUILD)/tests/frf_accuracy ## the forced response's accuracy on synthetic records, the flights' signal-to-noise too (make test runs the first two levels)
	$(BUILD)/tests/frf_accuracy --all
ident-accuracy: $(BUILD)/tests/ident_accuracy ## the identification's accuracy on synthetic records of known modes (make test runs it)
	$(BUILD)/tests/ident_accuracy

watch-accuracy: $(BUILD)/tests/watch_accuracy ## the damping watch's accuracy on synthetic records of known modes (make test runs it)
	$(BUILD)/tests/watch_accuracy

lumped-report: $(BUILD)/tests/lumped_check ## the lumped-mass model's full report (convergence, heavy wire, full drag)
	$(BUILD)/tests/lumped_check --full

lumped-plot: $(BUILD)/bin/towsim ## remake docs/lumped-full-drag.png (a test checks it is current)
	sh tools/lumped_plot.sh $(BUILD) docs/lumped-full-drag.png

bit-builds: $(BIT_BINS)

mutate: ## mutation testing of firmware/ against the unit tests (tests/bench/mutate.py; slow, not in make test)
	python3 tests/bench/mutate.py --jobs 2 --out $(BUILD)/mutate.txt

run: ## replay the bundled sortie: summary on the terminal, CSV and plot in build/
	sh tools/install_deps.sh run
	$(MAKE) $(BUILD)/bin/towreplay
	$(BUILD)/bin/towreplay --config examples/sortie.ini -o $(BUILD)/sortie_advisory.csv \
	    --plot $(BUILD)/sortie.png examples/sortie.log
	@echo "advisory CSV: $(BUILD)/sortie_advisory.csv   plot: $(BUILD)/sortie.png"

plan-examples: $(BUILD)/bin/towplan ## remake docs/towplan-*.png and the example card (a test checks they are current)
	sh tools/plan_examples.sh $(BUILD) docs

example-log: $(BUILD)/bin/towsim ## remake examples/sortie.log from its scenario (a test checks it is current)
	$(BUILD)/bin/towsim examples/sortie.scn --config examples/sortie.ini --candump examples/sortie.log

tables: $(BUILD)/bin/towgen ## regenerate firmware/tow_wire_table.c (a test checks it regenerates byte for byte)
	$(BUILD)/bin/towgen > firmware/tow_wire_table.c

dbc: $(BUILD)/bin/towdbc ## regenerate hal/towadvisor.dbc from firmware/tow_signals.h (checked like the tables)
	$(BUILD)/bin/towdbc > hal/towadvisor.dbc

config-doc: ## regenerate docs/configuration.md's key table from firmware/tow_config.h's list (checked like the DBC)
	python3 tools/mkconfig_doc.py firmware/tow_config.h docs/configuration.md

# ---- tests ----
$(filter-out %/test_candump %/test_frames %/test_ident %/test_fly %/test_slcan %/test_frf,$(TEST_BINS)): $(BUILD)/tests/%: $(BUILD)/tests/unit/%.o $(REF_OBJ) $(ASSERT_OBJ) $(HOST_LIB) $(FW_LIB)
	$(CC) $(CFLAGS_HOST) $< $(REF_OBJ) $(ASSERT_OBJ) $(LIBS) -lcmocka -o $@
$(BUILD)/tests/test_ident: $(call obj,tests/unit/test_ident.c $(IDENT_SRC))
	$(CC) $(CFLAGS_HOST) $^ -lm $(LAPACK_LIBS) -lcmocka -o $@
$(BUILD)/tests/test_fly: $(call obj,tests/unit/test_fly.c $(FLY_SRC) $(LUMPED_SRC)) $(REF_OBJ) $(ASSERT_OBJ) $(HOST_LIB) $(FW_LIB)
	$(CC) $(CFLAGS_HOST) $(filter %.o,$^) $(LIBS) $(LAPACK_LIBS) -lcmocka -o $@
$(BUILD)/tests/test_frf: $(call obj,tests/unit/test_frf.c $(IDENT_SRC) $(FLY_SRC) $(LUMPED_SRC)) $(REF_OBJ) $(ASSERT_OBJ) $(HOST_LIB) $(FW_LIB)
	$(CC) $(CFLAGS_HOST) $(filter %.o,$^) $(LIBS) $(LAPACK_LIBS) -lcmocka -o $@

$(BUILD)/tests/test_candump: $(call obj,tests/unit/test_candump.c tests/unit/ref_candump.c) $(ASSERT_OBJ) $(HOST_LIB) $(FW_LIB)
	$(CC) $(CFLAGS_HOST) $(filter %.o,$^) $(LIBS) -lcmocka -o $@

$(BUILD)/tests/test_frames: $(call obj,tests/unit/test_frames.c hal/fake/hal_fake.c hal/tow_loop.c) $(ASSERT_OBJ) $(HOST_LIB) $(FW_LIB)
	$(CC) $(CFLAGS_HOST) $(filter %.o,$^) $(LIBS) -lcmocka -o $@

$(BUILD)/tests/test_slcan: $(call obj,tests/unit/test_slcan.c hal/tow_slcan.c)
	$(CC) $(CFLAGS_HOST) $^ -lcmocka -o $@

deps: ## install the Debian packages the tests need (CI and a fresh machine call it)
	sh tools/install_deps.sh

# the MCU's facts, for the scripts the test runner calls
export MCU_CC MCU_ARCH MCU_LDSCRIPT MCU_QEMU MCU_NAME MCU_SIZE MCU_NM BUDGET_FLASH BUDGET_RAM BUDGET_STACK

# T=NAME: only that test (a unit test binary's or a check's name, as the run prints it)
T ?=
test: ## everything: packages, build, unit tests, host checks, target, vcan VM, lint, fuzz, ASan (README's test command)
	sh tools/install_deps.sh
	$(MAKE) -j$(JOBS) all firmware
	T=$(T) sh tests/run_all.sh $(BUILD)

# the fast loop leaves out what make test alone runs: the emulators, the VMs,
# the browser, fuzzing and the sanitizers, the deployment (install tree,
# package, arm64, ssh fleet) and the five slowest host checks (SKIP_SLOW);
# with T=NAME it runs that one test whatever it is
check: all ## the fast loop, about 50 s: unit tests and host checks (no installs, VMs, browser, package, cross build); T=NAME one test
	$(if $(T),T=$(T),SKIP_TARGET=1 SKIP_VCAN=1 SKIP_RELIABILITY=1 SKIP_DISPLAY=1 SKIP_DEPLOY=1 SKIP_SLOW=1) \
	    sh tests/run_all.sh $(BUILD)

screenshots: all ## refresh docs/towview-*.png (the display in chromium: 1024x600 and 1920x1080 light and dark, 800x480, 1024x457)
	/usr/bin/python3 tests/host/test_towview.py $(BUILD) docs

bench: $(BUILD)/bench/bench_update ## instructions per advisory update (callgrind), table vs exact path; Thumb-2 per frame and set (QEMU)
	sh tests/bench/bench.sh $(BUILD)
	sh tests/target/bench_slcan.sh $(BUILD)

bench-replay: $(BUILD)/bin/towreplay $(BUILD)/bin/towsim ## replay speed against python-can, and peak memory
	sh tests/bench/bench_replay.sh $(BUILD)

bench-formats: $(BUILD)/bin/towreplay $(BUILD)/bin/towsim $(BUILD)/bench/bench_logrd ## frames a second per log format against python-can's reader
	sh tests/bench/bench_formats.sh $(BUILD)

$(BUILD)/bench/bench_logrd: $(call obj,tests/bench/bench_logrd.c) $(ASSERT_OBJ) $(HOST_LIB) $(FW_LIB)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_HOST) $(filter %.o,$^) $(LIBS) -o $@

$(BUILD)/bench/bench_update: $(call obj,tests/bench/bench_update.c) $(REF_OBJ) $(ASSERT_OBJ) $(FW_LIB)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_HOST) $(filter %.o,$^) $(FW_LIB) -lm -o $@

# ---- the MCU target (linker/$(MCU).mk) ----
TGT := $(BUILD)/target
MCU_CFLAGS := $(FW_STRICT) $(FW_DEFS) $(MCU_ARCH) -O2 -g -ffunction-sections -fdata-sections \
              -fno-math-errno -fno-trapping-math -fstack-usage -fcallgraph-info=su $(DEPFLAGS)
MCU_LDFLAGS := $(MCU_ARCH) -nostdlib -T $(MCU_LDSCRIPT) -Wl,--defsym=BUDGET_FLASH=$(BUDGET_FLASH) \
               -Wl,--gc-sections -Wl,-Map=$(TGT)/selftest.map
MCU_FW_OBJ := $(FW_SRC:firmware/%.c=$(TGT)/fw/%.o)
export MCU_FW_OBJ
MCU_HAL_OBJ := $(TGT)/hal/startup.o $(TGT)/hal/semihost.o $(TGT)/hal/selftest.o $(TGT)/hal/libc_min.o \
               $(TGT)/st_vectors.o
export MCU_LDFLAGS_STRAY := $(MCU_ARCH) -nostdlib -T $(MCU_LDSCRIPT) -Wl,--defsym=BUDGET_FLASH=$(BUDGET_FLASH)

# each object's flags in a file beside it, rewritten only when they change,
# so that a file whose own flags (MCU_CFLAGS_NAME below) change is rebuilt
# (-MMD sees the headers, not the command line)
$(TGT)/fw/%.flags: FORCE
	@mkdir -p $(dir $@)
	@echo '$(MCU_CFLAGS) $(MCU_CFLAGS_$*)' | cmp -s - $@ || echo '$(MCU_CFLAGS) $(MCU_CFLAGS_$*)' > $@
$(TGT)/fw/%.o: firmware/%.c $(TGT)/fw/%.flags
	@mkdir -p $(dir $@)
	$(MCU_CC) $(MCU_CFLAGS) $(MCU_CFLAGS_$*) -Ifirmware -c $< -o $@
.PRECIOUS: $(TGT)/fw/%.flags
FORCE: # no recipe, no file: whatever needs it is always remade
# the damping watch for size (its filters and fits are off the advisory's
# hot path; the images' flash is within 1 KiB of the budget): the same
# IEEE operations, which the self-test's watch vectors check bit for bit.
# The elementary functions too: -Os saves 1,576 bytes and the Thumb-2
# instructions per advisory set stay as they were (27,704 against 27,706,
# make bench); without it the watch's energy path put the images 1.2 KiB
# over the budget
MCU_CFLAGS_tow_watch := -Os
MCU_CFLAGS_tow_math := -Os

$(TGT)/hal/%.o: hal/cortex_m/%.c
	@mkdir -p $(dir $@)
	$(MCU_CC) $(MCU_CFLAGS) -fno-tree-loop-distribute-patterns -Ifirmware -Ihal -Ihal/cortex_m -c $< -o $@

# hal/'s portable parts the image takes: the daemon's loop, the SLCAN codec
$(TGT)/hal_common/%.o: hal/%.c
	@mkdir -p $(dir $@)
	$(MCU_CC) $(MCU_CFLAGS) -fno-tree-loop-distribute-patterns -Ifirmware -Ihal -c $< -o $@

$(BUILD)/bin/gen_vectors: $(call obj,tests/target/gen_vectors.c) $(ASSERT_OBJ) $(HOST_LIB) $(FW_LIB)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_HOST) $^ -lm -o $@

$(TGT)/st_vectors.c: $(BUILD)/bin/gen_vectors
	@mkdir -p $(dir $@)
	$(BUILD)/bin/gen_vectors > $@

$(TGT)/st_vectors.o: $(TGT)/st_vectors.c
	$(MCU_CC) $(MCU_CFLAGS) -Ifirmware -Ihal/cortex_m -c $< -o $@

$(TGT)/selftest.elf: $(MCU_FW_OBJ) $(MCU_HAL_OBJ) $(MCU_LDSCRIPT)
	$(MCU_CC) $(MCU_LDFLAGS) $(MCU_FW_OBJ) $(MCU_HAL_OBJ) -lgcc -o $@

# the whole application over the example sortie (tests/target/test_flight.sh)
$(TGT)/flight_cfg.c: $(BUILD)/bin/gen_vectors examples/sortie.ini
	@mkdir -p $(dir $@)
	$(BUILD)/bin/gen_vectors --config examples/sortie.ini > $@
$(TGT)/flight_cfg.o: $(TGT)/flight_cfg.c
	$(MCU_CC) $(MCU_CFLAGS) -Ifirmware -c $< -o $@
# the application behind an SLCAN line on UART0 (tests/target/test_slcan.sh)
SLCAN_IMAGE_OBJ := $(TGT)/hal/startup.o $(TGT)/hal/semihost.o $(TGT)/hal/libc_min.o $(TGT)/hal/slcan_app.o \
                   $(TGT)/hal/hal_slcan_uart.o $(TGT)/hal_common/tow_slcan.o $(TGT)/hal_common/tow_loop.o
export SLCAN_IMAGE_OBJ
$(TGT)/slcan.elf: $(MCU_FW_OBJ) $(SLCAN_IMAGE_OBJ) $(TGT)/flight_cfg.o $(MCU_LDSCRIPT)
	$(MCU_CC) $(subst selftest.map,slcan.map,$(MCU_LDFLAGS)) $(filter %.o,$^) -lgcc -o $@
# Thumb-2 instructions per received frame and per set (tests/target/bench_slcan.sh)
$(TGT)/slcan_bench_frames.c: $(BUILD)/vm/main.log
	@mkdir -p $(dir $@)
	awk 'BEGIN { print "/* generated from $<'"'"'s first 600 frames by the Makefile: do not edit */"; \
	     print "#include \"tow_frames.h\""; print "typedef struct { uint32_t t_ms; tow_can_frame_t f; } bench_frame_t;"; \
	     print "__attribute__((section(\".testvec\"))) const bench_frame_t slcan_bench_frames[] = {" } \
	     NR <= 600 { t = substr($$1, 2, 17); if (NR == 1) t0 = t; split($$3, f, "#"); n = length(f[2]) / 2; \
	       printf "    {%du, {0x%su, %du, {", (t - t0) * 1000 + 0.5, f[1], n; \
	       for (i = 0; i < n; i++) printf "%s0x%s", i ? ", " : "", substr(f[2], 2 * i + 1, 2); print "}}}," } \
	     END { print "};"; printf "const uint32_t slcan_bench_n = %du;\n", NR < 600 ? NR : 600 }' $< > $@
$(TGT)/slcan_bench_frames.o: $(TGT)/slcan_bench_frames.c
	$(MCU_CC) $(MCU_CFLAGS) -Ifirmware -c $< -o $@
$(TGT)/slcan_bench.elf: $(MCU_FW_OBJ) $(TGT)/hal/startup.o $(TGT)/hal/semihost.o $(TGT)/hal/libc_min.o $(TGT)/hal/slcan_bench.o \
                        $(TGT)/hal_common/tow_slcan.o $(TGT)/slcan_bench_frames.o $(TGT)/flight_cfg.o $(MCU_LDSCRIPT)
	$(MCU_CC) $(subst selftest.map,slcan_bench.map,$(MCU_LDFLAGS)) $(filter %.o,$^) -lgcc -o $@
$(TGT)/flight.elf: $(MCU_FW_OBJ) $(TGT)/hal/startup.o $(TGT)/hal/semihost.o $(TGT)/hal/libc_min.o $(TGT)/hal/flight.o $(TGT)/flight_cfg.o $(MCU_LDSCRIPT)
	$(MCU_CC) $(subst selftest.map,flight.map,$(MCU_LDFLAGS)) $(filter %.o,$^) -lgcc -o $@

# the self-test with one bit of the wire table flipped (the built-in test must say so)
$(TGT)/bit/tow_wire_table_flip.o: $(BUILD)/bit/tow_wire_table_flip.c
	@mkdir -p $(dir $@)
	$(MCU_CC) $(MCU_CFLAGS) -Ifirmware -c $< -o $@
$(TGT)/selftest_flip.elf: $(filter-out $(TGT)/fw/tow_wire_table.o,$(MCU_FW_OBJ)) $(TGT)/bit/tow_wire_table_flip.o $(MCU_HAL_OBJ) $(MCU_LDSCRIPT)
	$(MCU_CC) $(subst selftest.map,selftest_flip.map,$(MCU_LDFLAGS)) $(filter %.o,$^) -lgcc -o $@

# the build fails when a budget is exceeded: flash by the linker script's
# ASSERT, core RAM and worst-case stack by the report's --check
firmware: $(TGT)/selftest.elf $(TGT)/selftest_flip.elf $(TGT)/flight.elf $(TGT)/slcan.elf ## the MCU images (self-test, flipped-table self-test, flight, SLCAN), failing when a budget is exceeded
	$(MCU_SIZE) $<
	python3 tests/target/size_report.py $(TGT) --check > $(TGT)/size.txt || { cat $(TGT)/size.txt; exit 1; }

target-check: firmware ## the MCU self-test under its emulator (bit-exact against the host), budgets, stray malloc
	sh tests/target/test_selftest.sh $(BUILD)

size stack: $(TGT)/selftest.elf ## the MCU memory report (flash, RAM, stack per entry point), recorded in docs/measurements.md
	python3 tests/target/size_report.py $(TGT) > $(TGT)/size_report.txt || { cat $(TGT)/size_report.txt; exit 1; }
	cat $(TGT)/size_report.txt
	sh tests/bench/record.sh size $(TGT)/size_report.txt

# ---- installing (GNU conventions: PREFIX, DESTDIR) ----
PREFIX  ?= /usr/local
BINDIR  ?= $(PREFIX)/bin
SBINDIR ?= $(PREFIX)/sbin
MANDIR  ?= $(PREFIX)/share/man
DATADIR ?= $(PREFIX)/share/towadvisor
# /etc and /lib/systemd/system for the system's own prefix, else under PREFIX
SYSCONFDIR ?= $(if $(filter /usr,$(PREFIX)),/etc,$(PREFIX)/etc)
UNITDIR    ?= $(if $(filter /usr,$(PREFIX)),/lib/systemd/system,$(PREFIX)/lib/systemd/system)
VERSION := $(shell sed -n 's/^\#define TOW_VERSION "\(.*\)"/\1/p' host_sim/support/tow_cli.h)
# the pages' date: the last commit's (a tree without git: the version file's)
MAN_EPOCH := $(shell git log -1 --format=%ct 2>/dev/null || stat -c %Y host_sim/support/tow_cli.h)
MAN1 := towreplay towsim towplan towgen towdbc towview towid
MANS := $(MAN1:%=$(BUILD)/man/%.1) $(BUILD)/man/towadvd.8 $(BUILD)/man/towadvisor.ini.5
UNITS := towadvd@.service towview.service

programs: $(BINS)

man: $(MANS) ## the man pages (help2man from each program's --help, towadvisor.ini(5) from docs/configuration.md)

$(BUILD)/man/%.1: $(BUILD)/bin/% docs/man/%.h2m
	@mkdir -p $(dir $@)
	SOURCE_DATE_EPOCH=$(MAN_EPOCH) help2man --no-info --version-string=$(VERSION) -s 1 -i docs/man/$*.h2m $< > $@

$(BUILD)/man/towadvd.8: $(BUILD)/bin/towadvd docs/man/towadvd.h2m
	@mkdir -p $(dir $@)
	SOURCE_DATE_EPOCH=$(MAN_EPOCH) help2man --no-info --version-string=$(VERSION) -s 8 -i docs/man/towadvd.h2m $< > $@

$(BUILD)/man/towadvisor.ini.5: docs/configuration.md tools/mkman_ini.py
	@mkdir -p $(dir $@)
	python3 tools/mkman_ini.py docs/configuration.md $(VERSION) "$$(LC_ALL=C date -u -d @$(MAN_EPOCH) '+%B %Y')" > $@

SUBST = sed -e 's|@BINDIR@|$(BINDIR)|g' -e 's|@SBINDIR@|$(SBINDIR)|g' -e 's|@SYSCONFDIR@|$(SYSCONFDIR)|g' \
            -e 's|@DATADIR@|$(DATADIR)|g'

install: programs man ## install under DESTDIR/PREFIX: programs, man pages, example configs, web files, DBC, systemd units
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(SBINDIR) $(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(MANDIR)/man5 \
	    $(DESTDIR)$(MANDIR)/man8 $(DESTDIR)$(SYSCONFDIR)/towadvisor $(DESTDIR)$(SYSCONFDIR)/default \
	    $(DESTDIR)$(DATADIR)/web $(DESTDIR)$(DATADIR)/examples $(DESTDIR)$(UNITDIR)
	install -m 755 $(MAN1:%=$(BUILD)/bin/%) $(DESTDIR)$(BINDIR)
	install -m 755 $(BUILD)/bin/towadvd $(DESTDIR)$(SBINDIR)
	install -m 644 $(MAN1:%=$(BUILD)/man/%.1) $(DESTDIR)$(MANDIR)/man1
	install -m 644 $(BUILD)/man/towadvd.8 $(DESTDIR)$(MANDIR)/man8
	install -m 644 $(BUILD)/man/towadvisor.ini.5 $(DESTDIR)$(MANDIR)/man5
	install -m 644 examples/sortie.ini examples/loadcell.ini examples/lateral.ini $(DESTDIR)$(SYSCONFDIR)/towadvisor
	install -m 644 web/index.html web/towview.js web/towview.css $(DESTDIR)$(DATADIR)/web
	install -m 644 hal/towadvisor.dbc hal/linux/systemd/80-can0.network $(DESTDIR)$(DATADIR)
	install -m 644 examples/sortie.log examples/*.scn $(DESTDIR)$(DATADIR)/examples
	for u in $(UNITS); do $(SUBST) hal/linux/systemd/$$u.in > $(DESTDIR)$(UNITDIR)/$$u; chmod 644 $(DESTDIR)$(UNITDIR)/$$u; done
	$(SUBST) hal/linux/systemd/towview.default.in > $(DESTDIR)$(SYSCONFDIR)/default/towview

# ---- arm64 (Debian's cross compiler and the :arm64 libraries) ----
# -ffp-contract=off everywhere: aarch64 fuses a*b+c into one rounding
# (FMA), which the x86-64 build never does; the core's -std=c99 already
# means off, the host code's gnu11 would mean fast
cross-arm64: ## the daemon and host tools for arm64 in build-arm64/ (gcc-aarch64-linux-gnu; bit-exact with x86-64)
	$(MAKE) -j$(JOBS) BUILD=build-arm64 CC=aarch64-linux-gnu-gcc EXTRA_CFLAGS=-ffp-contract=off programs bit-builds \
	    build-arm64/tests/notify_listen

deb: ## the Debian package from the committed tree (debian/, dpkg-buildpackage) in BUILD/deb, lintian-checked
	rm -rf $(BUILD)/deb && mkdir -p $(BUILD)/deb/towadvisor-$(VERSION)
	git archive HEAD | tar -x -C $(BUILD)/deb/towadvisor-$(VERSION)
	cd $(BUILD)/deb/towadvisor-$(VERSION) && dpkg-buildpackage -us -uc -b -j$(JOBS) > ../build.log 2>&1 || { tail -30 ../build.log; exit 1; }
	lintian --fail-on error $(BUILD)/deb/towadvisor_$(VERSION)_*.changes | tee $(BUILD)/deb/lintian.txt
	ls -l $(BUILD)/deb/*.deb

# ---- reliability ----
FUZZ_SECONDS ?= 600
FUZZ_NAMES := frames candump csv ini asc trc blf sqlite zlog slcan
export FUZZ_NAMES
FUZZ_BINS := $(FUZZ_NAMES:%=$(BUILD)/fuzz/fuzz_%)
FUZZ_CFLAGS := -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all $(FW_DEFS) $(INC) $(DEPFLAGS)
FUZZ_OBJ := $(patsubst %.c,$(BUILD)/fuzz/obj/%.o,$(FW_SRC) $(HOST_SRC) host_sim/support/tow_assert.c tests/unit/ref_candump.c \
              hal/tow_slcan.c)

$(BUILD)/fuzz/obj/%.o: %.c
	@mkdir -p $(dir $@)
	clang $(FUZZ_CFLAGS) -c $< -o $@

$(BUILD)/fuzz/fuzz_%: $(BUILD)/fuzz/obj/tests/fuzz/fuzz_%.o $(FUZZ_OBJ)
	clang $(FUZZ_CFLAGS) $^ -lm $(LOG_LIBS) -o $@

fuzz-bins: $(FUZZ_BINS)

fuzz: $(FUZZ_BINS) ## each fuzzer for FUZZ_SECONDS (600)
	sh tests/fuzz/test_fuzz.sh $(BUILD) $(FUZZ_SECONDS)

lint: ## clang-tidy and cppcheck on firmware/, hal/, the INI loader, the log readers and the lumped model
	sh tests/host/test_lint.sh

# Under the sanitizers test_box_limits_dense takes 2 cases instead of 4
# (its exact reference, ref_advise at 275 samples a case, is its time); the
# suite runs as two shards at once, one a core.
asan: ## the host suite under AddressSanitizer + UndefinedBehaviorSanitizer
	$(MAKE) -j$(JOBS) BUILD=build-asan EXTRA_CFLAGS="$(SAN)" all
	SKIP_TARGET=1 SKIP_VCAN=1 SKIP_RELIABILITY=1 SKIP_PURITY=1 SKIP_DISPLAY=1 SKIP_DEPLOY=1 TOW_BOX_LIMIT_CASES=2 \
	    TOW_IDENT_QUICK=1 TOW_TOWID_SEEDS=2 TOW_FLY_SEEDS=1 SHARDS=2 \
	    sh tests/run_all.sh build-asan

coverage: ## gcov line and branch coverage of firmware/ from the unit tests
	rm -rf build-cov
	$(MAKE) BUILD=build-cov EXTRA_CFLAGS="--coverage -O0" all
	sh tests/bench/coverage.sh build-cov

clean: ## remove every build directory
	rm -rf $(BUILD) build-asan build-cov build-arm64 build-deb

-include $(shell find $(BUILD) -name '*.d' -type f -not -path '*/vm*' 2>/dev/null)
