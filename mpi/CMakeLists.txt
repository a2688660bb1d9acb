# The serial driver layer (no MPI): mpi/driver/.
add_subdirectory(driver)

# thom_parallel: the master/worker protocol over Boost.MPI (PROTOCOL.md).
add_library(thom_parallel STATIC
  master.cpp
  worker.cpp
)
target_link_libraries(thom_parallel PUBLIC thom_driver Boost::mpi Boost::serialization MPI::MPI_CXX)

add_executable(thom_mpi main.cpp)
target_link_libraries(thom_mpi PRIVATE thom_parallel)
# build/thom_mpi, where the README and the job scripts look for it.
set_target_properties(thom_mpi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
