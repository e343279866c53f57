#include "cli/interrupt_scope.h"

namespace bendrt {

namespace {
std::atomic<bool> gInterrupted{false};
void OnSigint(int) { gInterrupted = true; }
}  // namespace

InterruptScope::InterruptScope() {
    gInterrupted = false;
    previous_ = std::signal(SIGINT, OnSigint);
}

InterruptScope::~InterruptScope() { std::signal(SIGINT, previous_); }

const std::atomic<bool> *InterruptScope::Flag() { return &gInterrupted; }

}  // namespace bendrt
