# driver: the serial driver layer mpi/driver/ (JobState, units of work, verification,
# summary), no MPI; records compared with the io tests' field-by-field comparison.
if(TARGET thom_driver)
  thom_add_gtest(test_driver_verification SOURCES test_verification.cpp LIBS thom_driver thom_io_test_support)
  thom_add_gtest(test_driver_job_state SOURCES test_job_state.cpp LIBS thom_driver thom_io_test_support)
  thom_add_gtest(test_driver_second_search SOURCES test_second_search.cpp LIBS thom_driver thom_io_test_support)
  thom_add_gtest(test_driver_setup_phases SOURCES test_setup_phases.cpp LIBS thom_driver)
endif()
