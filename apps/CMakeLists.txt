# The nvis command-line tool. The target is nvis_cli (the name nvis belongs
# to the library); the program is bin/nvis in the build tree. Every
# subdirectory with a CMakeLists.txt is one subcommand: it builds its own
# library and links it into nvis_cli (see query/CMakeLists.txt).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(nvis_cli main.cpp)
set_target_properties(nvis_cli PROPERTIES OUTPUT_NAME nvis RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_compile_definitions(nvis_cli PRIVATE NVIS_VERSION="${PROJECT_VERSION}")
target_link_libraries(nvis_cli PRIVATE CLI11::CLI11)
nvis_warnings(nvis_cli)
install(TARGETS nvis_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT nvis_cli)

file(GLOB NVIS_APP_SUBDIRS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(f IN LISTS NVIS_APP_SUBDIRS)
  get_filename_component(dir ${f} DIRECTORY)
  add_subdirectory(${dir})
endforeach()
