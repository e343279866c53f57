// The Slurm options shared by `bendrt render --tiles` and `bendrt turntable`.
#include "cli/commands.h"
#include "renderer/render/slurm_jobs.h"

namespace bendrt {

void AddSlurmOptions(CLI::App *cmd, SlurmOptions &o) {
    cmd->add_flag("--slurm", o.enabled, "write sbatch scripts (a job array of tasks + an afterok assemble job) instead of rendering");
    cmd->add_flag("--submit", o.submit, "with --slurm: submit both scripts with sbatch and print the job ids");
    cmd->add_option("--partition", o.partition, "with --slurm: #SBATCH --partition");
    cmd->add_option("--time", o.time, "with --slurm: #SBATCH --time (e.g. 01:00:00)");
    cmd->add_option("--cpus-per-task", o.cpusPerTask, "with --slurm: #SBATCH --cpus-per-task, the tasks' --threads (default 2)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--sbatch-prologue", o.prologueFile, "with --slurm: a file of lines run before each task (module load ...)");
}

}  // namespace bendrt
