# cmake -DBUILD_DIR=... -DWORK_DIR=... -DPROJECT_DIR=... -DCXX=... -P run_consumer.cmake
# Install, configure, build, run, compare: each step must succeed.
foreach(var BUILD_DIR WORK_DIR PROJECT_DIR CXX)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_consumer.cmake needs -D${var}=...")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "consumer: ${name} failed (${result})\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

step("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --component nvis_library)
step("configure" ${CMAKE_COMMAND} -S ${PROJECT_DIR} -B ${WORK_DIR}/build -DCMAKE_BUILD_TYPE=Release
     -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${prefix})
step("build" ${CMAKE_COMMAND} --build ${WORK_DIR}/build --parallel 2)
step("run" ${WORK_DIR}/build/app)

set(expected "interior boundary miss in_plane face.not_planar\n")
if(NOT step_output STREQUAL expected)
  message(FATAL_ERROR "consumer: the app printed\n'${step_output}'\nexpected\n'${expected}'")
endif()
message(STATUS "consumer: installed nvis package works: ${step_output}")
