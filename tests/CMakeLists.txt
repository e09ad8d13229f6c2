find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest executable per folder of C++ tests, so each area builds and runs on its own.
foreach(area unit regression)
  file(GLOB_RECURSE area_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  if(area_sources)
    add_executable(ascent_${area}_tests ${area_sources})
    target_link_libraries(ascent_${area}_tests PRIVATE ascent_core GTest::gtest_main)
    target_include_directories(ascent_${area}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
    # Tests build result records as aggregates and leave the trailing members that do not matter
    # to them (a failed trial's reason, a goal's written unit) to their default member
    # initializers, which C++ guarantees; -Wextra would flag every such brace list.
    target_compile_options(ascent_${area}_tests PRIVATE -Wno-missing-field-initializers)
    target_compile_definitions(ascent_${area}_tests PRIVATE
      ASCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      ASCENT_BINARY="$<TARGET_FILE:ascent>")
    add_dependencies(ascent_${area}_tests ascent)
    gtest_discover_tests(ascent_${area}_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
  endif()
endforeach()

# Throughput benchmarks: built, smoke-run only (tests/bench/CMakeLists.txt).
add_subdirectory(bench)

# Tests that drive the installed shape of the tool from outside: the CLI, the schema, the missions.
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cmake)
foreach(script ${cli_tests})
  include(${script})
endforeach()

# The libFuzzer target and its two ctests (label fuzz): a fixed, repeatable pass and the corpus.
if(ASCENT_FUZZ)
  add_subdirectory(fuzz)
endif()
