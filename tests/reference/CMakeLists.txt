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
