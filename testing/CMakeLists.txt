# What the tests, the benchmarks and the fuzz harness share: input
# generators, known-answer scenes, independent judges and validators, the
# non-minimal polytope baseline. Header-only, never installed: it is not
# part of the library a consumer links.
add_library(nvis_testing INTERFACE)
target_include_directories(nvis_testing INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nvis_testing INTERFACE nvis::nvis)
