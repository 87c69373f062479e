# Writes OUT, the definition of build_info.h's functions: VERSION and `git describe
# --always --dirty` of SOURCE_DIR ("git: not available" without git or a repository).
# Run at configure time and before every build; OUT is rewritten only when its text
# changes, so an unchanged tree recompiles nothing.
set(describe "git: not available")
find_program(MRMS_GIT git)
if(MRMS_GIT AND EXISTS "${SOURCE_DIR}/.git")
  execute_process(COMMAND "${MRMS_GIT}" -C "${SOURCE_DIR}" describe --always --dirty
                  OUTPUT_VARIABLE d RESULT_VARIABLE rc ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(rc EQUAL 0 AND NOT d STREQUAL "")
    set(describe "git ${d}")
  endif()
endif()
set(text "// Written by src/common/write_build_info.cmake; do not edit.
#include \"src/common/build_info.h\"

namespace mrms {
const char* suite_version_number() { return \"${VERSION}\"; }
const char* suite_version() { return \"${VERSION} (${describe})\"; }
}  // namespace mrms
")
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
