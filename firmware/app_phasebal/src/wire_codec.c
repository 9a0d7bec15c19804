/**
 * @file wire_codec.c
 * The wire codec (protocol/c/pb_wire.c) compiled as a unit of the app, so
 * that the Kbuild of this out-of-tree app, the arm-check and the host
 * library build it from its one source in protocol/ without copying it.
 * The include path (-I protocol/c -I protocol/generated/c) comes from the
 * app's Makefile / CMake target.
 */
#include "pb_wire.c"
