# thom_io: configuration files and HDF5 result files. No MPI.

# The HDF5 C library as one target, whichever way FindHDF5 / hdf5-config exposes it.
add_library(thom_hdf5 INTERFACE)
if(TARGET hdf5::hdf5)
  target_link_libraries(thom_hdf5 INTERFACE hdf5::hdf5)
elseif(TARGET HDF5::HDF5)
  target_link_libraries(thom_hdf5 INTERFACE HDF5::HDF5)
else()
  target_include_directories(thom_hdf5 INTERFACE ${HDF5_C_INCLUDE_DIRS})
  target_link_libraries(thom_hdf5 INTERFACE ${HDF5_C_LIBRARIES})
  target_compile_definitions(thom_hdf5 INTERFACE ${HDF5_C_DEFINITIONS})
endif()

add_library(thom_io STATIC
  config_error.cpp
  ini_reader.cpp
  decimal_order.cpp
  config_values.cpp
  job_config.cpp
  dh_table.cpp
  dh_section.cpp
  collision_config.cpp
  parameter_index.cpp
  h5_handle.cpp
  h5_table.cpp
  result_layout.cpp
  collision_layout.cpp
  result_writer.cpp
  boundary_witness.cpp
  result_reader.cpp
  check_writable.cpp
  output_guard.cpp
  message_text.cpp
  sha256.cpp
  h5_digest.cpp
  stored_config.cpp
  minibex.cpp
)
# Headers are included as "io/<name>.hpp".
target_include_directories(thom_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(thom_io PUBLIC thom_core PRIVATE thom_hdf5)

# build/thom_dh: a [dh] table as thom's parameters, and a result in the table's joint variables.
add_executable(thom_dh thom_dh.cpp)
target_link_libraries(thom_dh PRIVATE thom_io)
set_target_properties(thom_dh PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
