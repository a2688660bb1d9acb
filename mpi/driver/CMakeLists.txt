# thom_driver: the serial driver layer, free of MPI (no MPI header, no MPI library):
# the job's bookkeeping (JobState: cells, queue, running items, refinement,
# verification), units of work under a budget (work_units), the serial run, the result
# file kept up to date (run_file), the canonical cell order, the summary, --merge,
# progress lines and stop signals. The parallel layer (mpi/) and the tests build on it.
add_library(thom_driver STATIC
  cell_order.cpp
  collision_summary.cpp
  job_state.cpp
  merge.cpp
  progress.cpp
  run_file.cpp
  serial_run.cpp
  signals.cpp
  summary.cpp
  verification.cpp
  work_units.cpp
)
target_include_directories(thom_driver PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(thom_driver PUBLIC THOM_VERSION="${PROJECT_VERSION}")
target_link_libraries(thom_driver PUBLIC thom_io thom_core)
