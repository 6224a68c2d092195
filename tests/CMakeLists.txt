find_package(Catch2 2 REQUIRED)
find_package(rapidcheck REQUIRED)
include(Catch)

# In an optimized tree the tests are compiled at -O1: test_visible_region.cpp
# took 39 s of CPU at -O1 against 62 s at -O3, and make test compiles far
# longer than it runs. The CLI tests and the demo still run the -O3 library
# (docs/build-time.md). The precompiled header needs the same flag.
set(NVIS_TEST_OPTIMIZATION "-O1" CACHE STRING "Optimization flag of the tests in optimized trees (empty: the build type's)")
function(nvis_test_optimization target)
  if(NVIS_TEST_OPTIMIZATION AND CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo|MinSizeRel)$")
    target_compile_options(${target} PRIVATE ${NVIS_TEST_OPTIMIZATION})
  endif()
endfunction()

add_library(nvis_test_main STATIC catch_main.cpp)
target_link_libraries(nvis_test_main PUBLIC Catch2::Catch2)
nvis_test_optimization(nvis_test_main)

# Parsing Catch2 and the kernels (CGAL, GMP, Boost) cost each test that
# includes both 2 to 4 s of CPU, in both trees of make test; they are
# precompiled once per tree instead (docs/build-time.md). A test gets the
# header only if its source includes both, so none sees a header it did not
# ask for; GCC refuses a header built with other flags and parses as before.
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/nvis_test_pch.cpp CONTENT "// holds the tests' precompiled header\n")
add_library(nvis_test_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/nvis_test_pch.cpp)
target_link_libraries(nvis_test_pch PRIVATE nvis::nvis Catch2::Catch2)
target_precompile_headers(nvis_test_pch PRIVATE <catch2/catch.hpp> <nvis/kernels/kernels.hpp>)
nvis_warnings(nvis_test_pch)
nvis_test_optimization(nvis_test_pch)

# A [slow] test's ctest timeout: 900 s in Release; the sanitizer tree, where
# they run only in make test-nightly at -O0, takes the nightly's.
set(NVIS_SLOW_TEST_TIMEOUT 900 CACHE STRING "ctest timeout in seconds of each [slow] test")

# Every tests/test_*.cpp is one executable (short rebuilds on two cores);
# its test cases are registered with ctest one by one. A test case tagged
# [slow] is left out of the sanitizer run, which takes the label "fast".
file(GLOB NVIS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src IN LISTS NVIS_TEST_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  # The renderer's tests need its library (apps/shadows: Embree, TBB, OBJ).
  if(name MATCHES "^test_(scene|shading|shadows)" AND NOT TARGET nvis_shadows)
    continue()
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE nvis::nvis nvis_instances nvis_testing nvis_test_main rapidcheck)
  if(name MATCHES "^test_(scene|shading|shadows)")
    target_link_libraries(${name} PRIVATE nvis_shadows)
    target_compile_definitions(${name} PRIVATE NVIS_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
    add_dependencies(${name} nvis_scenes)
  endif()
  # The polytope ops' protocol test calls the query library directly.
  if(name STREQUAL "test_polytope_query")
    target_link_libraries(${name} PRIVATE nvis_query)
  endif()
  # The PPL oracle links the Parma Polyhedra Library, as bench/ does.
  if(name STREQUAL "test_ppl_oracle")
    target_link_libraries(${name} PRIVATE ppl gmpxx gmp)
  endif()
  # The visibility oracle runs the fuzz harness's scene generators; the
  # fuzz report's test, its scene checks; the generators' own test, them.
  if(name MATCHES "^test_(visibility_oracle|fuzz_report|fuzz_generators)$")
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
  endif()
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  nvis_warnings(${name})
  nvis_test_optimization(${name})
  file(STRINGS ${src} pch_includes REGEX "^#include [<\"](catch2/catch|nvis/kernels/kernels)\\.hpp[>\"]")
  list(LENGTH pch_includes pch_count)
  if(pch_count EQUAL 2)
    target_precompile_headers(${name} REUSE_FROM nvis_test_pch)
  endif()
  catch_discover_tests(${name} TEST_SPEC "~[slow]~[open]" PROPERTIES LABELS "fast" TIMEOUT 600)
  catch_discover_tests(${name} TEST_SPEC "[slow]~[open]" TEST_SUFFIX " (slow)" PROPERTIES LABELS "slow" TIMEOUT ${NVIS_SLOW_TEST_TIMEOUT})
endforeach()

# Extra test directories (CLI protocol tests, the installed-package consumer).
file(GLOB NVIS_TEST_SUBDIRS CONFIGURE_DEPENDS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(f IN LISTS NVIS_TEST_SUBDIRS)
  get_filename_component(dir ${f} DIRECTORY)
  add_subdirectory(${dir})
endforeach()
