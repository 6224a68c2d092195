# Every dependency is a Debian 12 package (scripts/install-deps.sh).
find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED)

# Interval arithmetic needs the compiler to respect rounding modes and never
# to contract a*b+c into an fma that the error analysis did not count.
set(NVIS_FP_FLAGS -frounding-math -ffp-contract=off)

function(nvis_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
endfunction()

if(NVIS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
