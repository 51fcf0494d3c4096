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
CFLAGS_FW := $(FW_STRICT) -O2 -g
CFLAGS_HOST := -std=gnu11 -Wall -Wextra -Wshadow -Werror -O2 -g
SAN     := -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
INC     := -Ifirmware -Ihost_sim -Ihal

FW_SRC  := firmware/tow_math.c firmware/tow_config.c firmware/tow_table.c firmware/tow_wire_table.c \
           firmware/tow_chain.c firmware/tow_stability.c firmware/tow_advisor.c
FW_OBJ  := $(FW_SRC:%.c=$(BUILD)/%.o)
FW_LIB  := $(BUILD)/libtowfw.a
EXACT_SRC := host_sim/tx_exact.c host_sim/tx_advise.c
EXACT_OBJ := $(EXACT_SRC:%.c=$(BUILD)/%.o)

TEST_NAMES := test_paper test_table test_advisor test_config
TEST_BINS  := $(TEST_NAMES:%=$(BUILD)/tests/%)

.PHONY: all test tables check-tables bench clean purity deps
all: $(FW_LIB) $(BUILD)/bin/towgen $(TEST_BINS)

$(BUILD)/firmware/%.o: firmware/%.c firmware/*.h
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_FW) -Ifirmware -c $< -o $@

$(FW_LIB): $(FW_OBJ)
	ar rcs $@ $^

$(BUILD)/host_sim/%.o: host_sim/%.c host_sim/*.h firmware/*.h
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_HOST) $(INC) -c $< -o $@

$(BUILD)/bin/towgen: host_sim/towgen.c $(BUILD)/host_sim/tx_exact.o
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_HOST) $(INC) $^ -lm -o $@

# The committed table is what the firmware builds from; `make tables` rewrites it.
tables: $(BUILD)/bin/towgen
	$(BUILD)/bin/towgen > firmware/tow_wire_table.c

$(BUILD)/tests/%: tests/%.c $(EXACT_OBJ) $(FW_LIB)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_HOST) $(INC) $< $(EXACT_OBJ) $(FW_LIB) -lcmocka -lm -o $@

# Debian packages the tests need (CI and a fresh machine: .ci/run calls this).
deps:
	sh tests/install_deps.sh

test: all
	sh tests/run_all.sh $(BUILD)

bench: $(BUILD)/bench/bench_update
	sh tests/bench.sh $(BUILD)

$(BUILD)/bench/bench_update: tests/bench_update.c $(EXACT_OBJ) $(FW_LIB)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_HOST) $(INC) $< $(EXACT_OBJ) $(FW_LIB) -lm -o $@

clean:
	rm -rf $(BUILD)
