# thom against the independent oracle (tests/reference): the model's polynomials, and the
# soundness of every certified box on the paper's cases, on non-orthogonal designs and on
# the parameter box of case c, and on parameter boxes with internal motion.
add_library(thom_solver_checks STATIC thom_oracle.cpp soundness_checks.cpp)
target_link_libraries(thom_solver_checks PUBLIC thom_core thom_reference GTest::gtest)

thom_add_gtest(test_solver_model SOURCES test_model.cpp LIBS thom_solver_checks)
thom_add_gtest(test_solver_paper_cases SOURCES test_paper_cases.cpp LIBS thom_solver_checks)
thom_add_gtest(test_solver_non_orthogonal SOURCES test_non_orthogonal.cpp LIBS thom_solver_checks)
thom_add_gtest(test_solver_parameter_box SOURCES test_parameter_box.cpp LIBS thom_solver_checks)
thom_add_gtest(test_solver_continuation SOURCES test_continuation.cpp LIBS thom_solver_checks)
thom_add_gtest(test_solver_internal_motion SOURCES test_internal_motion_cells.cpp LIBS thom_solver_checks)
thom_add_gtest(test_solver_line_roots SOURCES test_line_roots.cpp LIBS thom_solver_checks)
# The θ2 mirror of robots with r3 = β2 = β3 = 0, on the oracle's chain, and where thom uses it.
thom_add_gtest(test_solver_mirror SOURCES test_mirror.cpp LIBS thom_solver_checks)
thom_add_gtest(test_solver_singular_set SOURCES test_singular_set.cpp LIBS thom_solver_checks)
# Random robots (tests/random) against the oracle's census: counts and enclosures.
thom_add_gtest(test_solver_random_robots SOURCES test_random_robots.cpp LIBS thom_solver_checks)
target_include_directories(test_solver_random_robots PRIVATE ${PROJECT_SOURCE_DIR}/tests/random)
# Hard robots of issue 11 (tiny singular values, near-degenerate designs): proved with
# the default precisions, against the oracle's census.
thom_add_gtest(test_solver_hard_robots SOURCES test_hard_robots.cpp LIBS thom_solver_checks)
# Chart cells run as a sweep (JobState, serially): node counts over cells and certified
# boundaries against the oracle.
if(TARGET thom_driver)
  thom_add_gtest(test_solver_chart_cells SOURCES test_chart_cells.cpp LIBS thom_solver_checks thom_driver thom_io_test_support)
  target_include_directories(test_solver_chart_cells PRIVATE ${PROJECT_SOURCE_DIR}/tests/driver)
endif()
# Tolerance boxes around cases a, b, e (±0.005 on d2, d3, d4, r2): both counts proved by
# continuation, against the oracle at corners, centre and interior designs, on the torus
# and on the paper's J (a border).
thom_add_gtest(test_solver_tolerance_boxes SOURCES test_tolerance_boxes.cpp LIBS thom_solver_checks TIMEOUT 300)
# Continuation on a J with a border: counts proved in J against the oracle's census over
# the same J, and boxes whose roots cross the border not proved.
if(TARGET thom_driver)
  thom_add_gtest(test_solver_bordered_j SOURCES test_bordered_j.cpp LIBS thom_solver_checks thom_driver thom_io_test_support)
  target_include_directories(test_solver_bordered_j PRIVATE ${PROJECT_SOURCE_DIR}/tests/driver)
endif()
