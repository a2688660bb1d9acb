# Integration tests: thom_mpi run as a user runs it, under mpiexec, results read back
# from HDF5 by Python (h5py) and checked against an independent oracle.

# ---- Table 1: cases a–f with 1 (no mpirun), 2 and 4 ranks
foreach(case a b c d e f)
  add_test(NAME table1_case_${case}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_table1.py
            $<TARGET_FILE:thom_mpi> ${MPIEXEC_EXECUTABLE}
            ${PROJECT_SOURCE_DIR}/jobs/cases/case_${case}.cfg
            ${THOM_TEST_DATA}/paper_cases_reference.json
            ${CMAKE_CURRENT_BINARY_DIR}/table1_${case})
  set_tests_properties(table1_case_${case} PROPERTIES TIMEOUT 900 LABELS integration)
endforeach()
