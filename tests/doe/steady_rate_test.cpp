// The steady discharge rate on logs whose rate is known: a start-up, a steady 40 g/s and a
// plateau, with and without a scale's noise, and the logs it refuses.
#include <cmath>
#include <vector>

#include <doctest/doctest.h>

#include "repose/doe/steady_rate.h"

using namespace repose;

namespace {

// 0 g until 1 s, then a start-up over 0.5 s, a steady 40 g/s, a plateau at 200 g from 6.25 s;
// samples every 0.05 s, plus `noise` × a deterministic wobble.
struct Log {
  std::vector<double> t, m;
};
Log discharge(double noise) {
  Log log;
  for (int i = 0; i <= 160; ++i) {
    const double t = 0.05 * i;
    double m = 0;
    if (t > 1.5)
      m = 10 + 40 * (t - 1.5);
    else if (t > 1)
      m = 10 * (t - 1) * (t - 1) / 0.25;  // accelerating start-up, 10 g at 1.5 s
    m = std::min(m, 200.0);
    log.t.push_back(t);
    log.m.push_back(m + noise * std::sin(7.3 * i));
  }
  return log;
}

}  // namespace

TEST_CASE("steady rate: 40 g/s between 20 and 80 % of the rise") {
  const auto log = discharge(0);
  const auto r = doe::steadyRate(log.t, log.m);
  CHECK(r.rate == doctest::Approx(40).epsilon(1e-9));
  CHECK(r.standardError < 1e-9);
  CHECK(r.r2 == doctest::Approx(1.0));
  // 40 g and 160 g are reached at 2.25 s and 5.25 s.
  CHECK(r.windowStart == doctest::Approx(2.25));
  CHECK(r.windowEnd == doctest::Approx(5.25));
  CHECK(r.initialMass == 0);
  CHECK(r.finalMass == 200);
  // A wider window takes in the start-up and reads lower.
  CHECK(doe::steadyRate(log.t, log.m, 0.0, 1.0).rate < 39);
}

TEST_CASE("steady rate: a scale's noise gives a standard error and an interval that holds the rate") {
  const auto log = discharge(0.5);
  const auto r = doe::steadyRate(log.t, log.m);
  CHECK(r.rate == doctest::Approx(40).epsilon(0.01));
  CHECK(r.standardError > 0);
  CHECK(r.ciLow < 40);
  CHECK(r.ciHigh > 40);
  CHECK(r.df == r.lastSample - r.firstSample - 1);
}

TEST_CASE("steady rate: logs it cannot read are refused, saying why") {
  auto log = discharge(0);
  auto back = log;
  back.t[50] = back.t[49];
  try {
    doe::steadyRate(back.t, back.m);
    FAIL("accepted a time that does not increase");
  } catch (const doe::TimeNotIncreasing& e) {
    CHECK(e.index == 50);
    CHECK(std::string(e.what()).find("the time does not increase") != std::string::npos);
  }
  std::vector<double> flat(log.t.size(), 5.0);
  CHECK_THROWS_WITH_AS(doe::steadyRate(log.t, flat), doctest::Contains("the mass never rises"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::steadyRate({0, 1, 2, 3}, {0, 0, 10, 10}), doctest::Contains("fewer than 3 samples"),
                       std::invalid_argument);
  CHECK_THROWS_AS(doe::steadyRate(log.t, log.m, 0.8, 0.2), std::invalid_argument);
  CHECK_THROWS_AS(doe::steadyRate({0, 1}, {0, 1, 2}), std::invalid_argument);
}
