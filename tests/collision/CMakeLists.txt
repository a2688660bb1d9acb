# The collision analysis (src/collision) against an independent long-double geometry
# (collision_oracle) and the reference determinant (tests/reference).
add_library(thom_collision_oracle STATIC collision_oracle.cpp case_runs.cpp)
target_include_directories(thom_collision_oracle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(thom_collision_oracle PUBLIC thom_io thom_core)

set(COLLISION_DEFS THOM_CASES="${PROJECT_SOURCE_DIR}/jobs/cases" THOM_COLLISION_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
thom_add_gtest(test_collision_pair_tests SOURCES test_collision_pair_tests.cpp LIBS thom_collision_oracle)
thom_add_gtest(test_collision_cases SOURCES test_collision_cases.cpp LIBS thom_collision_oracle thom_reference)
thom_add_gtest(test_collision_config SOURCES test_collision_config.cpp LIBS thom_collision_oracle)
foreach(t test_collision_pair_tests test_collision_cases test_collision_config)
  target_compile_definitions(${t} PRIVATE ${COLLISION_DEFS})
endforeach()
