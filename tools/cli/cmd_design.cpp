#include <cctype>
#include <cmath>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "atomic_file.h"
#include "commands.h"
#include "doe_json.h"
#include "doe_levels.h"
#include "errors.h"
#include "repose/doe/design.h"
#include "repose/doe/surface.h"

namespace repose::cli {

namespace {

struct DesignOptions {
  std::string type;
  std::vector<std::string> factors;
  std::size_t k = 0;
  std::size_t runs = 0;
  std::size_t center = 0;
  std::size_t axialCenter = 0;
  bool threeLevel = false;
  std::vector<std::string> generators;
  std::string ccdType = "circumscribed";
  std::string alpha = "rotatable";
  std::string levels;
  std::vector<double> start, step;
  std::size_t steps = 6;
  std::string model;
  double stepCoded = 0.5;
  bool descent = false;
  std::uint64_t seed = 0;
  bool seeded = false;
  std::string output;
  bool json = false;
};

// Names become model terms and CSV headers: a letter, then letters, digits or '_'.
bool isName(const std::string& s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

void checkFactorNames(const DesignOptions& o) {
  for (std::size_t i = 0; i < o.factors.size(); ++i) {
    if (!isName(o.factors[i]))
      throw UsageError("--factors: '" + o.factors[i] + "' is not a name (a letter, then letters, digits or _)");
    for (std::size_t j = 0; j < i; ++j)
      if (o.factors[j] == o.factors[i]) throw UsageError("--factors: '" + o.factors[i] + "' is named twice");
  }
  if (!o.factors.empty() && o.k != 0 && o.k != o.factors.size())
    throw UsageError("-k " + std::to_string(o.k) + " disagrees with --factors, which names " +
                     std::to_string(o.factors.size()) + ": give one of them");
  if (o.factors.empty() && o.k > 26)
    throw UsageError("-k " + std::to_string(o.k) + ": -k names at most 26 factors (A to Z); name more with --factors");
}

std::vector<std::string> factorNames(const DesignOptions& o, std::size_t needed) {
  if (!o.factors.empty()) return o.factors;
  if (needed == 0) throw UsageError("design " + o.type + ": give --factors A,B,... or -k N");
  std::vector<std::string> names;
  for (std::size_t i = 0; i < needed; ++i) names.push_back(std::string(1, static_cast<char>('A' + i)));
  return names;
}

doe::CcdOptions ccdOptions(const DesignOptions& o) {
  doe::CcdOptions c;
  if (o.ccdType == "circumscribed")
    c.type = doe::CcdType::circumscribed;
  else if (o.ccdType == "inscribed")
    c.type = doe::CcdType::inscribed;
  else if (o.ccdType == "face" || o.ccdType == "face-centred")
    c.type = doe::CcdType::faceCentred;
  else
    throw UsageError("--ccd-type: '" + o.ccdType + "' is not one of circumscribed, inscribed, face");
  if (o.alpha == "rotatable")
    c.alpha = doe::CcdAlpha::rotatable;
  else if (o.alpha == "orthogonal" || o.alpha == "orthogonal-blocking")  // "orthogonal": R rsm's, pyDOE3's name
    c.alpha = doe::CcdAlpha::orthogonalBlocking;
  else if (o.alpha == "orthogonal-quadratic")
    c.alpha = doe::CcdAlpha::orthogonalQuadratic;
  else {
    c.alpha = doe::CcdAlpha::value;
    try {
      std::size_t used = 0;
      c.alphaValue = std::stod(o.alpha, &used);
      if (used != o.alpha.size() || !(c.alphaValue > 0) || !std::isfinite(c.alphaValue))
        throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw UsageError("--alpha: '" + o.alpha +
                       "' is not rotatable, orthogonal-blocking (orthogonal), orthogonal-quadratic or a positive "
                       "number");
    }
  }
  c.cubeCentres = o.center;
  c.axialCentres = o.axialCenter;
  return c;
}

struct Built {
  std::vector<std::string> names;
  doe::Matrix coded;   // empty when the design has no coding (user step path without levels)
  doe::Matrix actual;  // empty when no levels are known
  std::vector<doe::Factor> factors;
};

Built build(const DesignOptions& o) {
  checkFactorNames(o);
  Built b;
  const std::size_t k = o.factors.empty() ? o.k : o.factors.size();
  if (o.type == "pb") {
    if (o.runs == 0) throw UsageError("design pb: give --runs 8|12|16|20|24");
    b.names = factorNames(o, k);
    b.coded = doe::withCentrePoints(doe::plackettBurman(o.runs, b.names.size()), o.center);
  } else if (o.type == "ff") {
    b.names = factorNames(o, k);
    b.coded = doe::withCentrePoints(doe::fullFactorial(b.names.size(), o.threeLevel ? 3 : 2), o.center);
  } else if (o.type == "frac") {
    b.names = factorNames(o, k);
    b.coded = doe::withCentrePoints(doe::fractionalFactorial(b.names.size(), o.generators), o.center);
  } else if (o.type == "bbd") {
    b.names = factorNames(o, k);
    b.coded = doe::withCentrePoints(doe::boxBehnken(b.names.size()), o.center);
  } else if (o.type == "ccd") {
    b.names = factorNames(o, k);
    b.coded = doe::centralComposite(b.names.size(), ccdOptions(o));
  } else if (o.type == "lhs") {
    if (o.runs == 0) throw UsageError("design lhs: give --runs N");
    b.names = factorNames(o, k);
    b.coded = doe::latinHypercube(o.runs, b.names.size(), o.seeded ? o.seed : 1);
  } else if (o.type == "steepest") {
    if (!o.model.empty()) {
      const auto m = readModelFile(o.model);
      b.factors = m.factors;
      for (const auto& f : m.factors) b.names.push_back(f.name);
      b.coded = doe::steepestAscent(doe::quadraticForm(m.terms, m.coded), o.stepCoded, o.steps, o.descent);
      b.actual = doe::decode(b.coded, m.factors);
      return b;
    }
    if (o.start.empty() || o.step.empty())
      throw UsageError("design steepest: give --model MODEL.json, or --start and --step (one value per factor)");
    b.names = factorNames(o, o.start.size());
    if (b.names.size() != o.start.size())
      throw UsageError("design steepest: " + std::to_string(b.names.size()) + " factors but " +
                       std::to_string(o.start.size()) + " --start values");
    b.actual = doe::stepPath(o.start, o.step, o.steps);
    return b;
  } else {
    throw UsageError("design: unknown type '" + o.type + "' (pb, ff, frac, bbd, ccd, lhs, steepest)");
  }
  if (!o.levels.empty()) {
    b.factors = selectFactors(readLevelsFile(o.levels), b.names, o.levels);
    b.actual = doe::decode(b.coded, b.factors);
  }
  return b;
}

std::string csvNumber(double v) {
  std::ostringstream s;
  s.precision(10);
  s << (v == 0 ? 0.0 : v);  // no "-0"
  return s.str();
}

// The sizes come from the command line: a design too large to make is a usage error.
Built buildWithinSize(const DesignOptions& o) {
  try {
    return build(o);
  } catch (const doe::DesignTooLarge& e) {
    throw UsageError("design " + o.type + ": " + e.what());
  }
}

void runDesign(const DesignOptions& o) {
  const Built b = buildWithinSize(o);
  const doe::Matrix& shown = b.actual.empty() ? b.coded : b.actual;
  const std::size_t n = shown.size();
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  if (o.seeded && o.type != "steepest") order = doe::randomRunOrder(n, o.seed);

  std::string text;
  if (o.json) {
    nlohmann::json j{{"design", o.type}, {"factors", b.names}, {"randomized", o.seeded && o.type != "steepest"}};
    if (!b.factors.empty()) {
      j["levels"] = nlohmann::json::array();
      for (const auto& f : b.factors) j["levels"].push_back({{"name", f.name}, {"low", f.low}, {"high", f.high}});
    }
    j["runs"] = nlohmann::json::array();
    for (std::size_t r = 0; r < n; ++r) {
      const std::size_t s = order[r];
      nlohmann::json run{{"run", r + 1}, {"std", s + 1}};
      if (!b.coded.empty()) run["coded"] = b.coded[s];
      if (!b.actual.empty()) run["actual"] = b.actual[s];
      j["runs"].push_back(run);
    }
    text = j.dump(2) + "\n";
  } else {
    text = "std,run";
    for (const auto& name : b.names) text += "," + name;
    text += "\n";
    for (std::size_t r = 0; r < n; ++r) {
      const std::size_t s = order[r];
      text += std::to_string(s + 1) + "," + std::to_string(r + 1);
      for (double v : shown[s]) text += "," + csvNumber(v);
      text += "\n";
    }
  }
  if (o.output.empty())
    std::cout << text;
  else
    writeFileAtomically(o.output, text);
}

}  // namespace

void addDesignCommand(CLI::App& app) {
  auto o = std::make_shared<DesignOptions>();
  auto* sub = app.add_subcommand("design", "Generate an experimental design (CSV, coded or in actual units)");
  sub->footer("A design has at most " + std::to_string(doe::kMaxDesignRuns) + " runs and " +
              std::to_string(doe::kMaxDesignValues) + " values (runs x factors).");
  sub->add_option("type", o->type, "pb, ff, frac, bbd, ccd, lhs or steepest")->required();
  sub->add_option("--factors", o->factors, "factor names, e.g. A,B,C")->delimiter(',');
  sub->add_option("-k", o->k, "number of factors when --factors is not given (named A, B, ...)");
  sub->add_option("--runs", o->runs, "runs: Plackett-Burman 8, 12, 16, 20 or 24; Latin hypercube any");
  sub->add_option("--center", o->center, "centre points (ccd: in the cube block)")->capture_default_str();
  sub->add_option("--axial-center", o->axialCenter, "ccd: centre points in the axial block")->capture_default_str();
  sub->add_flag("--three-level", o->threeLevel, "ff: 3^k instead of 2^k");
  sub->add_option("--generators", o->generators, "frac: generators such as D=ABC,E=-AB")->delimiter(',');
  sub->add_option("--ccd-type", o->ccdType, "ccd: circumscribed, inscribed or face")->capture_default_str();
  sub->add_option("--alpha", o->alpha,
                  "ccd: rotatable; orthogonal-blocking (also 'orthogonal', as R rsm and pyDOE3 name it): the cube "
                  "and the axial points are orthogonal blocks; orthogonal-quadratic: the square columns are "
                  "uncorrelated; or a value")
      ->capture_default_str();
  sub->add_option("--levels", o->levels, "CSV factor,low,high: print actual settings instead of coded")
      ->check(CLI::ExistingFile);
  sub->add_option("--start", o->start, "steepest: first point (actual units), one value per factor")->delimiter(',');
  sub->add_option("--step", o->step, "steepest: step per factor (actual units)")->delimiter(',');
  sub->add_option("--steps", o->steps, "steepest: number of points")->capture_default_str();
  sub->add_option("--model", o->model, "steepest: follow the gradient of a model saved by 'repose analyze'")
      ->check(CLI::ExistingFile);
  sub->add_option("--step-coded", o->stepCoded, "steepest --model: coded distance between points")
      ->capture_default_str();
  sub->add_flag("--descent", o->descent, "steepest --model: descend instead of ascend");
  sub->add_option("--seed", o->seed, "randomise the run order (lhs: also the sampling) with this seed")
      ->each([o](const std::string&) { o->seeded = true; });
  sub->add_option("-o,--output", o->output, "write to this file instead of stdout");
  sub->add_flag("--json", o->json, "print JSON");
  sub->callback([o] { runDesign(*o); });
}

}  // namespace repose::cli
