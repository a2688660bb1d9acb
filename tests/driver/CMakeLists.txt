# driver: the job bookkeeping of mpi/ (JobState, verification, summary) without MPI.
if(TARGET thom_driver)
  thom_add_gtest(test_driver_verification SOURCES test_verification.cpp LIBS thom_driver)
  thom_add_gtest(test_driver_setup_phases SOURCES test_setup_phases.cpp LIBS thom_driver)
endif()
