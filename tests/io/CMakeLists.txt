# io: config files and HDF5 result files.

# Sample records with real solver content, and an MPFR decimal oracle.
add_library(thom_io_test_support STATIC sample_run.cpp record_compare.cpp decimal_oracle.cpp)
target_include_directories(thom_io_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${MPFR_INCLUDE_DIR})
target_link_libraries(thom_io_test_support PUBLIC thom_io GTest::gtest ${MPFR_LIBRARY} ${GMP_LIBRARY})

thom_add_gtest(test_io_config SOURCES test_job_config.cpp test_decimal_order.cpp
               LIBS thom_io thom_io_test_support)
thom_add_gtest(test_io_result_file SOURCES test_result_file.cpp
               LIBS thom_io thom_io_test_support thom_hdf5)

# The layout as io/FORMAT.md documents it, checked from Python with h5py on files
# written by thom (an independent reader of the files).
add_executable(io_write_sample write_sample.cpp)
target_link_libraries(io_write_sample PRIVATE thom_io_test_support)
set(IO_SAMPLE_SWEEP ${CMAKE_CURRENT_BINARY_DIR}/layout_sweep.h5)
set(IO_SAMPLE_SINGLE ${CMAKE_CURRENT_BINARY_DIR}/layout_single.h5)
add_test(NAME io_write_sample COMMAND io_write_sample ${IO_SAMPLE_SWEEP} ${IO_SAMPLE_SINGLE})
set_tests_properties(io_write_sample PROPERTIES FIXTURES_SETUP io_layout_files)
add_test(NAME io_check_layout
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layout.py
                 ${CMAKE_SOURCE_DIR}/io/FORMAT.md ${THOM_TEST_DATA}/paper_cases_reference.json
                 ${IO_SAMPLE_SWEEP} ${IO_SAMPLE_SINGLE})
set_tests_properties(io_check_layout PROPERTIES FIXTURES_REQUIRED io_layout_files)

# [dh]: Denavit–Hartenberg tables converted to thom's parameters; round trips, the tip
# against 4×4 matrices and the oracle's chain (tests/reference), errors.
thom_add_gtest(test_io_dh_table SOURCES test_dh_table.cpp LIBS thom_io thom_io_test_support thom_reference)
target_include_directories(test_io_dh_table PRIVATE ${PROJECT_SOURCE_DIR}/tests/random)
target_compile_definitions(test_io_dh_table PRIVATE THOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
