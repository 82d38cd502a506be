// lion config [--config FILE] [--dump | --markdown | --from-bag BAG]: checks a config file;
// prints the effective configuration as YAML (descriptions and units as comments), the
// reference of every key as Markdown (docs/configuration.md is this output), or a starting
// config written from what a recording holds (config_from_bag.h).
#include <spdlog/spdlog.h>

#include <iostream>

#include "command.h"
#include "config_from_bag.h"
#include "lion/config/lion_config.h"
#include "lion/io/bag_reader.h"

namespace {
struct ConfigOptions {
  std::string config_file;
  bool dump = false;
  bool markdown = false;
  std::string from_bag;
};

lion::cli::CommandRegistrar reg(10, [](CLI::App& app) {
  auto opts = std::make_shared<ConfigOptions>();
  auto* sub = app.add_subcommand("config", "Check a config file and print the effective configuration");
  sub->add_option("--config", opts->config_file, "YAML config file (defaults when absent)")->check(CLI::ExistingFile);
  auto* dump = sub->add_flag("--dump", opts->dump, "Print the effective configuration as YAML");
  auto* markdown =
      sub->add_flag("--markdown", opts->markdown, "Print the reference of every key as Markdown (docs/configuration.md)")
          ->excludes(dump);
  sub->add_option("--from-bag", opts->from_bag,
                  "Print a starting config written from a recording (ROS 1 .bag, rosbag2 directory, .mcap, .db3): "
                  "its IMU, lidar and wheel topics, T_B_L from /tf_static, rates, lidar time field; keys it does not "
                  "set come from --config (or the defaults)")
      ->check(CLI::ExistingPath)
      ->excludes(dump)
      ->excludes(markdown);
  sub->callback([opts] {
    const lion::LionConfig config =
        opts->config_file.empty() ? lion::LionConfig{} : lion::loadConfigFile(opts->config_file);
    if (!opts->from_bag.empty()) {
      lion::cli::ConfigFromBag made;
      try {
        made = lion::cli::configFromBag(opts->from_bag, config);
      } catch (const lion::BagError& e) {
        throw lion::cli::CommandFailure(e.what(), 1);
      }
      for (const lion::cli::ConfigNote& n : made.notes) {
        if (n.warning) {
          spdlog::warn("{}", n.text);
        } else {
          spdlog::info("{}", n.text);
        }
      }
      std::cout << made.yaml;
    } else if (opts->markdown) {
      std::cout << lion::configMarkdown();
    } else if (opts->dump) {
      std::cout << lion::dumpConfig(config);
    } else {
      std::cout << "config OK" << (opts->config_file.empty() ? " (defaults)" : " (" + opts->config_file + ")") << "\n";
    }
  });
});
}  // namespace
