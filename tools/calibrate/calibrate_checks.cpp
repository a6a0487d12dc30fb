#include "calibrate_checks.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <regex>
#include <set>
#include <stdexcept>

#include "calibration_stages.h"
#include "config_reader.h"
#include "executor.h"
#include "heap_config.h"

namespace repose::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Bounds that keep a calibration to what a machine can run: far above any sensible plan,
// low enough that a typo (a million repeats) is caught rather than queued.
constexpr int kMaxReplicates = 100, kMaxCentrePoints = 100, kMaxSteps = 100, kMaxRepeats = 1000, kMaxRounds = 20;
constexpr int kMaxJobs = 4096, kMaxThreads = 1024, kMaxSequentialRuns = 10'000;
constexpr int kMaxSeed = 2'147'483'647;
// The box's corners are checked up to this many factors (2^10 heap configs, well under a second).
constexpr std::size_t kMaxCornerFactors = 10;

class Checker {
 public:
  Checker(CalibrateConfig& c, const fs::path& file) : c_(c), file_(file), read_(c.json, file.string()) {}

  [[noreturn]] void bad(const std::string& pointer, const std::string& what) const {
    throw std::runtime_error(file_.string() + ": " + pointer + ": " + what);
  }

  // A number given inside an object the defaults do not fix (ranges, point): finite.
  double number(const std::string& pointer, const json& v) const {
    if (!v.is_number() || !std::isfinite(v.get<double>())) bad(pointer, "must be a finite number, got " + v.dump());
    return v.get<double>();
  }

  std::size_t factorIndex(const std::string& pointer, const json& name) const {
    if (name.is_string())
      if (const auto i = c_.factorIndex(name.get<std::string>())) return *i;
    bad(pointer, name.dump() + " names no factor");
  }

