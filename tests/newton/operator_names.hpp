// The two interval Newton operators as a GoogleTest parameter, named for the test names
// (Suite/Test.Name/Krawczyk, …/HansenSengupta).
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "newton/interval_newton.hpp"

namespace thom_test {

inline auto both_operators() {
  return ::testing::Values(thom::NewtonOperator::Krawczyk, thom::NewtonOperator::HansenSengupta);
}

inline std::string operator_name(const ::testing::TestParamInfo<thom::NewtonOperator>& info) {
  return info.param == thom::NewtonOperator::Krawczyk ? "Krawczyk" : "HansenSengupta";
}

}  // namespace thom_test
