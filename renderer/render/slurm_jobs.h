// Scale-out on Slurm: bendrt writes sbatch scripts for its own task commands (a turntable frame,
// a tile of a frame) and, when asked, submits them with sbatch; it never schedules work itself.
// The cluster is assumed to share the filesystem: scripts name absolute paths to the binary, the
// scene and the outputs; logs go to OUTDIR/logs/.
#pragma once
#include <string>
#include <vector>

namespace bendrt {

struct SlurmOptions {
    bool enabled = false;  // --slurm
    bool submit = false;   // --submit
    std::string partition, time;
    int cpusPerTask = 2;
    std::string prologueFile;  // lines copied into each script before the command (module load ...)
};

// A single-quoted shell word.
std::string ShellQuote(const std::string &s);

// The text of an sbatch script: #SBATCH lines (job name, array "0-3" or "", logs, partition, time,
// cpus), the prologue file's lines, then `command` (run with exec; "$SLURM_ARRAY_TASK_ID" and
// "$SLURM_CPUS_PER_TASK" may appear in it). Throws UserError for an unreadable prologue.
std::string SbatchScript(const std::string &jobName, const std::string &array, const std::string &logDir,
                         const SlurmOptions &o, const std::string &command);

// Writes the script (executable, through a temporary file).
void WriteScript(const std::string &path, const std::string &text);

// Runs `sbatch --parsable [--dependency=afterok:DEP] SCRIPT` and returns the job id; a UserError
// with sbatch's own message when it fails or is not installed.
std::string SubmitSbatch(const std::string &script, const std::string &afterOk = "");

// With `submit`: sbatch the task array, then the assemble script afterok it, and print
// "LABEL job ID (N tasks)" and "assemble job ID (afterok:ID)". Without: print where the scripts
// are and the two sbatch lines that submit them.
void SubmitOrShowJobs(const std::string &tasksScript, const std::string &assembleScript, bool submit,
                      const std::string &label, int tasks);


}  // namespace bendrt
