# nvis as a CMake package: find_package(nvis CONFIG REQUIRED), then
# target_link_libraries(app PRIVATE nvis::nvis). The library's files form the
# install component nvis_library (the tests/consumer test installs only it).
include(CMakePackageConfigHelpers)

install(DIRECTORY kernels/include/ lib/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT nvis_library)
install(TARGETS nvis_kernels nvis EXPORT nvisTargets COMPONENT nvis_library)
install(EXPORT nvisTargets NAMESPACE nvis:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/nvis COMPONENT nvis_library)

configure_package_config_file(cmake/nvisConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/nvisConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/nvis)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/nvisConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/nvisConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/nvisConfigVersion.cmake
              cmake/nvisNumbers.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/nvis COMPONENT nvis_library)
