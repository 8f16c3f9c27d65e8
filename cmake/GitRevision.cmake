# Run at build time (cmake -P): writes OUT, a header defining
# VEDUTE_GIT_REVISION as `git describe --always --dirty` of SOURCE_DIR
# ("unknown" outside git), and rewrites it only when the revision changed,
# so a benchmark reports the tree it was built from, not the one CMake was
# configured at, without rebuilding anything when nothing changed.
execute_process(COMMAND git describe --always --dirty --abbrev=7 WORKING_DIRECTORY "${SOURCE_DIR}"
                OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT revision)
  set(revision unknown)
endif()
set(content "// Written at build time by cmake/GitRevision.cmake.\n#pragma once\n#define VEDUTE_GIT_REVISION \"${revision}\"\n")
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL content)
  file(WRITE "${OUT}" "${content}")
endif()
