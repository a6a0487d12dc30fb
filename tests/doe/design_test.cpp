#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include <doctest/doctest.h>

#include "doe_test_data.h"
#include "repose/doe/design.h"

using namespace repose;

namespace {

double columnDot(const doe::Matrix& m, std::size_t a, std::size_t b) {
  double s = 0;
  for (const auto& r : m) s += r[a] * r[b];
  return s;
}

}  // namespace

TEST_CASE("Plackett-Burman designs reproduce the 1946 generator rows and are orthogonal") {
  const auto& ref = doe_test::referenceCase("pb_1946_generators")["expected"];
  const std::pair<std::size_t, const char*> sizes[] = {{8, "N8"}, {12, "N12"}, {16, "N16"}, {20, "N20"}, {24, "N24"}};
  for (const auto& [N, key] : sizes) {
    const auto d = doe::plackettBurman(N, N - 1);
    REQUIRE(d.size() == N);
    const auto first = ref["first_rows"][key].get<std::vector<double>>();
    CHECK(d[0] == first);
    CHECK(std::all_of(d.back().begin(), d.back().end(), [](double v) { return v == -1; }));
    for (std::size_t a = 0; a < N - 1; ++a)
      for (std::size_t b = a; b < N - 1; ++b) CHECK(columnDot(d, a, b) == (a == b ? double(N) : 0.0));
  }
  CHECK(doe::plackettBurman(12, 11) == ref["PB12_full"].get<doe::Matrix>());
  CHECK(doe::plackettBurman(20, 19) == ref["PB20_full"].get<doe::Matrix>());
  CHECK_THROWS_WITH_AS(doe::plackettBurman(10, 4), "Plackett-Burman designs have 8, 12, 16, 20 or 24 runs, not 10",
                       std::invalid_argument);
  CHECK_THROWS_AS(doe::plackettBurman(12, 12), std::invalid_argument);
}

TEST_CASE("Plackett-Burman 12 runs, 4 factors is the paper's Table 8 in its run order") {
  const auto t8 = doe_test::readPaperTable("plackett_burman_table8.csv");
  const auto d = doe::plackettBurman(12, 4);
  for (std::size_t r = 0; r < 12; ++r)
    for (std::size_t c = 0; c < 4; ++c) CHECK(d[r][c] == std::stod(t8.rows[r][1 + c]));
  // Table 8's run 13 is the centre point.
  const auto withCentre = doe::withCentrePoints(d, 1);
  CHECK(withCentre.back() == std::vector<double>{0, 0, 0, 0});
}

TEST_CASE("Box-Behnken designs: rsm's k = 3 layout and the published run counts for k = 3..7") {
  const auto& ref = doe_test::referenceCase("bbd_rsm_k3_n0_3")["expected"]["matrix"];
  CHECK(doe::withCentrePoints(doe::boxBehnken(3), 3) == ref.get<doe::Matrix>());
  const std::size_t runs[] = {12, 24, 40, 48, 56};
  for (std::size_t k = 3; k <= 7; ++k) {
    const auto d = doe::boxBehnken(k);
    CHECK(d.size() == runs[k - 3]);
    // Every factor at three levels, balanced; every column orthogonal to every other.
    for (std::size_t a = 0; a < k; ++a) {
      for (std::size_t b = a + 1; b < k; ++b) CHECK(columnDot(d, a, b) == 0);
      CHECK(std::count_if(d.begin(), d.end(), [&](const auto& r) { return r[a] == 1; }) ==
            std::count_if(d.begin(), d.end(), [&](const auto& r) { return r[a] == -1; }));
    }
  }
  // k = 7 is built on a balanced incomplete block design: each pair of factors meets in one block.
  const auto d7 = doe::boxBehnken(7);
  for (std::size_t a = 0; a < 7; ++a)
    for (std::size_t b = a + 1; b < 7; ++b)
      CHECK(std::count_if(d7.begin(), d7.end(), [&](const auto& r) { return r[a] != 0 && r[b] != 0; }) == 8);
  CHECK_THROWS_AS(doe::boxBehnken(2), std::invalid_argument);
  CHECK_THROWS_AS(doe::boxBehnken(8), std::invalid_argument);
}

