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
void AddStudioCommand(CLI::App &app, int *exitCode);
void AddNanoVdbCommand(CLI::App &app, int *exitCode);

struct SlurmOptions;
// --slurm, --submit, --partition, --time, --cpus-per-task, --sbatch-prologue (render, turntable).
void AddSlurmOptions(CLI::App *cmd, SlurmOptions &o);

// The process's exit status, the same for every subcommand (README, "Exit codes").
enum ExitCode : int {
    kExitOk = 0,
    kExitUserError = 1,     // bad input: a scene, file or parameter; every message printed as "Error: ..."
    kExitUsage = 2,         // the command line itself: unknown option, missing argument, bad value
    kExitInterrupted = 130  // Ctrl-C (SIGINT): what was finished is kept, a partial image is named so
};

// Runs a subcommand's body and returns its status; a std::exception escaping it is reported (every
// message of a UserError as "Error: ...") and gives kExitUserError. The one place commands catch.
int GuardedRun(const std::function<int()> &body);

// A CLI11 callback that stores GuardedRun(body) in *exitCode.
inline std::function<void()> GuardedCallback(int *exitCode, std::function<int()> body) {
    return [exitCode, body = std::move(body)] { *exitCode = GuardedRun(body); };
}

}  // namespace bendrt
