# The SLURM job scripts (jobs/slurm) run for real on a private one-node cluster.
# Exit 77 = skipped: SLURM is not installed and cannot be installed (no root, no network).
if(TARGET thom_mpi)
  add_test(NAME slurm_sweep
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_test.sh $<TARGET_FILE:thom_mpi>
            ${PROJECT_SOURCE_DIR})
  # RUN_SERIAL: the jobs need both cores; the script's own limits end it well before.
  set_tests_properties(slurm_sweep PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 400 RUN_SERIAL TRUE LABELS slurm)
endif()
