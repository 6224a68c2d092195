# Every bench/bench_*.cpp is one Google Benchmark executable linked to
# nvis::nvis. A file says which extra libraries it needs in a comment line
#   // bench-link: ppl gmpxx gmp
# and, by name, bench_ppl_*.cpp gets PPL and bench_cdd_*.cpp gets cddlib
# without one. CGAL's Epick_d (the anchor of the predicate benchmarks) needs
# Eigen3: a file that uses it gets NVIS_HAVE_EIGEN3 when Eigen3 is present.
find_package(benchmark REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 3.1 QUIET NO_MODULE)
if(Eigen3_FOUND)
  include(CGAL_Eigen3_support)
endif()

file(GLOB NVIS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src IN LISTS NVIS_BENCH_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE nvis::nvis nvis_instances nvis_testing benchmark::benchmark CLI11::CLI11)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  nvis_warnings(${name})
  # The small-query and tail benchmarks draw the fuzz harness's scenes.
  if(name STREQUAL "bench_small_queries" OR name STREQUAL "bench_query_p99")
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
  endif()

  set(libs "")
  if(name MATCHES "^bench_ppl_")
    list(APPEND libs ppl gmpxx gmp)
  elseif(name MATCHES "^bench_cdd_")
    list(APPEND libs cddgmp gmp)
  endif()
  file(STRINGS ${src} link_lines REGEX "^// bench-link:")
  foreach(line IN LISTS link_lines)
    string(REGEX REPLACE "^// bench-link:[ ]*" "" extra "${line}")
    separate_arguments(extra)
    list(APPEND libs ${extra})
  endforeach()
  if(libs)
    target_link_libraries(${name} PRIVATE ${libs})
  endif()
  if(TARGET CGAL::Eigen3_support)
    target_link_libraries(${name} PRIVATE CGAL::Eigen3_support)
    target_compile_definitions(${name} PRIVATE NVIS_HAVE_EIGEN3=1)
  endif()
endforeach()

# Programs that are not Google Benchmarks (the stability sweep, the bit-growth
# measurement) are listed in their own directory.
add_subdirectory(stability)
