// The paper's verification statistics (Wang et al. 2022, Tables 14–16) from its printed numbers,
// and the recomputed values of reference case paper_validation_tables14_16.
//
// The paper is inconsistent: Table 15 prints SH361's simulated variance as 0.44498, but the
// variance of Table 14's five SH361 values is 0.03398. Table 15's F and P follow from 0.44498;
// Table 16's t follows from 0.03398. Each is reproduced from the numbers it was computed from,
// and the consistent F-test (from Table 14's values) is checked on its own (docs/STATS.md).
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "repose/doe/stats.h"

using namespace repose;

namespace {

std::vector<std::vector<std::string>> readCsv(const std::string& name) {
  std::ifstream in(std::string(REPOSE_TEST_DATA_DIR) + "/wang2022/" + name);
  REQUIRE(in.good());
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

// Table 14: the five simulated angles of one variety.
std::vector<double> table14(const std::string& column) {
  const auto rows = readCsv("verification_table14.csv");
  std::size_t c = 0;
  while (rows[0].at(c) != column) ++c;
  std::vector<double> v;
  for (std::size_t r = 1; r < rows.size(); ++r) v.push_back(std::stod(rows[r].at(c)));
  return v;
}

// Tables 15/16 as printed: (variety, quantity) -> {simulated, physical} cells.
std::map<std::pair<std::string, std::string>, std::pair<std::string, std::string>> table15and16() {
  std::map<std::pair<std::string, std::string>, std::pair<std::string, std::string>> t;
  for (const auto& row : readCsv("verification_tests_table15_16.csv"))
    if (row.size() >= 3) t[{row[0], row[1]}] = {row[2], row.size() > 3 ? row[3] : ""};
  return t;
}

double sim(const std::string& variety, const std::string& q) {
  return std::stod(table15and16().at({variety, q}).first);
}
double phys(const std::string& variety, const std::string& q) {
  return std::stod(table15and16().at({variety, q}).second);
}

doe::SampleSummary printed(const std::string& variety, bool simulated) {
  const auto n = static_cast<std::size_t>(simulated ? sim(variety, "n") : phys(variety, "n"));
  return simulated ? doe::SampleSummary{n, sim(variety, "mean_deg"), sim(variety, "variance")}
                   : doe::SampleSummary{n, phys(variety, "mean_deg"), phys(variety, "variance")};
}

const nlohmann::json& validationCase() {
  static const nlohmann::json c = [] {
    std::ifstream in(std::string(REPOSE_TEST_DATA_DIR) + "/reference/reference_cases.json");
    const auto all = nlohmann::json::parse(in);
    for (const auto& k : all["cases"])
      if (k["id"] == "paper_validation_tables14_16") return k;
    FAIL("case paper_validation_tables14_16 missing");
    return nlohmann::json{};
  }();
  return c;
}

// Printed to five decimals: half a unit in the last place.
constexpr double kPrinted = 0.5e-5;

}  // namespace

TEST_CASE("paper Table 15: the printed F and one-tailed P follow from the printed variances (SH361 0.44498)") {
  // As printed: simulated variance 0.44498 vs physical 2.94128, five values each.
  const auto f = doe::varianceFTest(printed("SH361", true), printed("SH361", false));
  CHECK(std::fabs(f.F - sim("SH361", "F")) <= kPrinted);                                      // 0.15129
  CHECK(std::fabs(f.pOneSidedExcel - sim("SH361", "P_F_one_tailed")) <= kPrinted);            // 0.04727
  CHECK(std::fabs(f.criticalOneSidedExcel - sim("SH361", "F_crit_one_tailed")) <= kPrinted);  // 0.15654
  CHECK(f.pOneSidedExcel == f.pLower);  // F < 1: Excel reports the lower tail
  // Recomputed digits of the reference case.
  const auto& e = validationCase()["expected"]["SH361_F_test_as_printed (var 0.44498)"];
  CHECK(f.F == doctest::Approx(e["F"].get<double>()).epsilon(1e-9));
  CHECK(f.pLower == doctest::Approx(e["P_one_tail_lower"].get<double>()).epsilon(1e-9));
  CHECK(f.criticalLower == doctest::Approx(e["F_crit_one_tail_lower_0.05"].get<double>()).epsilon(1e-9));
  CHECK(f.pTwoSided == doctest::Approx(e["P_two_sided_R_var_test"].get<double>()).epsilon(1e-9));

  const auto g = doe::varianceFTest(printed("SH363", true), printed("SH363", false));
  CHECK(std::fabs(g.F - sim("SH363", "F")) <= kPrinted);                                      // 0.02940
  CHECK(std::fabs(g.pOneSidedExcel - sim("SH363", "P_F_one_tailed")) <= kPrinted);            // 0.00240
  CHECK(std::fabs(g.criticalOneSidedExcel - sim("SH363", "F_crit_one_tailed")) <= kPrinted);  // 0.15654
}

TEST_CASE("paper Table 14 vs 15: SH361's printed variance 0.44498 is not that of its five simulated values") {
  const auto sh361 = doe::summarize(table14("SH361_sim_deg"));
  const auto sh363 = doe::summarize(table14("SH363_sim_deg"));
  const auto& e = validationCase()["expected"];
  CHECK(sh361.variance == doctest::Approx(e["SH361_sim_var_from_table14"].get<double>()).epsilon(1e-9));  // 0.03398
  CHECK(sh363.variance == doctest::Approx(e["SH363_sim_var_from_table14"].get<double>()).epsilon(1e-9));  // 0.1724
  CHECK(std::fabs(sh361.variance - sim("SH361", "variance")) > 0.4);        // printed 0.44498: inconsistent
  CHECK(std::fabs(sh363.variance - sim("SH363", "variance")) <= kPrinted);  // printed 0.1724: consistent
  CHECK(std::fabs(sh361.mean - sim("SH361", "mean_deg")) <= 0.005);
  CHECK(std::fabs(sh363.mean - sim("SH363", "mean_deg")) <= 0.005);
}

TEST_CASE("paper Table 15 recomputed consistently: F-tests from Table 14's simulated values") {
  const auto& e = validationCase()["expected"];
  const auto sh361 = doe::summarize(table14("SH361_sim_deg"));
  const auto f = doe::varianceFTest(sh361, printed("SH361", false));
  const auto& e1 = e["SH361_F_test_with_table14_var"];
  CHECK(f.F == doctest::Approx(e1["F"].get<double>()).epsilon(1e-9));
  CHECK(f.pLower == doctest::Approx(e1["P_one_tail_lower"].get<double>()).epsilon(1e-9));
  CHECK(f.pTwoSided == doctest::Approx(e1["P_two_sided_R_var_test"].get<double>()).epsilon(1e-9));
  CHECK(f.pOneSidedExcel < 0.05);  // the conclusion (unequal variances) holds, more strongly

  const auto g = doe::varianceFTest(doe::summarize(table14("SH363_sim_deg")), printed("SH363", false));
  const auto& e2 = e["SH363_F_test"];
  CHECK(g.F == doctest::Approx(e2["F"].get<double>()).epsilon(1e-9));
  CHECK(g.pLower == doctest::Approx(e2["P_one_tail_lower"].get<double>()).epsilon(1e-9));
  CHECK(g.pTwoSided == doctest::Approx(e2["P_two_sided_R_var_test"].get<double>()).epsilon(1e-9));
  CHECK(g.criticalOneSidedExcel == doctest::Approx(e2["F_crit_one_tail_lower_0.05"].get<double>()).epsilon(1e-9));
}

TEST_CASE("paper Table 16: Excel's rounded Welch df reproduces t and P from the printed means (variance 0.03398)") {
  const auto& e = validationCase()["expected"];
  // Table 16's t follows from Table 14's variance 0.03398, not the 0.44498 it prints.
  const auto simulated =
      doe::SampleSummary{5, sim("SH361", "mean_deg"), doe::summarize(table14("SH361_sim_deg")).variance};
  const auto excel = doe::welchTTest(simulated, printed("SH361", false), {.excelRoundedDf = true});
  CHECK(std::fabs(excel.t - sim("SH361", "welch_t")) <= kPrinted);                           // 0.36298
  CHECK(excel.df == sim("SH361", "welch_df_reported"));                                      // 4
  CHECK(std::fabs(excel.pTwoSided - sim("SH361", "P_t_two_tailed")) <= kPrinted);            // 0.73499
  CHECK(std::fabs(excel.pOneSided - 0.36749) <= kPrinted);                                   // Table 16 one-tailed
  CHECK(std::fabs(excel.criticalTwoSided - sim("SH361", "t_crit_two_tailed")) <= kPrinted);  // 2.77645
  CHECK(std::fabs(excel.criticalOneSided - 2.13185) <= kPrinted);

  const auto& w = e["SH361_welch_excel (means 19.82 vs 19.54, var 0.03398)"];
  CHECK(excel.t == doctest::Approx(w["t"].get<double>()).epsilon(1e-9));
  CHECK(excel.dfSatterthwaite == doctest::Approx(w["df_welch"].get<double>()).epsilon(1e-9));
  CHECK(excel.df == w["df_excel_rounded"].get<double>());
  CHECK(excel.pTwoSided == doctest::Approx(w["P_two_tail_excel_df"].get<double>()).epsilon(1e-9));
  CHECK(excel.pOneSided == doctest::Approx(w["P_one_tail_excel_df"].get<double>()).epsilon(1e-9));
  CHECK(excel.criticalTwoSided == doctest::Approx(w["t_crit_two_tail_excel_df"].get<double>()).epsilon(1e-9));
  // The case's t_crit_one_tail_excel_df (2.13184678133629) is 2.3e-9 below R's qt(0.95, 4) =
  // 2.13184678632665 (case distribution_functions); it is checked against R's value.
  CHECK(excel.criticalOneSided == doctest::Approx(2.13184678632665).epsilon(1e-12));
  CHECK(std::fabs(excel.criticalOneSided - w["t_crit_one_tail_excel_df"].get<double>()) < 1e-8);

  // Unrounded Satterthwaite df (R's t.test) gives a slightly different P.
  const auto welch = doe::welchTTest(simulated, printed("SH361", false));
  CHECK(welch.df == doctest::Approx(4.092410013043043).epsilon(1e-9));
  CHECK(welch.pTwoSided == doctest::Approx(w["P_two_tail_welch_df"].get<double>()).epsilon(1e-9));
  CHECK(std::fabs(welch.pTwoSided - sim("SH361", "P_t_two_tailed")) > kPrinted);  // 0.73459, not 0.73499

  // With the variance Table 16 prints (0.44498), t would be 0.3402, not 0.36298.
  const auto asPrinted = doe::welchTTest(printed("SH361", true), printed("SH361", false), {.excelRoundedDf = true});
  CHECK(std::fabs(asPrinted.t - sim("SH361", "welch_t")) > 0.01);
}

TEST_CASE("paper Table 16, SH363: t and P from the test mean the printed 22.44 was rounded from") {
  const auto& c = validationCase();
  const double testMean = c["inputs"]["test_SH363"]["mean_inferred"];
  // t printed to five decimals pins the test mean to 22.435 ± 6e-6: the printed 22.44 is 22.435
  // rounded half up. With 22.44 itself t would be −0.0819.
  CHECK(std::fabs(testMean - 22.435) < 6e-6);
  CHECK(std::fabs(doe::welchTTest(doe::summarize(table14("SH363_sim_deg")), printed("SH363", false)).t -
                  sim("SH363", "welch_t")) > 0.004);
  const auto simulated = doe::summarize(table14("SH363_sim_deg"));
  const auto r = doe::welchTTest(simulated, {5, testMean, phys("SH363", "variance")}, {.excelRoundedDf = true});
  const auto& w = c["expected"]["SH363_welch_excel (inferred test mean)"];
  CHECK(r.t == doctest::Approx(w["t"].get<double>()).epsilon(1e-9));
  CHECK(r.dfSatterthwaite == doctest::Approx(w["df_welch"].get<double>()).epsilon(1e-9));
  CHECK(r.pTwoSided == doctest::Approx(w["P_two_tail_excel_df"].get<double>()).epsilon(1e-9));
  CHECK(std::fabs(r.t - sim("SH363", "welch_t")) <= kPrinted);                 // −0.07736
  CHECK(std::fabs(r.pTwoSided - sim("SH363", "P_t_two_tailed")) <= kPrinted);  // 0.94205
  CHECK(std::fabs(r.pOneSided - 0.47103) <= kPrinted);
}
