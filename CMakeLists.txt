# Host build of the phasebal C sources: the shared library that the Python
# package loads through ctypes. The same sources build for the Crazyflie
# through firmware/app_phasebal/Makefile (arm-none-eabi, firmware flags).
cmake_minimum_required(VERSION 3.18)
project(phasebal LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wdouble-promotion -Werror)

set(APP_DIR ${CMAKE_CURRENT_SOURCE_DIR}/firmware/app_phasebal)

# The control core: curve geometry, phase tables, the law (drone code).
set(PHASEBAL_CORE_SOURCES
  ${APP_DIR}/src/pb_math.c
  ${APP_DIR}/src/pb_status.c
  ${APP_DIR}/src/curve.c
  ${APP_DIR}/src/phase_law.c
)

# Core + host-only unicycle simulator, loaded by phasebal.core.
add_library(phasebal_core SHARED ${PHASEBAL_CORE_SOURCES} ${APP_DIR}/sim/unicycle_swarm.c ${APP_DIR}/sim/host_abi.c)
target_include_directories(phasebal_core PRIVATE ${APP_DIR}/src ${APP_DIR}/sim)
target_link_libraries(phasebal_core PRIVATE m)
install(TARGETS phasebal_core LIBRARY DESTINATION phasebal)

# The wire protocol's C codec (generated from protocol/), if present.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/protocol/CMakeLists.txt)
  add_subdirectory(protocol)
endif()
add_subdirectory(firmware/app_phasebal/host)
