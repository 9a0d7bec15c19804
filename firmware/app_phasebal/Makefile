# app_phasebal: out-of-tree Crazyflie app (see README.md).
#
#   make CRAZYFLIE_BASE=/path/to/crazyflie-firmware        -> build/cf2.bin
#   make CRAZYFLIE_BASE=/path/to/crazyflie-firmware cload  -> flash over the radio
#   make arm-check    -> compile every app source for the Cortex-M4F with the
#                        firmware's flags against host/include (declarations of
#                        the firmware API), -Werror, and check that no object
#                        needs a double-precision helper. Needs no firmware checkout.

APP_DIR := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
PROTOCOL_DIR := $(abspath $(APP_DIR)/../../protocol)

APP_SOURCES := app_phasebal.c mission_fsm.c mission_link.c peer_table.c wire_codec.c \
               pb_math.c pb_status.c curve.c phase_law.c

# The flags and the forbidden-symbol list live once, in tools/arm_check.py.
ARM_INCLUDES := -I $(APP_DIR)/host/include -I $(PROTOCOL_DIR)/c -I $(PROTOCOL_DIR)/generated/c

.PHONY: arm-check
arm-check:
	@python3 $(APP_DIR)/../../tools/arm_check.py $(ARM_INCLUDES) $(addprefix $(APP_DIR)/src/,$(APP_SOURCES))

ifeq ($(filter arm-check,$(MAKECMDGOALS)),)
# Firmware build: a crazyflie-firmware checkout (tag 2026.08 or later).
CRAZYFLIE_BASE ?= ../../../crazyflie-firmware
OOT_CONFIG := $(APP_DIR)/app-config
EXTRA_CFLAGS += -I$(PROTOCOL_DIR)/c -I$(PROTOCOL_DIR)/generated/c
include $(CRAZYFLIE_BASE)/tools/make/oot.mk
endif
