# Every dependency is a Debian 12 package (scripts/install-deps.sh).
find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED)

# Interval arithmetic needs the compiler to respect rounding modes and never
# to contract a*b+c into an fma that the error analysis did not count.
set(NVIS_FP_FLAGS -frounding-math -ffp-contract=off)

function(nvis_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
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
