// Read throughput of one simulated recording (arch-coal-mine, 20 s, seed 1: VLP-16 lidar,
// IMU 200 Hz, wheels 50 Hz, ground truth 100 Hz) stored in each container LION reads:
// a ROS 1 bag uncompressed and with LZ4 chunks, a rosbag2 directory with a zstd-chunked
// MCAP file, a rosbag2 directory with a sqlite3 file. The recordings are written once per
// process into <build>/bench_recording_read.<pid>/ (removed at exit) and read from the page
// cache. Bytes processed = the recording's bytes on disk per pass, so MB/s compare formats
// on what would be read from a drive.
//   BM_Container/<format>: lion::openRecording + next() over every message (raw bytes).
//   BM_BagReader/<format>: lion::BagReader, default BagReaderOptions, over every message of
//                          the IMU, lidar and wheel topics (decode and stamp reorder included).
// Counters: msgs (messages per pass), payload_MB_per_s (message bytes handed out, container
// family only).
#include <benchmark/benchmark.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "lion/io/bag_reader.h"
#include "lion/io/bag_writer.h"
#include "lion/io/recording.h"
#include "lion/sim/scenario.h"
#include "lion/sim/sim_output.h"
#include "lion/sim/simulator.h"

namespace {

namespace fs = std::filesystem;

constexpr const char* kScenario = "arch-coal-mine";
constexpr double kDuration = 20.0;  // [s] simulated

struct Stored {
  std::string path;
  std::uint64_t bytes = 0;  ///< on disk (a directory: every file in it)
};

std::uint64_t bytesOnDisk(const fs::path& p) {
  if (fs::is_regular_file(p)) return fs::file_size(p);
  std::uint64_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(p)) {
    if (e.is_regular_file()) n += e.file_size();
  }
  return n;
}

/// The simulated recording in every format, written on first use; the directory goes at exit.
class Recordings {
 public:
  Recordings() : dir_(fs::path(LION_BINARY_DIR) / ("bench_recording_read." + std::to_string(::getpid()))) {
    fs::remove_all(dir_);
    lion::sim::Scenario sc = lion::sim::loadScenarioFile(
        lion::sim::findScenario(kScenario, {std::string(LION_SOURCE_DIR) + "/config/scenarios"}), "");
    lion::sim::SimulatorOptions o;
    o.seed = 1;
    o.duration = kDuration;
    std::shared_ptr<const lion::sim::World> world;
    const auto write = [&](const std::string& name, lion::sim::SimBagFormat format, lion::BagCompression c) {
      auto sim = world ? std::make_unique<lion::sim::Simulator>(sc, world, o) : std::make_unique<lion::sim::Simulator>(sc, o);
      world = sim->worldPtr();
      lion::sim::SimOutputNames names = lion::sim::defaultOutputNames(sc, format);
      names.ros1_compression = c;
      const lion::sim::SimOutputResult r = lion::sim::writeSimulation(*sim, (dir_ / name).string(), names);
      stored_[name] = Stored{r.bag_path, bytesOnDisk(r.bag_path)};
    };
    write("ros1", lion::sim::SimBagFormat::kRos1, lion::BagCompression::kNone);
    write("ros1-lz4", lion::sim::SimBagFormat::kRos1, lion::BagCompression::kLz4);
    write("mcap-zstd", lion::sim::SimBagFormat::kMcap, lion::BagCompression::kNone);
    write("sqlite3", lion::sim::SimBagFormat::kSqlite3, lion::BagCompression::kNone);
  }
  ~Recordings() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  Recordings(const Recordings&) = delete;
  Recordings& operator=(const Recordings&) = delete;

  const Stored& at(const std::string& name) const { return stored_.at(name); }

  static const Recordings& get() {
    static const Recordings r;
    return r;
  }

 private:
  fs::path dir_;
  std::map<std::string, Stored> stored_;
};

/// The stored recording, or nullptr after SkipWithError (the simulation or a write failed).
const Stored* storedOrSkip(benchmark::State& state, const std::string& format) {
  try {
    return &Recordings::get().at(format);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return nullptr;
  }
}

void BM_Container(benchmark::State& state, const std::string& format) {
  const Stored* stored = storedOrSkip(state, format);
  if (stored == nullptr) return;
  const Stored& s = *stored;
  std::size_t messages = 0, payload = 0;
  for (auto _ : state) {
    const std::unique_ptr<lion::RecordingReader> reader = lion::openRecording(s.path);
    lion::RecordedMessage m;
    messages = 0;
    while (reader->next(m)) {
      ++messages;
      payload += m.data.size();
      benchmark::DoNotOptimize(m.data.data());
    }
  }
  if (messages == 0) state.SkipWithError(("no message read from " + s.path).c_str());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * s.bytes));
  state.counters["msgs"] = static_cast<double>(messages);
  state.counters["payload_MB_per_s"] = benchmark::Counter(static_cast<double>(payload) * 1e-6, benchmark::Counter::kIsRate);
  state.SetLabel(std::to_string(s.bytes >> 20) + " MiB on disk");
}

void BM_BagReader(benchmark::State& state, const std::string& format) {
  const Stored* stored = storedOrSkip(state, format);
  if (stored == nullptr) return;
  const Stored& s = *stored;
  std::size_t messages = 0, points = 0;
  for (auto _ : state) {
    lion::BagReader reader(s.path, lion::BagReaderOptions{});
    lion::SensorMessage m;
    messages = 0;
    while (reader.next(m)) {
      ++messages;
      if (m.kind == lion::SensorMessage::Kind::kLidar) points += m.lidar.points.size();
    }
    benchmark::DoNotOptimize(points);
  }
  if (messages == 0) state.SkipWithError(("no sensor message decoded from " + s.path).c_str());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * s.bytes));
  state.counters["msgs"] = static_cast<double>(messages);
  state.SetLabel(std::to_string(s.bytes >> 20) + " MiB on disk");
}

BENCHMARK_CAPTURE(BM_Container, ros1, std::string("ros1"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Container, ros1_lz4, std::string("ros1-lz4"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Container, mcap_zstd, std::string("mcap-zstd"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Container, sqlite3, std::string("sqlite3"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BagReader, ros1, std::string("ros1"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BagReader, ros1_lz4, std::string("ros1-lz4"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BagReader, mcap_zstd, std::string("mcap-zstd"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BagReader, sqlite3, std::string("sqlite3"))->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  spdlog::set_level(spdlog::level::warn);  // BagReader logs each cloud layout it detects
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
