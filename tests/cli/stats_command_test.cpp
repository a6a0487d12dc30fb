// `repose stats` end to end: the paper's Tables 14-16 from its CSV files and printed summary
// statistics, each test form, and the bad-input messages word for word.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "run_command.h"

namespace {

const std::string kTable14 = std::string("'") + REPOSE_TEST_DATA_DIR + "/wang2022/verification_table14.csv'";

nlohmann::json runJson(const std::string& args) {
  const auto r = runRepose(args + " --json");
  INFO(args << "\nstderr: " << r.err);
  REQUIRE(r.exitCode == 0);
  return nlohmann::json::parse(r.out);
}

// A CSV file in the temporary directory, removed with the object.
struct TempCsv {
  std::filesystem::path path;
  explicit TempCsv(const std::string& text)
      : path(std::filesystem::temp_directory_path() / ("repose-stats-" + std::to_string(::getpid()) + "-" +
                                                       std::to_string(std::hash<std::string>{}(text)) + ".csv")) {
    std::ofstream(path) << text;
  }
  ~TempCsv() { std::filesystem::remove(path); }
  std::string arg() const {
    std::string quoted = path.string();
    quoted.insert(quoted.begin(), '\'');
    quoted.push_back('\'');
    return quoted;
  }
};

}  // namespace

TEST_CASE("repose stats shapiro: Table 14's simulated angles give R's W and p") {
  const auto j = runJson("stats shapiro " + kTable14 + " --column SH361_sim_deg --column SH363_sim_deg");
  CHECK(j["test"] == "shapiro_wilk");
  REQUIRE(j["results"].size() == 2);
  CHECK(j["results"][0]["name"] == "SH361_sim_deg");
  CHECK(j["results"][0]["W"].get<double>() == doctest::Approx(0.896856671910465).epsilon(1e-9));  // R shapiro.test
  CHECK(j["results"][0]["p"].get<double>() == doctest::Approx(0.392757042360784).epsilon(1e-9));
  CHECK(j["results"][1]["W"].get<double>() == doctest::Approx(0.899748257610993).epsilon(1e-9));
  CHECK(j["results"][1]["p"].get<double>() == doctest::Approx(0.4084957019802).epsilon(1e-9));
}

TEST_CASE("repose stats ftest --summary reproduces Table 15 from the printed variances") {
  const auto j = runJson("stats ftest --summary 19.82,0.44498,5 --summary 19.54,2.94128,5");
  CHECK(j["F"].get<double>() == doctest::Approx(0.15129).epsilon(1e-4));
  CHECK(j["df1"] == 4);
  CHECK(j["p_one_sided_excel"].get<double>() == doctest::Approx(0.04727).epsilon(1e-4));
  CHECK(j["F_critical_one_sided_excel"].get<double>() == doctest::Approx(0.15654).epsilon(1e-4));
  const auto excel = runRepose("stats ftest --summary 19.82,0.44498,5 --summary 19.54,2.94128,5 --excel");
  CHECK(excel.exitCode == 0);
  CHECK(excel.out.find("P(F<=f) one-tail     0.0472655") != std::string::npos);
}

TEST_CASE("repose stats ttest --excel reproduces Table 16 from the printed means and Table 14's variance") {
  const auto j = runJson("stats ttest --summary 19.82,0.03398,5 --summary 19.54,2.94128,5 --excel");
  CHECK(j["test"] == "welch_t");
  CHECK(j["t"].get<double>() == doctest::Approx(0.36298).epsilon(1e-4));
  CHECK(j["df"] == 4);
  CHECK(j["df_satterthwaite"].get<double>() == doctest::Approx(4.0924).epsilon(1e-4));
  CHECK(j["p_two_sided"].get<double>() == doctest::Approx(0.73499).epsilon(1e-4));
  CHECK(j["p_one_sided"].get<double>() == doctest::Approx(0.36749).epsilon(1e-4));
  CHECK(j["t_critical_two_sided"].get<double>() == doctest::Approx(2.77645).epsilon(1e-5));
  // Without --excel the df stays 4.09 (R t.test) and P moves in the fourth digit.
  const auto r = runJson("stats ttest --summary 19.82,0.03398,5 --summary 19.54,2.94128,5");
  CHECK(r["p_two_sided"].get<double>() == doctest::Approx(0.734594803852979).epsilon(1e-9));
}

