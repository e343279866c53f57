#include "renderer/render/slurm_jobs.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/error.h"
#include "core/file_path.h"

namespace bendrt {

std::string ShellQuote(const std::string &s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::string SbatchScript(const std::string &jobName, const std::string &array, const std::string &logDir,
                         const SlurmOptions &o, const std::string &command) {
    // Slurm does not create the directories of --output/--error: a missing one fails the task.
    std::filesystem::create_directories(logDir);
    std::ostringstream s;
    s << "#!/bin/bash\n# Written by bendrt; submit with sbatch (bendrt ... --slurm --submit does).\n";
    s << "#SBATCH --job-name=" << jobName << "\n";
    if (!array.empty()) s << "#SBATCH --array=" << array << "\n";
    const std::string log = (std::filesystem::path(logDir) / (jobName + (array.empty() ? "_%j" : "_%a"))).string();
    s << "#SBATCH --output=" << log << ".out\n#SBATCH --error=" << log << ".err\n";
    if (!o.partition.empty()) s << "#SBATCH --partition=" << o.partition << "\n";
    if (!o.time.empty()) s << "#SBATCH --time=" << o.time << "\n";
    s << "#SBATCH --cpus-per-task=" << o.cpusPerTask << "\n";
    s << "set -euo pipefail\n";
    if (!o.prologueFile.empty()) {
        std::ifstream in(o.prologueFile);
        if (!in) throw UserError("--sbatch-prologue: " + o.prologueFile + ": cannot read");
        s << "# prologue from " << o.prologueFile << "\n" << in.rdbuf() << "\n";
    }
    s << "exec " << command << "\n";
    return s.str();
}

void WriteScript(const std::string &path, const std::string &text) {
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    WriteAtomically(path, [&](const std::string &tmp) {
        std::ofstream out(tmp);
        out << text;
        if (!out) throw UserError(path + ": cannot write");
        out.close();
        std::filesystem::permissions(tmp, std::filesystem::perms::owner_exec | std::filesystem::perms::group_exec |
                                               std::filesystem::perms::others_exec,
                                     std::filesystem::perm_options::add);
    });
}

std::string SubmitSbatch(const std::string &script, const std::string &afterOk) {
    std::string cmd = "sbatch --parsable";
    if (!afterOk.empty()) cmd += " --dependency=afterok:" + afterOk;
    cmd += " " + ShellQuote(script) + " 2>&1";
    FILE *p = popen(cmd.c_str(), "r");
    if (!p) throw UserError("sbatch: cannot run: " + cmd);
    std::string out;
    std::array<char, 256> buf;
    while (fgets(buf.data(), int(buf.size()), p)) out += buf.data();
    int status = pclose(p);
    while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
    if (status != 0 || out.empty() || out.find_first_not_of("0123456789;") != std::string::npos)
        throw UserError("sbatch " + script + " failed" + (WIFEXITED(status) && WEXITSTATUS(status) == 127
                                                                ? " (sbatch is not installed or not on PATH)"
                                                                : "") +
                        ": " + out);
    return out.substr(0, out.find(';'));  // "id;cluster" on multi-cluster setups
}

void SubmitOrShowJobs(const std::string &tasksScript, const std::string &assembleScript, bool submit,
                      const std::string &label, int tasks) {
    if (!submit) {
        std::cout << "wrote " << tasksScript << " and " << assembleScript << "\nsubmit: jid=$(sbatch --parsable "
                  << tasksScript << ") && sbatch --dependency=afterok:$jid " << assembleScript << "\n";
        return;
    }
    const std::string jid = SubmitSbatch(tasksScript), aid = SubmitSbatch(assembleScript, jid);
    std::cout << label << " job " << jid << " (" << tasks << " tasks)\nassemble job " << aid << " (afterok:" << jid << ")\n";
}

}  // namespace bendrt
