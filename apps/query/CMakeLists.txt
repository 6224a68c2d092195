# `nvis query`: the JSON Lines protocol (PROTOCOL.md). nvis_query holds
# answer_line(), the whole protocol without any I/O, so tests and fuzz
# targets call it directly. One op is one op_*.cpp
# file, which instantiates the op for its 3 kernels x 4 dimensions.
file(GLOB NVIS_QUERY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM NVIS_QUERY_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/command.cpp)
add_library(nvis_query STATIC ${NVIS_QUERY_SOURCES})
target_include_directories(nvis_query PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(nvis_query PUBLIC nvis::nvis nlohmann_json::nlohmann_json PRIVATE nvis_instances)
nvis_warnings(nvis_query)

target_sources(nvis_cli PRIVATE command.cpp)
target_link_libraries(nvis_cli PRIVATE nvis_query)
