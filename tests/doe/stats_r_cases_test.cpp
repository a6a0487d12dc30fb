// Checks against tests/data/stats/r_cases.json: R 4.2.2 / nortest 1.0-4 answers, made by
// tests/data/stats/make_r_cases.R, for what reference_cases.json does not cover (Anderson-Darling,
// larger Shapiro-Wilk and Lilliefors samples, one-sided and asymptotic KS, two-sample KS with and
// without ties, paired and one-sample t, all nine quantile types). Relative error <= 1e-9.
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "repose/doe/stats.h"

using namespace repose;
using nlohmann::json;

namespace {

constexpr double kRel = 1e-9;

const json& rCases() {
  static const json all = [] {
    std::ifstream in(std::string(REPOSE_TEST_DATA_DIR) + "/stats/r_cases.json");
    REQUIRE(in.good());
    return json::parse(in);
  }();
  return all;
}

std::vector<const json*> ofKind(const std::string& kind) {
  std::vector<const json*> out;
  for (const auto& c : rCases()["cases"])
    if (c["kind"] == kind) out.push_back(&c);
  REQUIRE(!out.empty());
  return out;
}

std::vector<double> sample(const std::string& name) {
  return rCases()["samples"][name].get<std::vector<double>>();
}

void near(double actual, double expected, const std::string& what) {
  INFO(what << ": actual " << actual << ", expected " << expected);
  CHECK(std::fabs(actual - expected) <= kRel * std::max(std::fabs(expected), 1e-300));
}

doe::Alternative alternative(const json& c) {
  const std::string a = c["inputs"]["alternative"];
  return a == "two.sided" ? doe::Alternative::TwoSided
         : a == "less"    ? doe::Alternative::Less
                          : doe::Alternative::Greater;
}

doe::KsMethod method(const json& c) {
  return c["inputs"]["exact"].get<bool>() ? doe::KsMethod::Exact : doe::KsMethod::Asymptotic;
}

}  // namespace

TEST_CASE("stats R cases: Anderson-Darling A and p match nortest::ad.test") {
  for (const json* c : ofKind("anderson_darling")) {
    const auto r = doe::andersonDarling((*c)["inputs"]["x"].get<std::vector<double>>());
    near(r.A, (*c)["expected"]["A"], (*c)["id"].get<std::string>() + " A");
    near(r.p, (*c)["expected"]["p"], (*c)["id"].get<std::string>() + " p");
  }
}

TEST_CASE("stats R cases: Shapiro-Wilk for n = 30, 40, 150 (Royston's n >= 12 branch)") {
  for (const json* c : ofKind("shapiro_wilk")) {
    const auto r = doe::shapiroWilk((*c)["inputs"]["x"].get<std::vector<double>>());
    near(r.W, (*c)["expected"]["W"], (*c)["id"].get<std::string>() + " W");
    near(r.p, (*c)["expected"]["p"], (*c)["id"].get<std::string>() + " p");
  }
}

TEST_CASE("stats R cases: Lilliefors beyond the p > 0.1 branch and beyond n = 100") {
  for (const json* c : ofKind("lilliefors")) {
    const auto r = doe::lilliefors((*c)["inputs"]["x"].get<std::vector<double>>());
    near(r.D, (*c)["expected"]["D"], (*c)["id"].get<std::string>() + " D");
    near(r.p, (*c)["expected"]["p"], (*c)["id"].get<std::string>() + " p");
  }
}

TEST_CASE("stats R cases: one-sample KS, two- and one-sided, exact and asymptotic") {
  for (const json* c : ofKind("ks_one_sample")) {
    const auto& in = (*c)["inputs"];
    const auto r = doe::ksOneSampleNormal(in["x"].get<std::vector<double>>(), in["mean"], in["sd"],
                                          {.alternative = alternative(*c), .method = method(*c)});
    near(r.D, (*c)["expected"]["D"], (*c)["id"].get<std::string>() + " D");
    near(r.p, (*c)["expected"]["p"], (*c)["id"].get<std::string>() + " p");
  }
}

TEST_CASE("stats R cases: two-sample KS, exact (also with ties) and asymptotic") {
  for (const json* c : ofKind("ks_two_sample")) {
    const auto& in = (*c)["inputs"];
    const auto r = doe::ksTwoSample(in["x"].get<std::vector<double>>(), in["y"].get<std::vector<double>>(),
                                    {.alternative = alternative(*c), .method = method(*c)});
    near(r.D, (*c)["expected"]["D"], (*c)["id"].get<std::string>() + " D");
    near(r.p, (*c)["expected"]["p"], (*c)["id"].get<std::string>() + " p");
  }
}

TEST_CASE("stats R cases: paired, one-sample and shifted Welch t-tests match R t.test") {
  auto check = [](const json& c, const doe::TTest& r) {
    const std::string id = c["id"];
    const auto& e = c["expected"];
    near(r.t, e["t"], id + " t");
    near(r.df, e["df"], id + " df");
    near(r.pTwoSided, e["p_two_sided"], id + " p");
    near(r.confidenceInterval[0], e["conf_int_95"][0], id + " CI low");
    near(r.confidenceInterval[1], e["conf_int_95"][1], id + " CI high");
  };
  check(*ofKind("paired_t")[0], doe::pairedTTest(sample("before"), sample("after")));
  check(*ofKind("one_sample_t")[0], doe::oneSampleTTest(sample("x12"), {.mu = 3}));
  check(*ofKind("welch_t")[0], doe::welchTTest(sample("x12"), sample("y9"), {.mu = -1}));
}

TEST_CASE("stats R cases: quantile types 1 to 9 match R quantile(type =)") {
  const auto& q = rCases()["quantiles"];
  const auto x = sample(q["x"]);
  const auto probs = q["probs"].get<std::vector<double>>();
  for (int type = 1; type <= 9; ++type)
    for (std::size_t i = 0; i < probs.size(); ++i)
      near(doe::quantile(x, probs[i], static_cast<doe::QuantileType>(type)),
           q["by_type"][static_cast<std::size_t>(type - 1)][i],
           "type " + std::to_string(type) + " p " + std::to_string(probs[i]));
}
