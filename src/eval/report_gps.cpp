// `lion report`: the GPS comparison (NavSatFix fixes of the run's recording in local ENU,
// each method fitted over the first metres of the track by comparePositionTrack()).
#include "report_gps.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <spdlog/spdlog.h>

#include "lion/eval/eval_error.h"
#include "lion/io/bag_reader.h"
#include "lion/io/recording.h"

namespace lion {

std::string readRunBag(const std::string& method_dir) {
  std::ifstream in(std::filesystem::path(method_dir) / "run.txt");
  std::string line;
  const std::string key = "bag: ";
  while (std::getline(in, line)) {
    if (line.compare(0, key.size(), key) == 0) return line.substr(key.size());
  }
  return "";
}

std::string findNavSatTopic(const std::string& recording) {
  const std::unique_ptr<RecordingReader> reader = openRecording(recording);
  std::string found;
  for (const RecordingTopic& t : reader->topics()) {
    if (canonicalTypeName(t.type) != "sensor_msgs/NavSatFix") continue;
    if (!found.empty()) return "";
    found = t.name;
  }
  return found;
}

namespace {

/// The recording to read: the option, else the first run.txt bag that exists.
std::string gpsRecording(const ReportData& data, const ReportOptions& options) {
  if (!options.gps_bag.empty()) return options.gps_bag;
  for (const ReportMethod& m : data.methods) {
    std::error_code ec;
    if (m.bag.empty()) continue;
    std::filesystem::path p(m.bag);
    // run.txt holds the path as given to `lion run`: relative to where it ran, or to the runs.
    if (p.is_relative() && !std::filesystem::exists(p, ec)) p = std::filesystem::path(m.dir) / m.bag;
    if (std::filesystem::exists(p, ec)) return p.string();
  }
  return "";
}

}  // namespace

void loadGpsComparison(ReportData& data, const ReportOptions& options) {
  const bool asked = !options.gps_bag.empty() || !options.gps_topic.empty();
  const std::string bag = gpsRecording(data, options);
  if (bag.empty()) {
    if (!options.gps_topic.empty()) {
      throw std::runtime_error("--gps-topic " + options.gps_topic +
                               ": no recording to read it from (pass --bag BAG; no run.txt names an existing bag)");
    }
    return;
  }
  std::vector<NavSatFix> fixes;
  std::string topic = options.gps_topic;
  try {
    if (topic.empty()) topic = findNavSatTopic(bag);
    if (topic.empty()) {
      if (asked) throw BagError("'" + bag + "' has no single sensor_msgs/NavSatFix topic (pass --gps-topic)");
      return;
    }
    fixes = readNavSatFixes(bag, topic);
  } catch (const BagError& e) {
    if (asked) throw std::runtime_error(std::string("GPS: ") + e.what());
    data.warnings.push_back(std::string("no GPS comparison: ") + e.what());
    spdlog::warn("lion report: {}", data.warnings.back());
    return;
  }
  data.gps = fixesToEnu(fixes);
  data.gps_bag = bag;
  data.gps_topic = topic;
  if (data.gps.empty()) {
    data.warnings.push_back("GPS topic '" + topic + "' of '" + bag + "' has no valid fix");
    return;
  }
  for (ReportMethod& m : data.methods) {
    try {
      m.gps = comparePositionTrack(data.gps, m.odometry, options.gps);
    } catch (const EvalError& e) {
      data.warnings.push_back("method '" + m.name + "' not compared with the GPS: " + e.what());
    }
  }
}

}  // namespace lion
