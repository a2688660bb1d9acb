# The interval Newton layer (src/newton) on small systems whose roots are known in closed
# form: the verdicts of one step, tightening, and ε-inflation (src/DESIGN.md §Interval Newton).
thom_add_gtest(test_newton_step SOURCES test_newton_step.cpp)
thom_add_gtest(test_newton_inflation SOURCES test_newton_inflation.cpp)
