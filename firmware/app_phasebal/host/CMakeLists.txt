# Host build of the Crazyflie app: the app's own sources, unchanged, over the
# host platform layer (host/src/host_platform.c implements the firmware API
# subset declared in host/include/). One loaded copy of libphasebal_app.so is
# one simulated Crazyflie (ground/phasebal/swarm loads a private copy per drone).
set(APP_SRC ${CMAKE_CURRENT_SOURCE_DIR}/../src)
set(PROTOCOL_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../../protocol)

add_library(phasebal_app SHARED
  ${APP_SRC}/app_phasebal.c
  ${APP_SRC}/mission_fsm.c
  ${APP_SRC}/mission_link.c
  ${APP_SRC}/peer_table.c
  ${APP_SRC}/wire_codec.c
  ${APP_SRC}/pb_math.c
  ${APP_SRC}/pb_status.c
  ${APP_SRC}/curve.c
  ${APP_SRC}/phase_law.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/host_platform.c
)
target_compile_definitions(phasebal_app PRIVATE PB_HOST_PLATFORM)
target_include_directories(phasebal_app PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_SOURCE_DIR}/src
  ${APP_SRC}
  ${PROTOCOL_DIR}/c
  ${PROTOCOL_DIR}/generated/c
)
find_package(Threads REQUIRED)
target_link_libraries(phasebal_app PRIVATE Threads::Threads m)
install(TARGETS phasebal_app LIBRARY DESTINATION phasebal)
# Next to the other libraries at the top of the build tree (tools/dev_build.sh
# collects libphasebal_*.so from there).
set_target_properties(phasebal_app PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
