// Scene creation reports every problem, not the first: each step runs through Collect, which
// adds a UserError (or any exception, located at the directive) to the collector instead of
// throwing it. Shared by the scene's creation and its live edits.
#pragma once
#include <exception>

#include "core/error.h"

namespace bendrt {

template <typename F> void Collect(ErrorCollector *errors, const FileLoc &loc, F &&f) {
    try {
        f();
    } catch (const UserError &e) {
        errors->Add(e);
    } catch (const std::exception &e) {
        errors->Add(loc, e.what());
    }
}

}  // namespace bendrt
