# driver: the serial driver layer mpi/driver/ (JobState, verification, summary), no MPI.
if(TARGET thom_driver)
  thom_add_gtest(test_driver_verification SOURCES test_verification.cpp LIBS thom_driver)
endif()
