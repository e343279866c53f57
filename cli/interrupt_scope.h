// Ctrl-C while a rendering command runs: instead of killing the process, SIGINT sets a flag that
// the render loop polls, so the command ends with a clean partial image (written under its final
// name's .partial twin) and a non-zero exit. The previous handler is back when the scope ends.
#pragma once
#include <atomic>
#include <csignal>

namespace bendrt {

class InterruptScope {
  public:
    InterruptScope();  // clears the flag and installs the handler
    ~InterruptScope();
    InterruptScope(const InterruptScope &) = delete;
    InterruptScope &operator=(const InterruptScope &) = delete;
    // Set once Ctrl-C was pressed inside the scope (what RenderFilm's cancel polls).
    static const std::atomic<bool> *Flag();

  private:
    void (*previous_)(int);
};

}  // namespace bendrt
