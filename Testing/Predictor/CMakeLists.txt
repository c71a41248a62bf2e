# SPDX-License-Identifier: BSD-3-Clause
# The Navigation Predictor's training set generator (scripts/train-predictor.sh runs it).
add_executable(MRNavTrainingSet NavigationTrainingSet.cxx)
target_link_libraries(MRNavTrainingSet PRIVATE MRNavControllerSuite MPI::MPI_C Threads::Threads)
# MPI's C interface only (Open MPI's header would pull in its C++ bindings).
target_compile_definitions(MRNavTrainingSet PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME Python.PredictorModel
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPredictorModel.py" $<TARGET_FILE:MRNavTrainingSet>)
set_tests_properties(Python.PredictorModel PROPERTIES LABELS python TIMEOUT 600)
add_test(NAME MPI.TrainingSetSpread
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestTrainingSet.py" $<TARGET_FILE:MRNavTrainingSet>
    "${MPIEXEC_EXECUTABLE}")
set_tests_properties(MPI.TrainingSetSpread PROPERTIES LABELS mpi TIMEOUT 600 PROCESSORS 2)
