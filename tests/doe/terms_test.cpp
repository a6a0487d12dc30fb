#include <stdexcept>

#include <doctest/doctest.h>

#include "repose/doe/terms.h"

using namespace repose;

TEST_CASE("model terms: linear, interaction and quadratic in Design-Expert order") {
  const std::vector<std::string> f{"A", "B", "C"};
  CHECK(doe::ModelTerms::linear(f).names() == std::vector<std::string>{"Intercept", "A", "B", "C"});
  CHECK(doe::ModelTerms::interaction(f, false).names() == std::vector<std::string>{"A", "B", "C", "AB", "AC", "BC"});
  CHECK(doe::ModelTerms::quadratic({"A", "B"}).names() ==
        std::vector<std::string>{"Intercept", "A", "B", "AB", "A^2", "B^2"});
  CHECK(doe::ModelTerms::quadratic({"mu_s", "mu_r"}).names() ==
        std::vector<std::string>{"Intercept", "mu_s", "mu_r", "mu_s*mu_r", "mu_s^2", "mu_r^2"});
}

TEST_CASE("model terms: custom lists parse, and bad ones name the term") {
  const std::vector<std::string> f{"A", "B"};
  const auto m = doe::ModelTerms::parse("A + B + AB + A^2", f);
  CHECK(m.names() == std::vector<std::string>{"Intercept", "A", "B", "AB", "A^2"});
  CHECK(doe::ModelTerms::parse("A,A*B", f, false).names() == std::vector<std::string>{"A", "AB"});
  CHECK(doe::ModelTerms::parse("1,B", f, false).hasIntercept());
  CHECK_THROWS_WITH_AS(doe::ModelTerms::parse("A + Q", f), "model term 'Q': unknown factor 'Q' (factors: A, B)",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::ModelTerms::parse("A + A", f), "model terms 'A + A': term 'A' listed twice",
                       std::invalid_argument);
  CHECK_THROWS_AS(doe::ModelTerms::parse("A^x", f), std::invalid_argument);
}

TEST_CASE("model matrix evaluates each monomial per run") {
  const auto m = doe::ModelTerms::quadratic({"A", "B"});
  const auto X = doe::modelMatrix(m, {{2, 3}});
  CHECK(X(0, 0) == 1);
  CHECK(X(0, 3) == 6);
  CHECK(X(0, 4) == 4);
  CHECK(X(0, 5) == 9);
  CHECK_THROWS_AS(doe::modelMatrix(m, {{1}}), std::invalid_argument);
}
