# The Python module nvis._nvis (pybind11 from Debian). The heavy ops reuse
# the protocol's op functions of nvis_query in-process; side and stabs and
# their batch forms are bound directly, so a call costs no JSON.
if(NOT TARGET nvis_query)
  message(FATAL_ERROR "NVIS_BUILD_PYTHON needs NVIS_BUILD_APPS (the module links the nvis_query library)")
endif()
if(NOT pybind11_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  set(Python_EXECUTABLE ${NVIS_PYTHON})
  find_package(pybind11 2.10 CONFIG REQUIRED)
endif()

# A shared module can only link position-independent objects.
set_target_properties(nvis_query nvis_instances PROPERTIES POSITION_INDEPENDENT_CODE ON)

pybind11_add_module(nvis_python MODULE NO_EXTRAS src/module.cpp src/predicates.cpp src/ops.cpp src/read.cpp)
# NO_EXTRAS: no LTO, whose serial link step warns and takes longer than the
# four sources compile.
set_target_properties(nvis_python PROPERTIES OUTPUT_NAME _nvis LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python
                                             CXX_VISIBILITY_PRESET hidden)
target_compile_definitions(nvis_python PRIVATE NVIS_VERSION="${PROJECT_VERSION}")
target_link_libraries(nvis_python PRIVATE nvis::nvis nvis_query nvis_instances)
nvis_warnings(nvis_python)

# The C++ side of docs/python.md's overhead table; built on request.
add_executable(nvis_py_overhead EXCLUDE_FROM_ALL bench/overhead.cpp)
target_link_libraries(nvis_py_overhead PRIVATE nvis::nvis nvis_query nvis_instances)
nvis_warnings(nvis_py_overhead)

# make test: install the package into a venv of this build tree (with the
# module just built, so pip does not build it again) and run pytest there.
if(NVIS_BUILD_TESTS)
  add_test(NAME python COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/run.sh ${NVIS_PYTHON} ${CMAKE_BINARY_DIR}/python
                               $<TARGET_FILE:nvis_python>)
  set_tests_properties(python PROPERTIES LABELS "python" TIMEOUT 600)
endif()
