#include "calibrate_config.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "calibrate_checks.h"
#include "heap_config.h"
#include "json_config.h"
#include "photo_target.h"
#include "repose/doe/stats_describe.h"

namespace repose::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Every key a calibrate config may have; null accepts any value (checked below).
const json& calibrateDefaults() {
  static const json d = json::parse(R"({
    "simulation": null,
    "set": [],
    "target": {"mean_deg": null, "sd_deg": 0, "n": 0, "values": [], "photos": null, "px_per_mm": null, "note": ""},
    "response": "image",
    "factors": null,
    "seed_key": "/fill/random_seed",
    "base_seed": 1,
    "strategy": "paper",
    "sequential": {"factors": null, "initial_runs": null, "replicates": 4, "noise": "replicates", "batch": null, "explore": 0.5,
                   "budget": 40, "probability": 0.95, "candidates": 1024, "seed": 1},
    "screening": {"skip": false, "runs": 12, "center_points": 1, "replicates": 1, "alpha": 0.05, "significant": null},
    "ascent": {"skip": false, "steps": 5, "replicates": 1},
    "surface": {"skip": false, "design": "grid", "center_points": 0, "replicates": 1, "ranges": null},
    "solve": {"closest_to": null},
    "verification": {"skip": false, "repeats": 5, "first_seed": 1001, "alpha": 0.05, "point": null,
                     "render": null, "rounds": 1, "tolerance_pct": 2.0},
    "on_failure": "stop",
    "executor": {"kind": "local", "jobs": 1, "threads_per_run": 1, "slurm_partition": ""}
  })");
  return d;
}

// Table 7, SH361: the paper's four friction factors.
json defaultFactors() {
  return json::parse(R"([
    {"name": "A", "key": "/seed_seed/static_friction", "low": 0.27, "high": 0.60},
    {"name": "B", "key": "/seed_seed/rolling_friction", "low": 0.0, "high": 0.20},
    {"name": "C", "key": "/seed_steel/static_friction", "low": 0.27, "high": 0.57},
    {"name": "D", "key": "/seed_steel/rolling_friction", "low": 0.0, "high": 0.20}])");
}

[[noreturn]] void bad(const fs::path& file, const std::string& pointer, const std::string& what) {
  throw std::runtime_error(file.string() + ": " + pointer + ": " + what);
}

// The image angle needs every stage that runs to render its heaps.
void checkResponse(CalibrateConfig& c, const fs::path& file) {
  c.response = c.json["response"];
  if (c.response != "geometric" && c.response != "image")
    bad(file, "/response", "must be \"geometric\" or \"image\", got \"" + c.response + "\"");
  if (c.response != "image") return;
  const bool simulationRenders = c.simulation["output"]["render"].get<bool>();
  const bool designRuns =
      c.strategy == "sequential" || !c.screening.skip || (!c.surface.ranges && !c.ascent.skip) || !c.surface.skip;
  if (designRuns && !simulationRenders)
    bad(file, "/response",
        "\"image\" needs rendered heaps, but the simulation does not render (output/render is false): set "
        "/simulation/output/render to true (or \"set\": [\"output.render=true\"]), or use \"geometric\"");
  if (!c.verification.skip && !c.verification.render.value_or(simulationRenders))
    bad(file, "/verification/render",
        "is false, but \"response\": \"image\" needs the verification runs rendered: set it to true or null");
}

}  // namespace

