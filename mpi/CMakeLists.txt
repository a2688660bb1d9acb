# thom_mpi: the master/worker driver over Boost.MPI.
add_library(thom_driver STATIC
  cell_order.cpp
  job_state.cpp
  master.cpp
  merge.cpp
  progress.cpp
  signals.cpp
  summary.cpp
  collision_summary.cpp
  verification.cpp
  worker.cpp
)
target_include_directories(thom_driver PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(thom_driver PUBLIC THOM_VERSION="${PROJECT_VERSION}")
target_link_libraries(thom_driver PUBLIC thom_io thom_core Boost::mpi Boost::serialization MPI::MPI_CXX)

add_executable(thom_mpi main.cpp)
target_link_libraries(thom_mpi PRIVATE thom_driver)
# build/thom_mpi, where the README and the job scripts look for it.
set_target_properties(thom_mpi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
