# The seeded config fuzzer: mutations of the example configs through thom's own checks
# (config_check, in-process, thousands per second) and a sample of them through thom_mpi
# as a user runs it (exit status, one-line errors, untouched outputs, SIGTERM honoured).
add_executable(config_check config_check.cpp)
target_link_libraries(config_check PRIVATE thom_io)

if(TARGET thom_mpi)
  set(FUZZ_SEEDS
      ${PROJECT_SOURCE_DIR}/jobs/cases/case_a.cfg ${PROJECT_SOURCE_DIR}/jobs/cases/case_b.cfg
      ${PROJECT_SOURCE_DIR}/jobs/cases/case_c.cfg ${PROJECT_SOURCE_DIR}/jobs/cases/case_d.cfg
      ${PROJECT_SOURCE_DIR}/jobs/cases/case_e.cfg ${PROJECT_SOURCE_DIR}/jobs/cases/case_f.cfg
      ${PROJECT_SOURCE_DIR}/jobs/cases/sweep_r2_0.5.cfg
      ${PROJECT_SOURCE_DIR}/tests/integration/resume/resume_sweep.cfg
      ${PROJECT_SOURCE_DIR}/tests/integration/verify_sweep.cfg)
  add_test(NAME fuzz_configs
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/config_fuzz.py
                   --check $<TARGET_FILE:config_check> --thom $<TARGET_FILE:thom_mpi>
                   --work ${CMAKE_CURRENT_BINARY_DIR}/work --seed 13 --mutations 2500 --runs 60
                   --analysis ${PROJECT_SOURCE_DIR}/analysis ${FUZZ_SEEDS})
  set_tests_properties(fuzz_configs PROPERTIES TIMEOUT 170 LABELS fuzz)
endif()
