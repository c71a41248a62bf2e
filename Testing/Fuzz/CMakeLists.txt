# SPDX-License-Identifier: BSD-3-Clause
# fuzz: libFuzzer targets (clang from Debian, with AddressSanitizer and UndefinedBehaviorSanitizer)
# for the reader's header checks and the flow-waveform parser, built from the same sources as the
# plugin. Each CTest seeds its corpus from Data/ and MRNAV_DATA_DIR, replays the kept regression
# inputs (Regressions/<target>/) and runs 10^5 executions (run_fuzzer.py).

# The study file is read in Python: a seeded mutation fuzzer of its own (no ParaView needed).
add_test(NAME Fuzz.StudyFile COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_study_file.py" 100000)
set_tests_properties(Fuzz.StudyFile PROPERTIES LABELS fuzz TIMEOUT 600
  ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/pvpython")

find_program(MRNAV_CLANGXX NAMES clang++ clang++-14)
if (NOT MRNAV_CLANGXX)
  message(WARNING "clang++ not found: the fuzz tests are left out (apt-get install clang libclang-rt-14-dev).")
  return ()
endif ()
find_package(ZLIB REQUIRED)

# mrnav_add_fuzzer(<target> SOURCES <file>... SEEDS <extension>...)
function(mrnav_add_fuzzer target)
  cmake_parse_arguments(arg "" "" "SOURCES;SEEDS;INCLUDES" ${ARGN})
  set(executable "${CMAKE_BINARY_DIR}/bin/${target}")
  set(includes)
  foreach (folder IN LISTS arg_INCLUDES)
    list(APPEND includes "-I${folder}")
  endforeach ()
  add_custom_command(OUTPUT "${executable}"
    COMMAND "${MRNAV_CLANGXX}" -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined
      -fno-sanitize-recover=undefined ${includes} ${arg_SOURCES} -o "${executable}" -lz
    DEPENDS ${arg_SOURCES}
    COMMENT "Building the fuzz target ${target} (clang, libFuzzer)"
    VERBATIM)
  add_custom_target(${target} ALL DEPENDS "${executable}")
  add_test(NAME Fuzz.${target}
    COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.py" "${executable}"
      --regressions "${CMAKE_CURRENT_SOURCE_DIR}/Regressions/${target}"
      --seeds "${PROJECT_SOURCE_DIR}/Data" --extensions ${arg_SEEDS} --runs 100000)
  set_tests_properties(Fuzz.${target} PROPERTIES LABELS fuzz TIMEOUT 600)
endfunction ()

set(headers "${PROJECT_SOURCE_DIR}/Filters/Imaging/Headers")
set(core "${PROJECT_SOURCE_DIR}/Filters/Core")
mrnav_add_fuzzer(FuzzNiftiHeader SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/FuzzNiftiHeader.cxx" "${headers}/ImageHeaders.cxx"
  INCLUDES "${headers}" SEEDS .nii .nii.gz .hdr)
mrnav_add_fuzzer(FuzzMetaImage SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/FuzzMetaImage.cxx" "${headers}/ImageHeaders.cxx"
  INCLUDES "${headers}" SEEDS .mha .mhd)
mrnav_add_fuzzer(FuzzNrrdHeader SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/FuzzNrrdHeader.cxx" "${headers}/ImageHeaders.cxx"
  INCLUDES "${headers}" SEEDS .nrrd .nhdr)
mrnav_add_fuzzer(FuzzFlowWaveform SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/FuzzFlowWaveform.cxx" "${core}/Navigation/FlowWaveform.cxx"
  INCLUDES "${core}/Navigation" SEEDS .dat .csv .txt)
