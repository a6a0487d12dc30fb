#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "repose/dem/verification.h"

namespace repose::cli {

namespace {

struct VerifyOptions {
  bool json = false;
};

// Exit code 1 when a check fails: thrown after the table so the table is always printed.
struct VerificationFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void runVerify(const VerifyOptions& o) {
  const std::vector<dem::VerificationCheck> checks = dem::runVerification();
  std::size_t failed = 0;
  for (const auto& c : checks) failed += c.pass ? 0 : 1;
  if (o.json) {
    nlohmann::json cases = nlohmann::json::array();
    for (const auto& c : checks)
      cases.push_back({{"name", c.name},
                       {"quantity", c.quantity},
                       {"measured", c.measured},
                       {"expected", c.expected},
                       {"tolerance", c.tolerance},
                       {"pass", c.pass}});
    std::cout << nlohmann::json{{"cases", cases}}.dump(2) << '\n';
  } else {
    std::printf("%-46s %-40s %14s %14s %9s  %s\n", "case", "quantity", "measured", "expected", "tol", "result");
    for (const auto& c : checks)
      std::printf("%-46s %-40s %14.6g %14.6g %9.2g  %s\n", c.name.c_str(), c.quantity.c_str(), c.measured, c.expected,
                  c.tolerance, c.pass ? "pass" : "FAIL");
    std::printf("%zu of %zu checks pass (tolerance relative to |expected|, absolute where expected is 0)\n",
                checks.size() - failed, checks.size());
  }
  std::cout.flush();
  if (failed > 0) throw VerificationFailed(std::to_string(failed) + " verification check(s) failed");
}

}  // namespace

void addVerifyCommand(CLI::App& app) {
  auto opts = std::make_shared<VerifyOptions>();
  auto* sub = app.add_subcommand("verify", "Run the DEM solver's analytic verification cases (Chung & Ooi 2011 style)");
  sub->add_flag("--json", opts->json,
                "print JSON: {\"cases\":[{name, quantity, measured, expected, tolerance, pass}]}");
  sub->callback([opts] { runVerify(*opts); });
}

}  // namespace repose::cli
