// The two orthogonal CCDs against the designs the packages make (tests/data/designs, with the
// scripts that generated them): orthogonal blocking is R rsm's and pyDOE3's "orthogonal",
// orthogonal quadratic is dexpy's (Stat-Ease) "orthogonal".
#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "repose/doe/design.h"

using namespace repose;

namespace {

nlohmann::json designCases(const std::string& file) {
  std::ifstream in(std::string(REPOSE_TEST_DATA_DIR) + "/designs/" + file);
  REQUIRE(in);
  return nlohmann::json::parse(in)["cases"];
}

doe::CcdOptions options(const nlohmann::json& c, doe::CcdAlpha alpha) {
  doe::CcdOptions o;
  o.alpha = alpha;
  o.type = c["type"] == "inscribed" ? doe::CcdType::inscribed : doe::CcdType::circumscribed;
  if (c["alpha"] == "faces") o.type = doe::CcdType::faceCentred;
  if (c.contains("centres")) {
    o.cubeCentres = c["centres"];  // unblocked: α depends on the total only
  } else {
    o.cubeCentres = c["cube_centres"];
    o.axialCentres = c["axial_centres"];
  }
  return o;
}

void checkSameRuns(doe::Matrix got, doe::Matrix expected, bool sameOrder) {
  REQUIRE(got.size() == expected.size());
  if (!sameOrder) {  // the packages list the cube in another order: compare the runs as multisets
    std::sort(got.begin(), got.end());
    std::sort(expected.begin(), expected.end());
  }
  for (std::size_t r = 0; r < got.size(); ++r)
    for (std::size_t f = 0; f < got[r].size(); ++f) {
      INFO("run " << r + 1 << ", factor " << f + 1);
      CHECK(std::abs(got[r][f] - expected[r][f]) <= 1e-12);
    }
}

// Σx_f²/n of the rows [begin, end): orthogonal blocks have the same value in each block.
double blockSecondMoment(const doe::Matrix& d, std::size_t begin, std::size_t end, std::size_t f) {
  double s = 0;
  for (std::size_t r = begin; r < end; ++r) s += d[r][f] * d[r][f];
  return s / static_cast<double>(end - begin);
}

}  // namespace

TEST_CASE("CCD orthogonal-blocking alpha is R rsm's ccd(alpha = \"orthogonal\"), run for run") {
  std::size_t checked = 0;
  for (const auto& c : designCases("ccd_rsm_cases.json")) {
    CAPTURE(c["call"].get<std::string>());
    const auto alpha = c["alpha"] == "rotatable" ? doe::CcdAlpha::rotatable : doe::CcdAlpha::orthogonalBlocking;
    const auto d = doe::centralComposite(c["k"], options(c, alpha));
    checkSameRuns(d, c["matrix"].get<doe::Matrix>(), true);
    ++checked;
  }
  CHECK(checked == 14);
  // The review's k = 3 and k = 4 with 4 + 4 centre points.
  CHECK(doe::ccdAlpha(3, {.alpha = doe::CcdAlpha::orthogonalBlocking, .cubeCentres = 4, .axialCentres = 4}) ==
        doctest::Approx(1.8257418583505536).epsilon(1e-14));
  CHECK(doe::ccdAlpha(4, {.alpha = doe::CcdAlpha::orthogonalBlocking, .cubeCentres = 4, .axialCentres = 4}) ==
        doctest::Approx(2.1908902300206647).epsilon(1e-14));
}

TEST_CASE("CCD orthogonal-blocking alpha is pyDOE3's ccdesign(alpha=\"orthogonal\"), orthogonal-quadratic dexpy's") {
  std::size_t pydoe3 = 0, dexpy = 0;
  for (const auto& c : designCases("ccd_python_cases.json")) {
    CAPTURE(c["call"].get<std::string>());
    const bool blocking = c["package"] == "pyDOE3";
    const auto alpha = blocking ? doe::CcdAlpha::orthogonalBlocking : doe::CcdAlpha::orthogonalQuadratic;
    checkSameRuns(doe::centralComposite(c["k"], options(c, alpha)), c["matrix"].get<doe::Matrix>(), false);
    ++(blocking ? pydoe3 : dexpy);
  }
  CHECK(pydoe3 == 18);
  CHECK(dexpy == 9);
  CHECK(doe::ccdAlpha(3, {.alpha = doe::CcdAlpha::orthogonalQuadratic, .cubeCentres = 4, .axialCentres = 4}) ==
        doctest::Approx(1.622729053388396).epsilon(1e-14));
  CHECK(doe::ccdAlpha(4, {.alpha = doe::CcdAlpha::orthogonalQuadratic, .cubeCentres = 4, .axialCentres = 4}) ==
        doctest::Approx(1.8203594422489096).epsilon(1e-14));
}

TEST_CASE("CCD orthogonal blocking: each block has the same second moment of every factor") {
  for (std::size_t k : {2, 3, 5})
    for (const auto& [n0c, n0a] : {std::pair<std::size_t, std::size_t>{4, 4}, {1, 3}, {6, 0}}) {
      const doe::CcdOptions o{.alpha = doe::CcdAlpha::orthogonalBlocking, .cubeCentres = n0c, .axialCentres = n0a};
      const auto d = doe::centralComposite(k, o);
      const std::size_t cube = (std::size_t{1} << k) + n0c;
      for (std::size_t f = 0; f < k; ++f)
        CHECK(blockSecondMoment(d, 0, cube, f) ==
              doctest::Approx(blockSecondMoment(d, cube, d.size(), f)).epsilon(1e-14));
    }
}
