cmake_minimum_required(VERSION 3.20)
project(PVR VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the renderer is useless at -O0.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Before the dependencies: some package configs define BUILD_TESTING themselves.
include(CTest)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(PvrDependencies)

add_compile_options(-Wall -Wextra)

# PVR is built where it runs (scripts/build.sh), so by default it uses the
# machine's whole instruction set: about 35% faster ray casting with AVX2/FMA.
# Turn off for a binary that must run on other x86-64 machines.
option(PVR_NATIVE_ARCH "Compile for the building machine's CPU (-march=native)" ON)
if(PVR_NATIVE_ARCH)
  add_compile_options(-march=native)
endif()

# ASan + UBSan, halting at the first report: the build the crash regressions and
# the fuzzers' findings are checked in (scripts/sanitize.sh).
option(PVR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(PVR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(src)
add_subdirectory(pvrsh)

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
