// The bendrt command dispatcher: each subcommand is one file that registers itself on the
// CLI11 app through one row of the table in main.cpp.
#pragma once
#include <CLI/CLI.hpp>

#include <functional>

namespace bendrt {

// Adds a subcommand to `app`; the callback it sets returns the process exit code through `*exitCode`.
using CommandRegistrar = void (*)(CLI::App &app, int *exitCode);

void AddRenderCommand(CLI::App &app, int *exitCode);
void AddBsdfCommand(CLI::App &app, int *exitCode);
void AddMatgenCommand(CLI::App &app, int *exitCode);
void AddEnvmapCommand(CLI::App &app, int *exitCode);
void AddEditCommand(CLI::App &app, int *exitCode);
void AddBtfCommand(CLI::App &app, int *exitCode);
void AddTurntableCommand(CLI::App &app, int *exitCode);
void AddCompareCommand(CLI::App &app, int *exitCode);
void AddCortexCommand(CLI::App &app, int *exitCode);
void AddMaskCommand(CLI::App &app, int *exitCode);

struct SlurmOptions;
// --slurm, --submit, --partition, --time, --cpus-per-task, --sbatch-prologue (render, turntable).
void AddSlurmOptions(CLI::App *cmd, SlurmOptions &o);

// Prints every message of a UserError as "Error: ..." and returns exit code 1.
int ReportUserError(const std::exception &e);

}  // namespace bendrt
