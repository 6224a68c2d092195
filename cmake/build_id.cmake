# cmake -DSOURCE_DIR=... -DOUTPUT=... -DVERSION=... -P build_id.cmake
# Writes OUTPUT (a header defining NVIS_BUILD_ID: the version and the git
# commit, "-dirty" with uncommitted changes) only when it changes, so that
# files a build stores (the shadows cache) can tell which builder made them
# and be rebuilt, not trusted, when another did.
execute_process(COMMAND git -C ${SOURCE_DIR} describe --always --dirty --abbrev=12
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE failed)
if(failed OR commit STREQUAL "")
  set(commit "unknown")
endif()
set(content "#pragma once\n#define NVIS_BUILD_ID \"${VERSION}-${commit}\"\n")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
endif()
if(NOT old STREQUAL content)
  file(WRITE ${OUTPUT} "${content}")
endif()
