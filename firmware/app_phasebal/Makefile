# app_phasebal: out-of-tree Crazyflie app (see README.md).
#
#   make CRAZYFLIE_BASE=/path/to/crazyflie-firmware -j2        -> build/cf2.bin in this folder
#   make -C firmware/app_phasebal CRAZYFLIE_BASE=/path/... -j2 (the same, from the repository root)
#   make CRAZYFLIE_BASE=/path/to/crazyflie-firmware cload      -> flash build/cf2.bin over the radio
#   make arm-check    -> compile every app source for the Cortex-M4F with the
#                        firmware's flags against host/include (declarations of
#                        the firmware API), -Werror, and check that no object
#                        needs a double-precision helper. Needs no firmware checkout.
#   make sources      -> print the app's sources (the one list, src/Kbuild)
#
# The default goal is the firmware build (`all`), whatever the folder make is
# started from: every path below comes from this Makefile's own location.

APP_DIR := $(patsubst %/,%,$(abspath $(dir $(lastword $(MAKEFILE_LIST)))))
PROTOCOL_DIR := $(abspath $(APP_DIR)/../../protocol)

.DEFAULT_GOAL := all

# The one list of the app's sources is src/Kbuild (`obj-y += NAME.o`, one per
# line): Kbuild builds exactly those, and arm-check and the host build
# (host/CMakeLists.txt) read the same lines.
APP_SOURCES := $(patsubst %.o,%.c,$(shell sed -n 's/^obj-y[[:space:]]*+=[[:space:]]*\([A-Za-z0-9_]*\.o\)[[:space:]]*$$/\1/p' $(APP_DIR)/src/Kbuild))

# The flags and the forbidden-symbol list live once, in tools/arm_check.py.
ARM_INCLUDES := -I $(APP_DIR)/host/include -I $(PROTOCOL_DIR)/c -I $(PROTOCOL_DIR)/generated/c

.PHONY: arm-check sources
arm-check:
	@python3 $(APP_DIR)/../../tools/arm_check.py $(ARM_INCLUDES) $(addprefix $(APP_DIR)/src/,$(APP_SOURCES))

sources:
	@echo $(APP_SOURCES)

# Goals that need no firmware checkout.
LOCAL_GOALS := arm-check sources
ifneq ($(filter-out $(LOCAL_GOALS),$(or $(MAKECMDGOALS),$(.DEFAULT_GOAL))),)
# Firmware build: a crazyflie-firmware checkout (tag 2026.08 or later), an
# absolute path or one relative to this folder. The default is a checkout
# next to this repository.
CRAZYFLIE_BASE ?= $(APP_DIR)/../../../crazyflie-firmware
override CRAZYFLIE_BASE := $(abspath $(CRAZYFLIE_BASE))
ifeq ($(wildcard $(CRAZYFLIE_BASE)/tools/make/oot.mk),)
$(error CRAZYFLIE_BASE=$(CRAZYFLIE_BASE) is not a crazyflie-firmware checkout (no tools/make/oot.mk): clone crazyflie-firmware (tag 2026.08 or later, with --recursive) and pass CRAZYFLIE_BASE=/absolute/path/to/it)
endif
# oot.mk would take the app folder from $(PWD), the shell's folder, which is
# not this one under `make -C`.
OOT := $(APP_DIR)
OOT_CONFIG := $(APP_DIR)/app-config
include $(CRAZYFLIE_BASE)/tools/make/oot.mk
endif