  // A set of factor names (screening/significant): an array of distinct known names.
  std::vector<std::size_t> factorList(const std::string& pointer) const {
    const json& list = read_.at(pointer);
    if (!list.is_array() || list.empty()) bad(pointer, "must be a non-empty array of factor names");
    std::vector<std::size_t> indices;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const auto k = factorIndex(pointer + "/" + std::to_string(i), list[i]);
      if (std::find(indices.begin(), indices.end(), k) != indices.end())
        bad(pointer + "/" + std::to_string(i), list[i].dump() + " is listed twice");
      indices.push_back(k);
    }
    return indices;
  }

  // A heap config through the heap config's own checks; `where` says which point it is.
  void simulateConfig(json config, unsigned seed, const std::string& pointer, const std::string& where) const {
    config[json::json_pointer(c_.seedKey)] = seed;
    try {
      parseHeapConfig(config, "simulation", fs::path());
    } catch (const std::exception& e) {
      std::string why = e.what();
      if (why.rfind("simulation: ", 0) == 0) why.erase(0, 12);
      bad(pointer, where + " is not a valid simulation: " + why);
    }
  }

  // A point of the designs: every factor at its value.
  void simulate(const std::vector<double>& values, unsigned seed, const std::string& pointer,
                const std::string& where) const {
    simulateConfig(pointConfig(c_, values, seed), seed, pointer, where);
  }

  // The base simulation with one factor's key at `value`.
  json withOne(std::size_t factor, const json& value) const {
    json config = c_.simulation;
    config[json::json_pointer(c_.factors[factor].key)] = value;
    config[json::json_pointer(c_.seedKey)] = c_.baseSeed;
    return config;
  }

  bool valid(const json& config) const {
    try {
      parseHeapConfig(config, "simulation", fs::path());
      return true;
    } catch (const std::exception&) {
      return false;
    }
  }

  std::string describe(const std::vector<double>& values) const {
    std::string s;
    for (std::size_t i = 0; i < values.size(); ++i)
      s += (s.empty() ? "" : ", ") + c_.factors[i].factor.name + " = " + json(values[i]).dump();
    return s;
  }

  void factors() const {
    std::set<std::string> names, keys;
    for (std::size_t i = 0; i < c_.factors.size(); ++i) {
      const auto& f = c_.factors[i];
      const std::string p = "/factors/" + std::to_string(i);
      if (!isFactorName(f.factor.name))
        bad(p + "/name", json(f.factor.name).dump() +
                             " is not a factor name: a letter, then letters, digits or _ (it becomes a model term)");
      if (!names.insert(f.factor.name).second) bad(p + "/name", "\"" + f.factor.name + "\" names two factors");
      if (!keys.insert(f.key).second) bad(p + "/key", "'" + f.key + "' is set by two factors");
      if (f.key == c_.seedKey) bad(p + "/key", "'" + f.key + "' is the runs' random seed (/seed_key)");
      if (!std::isfinite(f.factor.low) || !std::isfinite(f.factor.high)) bad(p, "low and high must be finite");
    }
    // A key that takes a whole number between low and high but not a fraction cannot be a
    // factor (a design's levels and the ascent's steps are fractions of the box). Then each
    // factor's low and high alone on the base simulation, which names the bound at fault, and
    // the centre and the corners together.
    for (std::size_t i = 0; i < c_.factors.size(); ++i) {
      const auto& f = c_.factors[i].factor;
      const std::string p = "/factors/" + std::to_string(i), key = c_.factors[i].key;
      // The same value as a JSON integer and as a JSON number with a fraction part: only a
      // whole-number key tells them apart.
      const double whole = std::round(f.low + (f.high - f.low) / std::numbers::pi);
      if (valid(withOne(i, static_cast<long long>(whole))) && !valid(withOne(i, whole)))
        bad(p + "/key", "'" + key +
                            "' takes whole numbers only: a design's levels lie between low and high, so it "
                            "cannot be a factor");
      simulateConfig(withOne(i, f.low), c_.baseSeed, p + "/low", key + " = " + json(f.low).dump());
      simulateConfig(withOne(i, f.high), c_.baseSeed, p + "/high", key + " = " + json(f.high).dump());
    }
    const auto centre = c_.centres();
    simulate(centre, c_.baseSeed, "/factors", "the centre of the factor box (" + describe(centre) + ")");
    if (c_.factors.size() > kMaxCornerFactors) return;
    for (std::size_t mask = 0; mask < (std::size_t{1} << c_.factors.size()); ++mask) {
      std::vector<double> corner;
      for (std::size_t i = 0; i < c_.factors.size(); ++i)
        corner.push_back((mask >> i) & 1 ? c_.factors[i].factor.high : c_.factors[i].factor.low);
      simulate(corner, c_.baseSeed, "/factors", "the corner " + describe(corner) + " of the factor box");
    }
  }

  void target() const {
    const auto& t = c_.target;
    if (!(t.mean > 0 && t.mean < 90))
      bad(c_.targetPhotos.empty() && t.values.empty() ? "/target/mean_deg" : "/target",
          "a repose angle lies between 0 and 90 degrees, got " + json(t.mean).dump());
    for (std::size_t i = 0; i < t.values.size(); ++i)
      if (!(t.values[i] > 0 && t.values[i] < 90))
        bad(c_.targetPhotos.empty() ? "/target/values/" + std::to_string(i) : "/target/photos",
            "a repose angle lies between 0 and 90 degrees, got " + json(t.values[i]).dump());
    if (!std::isfinite(t.sd) || t.sd < 0) bad("/target/sd_deg", "must be a finite number >= 0");
    read_.integer("/target/n", 0, 1'000'000);
  }

  void seeds() const {
    read_.integer("/base_seed", 0, kMaxSeed);
    const auto& def = heapConfigDefaults();
    const json::json_pointer seedKey(c_.seedKey);
    if (!def.contains(seedKey) || !def[seedKey].is_number_integer())
      bad("/seed_key",
          "'" + c_.seedKey + "' is not a whole-number heap-config key (the runs' seed: /fill/random_seed)");
  }

  void stages() {
    auto& screening = c_.screening;
    screening.skip = read_.boolean("/screening/skip");
    screening.replicates = replicates("/screening/replicates");
    c_.ascent.replicates = replicates("/ascent/replicates");
    c_.surface.replicates = replicates("/surface/replicates");
    screening.centrePoints = count("/screening/center_points", 0, kMaxCentrePoints);
    c_.surface.centrePoints = count("/surface/center_points", 0, kMaxCentrePoints);
    screening.alpha = read_.within("/screening/alpha", 0, 1, true, true);
    if (screening.skip) {
      screening.significant = factorList("/screening/significant");
    } else {
      if (!read_.at("/screening/significant").is_null())
        bad("/screening/significant", "is given only with \"skip\": true (screening finds the significant factors)");
      screening.runs = count("/screening/runs", 1, 1'000);
      try {
        screeningDesign(c_.designFactors(), screening.runs, 0);
      } catch (const std::exception& e) {
        bad("/screening/runs", e.what());
      }
    }
    c_.ascent.steps = count("/ascent/steps", 1, kMaxSteps);
    c_.ascent.skip = read_.boolean("/ascent/skip");
    const json& ranges = read_.at("/surface/ranges");
    if (!ranges.is_null())
      surfaceRanges(ranges);
    else if (c_.ascent.skip)
      bad("/ascent/skip", "give /surface/ranges when skipping the ascent (the surface's box comes from it)");
    c_.surface.design = read_.oneOf("/surface/design", {"grid", "bbd", "ccd"});
    c_.surface.skip = read_.boolean("/surface/skip");
    if (!c_.surface.skip) surfaceDesignFits();
    verification();
    seedsApart();
  }

  // The strategy, and the sequential one's settings (docs/SEQUENTIAL.md). After stages(), whose
  // verification seeds the sequential runs' seeds must stay clear of.
  void strategy() const {
    c_.strategy = read_.oneOf("/strategy", {"paper", "sequential"});
    if (c_.strategy != "sequential") return;
    auto& s = c_.sequential;
    if (read_.at("/sequential/factors").is_null()) {
      s.factors.clear();
      for (std::size_t i = 0; i < c_.factors.size(); ++i) s.factors.push_back(i);
    } else {
      s.factors = factorList("/sequential/factors");
    }
    const std::size_t k = s.factors.size();
    s.noiseFromReplicates = read_.oneOf("/sequential/noise", {"replicates", "fit"}) == "replicates";
    if (s.noiseFromReplicates) {
      const json& r = read_.at("/sequential/replicates");
      if (r.is_number_integer() && r.get<long long>() < 2 && r.get<long long>() >= 0)
        bad("/sequential/replicates",
            "the noise of a run is estimated from replicate fills, which needs at least 2 (got " + r.dump() +
                "); or set /sequential/noise to \"fit\"");
      s.replicates = replicates("/sequential/replicates");
    } else {
      s.replicates = static_cast<unsigned>(read_.integer("/sequential/replicates", 0, kMaxReplicates));
    }
    // The initial Latin hypercube: 2k + 2 points unless given, as a first look at every factor.
    s.initialRuns = read_.at("/sequential/initial_runs").is_null()
                        ? 2 * k + 2
                        : count("/sequential/initial_runs", 2, kMaxSequentialRuns);
    const std::size_t initial = s.initialRuns + s.replicates;
    s.budget = count("/sequential/budget", 2, kMaxSequentialRuns);
    if (s.budget < initial)
      bad("/sequential/budget", std::to_string(s.budget) + " runs is less than the initial design's " +
                                    std::to_string(initial) + " (" + std::to_string(s.initialRuns) +
                                    " Latin-hypercube points and " + std::to_string(s.replicates) +
                                    " replicate fills of the centre)");
    s.batch = read_.at("/sequential/batch").is_null() ? 0 : count("/sequential/batch", 1, kMaxJobs);
    s.probability = read_.within("/sequential/probability", 0, 1, true, true);
    s.explore = read_.within("/sequential/explore", 0, 1, false, false);
    s.candidates = count("/sequential/candidates", 16, 100'000);
    s.seed = static_cast<std::uint64_t>(read_.integer("/sequential/seed", 0, kMaxSeed));
    // Every sequential run has its own fill seed, base_seed + its number, so that the heaps'
    // scatter is independent from run to run as the surrogate's noise assumes.
    const auto& v = c_.verification;
    const unsigned last = c_.baseSeed + static_cast<unsigned>(s.budget) - 1;
    if (!v.skip && v.firstSeed <= last && v.firstSeed + v.rounds * v.repeats > c_.baseSeed)
      bad("/verification/first_seed", "the verification seeds overlap the sequential runs' seeds " +
                                          std::to_string(c_.baseSeed) + "…" + std::to_string(last) +
                                          " (base_seed and /sequential/budget)");
  }

  // closest_to names factors, so its keys cannot be in the defaults.
  void solve() const {
    const json& closest = read_.at("/solve/closest_to");
    if (closest.is_null()) return;
    if (!closest.is_object()) bad("/solve/closest_to", "must be an object {factor: value}");
    for (auto it = closest.begin(); it != closest.end(); ++it) {
      const std::string p = "/solve/closest_to/" + it.key();
      if (!c_.factorIndex(it.key())) bad(p, "names no factor");
      if (!it.value().is_number()) bad(p, "must be a number");
      c_.solve.closestTo[it.key()] = number(p, it.value());
    }
  }

  void executor() const {
    auto& e = c_.executor;
    e.kind = read_.oneOf("/executor/kind", {"local", "slurm"});
    e.jobs = read_.integer("/executor/jobs", 1, kMaxJobs);
    e.threadsPerRun = read_.integer("/executor/threads_per_run", 1, kMaxThreads);
    e.slurmPartition = read_.text("/executor/slurm_partition");
    try {
      requireSlurmPartition(e.slurmPartition, "is");
    } catch (const std::exception& ex) {
      bad("/executor/slurm_partition", ex.what());
    }
    c_.stopOnFailure = read_.oneOf("/on_failure", {"stop", "continue"}) == "stop";
  }

 private:
  void surfaceRanges(const json& ranges) const {
    if (!ranges.is_object()) bad("/surface/ranges", "must be an object {factor: [low, high]}");
    auto& box = c_.surface.ranges.emplace();
    for (auto it = ranges.begin(); it != ranges.end(); ++it) {
      const std::string p = "/surface/ranges/" + it.key();
      factorIndex("/surface/ranges", it.key());
      const json& r = it.value();
      if (!r.is_array() || r.size() != 2 || !(number(p, r[0]) < number(p, r[1])))
        bad(p, "give [low, high] with low < high");
      box[it.key()] = {r[0].get<double>(), r[1].get<double>()};
    }
    // Without screening's answer any factor may be significant, and each needs its range.
    const bool screeningSkipped = c_.screening.skip;
    std::vector<std::size_t> needed = c_.screening.significant;
    if (!screeningSkipped)
      for (std::size_t i = 0; i < c_.factors.size(); ++i) needed.push_back(i);
    for (const auto i : needed) {
      const auto& name = c_.factors[i].factor.name;
      if (!box.contains(name))
        bad("/surface/ranges", "no range for factor " + name +
                                   (screeningSkipped ? std::string(" (it is significant)")
                                                     : std::string(" (screening may find any factor significant)")));
      auto point = c_.centres();
      for (const double end : box.at(name)) {
        point[i] = end;
        simulate(point, c_.baseSeed, "/surface/ranges/" + name, c_.factors[i].key + " = " + json(end).dump());
      }
    }
  }

  // The number of surface factors is screening's answer; where it is known, the design must
  // exist for it, and where not, for at least one count the screening could give.
  void surfaceDesignFits() const {
    const std::string& kind = c_.surface.design;
    const auto& significant = c_.screening.significant;
    std::string why;
    const std::size_t lo = significant.empty() ? 1 : significant.size();
    const std::size_t hi = significant.empty() ? c_.factors.size() : significant.size();
    for (std::size_t k = lo; k <= hi; ++k) {
      try {
        surfaceDesign(std::vector<doe::Factor>(k, {"x", 0, 1}), kind, 0);
        return;
      } catch (const std::exception& e) {
        why = e.what();
      }
    }
    bad("/surface/design", why);
  }

  void verification() const {
    auto& v = c_.verification;
    v.skip = read_.boolean("/verification/skip");
    v.repeats = static_cast<unsigned>(read_.integer("/verification/repeats", 2, kMaxRepeats));
    v.rounds = static_cast<unsigned>(read_.integer("/verification/rounds", 1, kMaxRounds));
    v.firstSeed = static_cast<unsigned>(read_.integer("/verification/first_seed", 0, kMaxSeed));
    v.alpha = read_.within("/verification/alpha", 0, 1, true, true);
    v.tolerancePct = read_.within("/verification/tolerance_pct", 0, 100, true, false);
    const json& render = read_.at("/verification/render");
    if (!render.is_null() && !render.is_boolean()) bad("/verification/render", "must be true, false or null");
    if (render.is_boolean()) v.render = render.get<bool>();
    const json& point = read_.at("/verification/point");
    if (point.is_null()) {
      if (c_.surface.skip) bad("/verification/point", "give the parameters to verify when skipping the surface");
      return;
    }
    if (!point.is_object()) bad("/verification/point", "must be an object {factor: value}");
    auto values = c_.centres();
    for (auto it = point.begin(); it != point.end(); ++it) {
      const double value = number("/verification/point/" + it.key(), it.value());
      values[factorIndex("/verification/point", it.key())] = value;
      v.point[it.key()] = value;
    }
    simulate(values, v.firstSeed, "/verification/point", "the point " + describe(values));
  }

  // Replicate fills of the design points use seeds base_seed, base_seed + 1, …; the
  // verification's must be others, or a verification run would repeat a design run.
  void seedsApart() const {
    const unsigned replicates = std::max({c_.screening.replicates, c_.ascent.replicates, c_.surface.replicates});
    const auto& v = c_.verification;
    if (!v.skip && v.firstSeed < c_.baseSeed + replicates && v.firstSeed + v.rounds * v.repeats > c_.baseSeed)
      bad("/verification/first_seed", "the verification seeds overlap the design seeds " + std::to_string(c_.baseSeed) +
                                          "…" + std::to_string(c_.baseSeed + replicates - 1) +
                                          " (base_seed and the stages' replicates)");
  }

  unsigned replicates(const std::string& pointer) const {
    return static_cast<unsigned>(read_.integer(pointer, 1, kMaxReplicates));
  }

  std::size_t count(const std::string& pointer, int lo, int hi) const {
    return static_cast<std::size_t>(read_.integer(pointer, lo, hi));
  }

  CalibrateConfig& c_;
  const fs::path& file_;
  const ConfigReader read_;  // the stage and executor values, with the heap config's messages
};

}  // namespace

bool isFactorName(const std::string& name) {
  static const std::regex pattern("[A-Za-z][A-Za-z0-9_]*");
  return std::regex_match(name, pattern);
}

void readCalibrateSettings(CalibrateConfig& config, const fs::path& file) {
  Checker check(config, file);
  check.target();
  check.seeds();
  check.factors();
  check.stages();
  check.strategy();
  check.solve();
  check.executor();
}

}  // namespace repose::cli
