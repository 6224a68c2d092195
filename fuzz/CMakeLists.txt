# The fuzz harness (docs/fuzzing.md): one set of checks (nvis_fuzz/), a
# deterministic seeded driver run by ctest, and libFuzzer targets built only
# with -DNVIS_LIBFUZZER=ON and clang (scripts/build-fuzzers.sh).
add_library(nvis_fuzz_checks INTERFACE)
target_include_directories(nvis_fuzz_checks INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nvis_fuzz_checks INTERFACE nvis::nvis nvis_testing)

add_executable(nvis-fuzz driver/nvis_fuzz.cpp)
find_package(CLI11 REQUIRED)
target_link_libraries(nvis-fuzz PRIVATE nvis_fuzz_checks nvis_instances CLI11::CLI11)
nvis_warnings(nvis-fuzz)

# At most about a minute over all four dimensions (the time budget bounds it
# on a loaded machine; the case count on a fast one); the sanitizer run
# ("fast") takes a short smoke run of the same driver.
set(NVIS_FUZZ_CASES 400 CACHE STRING "Seeded fuzz cases per dimension run by ctest")
set(NVIS_FUZZ_SECONDS 40 CACHE STRING "Time budget of the ctest fuzz run, in seconds")
add_test(NAME nvis-fuzz COMMAND nvis-fuzz --seed 1 --cases ${NVIS_FUZZ_CASES} --dim all --max-seconds ${NVIS_FUZZ_SECONDS})
set_tests_properties(nvis-fuzz PROPERTIES LABELS "slow" TIMEOUT 300)
# Under the sanitizers a single n = 4 or 5 polytope case can take minutes,
# longer than the time budget that is checked between cases, so the smoke
# run keeps to n = 2 and 3; the Release run above covers all four.
add_test(NAME nvis-fuzz-smoke-2 COMMAND nvis-fuzz --seed 2 --cases 10 --dim 2 --max-seconds 30)
add_test(NAME nvis-fuzz-smoke-3 COMMAND nvis-fuzz --seed 2 --cases 4 --dim 3 --max-seconds 30)
set_tests_properties(nvis-fuzz-smoke-2 nvis-fuzz-smoke-3 PROPERTIES LABELS "fast" TIMEOUT 300)

# The visibility family (docs/fuzzing.md), judged by the oracle, seed 1.
# Each entry is dimension : cases : time budget (s) : scene generators.
# The budget is checked between cases, so one slow scene overshoots it,
# and --scene-cpu-seconds cuts a scene that turns slow (counted as
# limit.exceeded, not a failure) so that an entry stays bounded. n = 2, 3
# run up to 1000 fuzz scenes and 100 cases of the slab and simplex
# generators; n = 4 the first 10 cases of every generator (case 10 of the
# fuzz generator, a frame of 2^-637 .. 2^976, once ran for minutes); n = 5
# the first 6 fuzz and slab cases (case 6 of the fuzz generator takes over
# 25 s, and a pair of random 4-simplices tens of seconds, so the simplex
# generator is left to hand runs). Release only ("slow"); the sanitizer run
# gets a few n = 2 scenes.
foreach(spec IN ITEMS "2:1000:5:fuzz" "3:1000:6:fuzz" "2:100:10:slabs,simplices" "3:100:10:slabs,simplices"
                      "4:10:60:all" "5:6:60:fuzz,slabs")
  string(REPLACE ":" ";" spec ${spec})
  list(GET spec 0 dim)
  list(GET spec 1 cases)
  list(GET spec 2 seconds)
  list(GET spec 3 scenes)
  set(name nvis-fuzz-visibility-${dim})
  if(NOT scenes STREQUAL "fuzz" AND dim LESS 4)
    set(name ${name}-testing)
  endif()
  add_test(NAME ${name}
           COMMAND nvis-fuzz --visibility only --scenes ${scenes} --oracle on --seed 1 --cases ${cases} --dim ${dim}
                   --max-seconds ${seconds} --scene-cpu-seconds 20)
  set_tests_properties(${name} PROPERTIES LABELS "slow" TIMEOUT 300)
endforeach()
add_test(NAME nvis-fuzz-visibility-smoke COMMAND nvis-fuzz --visibility only --scenes all --oracle on --seed 2 --cases 20 --dim 2
                                          --max-seconds 10)
set_tests_properties(nvis-fuzz-visibility-smoke PROPERTIES LABELS "fast" TIMEOUT 300)

# Each libFuzzer target also builds, on demand, as <target>_replay: the same
# code with the normal toolchain and a standalone main, to rerun an artifact
# at Release speed (make fuzz_polytopes_double_replay).
foreach(name IN ITEMS fuzz_predicates fuzz_vec_ops fuzz_faces fuzz_polytopes fuzz_polytopes_double fuzz_visibility)
  add_executable(${name}_replay EXCLUDE_FROM_ALL targets/${name}.cpp targets/replay_main.cpp)
  target_link_libraries(${name}_replay PRIVATE nvis_fuzz_checks)
  nvis_warnings(${name}_replay)
endforeach()

option(NVIS_LIBFUZZER "Build the libFuzzer targets (needs clang)" OFF)
if(NVIS_LIBFUZZER)
  set(NVIS_FUZZ_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -g)
  file(GLOB NVIS_FUZZ_TARGETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/targets/fuzz_*.cpp)
  # The query target fuzzes the protocol library, which is instrumented for
  # coverage and sanitizers here; without the apps it is left out.
  if(TARGET nvis_query)
    target_compile_options(nvis_query PRIVATE -fsanitize=fuzzer-no-link ${NVIS_FUZZ_FLAGS})
  else()
    list(REMOVE_ITEM NVIS_FUZZ_TARGETS ${CMAKE_CURRENT_SOURCE_DIR}/targets/fuzz_query.cpp)
  endif()
  foreach(src IN LISTS NVIS_FUZZ_TARGETS)
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE nvis_fuzz_checks)
    if(name STREQUAL "fuzz_query")
      target_link_libraries(${name} PRIVATE nvis_query)
    endif()
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${NVIS_FUZZ_FLAGS})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    nvis_warnings(${name})
  endforeach()
endif()
