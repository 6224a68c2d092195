# The library proper: algebra, line space, faces, polytopes, BSP, visibility.
add_library(nvis INTERFACE)
add_library(nvis::nvis ALIAS nvis)
target_include_directories(nvis INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(nvis INTERFACE nvis_kernels)
