# Tests. Each area has its own folder; `ctest` runs them all.
find_package(GTest REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
find_path(MPFR_INCLUDE_DIR mpfr.h REQUIRED)
include(GoogleTest)

set(THOM_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

# thom_add_gtest(NAME SOURCES... [LIBS libs...]): a GoogleTest executable registered with ctest.
function(thom_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE thom_core GTest::gtest_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE THOM_TEST_DATA="${THOM_TEST_DATA}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(area arith io driver reference solver collision analysis slurm integration bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
