#pragma once
/// Subcommand registry of the `lion` CLI: each cmd_*.cpp registers itself with a
/// static CommandRegistrar, so a new subcommand is one new file.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace lion::cli {

/// Thrown by a subcommand to exit with a message and a non-zero status.
struct CommandFailure : std::runtime_error {
  explicit CommandFailure(const std::string& what, int code = 1) : std::runtime_error(what), exit_code(code) {}
  int exit_code;
};

using CommandSetup = std::function<void(CLI::App& app)>;

struct CommandRegistrar {
  /// order: position in `lion --help` (lower first).
  CommandRegistrar(int order, CommandSetup setup);
};

/// Adds every registered subcommand to app, in order.
void setupCommands(CLI::App& app);

/// The command line the process was started with (set by main; words with spaces quoted).
void setCommandLine(int argc, const char* const* argv);
const std::string& commandLine();

}  // namespace lion::cli
