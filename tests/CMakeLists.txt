# rga tests. Everything is found by GLOB (CONFIGURE_DEPENDS), so adding a file
# is enough; no one needs to edit this file to add a test:
#
#   tests/test_*.cpp     Catch2 unit tests, one executable per file    label unit
#   tests/static/*.cpp   static_assert-only files ("if it builds, it passes")
#                                                                     label static
#   tests/fail/*.cpp     compile-fail tests (built with and without
#                        RGA_FAIL_GOOD; `// expect: <regex>` lines)   label fail
#   include/rga/**.hpp   each header compiled alone                   label header
#   tests/consumer/*     find_package / add_subdirectory / pkg-config label consumer
#   tests/support/*.hpp  helpers, included as <support/....hpp>
#
# Every test target links rga_test_support (rga::rga, rga_warnings, tests/ on
# the include path, RGA_SEED_TABLES="<path>", nlohmann_json when found).

find_package(Catch2 REQUIRED)
include(Catch)

# Tests that build a target of this build tree (static, header, fail) run in
# parallel under `ctest -j`. So that they do not all regenerate the build
# system at once after an edit (CONFIGURE_DEPENDS globs, CMakeLists), the
# fixture test "build_system" brings it up to date first.
set(rga_build_cmd "${CMAKE_COMMAND}" --build "${PROJECT_BINARY_DIR}" --config $<CONFIG>)
add_custom_target(rga_build_system_check)
add_test(NAME build_system COMMAND ${rga_build_cmd} --target rga_build_system_check)
set_tests_properties(build_system PROPERTIES FIXTURES_SETUP rga_build_tree)

# rga_add_build_test(<test> <target> [WILL_FAIL])
function(rga_add_build_test test target)
  add_test(NAME ${test} COMMAND ${rga_build_cmd} --target ${target})
  set_tests_properties(${test} PROPERTIES FIXTURES_REQUIRED rga_build_tree)
  if("WILL_FAIL" IN_LIST ARGN)
    set_tests_properties(${test} PROPERTIES WILL_FAIL TRUE)
  endif()
endfunction()

# ---------------------------------------------------------------------------
# Catch2 unit tests
# ---------------------------------------------------------------------------
add_library(rga_catch_main STATIC catch_main.cpp)
target_link_libraries(rga_catch_main PUBLIC Catch2::Catch2)
target_compile_features(rga_catch_main PUBLIC cxx_std_20)

file(GLOB rga_unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src IN LISTS rga_unit_sources)
  get_filename_component(stem "${src}" NAME_WE)
  add_executable(${stem} "${src}")
  target_link_libraries(${stem} PRIVATE rga_test_support rga_catch_main)
  # --warn NoTests: a ctest whose name matches no Catch test case fails
  # instead of passing silently. (Catch2 2.13's discovery splits a test case
  # name at ';', so such names must not contain ';'.)
  catch_discover_tests(${stem}
    TEST_PREFIX "${stem}."
    EXTRA_ARGS --warn NoTests
    PROPERTIES LABELS unit)
endforeach()

# ---------------------------------------------------------------------------
# static_assert tests
#
# The object library is part of ALL, so a failing static_assert breaks the
# build itself: the build is the test. The ctest "static_asserts" re-runs the
# build of that one target, which is instant when it is up to date and
# recompiles whatever changed since, so it passes only if every file compiles
# now (no check on stale object files).
# ---------------------------------------------------------------------------
# The batch transform picks its lane width from the target (16 bytes with SSE2, 64 with
# AVX-512): test it again built for this machine's widest vectors.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native rga_have_march_native)
if(rga_have_march_native)
  add_executable(test_batch_native ${CMAKE_CURRENT_SOURCE_DIR}/test_batch.cpp)
  target_link_libraries(test_batch_native PRIVATE rga_test_support rga_catch_main)
  target_compile_options(test_batch_native PRIVATE -march=native)
  catch_discover_tests(test_batch_native
    TEST_PREFIX "test_batch_native."
    EXTRA_ARGS --warn NoTests
    PROPERTIES LABELS unit)
endif()

