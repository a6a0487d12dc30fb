#include "report_provenance.h"

#include <chrono>
#include <string>

#include "build_info.h"
#include "calibration_timing.h"
#include "machine.h"
#include "report_format.h"

namespace repose::cli {

using nlohmann::json;
using report_format::duration;

namespace {

std::size_t failedIn(const json& report, const std::string& stage) {
  std::size_t n = 0;
  for (const auto& f : report.value("failed_runs", json::array())) n += f["stage"] == stage ? 1 : 0;
  return n;
}

std::string seconds(const json& v) {
  return v.is_number() ? duration(v.get<double>()) : "–";
}

ReportTable costTable(const json& report, const json& timing) {
  ReportTable t{"Runs and time per stage (this call)",
                {"stage", "runs", "executed", "found finished", "failed", "wall time", "CPU time of the runs",
                 "wall time of the runs"},
                {}};
  std::size_t runs = 0, executed = 0, found = 0, failed = 0;
  double wall = 0;
  for (const auto& s : timing["stages"]) {
    const std::size_t f = failedIn(report, s["stage"]);
    t.rows.push_back({s["stage"], s["runs"].dump(), s["executed"].dump(), s["found_finished"].dump(),
                      f == 0 ? "none" : std::to_string(f), seconds(s["wall_s"]), seconds(s["cpu_s"]),
                      seconds(s["run_wall_s"])});
    runs += s["runs"].get<std::size_t>(), executed += s["executed"].get<std::size_t>();
    found += s["found_finished"].get<std::size_t>(), failed += f, wall += s["wall_s"].get<double>();
  }
  t.rows.push_back({"all stages", std::to_string(runs), std::to_string(executed), std::to_string(found),
                    failed == 0 ? "none" : std::to_string(failed), duration(wall), seconds(timing["cpu_s"]),
                    seconds(timing["run_wall_s"])});
  return t;
}

}  // namespace

json provenanceJson() {
  const MachineInfo m = thisMachine();
  return {{"written_utc", utcTimestamp(std::chrono::system_clock::now())},
          {"repose_version", reposeVersion()},
          {"commit", reposeCommit()},
          {"machine", {{"logical_cpus", m.logicalCpus}, {"usable_cpus", m.usableCpus}, {"cpu_model", m.cpuModel}}}};
}

ReportSection provenanceSection(const json& report) {
  ReportSection s{"Provenance and cost", {}, {}, {}};
  const json& p = report.value("provenance", json::object());
  const json& m = p.value("machine", json::object());
  ReportTable who{"Provenance", {"", ""}, {}};
  who.rows.push_back({"report written (UTC)", p.value("written_utc", "–")});
  who.rows.push_back({"repose version", p.value("repose_version", "–") + ", commit " + p.value("commit", "unknown")});
  who.rows.push_back({"machine", m.value("cpu_model", std::string("unknown")) + ", " +
                                     std::to_string(m.value("usable_cpus", 0)) + " of " +
                                     std::to_string(m.value("logical_cpus", 0)) + " logical CPUs usable"});
  const json& executor = report["config"].value("executor", json::object());
  if (executor.value("kind", std::string("local")) == "slurm")
    who.rows.push_back({"runs", "on Slurm: the machine above wrote the report, the cluster's nodes ran the runs"});
  s.tables.push_back(who);
  const json& timing = report.value("timing", json());
  if (!timing.is_object()) {
    s.text.push_back("No timing in report.json (written by an older version).");
    return s;
  }
  s.tables.back().rows.push_back({"calibration started (UTC)", timing.value("started_utc", "–")});
  s.tables.back().rows.push_back({"wall time of this call", seconds(timing["wall_s"])});
  s.tables.push_back(costTable(report, timing));
  if (timing.value("resumed", false))
    s.lead.push_back("This call resumed a calibration: " + timing["finished_before"].dump() +
                     " runs had finished before it started and are not counted in its times.");
  s.text.push_back(
      "Wall time is the stage's time in this call, waiting for its runs included; a run's CPU time is its process's "
      "user and system time, all threads (result.json cpu_s). \"Found finished\": runs done by an earlier call or "
      "shared with an earlier stage (the surface reuses the ascent's runs where its levels meet the path).");
  if (timing["stages"].is_array())
    for (const auto& st : timing["stages"])
      if (st.contains("runs_without_cpu_s"))
        s.text.push_back("Stage " + st["stage"].get<std::string>() + ": " + st["runs_without_cpu_s"].dump() +
                         " runs have no cpu_s (made by an older version) and add nothing to its CPU time.");
  return s;
}

}  // namespace repose::cli
