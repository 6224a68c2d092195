# nvis-stability: the stability sweep (docs/stability.csv);
# nvis-bit-growth: bit length of exact vertices along split chains
# (docs/bit-growth.csv). Both write CSV; scripts/charts.sh draws them.
foreach(prog IN ITEMS stability bit_growth)
  if(prog STREQUAL "bit_growth")
    set(src ${CMAKE_CURRENT_SOURCE_DIR}/../bit_growth.cpp)
  else()
    set(src ${CMAKE_CURRENT_SOURCE_DIR}/stability.cpp)
  endif()
  string(REPLACE "_" "-" target nvis-${prog})
  add_executable(${target} ${src})
  target_link_libraries(${target} PRIVATE nvis::nvis nvis_testing CLI11::CLI11)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/bench)
  nvis_warnings(${target})
endforeach()
