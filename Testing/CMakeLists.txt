# SPDX-License-Identifier: BSD-3-Clause
# MRNav's test layers, one CTest label each: unit, filters (beside each module), python, mpi,
# gui, validation. Validation tests read ../shared/data (or MRNAV_DATA_DIR); when a file is absent
# the whole test is skipped with a message (exit code 125), or fails under CI=true.
include(GoogleTest)
add_subdirectory(Unit)
add_subdirectory(Benchmarks)
add_subdirectory(Predictor)

set(mrnav_test_environment
  "PYTHONPATH=${PROJECT_SOURCE_DIR}/pvpython:${CMAKE_CURRENT_SOURCE_DIR}/Python"
  "MRNAV_PLUGIN=$<TARGET_FILE:MRNav>"
  "OMPI_ALLOW_RUN_AS_ROOT=1"
  "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  "OMPI_MCA_rmaps_base_oversubscribe=1")

# mrnav_add_pvpython_test(<name> <script> LABELS <label>... [MPI <ranks>] [ARGS <argument>...])
function(mrnav_add_pvpython_test name script)
  cmake_parse_arguments(arg "" "MPI" "LABELS;ARGS" ${ARGN})
  if (arg_MPI)
    set(command "${MPIEXEC_EXECUTABLE}" ${MPIEXEC_NUMPROC_FLAG} ${arg_MPI}
      $<TARGET_FILE:ParaView::pvbatch> --force-offscreen-rendering)
  else ()
    set(command $<TARGET_FILE:ParaView::pvpython> --force-offscreen-rendering)
  endif ()
  add_test(NAME "${name}" COMMAND ${command} "${CMAKE_CURRENT_SOURCE_DIR}/${script}" ${arg_ARGS})
  set_tests_properties("${name}" PROPERTIES
    LABELS "${arg_LABELS}"
    ENVIRONMENT "${mrnav_test_environment}"
    SKIP_RETURN_CODE 125
    TIMEOUT 600)
  if (arg_MPI)
    set_tests_properties("${name}" PROPERTIES PROCESSORS ${arg_MPI})
  endif ()
endfunction ()

find_package(MPI REQUIRED COMPONENTS C)
mrnav_add_pvpython_test(Python.CenterlinePCHIPSciPy Python/TestCenterlinePCHIPSciPy.py LABELS python)
mrnav_add_pvpython_test(Python.OldFilterNames Python/TestOldFilterNames.py LABELS python)
mrnav_add_pvpython_test(Validation.CenterlinePCHIPVMTK Python/TestCenterlinePCHIPVMTK.py LABELS validation)
mrnav_add_pvpython_test(Validation.VirtualFixtureVMTK Python/TestVirtualFixtureVMTK.py LABELS validation)
mrnav_add_pvpython_test(Validation.VesselSegmentationVMTK Python/TestVesselSegmentationVMTK.py LABELS validation)
mrnav_add_pvpython_test(Validation.MedicalImageReader Python/TestMedicalImageReader.py LABELS validation)
mrnav_add_pvpython_test(Validation.CenterlineExtractionVMTK Python/TestCenterlineExtractionVMTK.py LABELS validation)
mrnav_add_pvpython_test(Validation.CenterlineExtractionTOF Python/TestCenterlineExtractionTOF.py LABELS validation)
mrnav_add_pvpython_test(Validation.AnatomyFamilies Python/TestAnatomyFamilies.py LABELS validation)
mrnav_add_pvpython_test(Validation.AnatomyTreeFamilies Python/TestAnatomyTreeFamilies.py LABELS validation)
mrnav_add_pvpython_test(Validation.ThinVessels Python/TestThinVessels.py LABELS validation)
mrnav_add_pvpython_test(Validation.FlowWaveformOpenBF Python/TestFlowWaveformOpenBF.py LABELS validation)
mrnav_add_pvpython_test(Python.NavigationSeedScenario Python/TestNavigationSeedScenario.py LABELS python)
mrnav_add_pvpython_test(Python.SafetySeedScenarios Python/TestSafetySeedScenarios.py LABELS python)
mrnav_add_pvpython_test(Python.SeedFigures Python/TestSeedFigures.py LABELS python)
mrnav_add_pvpython_test(Python.ImageToCorridorPhantom Python/TestImageToCorridorPhantom.py LABELS python)
mrnav_add_pvpython_test(Python.StudyCommand Python/TestStudyCommand.py LABELS python)
mrnav_add_pvpython_test(Python.StudyScreen Python/TestStudyScreen.py LABELS python)
mrnav_add_pvpython_test(Python.RequirementConfirmation Python/TestRequirementConfirmation.py LABELS python)
mrnav_add_pvpython_test(Python.SyntheticAngiogram Python/TestSyntheticAngiogram.py LABELS python)
mrnav_add_pvpython_test(Python.GeometryFamilies Python/TestGeometryFamilies.py LABELS python)
mrnav_add_pvpython_test(Python.CenterlineBranches Python/TestCenterlineBranches.py LABELS python)
mrnav_add_pvpython_test(Python.ReaderBadHeaders Python/TestReaderBadHeaders.py LABELS python)
mrnav_add_pvpython_test(Python.BadInputCatalogue Python/TestBadInputCatalogue.py LABELS python)
mrnav_add_pvpython_test(Python.StudyDefinition Python/TestStudyDefinition.py LABELS python)
mrnav_add_pvpython_test(Validation.StudyAorta Python/TestStudyAorta.py LABELS validation)
# The study command's test runs the study twice and its bad inputs a dozen times.
set_tests_properties(Python.StudyCommand PROPERTIES TIMEOUT 1200)
mrnav_add_pvpython_test(MPI.CenterlinePCHIPParallel MPI/TestCenterlinePCHIPParallel.py LABELS mpi MPI 2)
mrnav_add_pvpython_test(Python.EnsembleStudy Python/TestEnsembleStudy.py LABELS python)
mrnav_add_pvpython_test(Python.NavigationPredictor Python/TestNavigationPredictor.py LABELS python)
mrnav_add_pvpython_test(Python.PropertySweep Python/TestPropertySweep.py LABELS python)
mrnav_add_pvpython_test(Validation.PredictorRealBranches Python/TestPredictorRealBranches.py LABELS validation)
# Two models, each trained without one real vessel on the bundled model's sets (16,960 runs,
# simulated here over two processes) and tested on all of that vessel through the filters: about
# 4 minutes on two shared cores.
mrnav_add_pvpython_test(Validation.PredictorVesselLeftOut Python/TestPredictorVesselLeftOut.py LABELS validation
  ARGS $<TARGET_FILE:MRNavTrainingSet> "${MPIEXEC_EXECUTABLE}")
set_tests_properties(Validation.PredictorVesselLeftOut PROPERTIES PROCESSORS 2 TIMEOUT 1200)
mrnav_add_pvpython_test(MPI.EnsembleStudyParallel MPI/TestEnsembleStudyParallel.py LABELS mpi MPI 2)
# The two-process table is compared with the one the serial test wrote.
set_tests_properties(Python.EnsembleStudy PROPERTIES FIXTURES_SETUP ensemble_serial)
set_tests_properties(MPI.EnsembleStudyParallel PROPERTIES FIXTURES_REQUIRED ensemble_serial)
mrnav_add_pvpython_test(MPI.ImagingParallel MPI/TestImagingParallel.py LABELS mpi MPI 2)
mrnav_add_pvpython_test(MPI.SegmentationSpread MPI/TestSegmentationSpread.py LABELS mpi)
# Six mpiexec runs, each with a hang guard of 120 s (a run takes 3 to 10 s): 720 s in all.
set_tests_properties(MPI.SegmentationSpread PROPERTIES PROCESSORS 2 TIMEOUT 900)
# pvpython connected to `mpiexec -n 2 pvserver` (started by the test on a free port).
mrnav_add_pvpython_test(MPI.ClientServer MPI/TestClientServer.py LABELS mpi)
# Its hang guards (two studies, two refused --server runs, the server's start and end) add up to
# 980 s; the test takes about 100 s.
set_tests_properties(MPI.ClientServer PROPERTIES PROCESSORS 2 TIMEOUT 1200)
set_tests_properties(Python.ImageToCorridorPhantom PROPERTIES FIXTURES_SETUP phantom_serial)
set_tests_properties(MPI.ImagingParallel PROPERTIES FIXTURES_REQUIRED phantom_serial)

# The study's output folder rule needs no ParaView: plain Python, quick.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_subdirectory(Fuzz)
add_test(NAME Unit.StudyOutputFolder COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestStudyOutput.py")
set_tests_properties(Unit.StudyOutputFolder PROPERTIES LABELS unit ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/pvpython")

# The navigation defaults agree between the proxies' XML and the core (plain Python, text only).
add_test(NAME Unit.NavigationDefaults COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestNavigationDefaults.py")
set_tests_properties(Unit.NavigationDefaults PROPERTIES LABELS unit)

# The proxies follow ParaView's property conventions (plain Python, the XML only).
add_test(NAME Unit.PropertyAudit COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPropertyAudit.py")
set_tests_properties(Unit.PropertyAudit PROPERTIES LABELS unit)

# One name per filter: XML name, class, label and header agree; old names are deprecated proxies.
add_test(NAME Unit.FilterNames COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestFilterNames.py")
set_tests_properties(Unit.FilterNames PROPERTIES LABELS unit)

# The house's size rules: every RequestData at most 100 lines, no pvpython module over 400.
add_test(NAME Unit.ThinWrappers COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestThinWrappers.py")
set_tests_properties(Unit.ThinWrappers PROPERTIES LABELS unit)

# The version is written once (pvpython/mrnav/version.py) and the project is built with it.
add_test(NAME Unit.VersionOnce
  COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckVersionOnce.cmake")
set_tests_properties(Unit.VersionOnce PROPERTIES LABELS unit)

# docs/filters.md is the reference scripts/make_filter_reference.py writes from Proxies/*.xml:
# the test fails when the committed file is out of date (plain Python, the XML only).
add_test(NAME Unit.FilterReference
  COMMAND Python3::Interpreter scripts/make_filter_reference.py --check docs/filters.md
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(Unit.FilterReference PROPERTIES LABELS unit)

# Every source file git tracks says its licence (SPDX) in its first lines, and LICENSE holds it.
add_test(NAME Unit.Licence COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestLicence.py"
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(Unit.Licence PROPERTIES LABELS unit)

# The VTK-free core must stay free of VTK and ITK (as TTK checks its base layer).
add_test(NAME Unit.CoreIsVTKFree
  COMMAND "${CMAKE_COMMAND}" -DCORE_DIR=${PROJECT_SOURCE_DIR}/Filters/Core
    -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckCoreIsVTKFree.cmake")
set_tests_properties(Unit.CoreIsVTKFree PROPERTIES LABELS unit)

# gui: the real ParaView client under an X server (the test command starts Xvfb) plays the
# XML events and compares the render view with the baseline (smTestDriver fails on a mismatch).
set(CenterlinePCHIPMenu_USES_DIRECT_DATA ON)
set(StudyToolbar_USES_DIRECT_DATA ON)
set(mrnav_client_test_plugin LOAD_PLUGIN MRNav PLUGIN_PATH "${CMAKE_BINARY_DIR}/${MRNAV_PLUGINS_DIR}/MRNav")
paraview_add_client_tests(${mrnav_client_test_plugin}
  BASELINE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline"
  TEST_SCRIPTS "${CMAKE_CURRENT_SOURCE_DIR}/XML/CenterlinePCHIPMenu.xml")
# The study's XML compares its view itself (pqcompareview, the baseline in the data directory),
# at 600x600 rather than the harness's 300x300: a changed trajectory moves enough pixels.
paraview_add_client_tests(${mrnav_client_test_plugin}
  DATA_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/Data"
  TEST_SCRIPTS "${CMAKE_CURRENT_SOURCE_DIR}/XML/StudyToolbar.xml")
set_tests_properties(pv.CenterlinePCHIPMenu pv.StudyToolbar PROPERTIES LABELS gui TIMEOUT 300)
# A trace of building the study in the GUI, replayed in pvpython (the test starts the GUI itself).
mrnav_add_pvpython_test(GUI.TraceReplay Python/TestTraceReplay.py LABELS gui)
# The GUI connected to `mpiexec -n 2 pvserver` plays the same study (the test starts both).
mrnav_add_pvpython_test(GUI.ClientServer Python/TestGUIClientServer.py LABELS gui mpi)
set_tests_properties(GUI.ClientServer PROPERTIES PROCESSORS 2)
# The GUI's run and the trace's replay have hang guards of 300 s each (mrnav_testing.py), the
# client-server test 90 s more for its server: 690 s at most.
set_tests_properties(GUI.TraceReplay GUI.ClientServer PROPERTIES TIMEOUT 900)
# The toolbar's button builds the study with mrnav.pipeline, in the GUI's Python.
set_property(TEST pv.StudyToolbar APPEND PROPERTY ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/pvpython")

# package: the Debian package, built with CPack and installed with apt-get into a clean Debian 12
# root, where mrnav-study, a plain pvpython script and the GUI run (needs root; skipped without).
add_test(NAME Package.CleanRoot COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/Package/test_package.sh" "${CMAKE_BINARY_DIR}")
set_tests_properties(Package.CleanRoot PROPERTIES LABELS package TIMEOUT 1800 SKIP_RETURN_CODE 125 RUN_SERIAL ON)

# The C++ sources follow .clang-format (as TTK's CI checks its own).
find_program(MRNAV_CLANG_FORMAT NAMES clang-format clang-format-14 REQUIRED)
file(GLOB_RECURSE mrnav_cxx_sources CONFIGURE_DEPENDS
  "${PROJECT_SOURCE_DIR}/Filters/*.h" "${PROJECT_SOURCE_DIR}/Filters/*.cxx"
  "${PROJECT_SOURCE_DIR}/Readers/*.h" "${PROJECT_SOURCE_DIR}/Readers/*.cxx"
  "${PROJECT_SOURCE_DIR}/Plugin/*.h" "${PROJECT_SOURCE_DIR}/Plugin/*.cxx"
  "${PROJECT_SOURCE_DIR}/Testing/*.h" "${PROJECT_SOURCE_DIR}/Testing/*.cxx")
add_test(NAME Unit.ClangFormat COMMAND "${MRNAV_CLANG_FORMAT}" --dry-run -Werror ${mrnav_cxx_sources})
set_tests_properties(Unit.ClangFormat PROPERTIES LABELS unit)
