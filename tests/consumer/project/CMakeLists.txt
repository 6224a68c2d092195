# A client of the installed nvis package, as a user would write it.
cmake_minimum_required(VERSION 3.25)
project(nvis_consumer LANGUAGES CXX)

find_package(nvis CONFIG REQUIRED)
add_executable(app main.cpp)
target_link_libraries(app PRIVATE nvis::nvis)
