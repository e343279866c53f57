// bendrt: a pbrt-v4-compatible path tracer for measured, editable materials.
#include <iostream>

#include "cli/commands.h"
#include "renderer/render/reference.h"
#include "core/error.h"

namespace bendrt {

int GuardedRun(const std::function<int()> &body) {
    try {
        return body();
    } catch (const UserError &e) {
        for (const auto &m : e.Messages()) ReportError(m);
    } catch (const std::exception &e) {
        ReportError(e.what());
    }
    return kExitUserError;
}

}  // namespace bendrt

int main(int argc, char **argv) {
    using namespace bendrt;
    const CommandRegistrar commands[] = {AddRenderCommand, AddBsdfCommand, AddMatgenCommand, AddEnvmapCommand,
                                          AddEditCommand, AddBtfCommand, AddTurntableCommand,
                                          AddCompareCommand, AddCortexCommand, AddMaskCommand, AddStudioCommand,
                                          AddNanoVdbCommand};

    CLI::App app{"bendrt " BENDRT_VERSION " - a pbrt-v4-compatible path tracer for measured, editable materials"};
    app.set_version_flag("--version", "bendrt " BENDRT_VERSION);
    app.require_subcommand(0, 1);
    int exitCode = 0;
    for (auto add : commands) add(app, &exitCode);
    CLI::App *help = app.add_subcommand(
        "help", "Show help for bendrt, a subcommand, or a plugin reference: 'help " + ReferenceTopicList(" | ") + "'");
    std::string helpTopic;
    help->add_option("topic", helpTopic, "a subcommand, or " + ReferenceTopicList(" | ") + " (markdown reference)");
    help->callback([&] {
        if (helpTopic.empty()) {
            std::cout << app.help();
            return;
        }
        if (helpTopic == "reference") {  // everything, as the README's generated section
            std::cout << FullReferenceMarkdown();
            return;
        }
        if (auto ref = ReferenceMarkdown(helpTopic)) {
            std::cout << *ref;
            return;
        }
        try {
            std::cout << app.get_subcommand(helpTopic)->help();
        } catch (const CLI::OptionNotFound &) {
            std::cerr << "Error: unknown command \"" << helpTopic << "\"\n";
            exitCode = kExitUsage;
        }
    });
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError &e) {
        // CLI11 prints the message (or the help it was asked for); its own codes (105, 106, ...)
        // become the one usage status.
        return app.exit(e) == 0 ? kExitOk : kExitUsage;
    }
    if (argc == 1) std::cout << app.help();
    return exitCode;
}
