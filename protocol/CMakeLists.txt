# Host build of the wire codec: libphasebal_protocol.so, loaded by the tests
# through ctypes (the ground station itself uses the generated Python codec).
# The drone builds c/pb_wire.c with the firmware flags through the app's Kbuild.
add_library(phasebal_protocol SHARED
  ${CMAKE_CURRENT_SOURCE_DIR}/c/pb_wire.c
  ${CMAKE_CURRENT_SOURCE_DIR}/c/pb_wire_host_abi.c
)
target_include_directories(phasebal_protocol PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/c
  ${CMAKE_CURRENT_SOURCE_DIR}/generated/c
  ${APP_DIR}/src
)
install(TARGETS phasebal_protocol LIBRARY DESTINATION phasebal)
