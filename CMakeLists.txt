cmake_minimum_required(VERSION 3.20)
project(rga VERSION 0.1.0 LANGUAGES CXX)

# PROJECT_IS_TOP_LEVEL only exists from CMake 3.21 on.
if(DEFINED PROJECT_IS_TOP_LEVEL)
  set(RGA_IS_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})
elseif(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(RGA_IS_TOP_LEVEL ON)
else()
  set(RGA_IS_TOP_LEVEL OFF)
endif()

# Our own targets are compiled as ISO C++20 (-std=c++20, not gnu++20).
if(RGA_IS_TOP_LEVEL AND NOT DEFINED CMAKE_CXX_EXTENSIONS)
  set(CMAKE_CXX_EXTENSIONS OFF)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# ---------------------------------------------------------------------------
# The library: header-only, C++20, Boost headers (Hana, Preprocessor,
# Multiprecision) as its only dependency.
# ---------------------------------------------------------------------------
find_package(Boost 1.81 REQUIRED)

add_library(rga INTERFACE)
add_library(rga::rga ALIAS rga)
target_compile_features(rga INTERFACE cxx_std_20)
target_include_directories(rga INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rga INTERFACE Boost::headers)

# ---------------------------------------------------------------------------
# Options: everything but the library is on only when rga is the top-level
# project (never when it is pulled in with add_subdirectory/FetchContent).
# ---------------------------------------------------------------------------
find_package(benchmark QUIET)
if(RGA_IS_TOP_LEVEL AND benchmark_FOUND)
  set(RGA_BENCH_DEFAULT ON)
else()
  set(RGA_BENCH_DEFAULT OFF)
endif()

option(RGA_BUILD_TESTS "Build and register the rga tests" ${RGA_IS_TOP_LEVEL})
option(RGA_BUILD_EXAMPLES "Build the rga examples (each is a ctest)" ${RGA_IS_TOP_LEVEL})
option(RGA_BUILD_VERIFY "Build the multiprecision verification programs" ${RGA_IS_TOP_LEVEL})
option(RGA_BUILD_BENCH "Build the google-benchmark binary rga_bench" ${RGA_BENCH_DEFAULT})

# ---------------------------------------------------------------------------
# Targets for the project's own code only (never installed or exported).
# ---------------------------------------------------------------------------
if(RGA_BUILD_TESTS OR RGA_BUILD_EXAMPLES OR RGA_BUILD_VERIFY OR RGA_BUILD_BENCH)
  # Warnings as errors for our own test/example targets, only when top level.
  add_library(rga_warnings INTERFACE)
  if(RGA_IS_TOP_LEVEL)
    target_compile_options(rga_warnings INTERFACE
      $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall -Wextra -Wpedantic -Werror>
      $<$<CXX_COMPILER_ID:MSVC>:/W4 /WX /permissive->
      # GCC 12 gives false -Wrestrict errors inside libstdc++'s std::string
      # at -O2 and above (GCC PR 105329, fixed in 13).
      $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
  endif()

  # Everything a test, verification program or benchmark needs besides rga:
  # warnings, tests/ on the include path (tests/support/*.hpp), the seed tables (test data in
  # the checkout: nothing the project builds or tests reads a path outside it).
  set(RGA_SEED_TABLES_FILE "${PROJECT_SOURCE_DIR}/tests/data/seed-tables.json" CACHE FILEPATH
    "The talk's tables (JSON) the tests check the computed tables against")
  if(NOT EXISTS "${RGA_SEED_TABLES_FILE}")
    message(WARNING "rga: seed tables not found at ${RGA_SEED_TABLES_FILE} "
                    "(set RGA_SEED_TABLES_FILE); tests that read them will fail")
  endif()

  add_library(rga_test_support INTERFACE)
  target_link_libraries(rga_test_support INTERFACE rga::rga rga_warnings)
  target_include_directories(rga_test_support INTERFACE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(rga_test_support INTERFACE
    RGA_SEED_TABLES="${RGA_SEED_TABLES_FILE}")
endif()

if(RGA_BUILD_TESTS OR RGA_BUILD_EXAMPLES OR RGA_BUILD_VERIFY)
  enable_testing()
endif()

foreach(_rga_dir IN ITEMS tests examples verify bench)
  string(TOUPPER "${_rga_dir}" _rga_opt)
  if(RGA_BUILD_${_rga_opt} AND EXISTS "${PROJECT_SOURCE_DIR}/${_rga_dir}/CMakeLists.txt")
    add_subdirectory(${_rga_dir})
  endif()
endforeach()

# Targets compiled at -O1 whatever the build's flags. scripts/test builds clang's pass at -O0
# (clang's warnings do not depend on the optimizer, and -O0 halves its compile time) but
# verify_accuracy evaluates 49 operations on 2000 inputs in 100 digits, minutes at -O0.
set(RGA_OPTIMIZED_TARGETS "" CACHE STRING "Targets compiled at -O1 regardless of the build's -O level")
foreach(_rga_target IN LISTS RGA_OPTIMIZED_TARGETS)
  if(TARGET ${_rga_target})
    target_compile_options(${_rga_target} PRIVATE -O1)
  endif()
endforeach()

# ---------------------------------------------------------------------------
# Install: headers, exported target rga::rga, package config + version file,
# pkg-config file. All architecture-independent (share/).
# ---------------------------------------------------------------------------
set(RGA_INSTALL_CMAKEDIR "${CMAKE_INSTALL_DATADIR}/cmake/rga" CACHE STRING
  "Where rgaConfig.cmake is installed (relative to the prefix)")
set(RGA_INSTALL_PKGCONFIGDIR "${CMAKE_INSTALL_DATADIR}/pkgconfig" CACHE STRING
  "Where rga.pc is installed (relative to the prefix)")

if(EXISTS "${PROJECT_SOURCE_DIR}/include/rga")
  install(DIRECTORY include/rga DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
install(TARGETS rga EXPORT rgaTargets)
install(EXPORT rgaTargets
  NAMESPACE rga::
  FILE rgaTargets.cmake
  DESTINATION ${RGA_INSTALL_CMAKEDIR})

configure_package_config_file(cmake/rgaConfig.cmake.in
  ${PROJECT_BINARY_DIR}/rgaConfig.cmake
  INSTALL_DESTINATION ${RGA_INSTALL_CMAKEDIR})
# Major version 0: SameMajorVersion would let 0.2 satisfy a request for 0.1,
# so the minor version is the compatibility boundary until 1.0.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rgaConfigVersion.cmake
  COMPATIBILITY SameMinorVersion
  ARCH_INDEPENDENT)
install(FILES
  ${PROJECT_BINARY_DIR}/rgaConfig.cmake
  ${PROJECT_BINARY_DIR}/rgaConfigVersion.cmake
  DESTINATION ${RGA_INSTALL_CMAKEDIR})

# rga.pc locates the prefix relative to itself (${pcfiledir}), so it stays
# right for `cmake --install --prefix <elsewhere>`.
file(RELATIVE_PATH RGA_PC_PREFIX_FROM_PCDIR
  "/prefix/${RGA_INSTALL_PKGCONFIGDIR}" "/prefix")
string(REGEX REPLACE "/$" "" RGA_PC_PREFIX_FROM_PCDIR "${RGA_PC_PREFIX_FROM_PCDIR}")
if(IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(RGA_PC_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}")
else()
  set(RGA_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
configure_file(cmake/rga.pc.in ${PROJECT_BINARY_DIR}/rga.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/rga.pc DESTINATION ${RGA_INSTALL_PKGCONFIGDIR})
