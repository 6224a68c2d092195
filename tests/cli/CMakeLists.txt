# Tests of the built `nvis query` program: they spawn it (NVIS_PROGRAM) and
# talk JSON Lines to it, as a client of PROTOCOL.md would.
if(NOT TARGET nvis_cli)
  return()
endif()
find_package(nlohmann_json 3 REQUIRED)

file(GLOB NVIS_CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_cli ${NVIS_CLI_TEST_SOURCES})
target_link_libraries(test_cli PRIVATE nvis_test_main nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE NVIS_PROGRAM="$<TARGET_FILE:nvis_cli>")
add_dependencies(test_cli nvis_cli)
nvis_warnings(test_cli)
nvis_test_optimization(test_cli)
# As in tests/: a case tagged [slow] stays out of the sanitizer run.
catch_discover_tests(test_cli TEST_PREFIX "cli: " TEST_SPEC "~[slow]" PROPERTIES LABELS "fast" TIMEOUT 600)
catch_discover_tests(test_cli TEST_PREFIX "cli: " TEST_SPEC "[slow]" TEST_SUFFIX " (slow)" PROPERTIES LABELS "slow"
                     TIMEOUT 900)
