#include "doe_json.h"

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace repose::cli {

namespace {

nlohmann::json coefficientsJson(const std::vector<doe::CoefficientRow>& rows) {
  auto out = nlohmann::json::array();
  for (const auto& r : rows)
    out.push_back({{"term", r.term},
                   {"estimate", jsonNumber(r.estimate)},
                   {"std_error", jsonNumber(r.stdError)},
                   {"t", jsonNumber(r.t)},
                   {"p", jsonNumber(r.p)},
                   {"vif", jsonNumber(r.vif)}});
  return out;
}

nlohmann::json factorsJson(const std::vector<doe::Factor>& factors) {
  auto out = nlohmann::json::array();
  for (const auto& f : factors) out.push_back({{"name", f.name}, {"low", f.low}, {"high", f.high}});
  return out;
}

}  // namespace

nlohmann::json jsonNumber(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json analysisJson(const doe::Analysis& a) {
  nlohmann::json j;
  j["factors"] = factorsJson(a.factors);
  j["coefficients"] = coefficientsJson(a.coefficients);
  j["coefficients_actual"] = coefficientsJson(a.coefficientsActual);
  j["anova"] = nlohmann::json::array();
  for (const auto& r : a.anova)
    j["anova"].push_back({{"source", r.source},
                          {"ss", jsonNumber(r.ss)},
                          {"df", r.df},
                          {"ms", jsonNumber(r.ms)},
                          {"F", jsonNumber(r.F)},
                          {"p", jsonNumber(r.p)}});
  const auto& s = a.statistics;
  j["fit"] = {{"r2", jsonNumber(s.r2)},
              {"r2_adj", jsonNumber(s.r2Adj)},
              {"r2_pred", jsonNumber(s.r2Pred)},
              {"press", jsonNumber(s.press)},
              {"cv_pct", jsonNumber(s.cvPct)},
              {"adeq_precision", jsonNumber(s.adeqPrecision)},
              {"residual_sd", jsonNumber(s.residualSd)},
              {"mean", jsonNumber(s.mean)},
              {"n", s.n},
              {"p", s.p}};
  j["effects"] = nlohmann::json::array();
  for (const auto& e : a.effects)
    j["effects"].push_back({{"term", e.term},
                            {"effect", jsonNumber(e.effect)},
                            {"ss", jsonNumber(e.ss)},
                            {"contribution_pct", jsonNumber(e.contributionPct)}});
  j["curvature_tested"] = a.curvatureTested;
  if (a.fittedInActualUnits)
    j["no_intercept_origin"] = "actual";
  else if (!a.terms.hasIntercept())
    j["no_intercept_origin"] = "coded";
  else
    j["no_intercept_origin"] = nullptr;
  return j;
}

nlohmann::json modelJson(const doe::ResponseModel& m) {
  nlohmann::json j{{"format", "repose-response-model"}, {"version", 1}, {"response", m.response}};
  j["factors"] = factorsJson(m.factors);
  j["terms"] = nlohmann::json::array();
  for (std::size_t i = 0; i < m.terms.terms.size(); ++i)
    j["terms"].push_back({{"name", m.terms.name(i)}, {"powers", m.terms.terms[i].powers}});
  j["coded_coefficients"] = std::vector<double>(m.coded.data(), m.coded.data() + m.coded.size());
  j["observed_min"] = m.observedMin;
  j["observed_max"] = m.observedMax;
  return j;
}

doe::ResponseModel readModelFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open for reading");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": not valid JSON: " + e.what());
  }
  const std::string where = file.string() + ": ";
  if (j.value("format", "") != "repose-response-model")
    throw std::runtime_error(where +
                             "not a response model (\"format\" is not \"repose-response-model\"); write one "
                             "with 'repose analyze --save-model'");
  try {
    doe::ResponseModel m;
    m.response = j.at("response").get<std::string>();
    for (const auto& f : j.at("factors"))
      m.factors.push_back({f.at("name").get<std::string>(), f.at("low").get<double>(), f.at("high").get<double>()});
    for (const auto& f : m.factors) m.terms.factors.push_back(f.name);
    for (const auto& t : j.at("terms")) {
      auto powers = t.at("powers").get<std::vector<int>>();
      if (powers.size() != m.factors.size())
        throw std::runtime_error("term '" + t.value("name", "?") + "' has " + std::to_string(powers.size()) +
                                 " powers for " + std::to_string(m.factors.size()) + " factors");
      m.terms.terms.push_back(doe::Term{std::move(powers)});
    }
    const auto coef = j.at("coded_coefficients").get<std::vector<double>>();
    if (coef.size() != m.terms.terms.size())
      throw std::runtime_error("\"coded_coefficients\" has " + std::to_string(coef.size()) + " values for " +
                               std::to_string(m.terms.terms.size()) + " terms");
    m.coded = Eigen::Map<const Eigen::VectorXd>(coef.data(), static_cast<Eigen::Index>(coef.size()));
    m.observedMin = j.at("observed_min").get<double>();
    m.observedMax = j.at("observed_max").get<double>();
    return m;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(where + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(where + e.what());
  }
}

}  // namespace repose::cli
