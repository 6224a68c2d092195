# A client of the installed nvis package, as a user would write it.
cmake_minimum_required(VERSION 3.25)
project(nvis_consumer LANGUAGES CXX)

find_package(nvis CONFIG REQUIRED)
add_executable(app main.cpp)
target_link_libraries(app PRIVATE nvis::nvis)

# Every installed header compiles on its own, with nothing but what the
# package gives (its include directory, flags and dependencies): one
# translation unit per header, at -O0 since only compiling is checked.
get_target_property(nvis_include nvis::nvis INTERFACE_INCLUDE_DIRECTORIES)
file(GLOB_RECURSE headers RELATIVE ${nvis_include} ${nvis_include}/nvis/*.hpp)
list(LENGTH headers header_count)
message(STATUS "consumer: ${header_count} installed headers")
set(units "")
foreach(h IN LISTS headers)
  string(MAKE_C_IDENTIFIER ${h} id)
  set(unit ${CMAKE_CURRENT_BINARY_DIR}/headers/${id}.cpp)
  file(CONFIGURE OUTPUT ${unit} CONTENT "#include \"${h}\"\n")
  list(APPEND units ${unit})
endforeach()
add_library(headers OBJECT ${units})
target_link_libraries(headers PRIVATE nvis::nvis)
target_compile_options(headers PRIVATE -O0 -Wall -Wextra -Werror)
add_dependencies(app headers)