CalibrateConfig loadCalibrateConfig(const fs::path& file) {
  const json user = readJsonFile(file);
  CalibrateConfig c;
  c.json = overlayConfig(calibrateDefaults(), user, file.string());
  const json& j = c.json;
  const fs::path dir = fs::absolute(file).parent_path();

  // The simulation: a heap-config file (relative to this config) or an inline object.
  json sim = json::object();
  fs::path simDir = dir;
  std::string origin = file.string() + " /simulation";
  if (j["simulation"].is_string()) {
    const fs::path simFile = dir / j["simulation"].get<std::string>();
    sim = readJsonFile(simFile);
    simDir = simFile.parent_path();
    origin = simFile.string();
  } else if (j["simulation"].is_object()) {
    sim = j["simulation"];
  } else if (!j["simulation"].is_null()) {
    bad(file, "/simulation", "must be a heap-config file name or an object");
  }
  if (sim.contains("seed") && sim["seed"].contains("template_file") && sim["seed"]["template_file"].is_string())
    sim["seed"]["template_file"] = fs::absolute(simDir / sim["seed"]["template_file"].get<std::string>()).string();
  // The lab photos' scale is the camera's, unless the simulation sets its own: a simulated seed
  // then covers as many pixels as a photographed one.
  const json& scale = j["target"]["px_per_mm"];
  if (!scale.is_null()) {
    if (!scale.is_number() || !(scale.get<double>() > 0))
      bad(file, "/target/px_per_mm", "must be the photos' scale in px/mm (> 0) or null");
    if (!sim.contains("camera") || (sim["camera"].is_object() && !sim["camera"].contains("px_per_mm")))
      sim["camera"]["px_per_mm"] = scale;
  }
  c.simulation = parseHeapConfig(sim, origin, simDir, j["set"].get<std::vector<std::string>>()).json;

  const json& t = j["target"];
  if (!t["photos"].is_null()) {
    if (!t["values"].empty() || !t["mean_deg"].is_null())
      bad(file, "/target/photos", "give the target one way: photos, values or mean_deg");
    std::vector<std::string> patterns;
    if (t["photos"].is_string())
      patterns.push_back(t["photos"]);
    else if (t["photos"].is_array() &&
             std::all_of(t["photos"].begin(), t["photos"].end(), [](const json& e) { return e.is_string(); }))
      patterns = t["photos"].get<std::vector<std::string>>();
    else
      bad(file, "/target/photos", "must be a folder, photo file or glob, or an array of them");
    c.targetPhotos = measureTargetPhotos(patterns, dir, file.string() + ": /target/photos");
    if (c.targetPhotos.size() < 2)
      bad(file, "/target/photos", "needs at least 2 photos, found " + std::to_string(c.targetPhotos.size()));
    std::vector<double> values;
    for (const auto& p : c.targetPhotos) values.push_back(p.measurement->meanDeg);
    const auto s = doe::summarize(values);
    c.target = {s.mean, std::sqrt(s.variance), values.size(), values};
  } else if (!t["values"].empty()) {
    const auto values = t["values"].get<std::vector<double>>();
    if (values.size() < 2) bad(file, "/target/values", "needs at least 2 measurements");
    const auto s = doe::summarize(values);
    c.target = {s.mean, std::sqrt(s.variance), values.size(), values};
  } else {
    if (!t["mean_deg"].is_number() || t["mean_deg"].get<double>() <= 0)
      bad(file, "/target/mean_deg", "give the physical angle (> 0), /target/values or /target/photos");
    c.target = {t["mean_deg"].get<double>(), t["sd_deg"].get<double>(), t["n"].get<std::size_t>(), {}};
    if (c.target.sd < 0) bad(file, "/target/sd_deg", "must be >= 0");
  }

  const json factors = j["factors"].is_null() ? defaultFactors() : j["factors"];
  if (!factors.is_array() || factors.empty()) bad(file, "/factors", "must be a non-empty array");
  for (std::size_t i = 0; i < factors.size(); ++i) {
    const std::string p = "/factors/" + std::to_string(i);
    const json& f = factors[i];
    try {
      CalibrationFactor cf{{f.at("name").get<std::string>(), f.at("low").get<double>(), f.at("high").get<double>()},
                           f.at("key").get<std::string>()};
      if (!(cf.factor.low < cf.factor.high)) bad(file, p, "needs low < high");
      if (!c.simulation.contains(json::json_pointer(cf.key)) || !c.simulation[json::json_pointer(cf.key)].is_number())
        bad(file, p + "/key", "'" + cf.key + "' is not a numeric heap-config key");
      c.factors.push_back(cf);
    } catch (const json::exception&) {
      bad(file, p, "needs name, key (JSON pointer), low and high");
    }
  }
  c.seedKey = j["seed_key"].get<std::string>();
  if (!c.simulation.contains(json::json_pointer(c.seedKey)))
    bad(file, "/seed_key", "'" + c.seedKey + "' is not a heap-config key");
  c.baseSeed = j["base_seed"].get<unsigned>();
  readCalibrateSettings(c, file);
  checkResponse(c, file);
  return c;
}

std::vector<doe::Factor> CalibrateConfig::designFactors() const {
  std::vector<doe::Factor> f;
  for (const auto& cf : factors) f.push_back(cf.factor);
  return f;
}

std::vector<double> CalibrateConfig::centres() const {
  std::vector<double> v;
  for (const auto& cf : factors) v.push_back(cf.factor.centre());
  return v;
}

std::optional<std::size_t> CalibrateConfig::factorIndex(const std::string& name) const {
  for (std::size_t i = 0; i < factors.size(); ++i)
    if (factors[i].factor.name == name) return i;
  return std::nullopt;
}

json pointConfig(const CalibrateConfig& config, const std::vector<double>& factorValues, unsigned seed) {
  json p = config.simulation;
  for (std::size_t i = 0; i < config.factors.size(); ++i)
    p[json::json_pointer(config.factors[i].key)] = factorValues.at(i);
  p[json::json_pointer(config.seedKey)] = seed;
  return p;
}

}  // namespace repose::cli
