#pragma once
/// One progress line on stderr for the long commands (`lion run`, `lion simulate`, `lion
/// bench`): done / total (seconds of data, or cells of a bench), the rate against real time
/// and the time left, rewritten in place at most 4 times a second. Drawn only when stderr
/// is a terminal and --quiet is not given. While a line is shown, log messages (spdlog,
/// through progressAwareSink) and printLine() erase it first and it is redrawn after.
#include <spdlog/sinks/sink.h>

#include <chrono>
#include <memory>
#include <mutex>
#include <string>

namespace CLI {
class App;
}
namespace lion {
class RecordingReader;
struct FeedOptions;
}  // namespace lion

namespace lion::cli {

class ProgressLine {
 public:
  enum class Unit { kDataSeconds, kCells };

  /// label: "run", "simulate", "bench table1"; total <= 0: unknown (no percentage, no ETA).
  ProgressLine(std::string label, Unit unit, double total, bool enabled);
  ~ProgressLine();  ///< erases the line
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// Whether a command draws one: stderr is a terminal and not `quiet`.
  static bool wanted(bool quiet);

  bool enabled() const { return enabled_; }
  void setTotal(double total);
  /// Records `done` and redraws when 0.25 s have passed since the last draw (or `force`).
  void update(double done, bool force = false);
  /// Erases the line and stops drawing (the command's summary follows).
  void finish();

  /// The text of the line for `done` after `wall` seconds of real time (no escapes).
  std::string text(double done, double wall) const;

  /// Erases the line of the progress being shown (if any) before other output to the
  /// terminal; redraw() puts it back. Used by the log sink and printLine().
  /// Returns whether a line was erased.
  static bool eraseActive();
  static void redrawActive();

 private:
  void draw();
  void erase();

  std::string label_;
  Unit unit_;
  double total_;
  bool enabled_;
  double done_ = 0.0;
  bool shown_ = false;
  int owner_pid_;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

/// A sink that forwards to `inner`, erasing the progress line before each message and
/// redrawing it after.
std::shared_ptr<spdlog::sinks::sink> progressAwareSink(std::shared_ptr<spdlog::sinks::sink> inner);

/// Adds `--quiet` (no progress line, no info logs) to a subcommand.
void addQuietFlag(CLI::App* sub, bool& quiet);
/// With `quiet`: logs below warn are dropped.
void applyQuiet(bool quiet);

/// The total of a progress line over a recording: its record-time span, cut at
/// `max_duration` (> 0); 0 when unknown.
double recordingProgressTotal(const RecordingReader& recording, double max_duration);

/// Makes `options.on_message` advance `progress` in seconds of data since the first
/// message (nothing when the line is not drawn).
void followInDataTime(FeedOptions& options, ProgressLine& progress);

}  // namespace lion::cli
