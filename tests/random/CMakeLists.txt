# Seeded random 3R designs (random_designs.hpp): the tool that lists them or writes one
# config per design (build/thom_random_designs), and the generator's own test.
add_executable(thom_random_designs thom_random_designs.cpp)
set_target_properties(thom_random_designs PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

thom_add_gtest(test_random_designs SOURCES test_random_designs.cpp)
target_include_directories(test_random_designs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
