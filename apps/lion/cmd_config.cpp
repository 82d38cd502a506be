// lion config [--config FILE] [--dump | --markdown]: checks a config file; prints the
// effective configuration as YAML (descriptions and units as comments), or the reference of
// every key as Markdown (docs/configuration.md is this output).
#include <iostream>

#include "command.h"
#include "lion/config/lion_config.h"

namespace {
struct ConfigOptions {
  std::string config_file;
  bool dump = false;
  bool markdown = false;
};

lion::cli::CommandRegistrar reg(10, [](CLI::App& app) {
  auto opts = std::make_shared<ConfigOptions>();
  auto* sub = app.add_subcommand("config", "Check a config file and print the effective configuration");
  sub->add_option("--config", opts->config_file, "YAML config file (defaults when absent)")->check(CLI::ExistingFile);
  auto* dump = sub->add_flag("--dump", opts->dump, "Print the effective configuration as YAML");
  sub->add_flag("--markdown", opts->markdown, "Print the reference of every key as Markdown (docs/configuration.md)")
      ->excludes(dump);
  sub->callback([opts] {
    const lion::LionConfig config =
        opts->config_file.empty() ? lion::LionConfig{} : lion::loadConfigFile(opts->config_file);
    if (opts->markdown) {
      std::cout << lion::configMarkdown();
    } else if (opts->dump) {
      std::cout << lion::dumpConfig(config);
    } else {
      std::cout << "config OK" << (opts->config_file.empty() ? " (defaults)" : " (" + opts->config_file + ")") << "\n";
    }
  });
});
}  // namespace
