# Integration tests: thom_mpi run as a user runs it, under mpiexec, results read back
# from HDF5 by Python (h5py) and checked against an independent oracle.

# ---- Table 1: cases a–f with 1 (with and without mpirun), 2, 3 and 4 ranks
foreach(case a b c d e f)
  add_test(NAME table1_case_${case}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_table1.py
            $<TARGET_FILE:thom_mpi> ${MPIEXEC_EXECUTABLE}
            ${PROJECT_SOURCE_DIR}/jobs/cases/case_${case}.cfg
            ${THOM_TEST_DATA}/paper_cases_reference.json
            ${CMAKE_CURRENT_BINARY_DIR}/table1_${case})
  set_tests_properties(table1_case_${case} PROPERTIES TIMEOUT 900 LABELS integration)
endforeach()

# ---- A sweep gives identical cells (and everything else) for 1, 2 and 4 ranks
add_test(NAME sweep_ranks
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sweep_ranks_test.py $<TARGET_FILE:thom_mpi>
          ${MPIEXEC_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_ranks.cfg ${CMAKE_CURRENT_BINARY_DIR}/sweep_ranks)
set_tests_properties(sweep_ranks PROPERTIES TIMEOUT 900 LABELS integration)
# ... and with [sweep] cell_budget: whether a cell passes it does not depend on the ranks
add_test(NAME sweep_ranks_budget
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sweep_ranks_test.py $<TARGET_FILE:thom_mpi>
          ${MPIEXEC_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_ranks_budget.cfg
          ${CMAKE_CURRENT_BINARY_DIR}/sweep_ranks_budget)
set_tests_properties(sweep_ranks_budget PROPERTIES TIMEOUT 900 LABELS integration)

add_test(NAME sweep_ranks_leaf
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sweep_ranks_test.py $<TARGET_FILE:thom_mpi>
          ${MPIEXEC_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_ranks_leaf.cfg
          ${CMAKE_CURRENT_BINARY_DIR}/sweep_ranks_leaf)
set_tests_properties(sweep_ranks_leaf PROPERTIES TIMEOUT 900 LABELS integration)
# ... and with [sweep] retry_precision: a leaf searched again goes out whole once more
add_test(NAME sweep_ranks_retry
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sweep_ranks_test.py $<TARGET_FILE:thom_mpi>
          ${MPIEXEC_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_ranks_retry.cfg
          ${CMAKE_CURRENT_BINARY_DIR}/sweep_ranks_retry)
set_tests_properties(sweep_ranks_retry PROPERTIES TIMEOUT 900 LABELS integration)

# ---- [search] item_budget: units cut at a small budget give the result of a run without
# budget, serially and with 1 and 3 workers (a robot where one item dominates, a sweep)
add_test(NAME item_budget
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/budget_test.py $<TARGET_FILE:thom_mpi>
          ${MPIEXEC_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/budget_case.cfg ${CMAKE_CURRENT_SOURCE_DIR}/sweep_ranks.cfg
          ${CMAKE_CURRENT_BINARY_DIR}/item_budget)
set_tests_properties(item_budget PROPERTIES TIMEOUT 300 LABELS integration)

# ---- [sweep] verify: point designs in every proved cell, /verify checked against /sweep;
# a crafted disagreement gives exit status 3 and its loud line (--resume, --merge)
add_test(NAME sweep_verify
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/verify_test.py $<TARGET_FILE:thom_mpi>
          ${MPIEXEC_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/verify_sweep.cfg ${CMAKE_CURRENT_BINARY_DIR}/sweep_verify)
set_tests_properties(sweep_verify PROPERTIES TIMEOUT 300 LABELS integration)

# ---- Checkpoint and resume (resume/): SIGKILL of the whole job at several moments then
# --resume, equal to an uninterrupted run; damaged or foreign files given to --resume;
# a worker killed mid-run. Each script bounds every job it starts with its own timeout.
set(THOM_RESUME_DIR ${CMAKE_CURRENT_SOURCE_DIR}/resume)
add_test(NAME resume_after_kill
  COMMAND /usr/bin/python3 ${THOM_RESUME_DIR}/resume_test.py $<TARGET_FILE:thom_mpi> ${MPIEXEC_EXECUTABLE}
          ${PROJECT_SOURCE_DIR}/jobs/cases/case_e.cfg ${THOM_RESUME_DIR}/resume_sweep.cfg
          ${CMAKE_CURRENT_BINARY_DIR}/resume_after_kill)
add_test(NAME resume_bad_files
  COMMAND /usr/bin/python3 ${THOM_RESUME_DIR}/resume_errors_test.py $<TARGET_FILE:thom_mpi> ${MPIEXEC_EXECUTABLE}
          ${THOM_RESUME_DIR}/resume_sweep.cfg ${CMAKE_CURRENT_BINARY_DIR}/resume_bad_files)
add_test(NAME resume_worker_death
  COMMAND /usr/bin/python3 ${THOM_RESUME_DIR}/worker_death_test.py $<TARGET_FILE:thom_mpi> ${MPIEXEC_EXECUTABLE}
          ${THOM_RESUME_DIR}/resume_sweep.cfg ${CMAKE_CURRENT_BINARY_DIR}/resume_worker_death)
set_tests_properties(resume_after_kill resume_bad_files resume_worker_death PROPERTIES
  TIMEOUT 300 LABELS "integration;resume")
# ---- end of checkpoint and resume

# ---- Issue 13, what fuzzing broke (hardening/): one test per failure found, each thom_mpi
# run as a user runs it (pytest; `-k` picks the item).
set(HARDENING_ENV
    "THOM_MPI=$<TARGET_FILE:thom_mpi>" "MPIEXEC=${MPIEXEC_EXECUTABLE}"
    "THOM_CASES=${PROJECT_SOURCE_DIR}/jobs/cases" "THOM_ANALYSIS=${PROJECT_SOURCE_DIR}/analysis"
    "HARDENING_WORK=${CMAKE_CURRENT_BINARY_DIR}/hardening" "PYTHONDONTWRITEBYTECODE=1")
foreach(item IN ITEMS "1_temp_output:item1" "2_sigterm_setup:item2_sigterm_and" "2_sigterm_mpirun:item2_sigterm_under"
                      "3_merge_into_input:item3" "4_output_is_config:item4" "5_edited_files:item5"
                      "6_messages:item6" "7_non_regular_inputs:item7" "8_meaningless_values:item8"
                      "9_report_checks_like_resume:item9")
  string(REPLACE ":" ";" parts "${item}")
  list(GET parts 0 name)
  list(GET parts 1 selector)
  add_test(NAME hardening_${name}
           COMMAND /usr/bin/python3 -m pytest -q -s -p no:cacheprovider -k ${selector}
                   ${CMAKE_CURRENT_SOURCE_DIR}/hardening/test_hardening.py)
  set_tests_properties(hardening_${name} PROPERTIES ENVIRONMENT "${HARDENING_ENV}" TIMEOUT 300
                       LABELS "integration;hardening")
endforeach()

# ---- Collision analysis: identical paving and answers for 1, 2 and 4 ranks, kill -9 and
# --resume, bad collision input
add_test(NAME collision_ranks_resume
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/collision_test.py $<TARGET_FILE:thom_mpi>
          ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR}/jobs/cases ${CMAKE_CURRENT_BINARY_DIR}/collision)
set_tests_properties(collision_ranks_resume PROPERTIES TIMEOUT 600 LABELS "integration;collision")

# ---- The independent audit of a result file (tests/bench/audit_chart): the oracle
# agrees with a chart piece's proved cells and certified leaves, and catches a wrong
# count and a wrong witness planted in copies of the file
add_test(NAME audit_chart
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/audit_chart_test.py $<TARGET_FILE:thom_mpi>
          ${CMAKE_CURRENT_SOURCE_DIR}/audit_chart.cfg ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/audit_chart)
set_tests_properties(audit_chart PROPERTIES TIMEOUT 900 LABELS integration)
