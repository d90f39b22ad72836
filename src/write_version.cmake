# Writes the version header at build time (not only at configure time), so the version stored in every result
# file names the commit the executable was built from, with "-dirty" for uncommitted changes. The file is
# rewritten only when its text changes, so an unchanged version rebuilds nothing.
# Inputs: SOURCE_DIR, OUTPUT, PROJECT_VERSION.
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE describe OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(describe)
  set(version "${PROJECT_VERSION}+${describe}")
else()
  set(version "${PROJECT_VERSION}")
endif()
set(text "// Generated at build time by src/write_version.cmake.\n#pragma once\nnamespace floatdyn {\ninline constexpr const char* version_string = \"${version}\";\n}\n")
set(old "")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUTPUT} "${text}")
endif()