file(GLOB rga_static_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/static/*.cpp)
if(rga_static_sources)
  add_library(rga_static_tests OBJECT ${rga_static_sources})
  target_link_libraries(rga_static_tests PRIVATE rga_test_support)
  rga_add_build_test(static_asserts rga_static_tests)
  set_tests_properties(static_asserts PROPERTIES LABELS static)
endif()

# ---------------------------------------------------------------------------
# Each header alone: one generated TU per header under include/rga, which
# includes it twice (the second include checks the include guard / #pragma
# once). Part of ALL, with a ctest like static_asserts.
# ---------------------------------------------------------------------------
file(GLOB_RECURSE rga_headers CONFIGURE_DEPENDS
  RELATIVE "${PROJECT_SOURCE_DIR}/include"
  "${PROJECT_SOURCE_DIR}/include/rga/*.hpp")
set(rga_header_tus)
foreach(hdr IN LISTS rga_headers)
  string(REGEX REPLACE "[/.]" "_" tu "${hdr}")
  set(tu "${CMAKE_CURRENT_BINARY_DIR}/header/${tu}.cpp")
  # file(CONFIGURE) rewrites only when the content changes: no needless rebuilds.
  file(CONFIGURE OUTPUT "${tu}"
    CONTENT "#include <${hdr}>\n#include <${hdr}>\n"
    @ONLY)
  list(APPEND rga_header_tus "${tu}")
endforeach()
if(rga_header_tus)
  add_library(rga_header_tests OBJECT ${rga_header_tus})
  target_link_libraries(rga_header_tests PRIVATE rga_test_support)
  rga_add_build_test(header_tests rga_header_tests)
  set_tests_properties(header_tests PROPERTIES LABELS header)
endif()

# ---------------------------------------------------------------------------
# Compile-fail tests: tests/fail/<stem>.cpp is built twice, outside ALL:
#   fail.<stem>.good  with -DRGA_FAIL_GOOD, must compile (proves the file is
#                     otherwise fine, so the bad variant fails for its reason)
#   fail.<stem>.bad   without it, must not compile. If the file has lines
#                     `// expect: <CMake regex>`, the compiler output must also
#                     match each of them (cmake/expect_compile_error.cmake);
#                     otherwise a plain WILL_FAIL test.
# The files are configure dependencies, so adding or removing an expect line
# re-runs CMake; the regexes themselves are re-read at each test run.
# ---------------------------------------------------------------------------
file(GLOB rga_fail_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fail/*.cpp)
foreach(src IN LISTS rga_fail_sources)
  get_filename_component(stem "${src}" NAME_WE)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${src}")

  add_library(rga_fail_${stem}_good OBJECT EXCLUDE_FROM_ALL "${src}")
  target_compile_definitions(rga_fail_${stem}_good PRIVATE RGA_FAIL_GOOD)
  add_library(rga_fail_${stem}_bad OBJECT EXCLUDE_FROM_ALL "${src}")
  foreach(tgt rga_fail_${stem}_good rga_fail_${stem}_bad)
    target_link_libraries(${tgt} PRIVATE rga_test_support)
  endforeach()

  rga_add_build_test(fail.${stem}.good rga_fail_${stem}_good)
  file(STRINGS "${src}" expect_lines REGEX "^[ \t]*//[ \t]*expect:")
  if(expect_lines)
    add_test(NAME fail.${stem}.bad
      COMMAND "${CMAKE_COMMAND}"
        "-DBUILD_DIR=${PROJECT_BINARY_DIR}"
        "-DTARGET=rga_fail_${stem}_bad"
        "-DCONFIG=$<CONFIG>"
        "-DSOURCE=${src}"
        -P "${PROJECT_SOURCE_DIR}/cmake/expect_compile_error.cmake")
    set_tests_properties(fail.${stem}.bad PROPERTIES FIXTURES_REQUIRED rga_build_tree)
  else()
    rga_add_build_test(fail.${stem}.bad rga_fail_${stem}_bad WILL_FAIL)
  endif()
  set_tests_properties(fail.${stem}.good fail.${stem}.bad PROPERTIES LABELS fail)
endforeach()

# ---------------------------------------------------------------------------
# Consumer tests: rga used the three documented ways from another project.
#   consumer.install        (fixture) cmake --install into a fresh prefix
#   consumer.find_package   find_package(rga 0.1 CONFIG REQUIRED) against it
#   consumer.pkg_config     the installed rga.pc, when pkg-config is present
#   consumer.add_subdirectory  add_subdirectory() of this source tree
# ---------------------------------------------------------------------------
set(rga_consumer_script "${PROJECT_SOURCE_DIR}/cmake/consumer_test.cmake")
set(rga_consumer_dir "${CMAKE_CURRENT_BINARY_DIR}/consumer")
set(rga_consumer_prefix "${rga_consumer_dir}/prefix")
set(rga_consumer_common
  "-DGENERATOR=${CMAKE_GENERATOR}"
  "-DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}"
  "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
  "-DCONFIG=$<CONFIG>"
  "-DBoost_DIR=${Boost_DIR}")

add_test(NAME consumer.install
  COMMAND "${CMAKE_COMMAND}" -DMODE=install
    "-DBUILD_DIR=${PROJECT_BINARY_DIR}"
    "-DPREFIX=${rga_consumer_prefix}"
    "-DCONFIG=$<CONFIG>"
    -P "${rga_consumer_script}")
set_tests_properties(consumer.install PROPERTIES
  FIXTURES_SETUP rga_installed FIXTURES_REQUIRED rga_build_tree LABELS consumer)

add_test(NAME consumer.find_package
  COMMAND "${CMAKE_COMMAND}" -DMODE=cmake ${rga_consumer_common}
    "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer/find_package"
    "-DBINARY_DIR=${rga_consumer_dir}/find_package"
    "-DPREFIX=${rga_consumer_prefix}"
    -P "${rga_consumer_script}")
set_tests_properties(consumer.find_package PROPERTIES
  FIXTURES_REQUIRED rga_installed LABELS consumer)

find_program(RGA_PKG_CONFIG NAMES pkg-config pkgconf)
if(RGA_PKG_CONFIG)
  add_test(NAME consumer.pkg_config
    COMMAND "${CMAKE_COMMAND}" -DMODE=pkg_config
      "-DPKG_CONFIG=${RGA_PKG_CONFIG}"
      "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
      "-DBOOST_INCLUDE_DIR=${Boost_INCLUDE_DIRS}"
      "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer/find_package/main.cpp"
      "-DBINARY_DIR=${rga_consumer_dir}/pkg_config"
      "-DPREFIX=${rga_consumer_prefix}"
      -P "${rga_consumer_script}")
  set_tests_properties(consumer.pkg_config PROPERTIES
    FIXTURES_REQUIRED rga_installed LABELS consumer)
endif()

add_test(NAME consumer.add_subdirectory
  COMMAND "${CMAKE_COMMAND}" -DMODE=cmake ${rga_consumer_common}
    "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer/add_subdirectory"
    "-DBINARY_DIR=${rga_consumer_dir}/add_subdirectory"
    "-DRGA_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    -P "${rga_consumer_script}")
set_tests_properties(consumer.add_subdirectory PROPERTIES LABELS consumer)
