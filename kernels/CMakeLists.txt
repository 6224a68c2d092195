# The arithmetic kernels: header-only, the lowest layer.
add_library(nvis_kernels INTERFACE)
add_library(nvis::kernels ALIAS nvis_kernels)
target_include_directories(nvis_kernels INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(nvis_kernels INTERFACE cxx_std_20)
target_compile_options(nvis_kernels INTERFACE -frounding-math -ffp-contract=off)
target_link_libraries(nvis_kernels INTERFACE CGAL::CGAL Boost::headers nvis::gmpxx nvis::gmp nvis::mpfr)
set_target_properties(nvis_kernels PROPERTIES EXPORT_NAME kernels)
