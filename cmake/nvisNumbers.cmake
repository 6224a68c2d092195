# GMP, gmpxx and MPFR, the exact kernel's numbers, as imported targets
# nvis::gmp, nvis::gmpxx and nvis::mpfr. They ship no CMake package of their
# own, so nvis finds them here, in its own build and, installed next to
# nvisConfig.cmake, for every consumer of the package: a missing library
# then fails at find_package with its name, not at link time.
foreach(lib IN ITEMS gmp gmpxx mpfr)
  if(TARGET nvis::${lib})
    continue()
  endif()
  string(TOUPPER ${lib} upper)
  find_library(NVIS_${upper}_LIBRARY NAMES ${lib})
  if(lib STREQUAL "gmpxx")
    find_path(NVIS_${upper}_INCLUDE_DIR NAMES gmpxx.h)
  else()
    find_path(NVIS_${upper}_INCLUDE_DIR NAMES ${lib}.h)
  endif()
  if(NOT NVIS_${upper}_LIBRARY OR NOT NVIS_${upper}_INCLUDE_DIR)
    message(FATAL_ERROR "nvis needs ${lib} (Debian: libgmp-dev, libmpfr-dev): library "
                        "'${NVIS_${upper}_LIBRARY}', header directory '${NVIS_${upper}_INCLUDE_DIR}'")
  endif()
  add_library(nvis::${lib} UNKNOWN IMPORTED)
  set_target_properties(nvis::${lib} PROPERTIES IMPORTED_LOCATION ${NVIS_${upper}_LIBRARY}
                                                INTERFACE_INCLUDE_DIRECTORIES ${NVIS_${upper}_INCLUDE_DIR})
endforeach()
set_property(TARGET nvis::gmpxx APPEND PROPERTY INTERFACE_LINK_LIBRARIES nvis::gmp)
set_property(TARGET nvis::mpfr APPEND PROPERTY INTERFACE_LINK_LIBRARIES nvis::gmp)
