cmake_minimum_required(VERSION 3.25)
project(vdt VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The exact predicates' filters are inline (src/core/exact/predicates_filters.h)
# and their error bounds assume every operation rounded on its own: no
# multiply-add contracted anywhere (GCC contracts by default in GNU modes and
# clang in all modes once FMA is enabled, e.g. -march=native).
add_compile_options(-ffp-contract=off)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VDT_WERROR "Treat warnings in vdt's own targets as errors" OFF)
option(VDT_BUILD_TESTS "Build the tests" ON)
option(VDT_BUILD_BENCH "Build the benchmarks (needs CGAL)" ON)
# A sanitizer build, e.g. -DVDT_SANITIZE=thread (data races in the worker and
# the background geometry builder) or address,undefined; scripts/sanitize.sh.
set(VDT_SANITIZE "" CACHE STRING "Sanitizers to build everything with (-fsanitize=...), empty for none")
if(VDT_SANITIZE)
  # No -g here: the build type says how much debug information (scripts/
  # sanitize.sh: RelWithDebInfo at -O1 -g1, line tables for the reports).
  add_compile_options(-fsanitize=${VDT_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${VDT_SANITIZE})
endif()

# libFuzzer harnesses for the file readers (fuzz/, scripts/fuzz.sh): clang
# only. Everything is built with ASan + UBSan and libFuzzer's coverage
# instrumentation, so that the readers in vdt_core are what the fuzzer sees.
option(VDT_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang; -fsanitize=fuzzer,address,undefined)" OFF)
if(VDT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VDT_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  # clang's -Wconversion also warns of sign conversions, which GCC (the
  # project's compiler) leaves out; they would bury what matters here.
  add_compile_options(-Wno-sign-conversion)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings for the project's own targets only (third-party headers are SYSTEM).
add_library(vdt_warnings INTERFACE)
target_compile_options(vdt_warnings INTERFACE -Wall -Wextra -Wshadow -Wconversion)
if(VDT_WERROR)
  target_compile_options(vdt_warnings INTERFACE -Werror)
endif()

find_package(OpenMesh REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(glm REQUIRED)

add_subdirectory(src/core)
add_subdirectory(src/optim)
add_subdirectory(src/ui)
add_subdirectory(src/render)
add_subdirectory(src/app)

if(VDT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VDT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(VDT_FUZZ)
  add_subdirectory(fuzz)
endif()
