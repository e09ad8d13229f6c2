cmake_minimum_required(VERSION 3.18)
project(ascent VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(yaml-cpp REQUIRED)   # Debian's 0.7 exports the target as plain `yaml-cpp`
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(NLopt REQUIRED)     # libnlopt-dev: the optimiser's SLSQP (solve/nlp_solvers.h)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)  # coinor-libipopt-dev: the optimiser's IPOPT

add_compile_options(-Wall -Wextra -Wpedantic)

# CI's second build: every target, tests included, under AddressSanitizer and UBSan; any UB is
# fatal (no recover), so a test that triggers it fails instead of printing and passing.
option(ASCENT_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
# The libFuzzer target tests/fuzz (clang only). Everything is then built with coverage
# instrumentation and ASan + UBSan too, so the fuzzer sees into ascent_core and the same build
# runs the whole suite under the sanitizers.
option(ASCENT_FUZZ "Build the libFuzzer target tests/fuzz (needs clang)" OFF)
if(ASCENT_SANITIZE OR ASCENT_FUZZ)
  set(ASCENT_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${ASCENT_SANITIZER_FLAGS})
  add_link_options(${ASCENT_SANITIZER_FLAGS})
endif()
if(ASCENT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ASCENT_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Everything but main() is a library, so the tests and the benchmarks link the same code.
file(GLOB_RECURSE ASCENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM ASCENT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
add_library(ascent_core STATIC ${ASCENT_SOURCES})
target_include_directories(ascent_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(ascent_core PUBLIC ASCENT_VERSION="${PROJECT_VERSION}")
target_link_libraries(ascent_core PUBLIC yaml-cpp fmt::fmt CLI11::CLI11 NLopt::nlopt PkgConfig::IPOPT)

add_executable(ascent src/main.cpp)
target_link_libraries(ascent PRIVATE ascent_core)

# `cmake --install build --prefix PREFIX`: PREFIX/bin/ascent, and the shipped missions (with the
# schema their first line points editors at) in PREFIX/share/ascent, where `ascent study` finds
# its default missions from any working directory. The binary finds that folder relative to
# itself, so the prefix can move after installation. Nothing else is read at run time.
include(GNUInstallDirs)
install(TARGETS ascent RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY missions schemas DESTINATION ${CMAKE_INSTALL_DATADIR}/ascent)
file(RELATIVE_PATH ASCENT_DATA_FROM_BIN /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_DATADIR}/ascent)
set_source_files_properties(src/cli/default_missions.cpp PROPERTIES
  COMPILE_DEFINITIONS ASCENT_DATA_FROM_BIN="${ASCENT_DATA_FROM_BIN}")

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
