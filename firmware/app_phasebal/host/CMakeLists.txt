# Host build of the Crazyflie app: the app's own sources, unchanged, over the
# host platform layer (host/src/host_*.c implement the firmware API subset
# declared in host/include/). One loaded copy of libphasebal_app.so is one
# simulated Crazyflie (ground/phasebal/swarm loads a private copy per drone).
set(APP_SRC ${CMAKE_CURRENT_SOURCE_DIR}/../src)
set(PROTOCOL_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../../protocol)

# The app's sources: the one list in src/Kbuild (`obj-y += NAME.o`), the same
# lines the firmware build and arm-check take.
file(STRINGS ${APP_SRC}/Kbuild APP_KBUILD_LINES REGEX "^obj-y[ \t]*\\+=")
set(APP_SOURCES)
foreach(line IN LISTS APP_KBUILD_LINES)
  if(NOT line MATCHES "^obj-y[ \t]*\\+=[ \t]*([A-Za-z0-9_]+)\\.o[ \t]*$")
    message(FATAL_ERROR "src/Kbuild: '${line}': write one `obj-y += NAME.o` per line")
  endif()
  list(APPEND APP_SOURCES ${APP_SRC}/${CMAKE_MATCH_1}.c)
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${APP_SRC}/Kbuild)

# The host platform layer: one file per firmware module it stands for (the
# table in ../README.md); src/host_state.h holds the state they share and
# src/host_exports.h the simulation's entry points.
set(HOST_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/host_param.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/host_log.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/host_freertos.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/host_console.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/host_radiolink.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/host_app_channel.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/host_commander.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/host_high_level.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/host_trajectory.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/host_stabilizer.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/host_estimator.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/host_positioning.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/host_pm.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/host_supervisor.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/host_exports.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/host_judge.c
)

add_library(phasebal_app SHARED
  ${APP_SOURCES}
  ${HOST_SOURCES}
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
