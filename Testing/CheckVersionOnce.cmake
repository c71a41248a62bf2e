# SPDX-License-Identifier: BSD-3-Clause
# Fails when MRNav's version (pvpython/mrnav/version.py) is written anywhere else in the sources:
# the project, the plugin, study.json and the output marker all take it from there. Only the files
# git tracks are read: what the main job (mrnav-output/) or a build writes into the checkout holds
# the version by design.
file(STRINGS "${SOURCE_DIR}/pvpython/mrnav/version.py" line REGEX "^VERSION = ")
string(REGEX REPLACE "^VERSION = \"([0-9.]+)\".*" "\\1" version "${line}")
if (NOT version MATCHES "^[0-9]+\\.[0-9]+\\.[0-9]+$")
  message(FATAL_ERROR "pvpython/mrnav/version.py holds no VERSION = \"X.Y.Z\" line")
endif ()
find_program(GIT NAMES git)
if (NOT GIT)
  message(FATAL_ERROR "git is needed to list the tracked sources (apt-get install git)")
endif ()
execute_process(COMMAND "${GIT}" -C "${SOURCE_DIR}" -c core.quotepath=off ls-files
  OUTPUT_VARIABLE tracked RESULT_VARIABLE status ERROR_VARIABLE error)
if (NOT status EQUAL 0)
  message(FATAL_ERROR "${SOURCE_DIR} is not a git checkout (git ls-files: ${error}); the check reads the tracked files")
endif ()
string(REPLACE "\n" ";" files "${tracked}")
set(others "")
foreach (file IN LISTS files)
  if (file STREQUAL "" OR file STREQUAL "pvpython/mrnav/version.py"
      OR NOT file MATCHES "\\.(txt|cmake|py|cxx|h|xml|json|md|plugin|sh)$"
      OR NOT EXISTS "${SOURCE_DIR}/${file}")  # deleted in the work tree, not yet in the index
    continue ()
  endif ()
  file(READ "${SOURCE_DIR}/${file}" text)
  string(FIND "${text}" "${version}" at)
  if (NOT at EQUAL -1)
    string(APPEND others "  ${file}\n")
  endif ()
endforeach ()
if (others)
  message(FATAL_ERROR "The version ${version} is written outside pvpython/mrnav/version.py:\n${others}")
endif ()
message(STATUS "version ${version} written once")
