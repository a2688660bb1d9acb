# Soundness of the interval arithmetic layer (src/arith) against MPFR.
# thom_arith_reference: the independent MPFR side (interval type, exact trig ranges,
# reference C, S, S'), shared by the test executables.
add_library(thom_arith_reference STATIC mpfr_interval.cpp root_trig_reference.cpp)
target_include_directories(thom_arith_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${MPFR_INCLUDE_DIR})
target_link_libraries(thom_arith_reference PUBLIC thom_core GTest::gtest ${MPFR_LIBRARY} ${GMP_LIBRARY})

set(ARITH_LIBS thom_arith_reference ${MPFR_LIBRARY} ${GMP_LIBRARY})
thom_add_gtest(test_arith_rounding SOURCES test_rounding_guard.cpp LIBS ${ARITH_LIBS})
thom_add_gtest(test_arith_interval_ops SOURCES test_interval_ops.cpp LIBS ${ARITH_LIBS})
thom_add_gtest(test_arith_constants SOURCES test_constants.cpp LIBS ${ARITH_LIBS})
thom_add_gtest(test_arith_decimal SOURCES test_decimal.cpp LIBS ${ARITH_LIBS})
thom_add_gtest(test_arith_sincos SOURCES test_sincos.cpp LIBS ${ARITH_LIBS})
thom_add_gtest(test_arith_root_trig SOURCES test_root_trig.cpp LIBS ${ARITH_LIBS})
thom_add_gtest(test_arith_interval_eigen SOURCES test_interval_eigen.cpp LIBS ${ARITH_LIBS})
