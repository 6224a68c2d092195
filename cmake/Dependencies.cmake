# Every dependency is a Debian 12 package (scripts/install-deps.sh).
find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED)
include(${CMAKE_CURRENT_LIST_DIR}/nvisNumbers.cmake)

# Interval arithmetic needs the compiler to respect rounding modes and never
# to contract a*b+c into an fma that the error analysis did not count.
set(NVIS_FP_FLAGS -frounding-math -ffp-contract=off)

# GCC 12 warns (-Wstringop-overread) wherever a boost small_vector with its
# elements inline is moved: it follows the branch for heap storage, where the
# copy would read past the inline buffer, though that branch never takes an
# inline vector. The warning was the only one of the build (17 of them, from
# the region filter's polygons and the lattice's index sets), and is off for
# GCC 12 alone. NVIS_WERROR makes every other warning an error (CI).
option(NVIS_WERROR "Compile nvis's own targets with -Werror" OFF)
function(nvis_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
     AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-stringop-overread)
  endif()
  if(NVIS_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# The sanitizer tree of make test. UBSan's checks on every access at -O0
# (null, alignment, object-size, nonnull attributes, vptr) are left out:
# ASan reports the null and out-of-object accesses they would, misaligned
# access is not a fault for these types on x86-64, and they took 43 % of the
# tree's compile time (test_visible_region.cpp: 63.9 -> 36.6 CPU s; ASan
# alone 34.2). The arithmetic checks (signed overflow, shifts, division,
# bounds, enum and bool values, unreachable code) stay; NVIS_SANITIZE_ALL
# turns the others back on (docs/build-time.md).
option(NVIS_SANITIZE_ALL "With NVIS_SANITIZE, every UBSan check" OFF)
if(NVIS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  if(NOT NVIS_SANITIZE_ALL)
    add_compile_options(-fno-sanitize=null,alignment,object-size,nonnull-attribute,returns-nonnull-attribute,vptr)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()
