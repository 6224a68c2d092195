find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(nvis_test_main STATIC catch_main.cpp)
target_link_libraries(nvis_test_main PUBLIC Catch2::Catch2)

# One executable per test file keeps rebuilds short on two cores.
function(nvis_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE nvis::nvis nvis_test_main ${ARGN})
  nvis_warnings(${name})
  catch_discover_tests(${name} PROPERTIES LABELS "fast")
endfunction()

nvis_test(test_algebra)
nvis_test(test_kernels)
nvis_test(test_face)