TEST_CASE(
    "central composite designs: rsm's rotatable k = 2 layout, orthogonal-quadratic alpha, inscribed and face-centred") {
  const auto& ref = doe_test::referenceCase("ccd_rsm_k2_rotatable_n0_4_4")["expected"]["matrix"];
  const auto d = doe::centralComposite(2, {.cubeCentres = 4, .axialCentres = 4});
  const auto expected = ref.get<doe::Matrix>();
  REQUIRE(d.size() == expected.size());
  for (std::size_t r = 0; r < d.size(); ++r)
    for (std::size_t c = 0; c < 2; ++c) CHECK(d[r][c] == doctest::Approx(expected[r][c]).epsilon(1e-12));

  // Orthogonal-quadratic α makes the centred square columns uncorrelated.
  for (std::size_t k : {2, 3, 4}) {
    const doe::CcdOptions o{.alpha = doe::CcdAlpha::orthogonalQuadratic, .cubeCentres = 2, .axialCentres = 1};
    const auto ccd = doe::centralComposite(k, o);
    const double n = static_cast<double>(ccd.size());
    double m0 = 0, m1 = 0, cross = 0;
    for (const auto& r : ccd) {
      m0 += r[0] * r[0] / n;
      m1 += r[1] * r[1] / n;
    }
    for (const auto& r : ccd) cross += (r[0] * r[0] - m0) * (r[1] * r[1] - m1);
    CHECK(std::abs(cross) < 1e-12);
  }
  CHECK(doe::ccdAlpha(2, {.alpha = doe::CcdAlpha::orthogonalQuadratic, .cubeCentres = 1}) == doctest::Approx(1.0));
  CHECK(doe::ccdAlpha(3, {}) == doctest::Approx(std::pow(8.0, 0.25)));

  const auto cci = doe::centralComposite(3, {.type = doe::CcdType::inscribed});
  double maxAbs = 0;
  for (const auto& r : cci)
    for (double v : r) maxAbs = std::max(maxAbs, std::abs(v));
  CHECK(maxAbs == doctest::Approx(1.0));
  CHECK(cci[0][0] == doctest::Approx(-1 / std::pow(8.0, 0.25)));
  const auto ccf = doe::centralComposite(3, {.type = doe::CcdType::faceCentred});
  CHECK(ccf.size() == 14);
  CHECK(ccf[8] == std::vector<double>{-1, 0, 0});
}

TEST_CASE("factorial designs in standard order and fractional factorials from generators") {
  const auto f2 = doe::fullFactorial(3, 2);
  REQUIRE(f2.size() == 8);
  CHECK(f2[0] == std::vector<double>{-1, -1, -1});
  CHECK(f2[1] == std::vector<double>{1, -1, -1});
  CHECK(f2[2] == std::vector<double>{-1, 1, -1});
  CHECK(f2[7] == std::vector<double>{1, 1, 1});
  const auto f3 = doe::fullFactorial(2, 3);
  REQUIRE(f3.size() == 9);
  CHECK(f3[0] == std::vector<double>{-1, -1});
  CHECK(f3[4] == std::vector<double>{0, 0});
  CHECK(f3[8] == std::vector<double>{1, 1});

  const auto half = doe::fractionalFactorial(4, {"D=ABC"});
  REQUIRE(half.size() == 8);
  for (const auto& r : half) CHECK(r[3] == r[0] * r[1] * r[2]);
  const auto quarter = doe::fractionalFactorial(5, {"D=AB", "E=-AC"});
  REQUIRE(quarter.size() == 8);
  for (const auto& r : quarter) {
    CHECK(r[3] == r[0] * r[1]);
    CHECK(r[4] == -r[0] * r[2]);
  }
  CHECK_THROWS_WITH_AS(doe::fractionalFactorial(4, {"ABE"}), "generator 'ABE': 'E' is not a base factor (A..C)",
                       std::invalid_argument);
  CHECK_THROWS_AS(doe::fractionalFactorial(4, {"E=ABC"}), std::invalid_argument);
  CHECK_THROWS_AS(doe::fractionalFactorial(2, {"AB", "AB"}), std::invalid_argument);
}

TEST_CASE("Latin hypercube: one point per stratum per factor, reproducible from the seed") {
  const auto d = doe::latinHypercube(10, 3, 42);
  REQUIRE(d.size() == 10);
  for (std::size_t f = 0; f < 3; ++f) {
    std::set<int> strata;
    for (const auto& r : d) {
      CHECK(r[f] >= -1);
      CHECK(r[f] <= 1);
      strata.insert(static_cast<int>(std::floor((r[f] + 1) / 2 * 10)));
    }
    CHECK(strata.size() == 10);
  }
  CHECK(doe::latinHypercube(10, 3, 42) == d);
  CHECK(doe::latinHypercube(10, 3, 43) != d);
}

TEST_CASE("random run order is a permutation fixed by the seed, step paths as in Table 10") {
  const auto o = doe::randomRunOrder(13, 7);
  std::vector<std::size_t> sorted = o;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < 13; ++i) CHECK(sorted[i] == i);
  CHECK(doe::randomRunOrder(13, 7) == o);
  CHECK(doe::randomRunOrder(13, 8) != o);

  // Table 10, SH361: A from 0.27 in steps of 0.066, B from 0 in steps of 0.04.
  const auto t10 = doe_test::readPaperTable("steepest_ascent_table10.csv");
  const auto path = doe::stepPath({0.27, 0.0}, {0.066, 0.04}, 6);
  for (std::size_t s = 0; s < 6; ++s) {
    CHECK(path[s][0] == doctest::Approx(std::stod(t10.rows[s][t10.column("A")])).epsilon(1e-12));
    CHECK(path[s][1] == doctest::Approx(std::stod(t10.rows[s][t10.column("B")])).epsilon(1e-12));
  }
}
