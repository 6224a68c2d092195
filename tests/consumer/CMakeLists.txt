# Proof that "link nvis as a robust backend" works: at test time the build
# tree's library component is installed into a temporary prefix, and a tiny
# outside project (project/) is configured, built and run against it with
# nothing but find_package(nvis CONFIG REQUIRED). Labelled "consumer", not
# "fast": the sanitizer run skips it (it builds with plain flags anyway).
add_test(NAME "consumer: the installed package builds and runs a client"
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
                 -DPROJECT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project -DCXX=${CMAKE_CXX_COMPILER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties("consumer: the installed package builds and runs a client" PROPERTIES LABELS "consumer" TIMEOUT 600)
