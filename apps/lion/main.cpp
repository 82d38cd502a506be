// The `lion` command-line tool. Subcommands live in cmd_*.cpp.
#include <spdlog/spdlog.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <vector>

#include "command.h"
#include "lion/config/field.h"
#include "lion/version.h"
#include "progress.h"

namespace lion::cli {
namespace {
std::vector<std::pair<int, CommandSetup>>& registry() {
  static std::vector<std::pair<int, CommandSetup>> r;
  return r;
}
}  // namespace

CommandRegistrar::CommandRegistrar(int order, CommandSetup setup) { registry().emplace_back(order, std::move(setup)); }

void setupCommands(CLI::App& app) {
  auto& r = registry();
  std::stable_sort(r.begin(), r.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [order, setup] : r) setup(app);
}

namespace {
std::string& commandLineStore() {
  static std::string s;
  return s;
}
}  // namespace

void setCommandLine(int argc, const char* const* argv) {
  std::string& s = commandLineStore();
  s.clear();
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    const bool quote = a.empty() || a.find_first_of(" \t'\"") != std::string::npos;
    s += (i > 0 ? " " : "") + (quote ? "'" + a + "'" : a);
  }
}

const std::string& commandLine() { return commandLineStore(); }

}  // namespace lion::cli

int main(int argc, char** argv) {
  CLI::App app{"LION: Lidar-Inertial Observability-Aware Navigator (C++)"};
  app.require_subcommand(0, 1);
  app.option_defaults()->always_capture_default();  // every --help shows the defaults
  app.set_version_flag("--version", std::string("lion ") + LION_VERSION);
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "trace | debug | info | warn | error | off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));

  // Logs go to stderr so stdout stays clean for tables and data; a progress line on the
  // terminal is erased before each message and redrawn after.
  auto logger = std::make_shared<spdlog::logger>(
      "lion", lion::cli::progressAwareSink(std::make_shared<spdlog::sinks::stderr_color_sink_mt>()));
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  app.parse_complete_callback([&] { spdlog::set_level(spdlog::level::from_str(log_level)); });

  lion::cli::setupCommands(app);
  lion::cli::setCommandLine(argc, argv);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const lion::cli::CommandFailure& e) {
    spdlog::error("{}", e.what());
    return e.exit_code;
  } catch (const lion::ConfigError& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  if (app.get_subcommands().empty()) {
    std::cerr << app.help() << "\nA subcommand is needed (lion SUBCOMMAND --help for its options).\n";
    return 2;
  }
  return 0;
}
