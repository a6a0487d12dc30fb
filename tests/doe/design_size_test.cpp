// Designs beyond the stated maximum are refused with their size, before anything is allocated
// (each request below would need from gigabytes to more memory than exists).
#include <doctest/doctest.h>

#include "repose/doe/design.h"
#include "repose/doe/surface.h"

using namespace repose;

TEST_CASE("a design beyond 1,000,000 runs or 10,000,000 values is refused with its size") {
  CHECK(doe::kMaxDesignRuns == 1'000'000);
  CHECK(doe::kMaxDesignValues == 10'000'000);
  CHECK_THROWS_WITH_AS(doe::fullFactorial(30, 2),
                       "a 2-level full factorial of 30 factors has 1073741824 runs; a design has at most 1000000",
                       doe::DesignTooLarge);
  // 3^50 overflows a 64-bit count: the check works on the real size.
  CHECK_THROWS_AS(doe::fullFactorial(50, 3), doe::DesignTooLarge);
  CHECK_THROWS_WITH_AS(doe::fractionalFactorial(22, {"V=ABC"}),
                       "a 2^(22-1) fractional factorial has 2097152 runs; a design has at most 1000000",
                       doe::DesignTooLarge);
  CHECK_THROWS_WITH_AS(doe::latinHypercube(4'000'000'000, 2, 1),
                       "a Latin hypercube has 4000000000 runs; a design has at most 1000000", doe::DesignTooLarge);
  CHECK_THROWS_WITH_AS(doe::latinHypercube(1'000'000, 11, 1),
                       "a Latin hypercube has 1000000 runs of 11 factors (11000000 values); a design has at most "
                       "10000000 values",
                       doe::DesignTooLarge);
  CHECK_THROWS_WITH_AS(doe::centralComposite(2, {.cubeCentres = 1'000'000'000}),
                       "a central composite design of 2 factors and 1000000000 + 0 centre points has 1000000008 runs; "
                       "a design has at most 1000000",
                       doe::DesignTooLarge);
  CHECK_THROWS_AS(doe::withCentrePoints(doe::fullFactorial(2), std::size_t(-1)), doe::DesignTooLarge);
  CHECK_THROWS_AS(doe::stepPath({0, 0}, {1, 1}, 4'000'000'000), doe::DesignTooLarge);
  CHECK_THROWS_AS(doe::steepestAscent({0, Eigen::Vector2d(1, 1), Eigen::Matrix2d::Zero()}, 0.5, 4'000'000'000),
                  doe::DesignTooLarge);
  CHECK_THROWS_AS(doe::randomRunOrder(4'000'000'000, 1), doe::DesignTooLarge);
  // DesignTooLarge is an invalid_argument, as the other design errors are.
  CHECK_THROWS_AS(doe::fullFactorial(21, 2), std::invalid_argument);
}