TEST_CASE("repose stats ttest: Welch on columns, paired and one-sample forms match R t.test") {
  const auto w = runJson("stats ttest " + kTable14 + " --column SH361_sim_deg --column SH363_sim_deg");
  CHECK(w["t"].get<double>() == doctest::Approx(-12.4332465093196).epsilon(1e-9));  // case ttest_t14_welch
  CHECK(w["df"].get<double>() == doctest::Approx(5.51783288831816).epsilon(1e-9));
  const std::string before = "12.9,13.5,12.8,15.6,17.2,19.2,12.6,15.3,14.4,11.3",
                    after = "12.7,13.6,12.0,15.2,16.8,20.0,12.0,15.9,16.0,11.1";
  const auto p = runJson("stats ttest --paired --values " + before + " --values " + after);
  CHECK(p["test"] == "paired_t");
  CHECK(p["t"].get<double>() == doctest::Approx(-0.2133084751273905).epsilon(1e-9));  // tests/data/stats/r_cases.json
  CHECK(p["df"] == 9);
  const auto one = runJson("stats ttest --values 2.1,3.4,1.9,5.6,4.4,3.3,2.8,4.9,3.7,3.1,2.5,6.8 --mu 3");
  CHECK(one["test"] == "one_sample_t");
  CHECK(one["p_two_sided"].get<double>() == doctest::Approx(0.12353362393055727).epsilon(1e-9));
  const auto pooled = runJson("stats ttest " + kTable14 + " --column SH361_sim_deg --column SH363_sim_deg --pooled");
  CHECK(pooled["test"] == "pooled_t");
  CHECK(pooled["df"] == 8);
}

TEST_CASE("repose stats describe, lilliefors, ad and ks on the command line") {
  const auto d = runJson("stats describe " + kTable14 + " --column SH361_sim_deg");
  CHECK(d["results"][0]["n"] == 5);
  CHECK(d["results"][0]["mean"].get<double>() == doctest::Approx(19.824));
  CHECK(d["results"][0]["variance"].get<double>() == doctest::Approx(0.03398).epsilon(1e-9));
  CHECK(d["results"][0]["q1"].get<double>() == doctest::Approx(19.67));
  const auto l = runJson("stats lilliefors " + kTable14 + " --column SH361_sim_deg");
  CHECK(l["results"][0]["D"].get<double>() == doctest::Approx(0.239843526162565).epsilon(1e-9));  // nortest
  CHECK(l["results"][0]["p"].get<double>() == doctest::Approx(0.450090644787629).epsilon(1e-9));
  const auto a = runJson("stats ad --values 148,154,158,160,161,162,166,170,182,195,236");
  CHECK(a["results"][0]["A"].get<double>() > 0);
  CHECK(a["results"][0]["p"].get<double>() < 0.05);
  const auto k2 = runJson(
      "stats ks --values 2.1,3.4,1.9,5.6,4.4,3.3,2.8,4.9,3.7,3.1,2.5,6.8 --values 4.2,5.1,3.9,6.6,5.8,4.9,7.2,5.5,6.1");
  CHECK(k2["test"] == "ks_two_sample");
  CHECK(k2["p"].get<double>() == doctest::Approx(0.011968836117437487).epsilon(1e-9));  // R ks.test, exact
  const auto k1 = runJson("stats ks " + kTable14 + " --column SH361_sim_deg --mean 19.8 --sd 0.2");
  CHECK(k1["results"][0]["exact"] == true);
  CHECK(k1["results"][0]["p"].get<double>() > 0.05);
}

