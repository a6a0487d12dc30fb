#pragma once

#include <CLI/CLI.hpp>

// Each subcommand lives in cmd_<name>.cpp and registers itself on the root app: it adds its
// options to a plain options struct and sets a callback that runs it. Errors are thrown and
// mapped to exit codes by main.
namespace repose::cli {

void addAnalyzeCommand(CLI::App& app);
void addCalibrateCommand(CLI::App& app);
void addDesignCommand(CLI::App& app);
void addDischargeCommand(CLI::App& app);
void addMaterialCommand(CLI::App& app);
void addMeasureCommand(CLI::App& app);
void addOptimizeCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addRunPointCommand(CLI::App& app);
void addShapeCommand(CLI::App& app);
void addSimulateCommand(CLI::App& app);
void addStatsCommand(CLI::App& app);
void addSyntheticHeapCommand(CLI::App& app);
void addTimestepCommand(CLI::App& app);
void addVerifyCommand(CLI::App& app);

}  // namespace repose::cli
