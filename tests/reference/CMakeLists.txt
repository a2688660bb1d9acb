# The independent high-precision oracle (MPFR; it shares no code with thom) and its tests.
add_library(thom_reference STATIC
  real.cpp
  point_reading.cpp
  newton.cpp
  singular_curves.cpp
  census.cpp
  paper_cases.cpp
)
target_include_directories(thom_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${MPFR_INCLUDE_DIR})
target_link_libraries(thom_reference PUBLIC Boost::headers ${MPFR_LIBRARY} ${GMP_LIBRARY})

thom_add_gtest(test_reference
  SOURCES test_differentiation.cpp test_reference_roots.cpp test_census.cpp
  LIBS thom_reference)

# The oracle's counts of designs listed on stdin (tests/bench/audit_chart audits result
# files with it): build/thom_oracle_counts.
add_executable(thom_oracle_counts thom_oracle_counts.cpp)
target_link_libraries(thom_oracle_counts PRIVATE thom_reference)
set_target_properties(thom_oracle_counts PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