TEST_CASE("repose stats anova --group and outliers (Tukey, Mahalanobis) on a CSV file") {
  const TempCsv csv("angle,rig\n19.1,A\n19.5,A\n19.3,A\n20.4,B\n20.9,B\n20.1,B\n19.8,C\n19.6,C\n20.0,C\n");
  const auto a = runJson("stats anova " + csv.arg() + " --column angle --group rig");
  CHECK(a["between"]["df"] == 2);
  CHECK(a["within"]["df"] == 6);
  REQUIRE(a["groups"].size() == 3);
  CHECK(a["groups"][1]["name"] == "B");
  CHECK(a["F"].get<double>() == doctest::Approx(a["between"]["ms"].get<double>() / a["within"]["ms"].get<double>()));

  const auto t = runJson("stats outliers --values 1,2,3,4,5,6,7,8,9,30");
  CHECK(t["results"][0]["outliers"] == nlohmann::json::array({30.0}));
  CHECK(t["results"][0]["inner_fences"][1].get<double>() ==
        doctest::Approx(14.5));  // R type 7, case boxplot_outlier_n10

  const TempCsv two("x,y\n1,2.1\n2,3.9\n3,6.2\n4,8.1\n5,9.8\n6,12.2\n7,13.9\n8,16.1\n9,2.0\n");
  const auto m = runJson("stats outliers " + two.arg() + " --column x --column y --cutoff beta");
  CHECK(m["test"] == "mahalanobis");
  CHECK(m["D2"].size() == 9);
  CHECK(m["outlier_rows"] == nlohmann::json::array({9}));
}

TEST_CASE("repose stats bad input: one clear error line each") {
  const auto few = runRepose("stats shapiro --values 1,2");
  CHECK(few.exitCode == 1);
  CHECK(few.err == "repose: error: Shapiro-Wilk test needs at least 3 values, got 2\n");
  const auto constant = runRepose("stats shapiro --values 3,3,3,3");
  CHECK(constant.err == "repose: error: Shapiro-Wilk test: all 4 values are equal (3), the data are constant\n");
  const auto column = runRepose("stats describe " + kTable14 + " --column nope");
  CHECK(column.exitCode == 1);
  CHECK(column.err.find(
            "no column 'nope' (columns: run, SH361_sim_deg, SH361_rel_err_pct, SH363_sim_deg, SH363_rel_err_pct)") !=
        std::string::npos);
  const TempCsv bad("a,b\n1,2\nNaN,3\n4,\n");
  const auto nan = runRepose("stats describe " + bad.arg() + " --column a");
  CHECK(nan.err.find("row 3, column 'a': NaN is not a value") != std::string::npos);
  const auto empty = runRepose("stats ttest --paired " + bad.arg() + " --column a --column b");
  CHECK(empty.exitCode == 1);
  CHECK(empty.err.find("row 3, column 'a': NaN is not a value") != std::string::npos);
  const TempCsv gap("a,b\n1,2\n2,\n3,4\n");
  const auto aligned = runRepose("stats outliers " + gap.arg() + " --column a --column b");
  CHECK(aligned.err.find("row 3, column 'b': empty cell") != std::string::npos);
  const auto values = runRepose("stats shapiro --values 1,nan,3");
  CHECK(values.exitCode == 2);
  CHECK(values.err == "repose: error: --values: 'nan' is not a finite number\n");
  const auto none = runRepose("stats describe");
  CHECK(none.exitCode == 2);
  CHECK(none.err == "repose: error: no data: give FILE.csv --column NAME, or --values 1.2,3.4,...\n");
  const auto count = runRepose("stats ftest --values 1,2,3");
  CHECK(count.err == "repose: error: stats ftest takes two samples, got 1\n");
}
