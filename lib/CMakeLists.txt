# The library proper: algebra, line space, faces, polytopes, BSP, visibility.
add_library(nvis INTERFACE)
add_library(nvis::nvis ALIAS nvis)
target_include_directories(nvis INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(nvis INTERFACE nvis_kernels)

# The visibility entry points instantiated once per build tree for the
# project's own programs (lib/instances/nvis/instances.hpp): only when nvis
# is built with them, and not installed.
if(NVIS_BUILD_TESTS OR NVIS_BUILD_APPS OR NVIS_BUILD_BENCH)
  add_library(nvis_instances STATIC instances/instances_n2.cpp instances/instances_n3.cpp
                                    instances/instances_n4.cpp instances/instances_n5.cpp)
  target_include_directories(nvis_instances PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/instances)
  target_link_libraries(nvis_instances PUBLIC nvis)
  nvis_warnings(nvis_instances)
endif()
