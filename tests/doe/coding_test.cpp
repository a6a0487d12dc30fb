#include <stdexcept>

#include <doctest/doctest.h>

#include "repose/doe/coding.h"

using namespace repose;

TEST_CASE("coding maps Table 7's levels onto -1 and +1") {
  // Table 7, factor A (seed–seed static friction): low 0.2, high 0.6.
  const doe::Factor a{"A", 0.2, 0.6};
  CHECK(doe::encode(a, 0.2) == doctest::Approx(-1));
  CHECK(doe::encode(a, 0.6) == doctest::Approx(1));
  CHECK(doe::encode(a, 0.4) == doctest::Approx(0));
  CHECK(doe::decode(a, 0.5) == doctest::Approx(0.5));
  CHECK(doe::decode(a, doe::encode(a, 0.37)) == doctest::Approx(0.37));
}

TEST_CASE("coding a whole design checks the row widths") {
  const std::vector<doe::Factor> f{{"A", 0.2, 0.6}, {"B", 0.01, 0.09}};
  const auto coded = doe::encode(doe::Matrix{{0.6, 0.01}, {0.4, 0.05}}, f);
  CHECK(coded[0][0] == doctest::Approx(1));
  CHECK(coded[0][1] == doctest::Approx(-1));
  CHECK(coded[1][1] == doctest::Approx(0));
  CHECK_THROWS_WITH_AS(doe::encode(doe::Matrix{{0.6}}, f), "design row 1 has 1 values, expected 2",
                       std::invalid_argument);
  CHECK_THROWS_AS(doe::encode(doe::Factor{"C", 1, 1}, 1.0), std::invalid_argument);
}
