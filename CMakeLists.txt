cmake_minimum_required(VERSION 3.25)
project(thom VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
# Release without -DNDEBUG: the solver's internal consistency checks stay on. -O3, not
# -O2: it inlines Boost.Interval's operations into the evaluation loops (a chart cell
# 15 s -> 11 s, identical result file); it changes no floating-point semantics.
set(CMAKE_CXX_FLAGS_RELEASE "-O3")

# Guaranteed enclosures need the compiler to respect the rounding mode and never to
# reassociate or contract floating-point expressions.
add_compile_options(-frounding-math -fno-fast-math -ffp-contract=off -Wall -Wextra)
# g++ 12 at -O3 warns falsely inside std::string's own copies (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

find_package(Boost 1.74 REQUIRED COMPONENTS mpi serialization)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)

add_subdirectory(src)
add_subdirectory(io)
add_subdirectory(mpi)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
