# The Navigation Predictor's training set generator (scripts/train-predictor.sh runs it).
add_executable(MRNavTrainingSet NavigationTrainingSet.cxx)
target_link_libraries(MRNavTrainingSet PRIVATE MRNavControllerSuite Threads::Threads)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME Python.PredictorModel
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPredictorModel.py" $<TARGET_FILE:MRNavTrainingSet>)
set_tests_properties(Python.PredictorModel PROPERTIES LABELS python TIMEOUT 600)
