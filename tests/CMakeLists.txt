# Tests. Each area has its own folder; `ctest` runs them all.
find_package(GTest REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
find_path(MPFR_INCLUDE_DIR mpfr.h REQUIRED)
include(GoogleTest)

set(THOM_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

# thom_add_gtest(NAME SOURCES... [LIBS libs...] [TIMEOUT seconds]): a GoogleTest executable
# registered with ctest (TIMEOUT: each of its tests fails past it, for searches that must end).
function(thom_add_gtest name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE thom_core GTest::gtest_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE THOM_TEST_DATA="${THOM_TEST_DATA}")
  # NO_PRETTY_VALUES: a parameterised test is named by its name generator alone
  # (Suite/Test.Name/a), never followed by the printed parameter (which, without a PrintTo,
  # is a dump of the struct's bytes that differs between builds).
  if(T_TIMEOUT)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES TIMEOUT ${T_TIMEOUT})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
  endif()
endfunction()

foreach(area arith newton search io driver reference random solver collision analysis slurm integration fuzz
             bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# Every test name short, printable and stable: no parameter dump (see above).
add_test(NAME ctest_names COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_test_names.py
                                  ${CMAKE_CTEST_COMMAND} ${CMAKE_BINARY_DIR})
