# cortex_m4f.mk - the MCU the firmware core is built and budgeted for
# (MCU ?= cortex_m4f in the Makefile includes this): compiler, flags,
# linker script, emulator, and the budgets every check reads from here.
MCU_CC      := arm-none-eabi-gcc
MCU_SIZE    := arm-none-eabi-size
MCU_NM      := arm-none-eabi-nm
MCU_ARCH    := -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
MCU_LDSCRIPT := linker/cortex_m4f.ld
# the self-test's image runs here (semihosting: output and exit status)
MCU_QEMU    := qemu-system-arm -M mps2-an386 -nographic -semihosting -kernel
MCU_NAME    := Cortex-M4F
# budgets (bytes): flash for code + tables, the core's .data + .bss, the
# deepest stack of any entry point
BUDGET_FLASH := 65536
BUDGET_RAM   := 2048
BUDGET_STACK := 1024
