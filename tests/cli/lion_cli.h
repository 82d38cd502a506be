#pragma once
// The CLI tests' way to run the `lion` command under test (LION_CLI, set by tests/CMakeLists.txt):
// its path, and a shell command run with stderr merged into the output.
#include <string>

#include "common/run_command.h"

namespace lion::test::cli {

inline std::string lion() { return std::string(LION_CLI); }
inline CommandResult run(const std::string& cmd) { return runCommand(cmd + " 2>&1"); }

}  // namespace lion::test::cli
