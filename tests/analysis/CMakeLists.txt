# analysis: thom_report (figures and tables) and the Minibex export, tested with pytest on
# files that thom_mpi writes during the test run.
if(TARGET thom_mpi)
  # thom's own values of the exported systems, to check the Minibex expressions against.
  add_executable(minibex_values minibex_values.cpp)
  target_link_libraries(minibex_values PRIVATE thom_io thom_core)

  set(ANALYSIS_ENV
      "THOM_MPI=$<TARGET_FILE:thom_mpi>"
      "THOM_REPORT=${PROJECT_SOURCE_DIR}/analysis/thom_report"
      "MINIBEX_VALUES=$<TARGET_FILE:minibex_values>"
      "THOM_CASES=${PROJECT_SOURCE_DIR}/jobs/cases"
      "ANALYSIS_WORK=${CMAKE_CURRENT_BINARY_DIR}/work"
      "PYTHONDONTWRITEBYTECODE=1"
      "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  foreach(name report minibex collision_report)
    add_test(NAME analysis_${name}
             COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
    set_tests_properties(analysis_${name} PROPERTIES ENVIRONMENT "${ANALYSIS_ENV}" TIMEOUT 300
                         LABELS analysis)
  endforeach()
endif()
