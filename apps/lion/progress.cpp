#include "progress.h"

#include <spdlog/sinks/base_sink.h>
#include <spdlog/spdlog.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "lion/io/recording.h"
#include "lion/pipeline/feed.h"

namespace lion::cli {
namespace {

/// Guards the terminal line and the active progress.
std::recursive_mutex& terminalMutex() {
  static std::recursive_mutex m;
  return m;
}
ProgressLine*& activeProgress() {
  static ProgressLine* p = nullptr;
  return p;
}

/// "42 s", "3 min 20 s", "1 h 05 min".
std::string duration(double s) {
  char buf[48];
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  if (t < 60) {
    std::snprintf(buf, sizeof(buf), "%ld s", t);
  } else if (t < 3600) {
    std::snprintf(buf, sizeof(buf), "%ld min %02ld s", t / 60, t % 60);
  } else {
    std::snprintf(buf, sizeof(buf), "%ld h %02ld min", t / 3600, (t % 3600) / 60);
  }
  return buf;
}

int terminalColumns() {
  winsize w{};
  if (ioctl(STDERR_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 0) return w.ws_col;
  return 80;
}

constexpr double kRedrawPeriod = 0.25;  ///< [s] between redraws (4 Hz)

}  // namespace

ProgressLine::ProgressLine(std::string label, Unit unit, double total, bool enabled)
    : label_(std::move(label)),
      unit_(unit),
      total_(total),
      enabled_(enabled),
      owner_pid_(static_cast<int>(getpid())),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {
  if (!enabled_) return;
  std::lock_guard<std::recursive_mutex> lock(terminalMutex());
  activeProgress() = this;
}

ProgressLine::~ProgressLine() { finish(); }

bool ProgressLine::wanted(bool quiet) { return !quiet && isatty(STDERR_FILENO) != 0; }

void ProgressLine::setTotal(double total) { total_ = total; }

void ProgressLine::update(double done, bool force) {
  if (!enabled_) return;
  std::lock_guard<std::recursive_mutex> lock(terminalMutex());
  done_ = done;
  const auto now = std::chrono::steady_clock::now();
  if (!force && shown_ && std::chrono::duration<double>(now - last_draw_).count() < kRedrawPeriod) return;
  if (!force && !shown_ && std::chrono::duration<double>(now - start_).count() < kRedrawPeriod) return;
  last_draw_ = now;
  draw();
}

void ProgressLine::finish() {
  if (!enabled_) return;
  std::lock_guard<std::recursive_mutex> lock(terminalMutex());
  erase();
  if (activeProgress() == this) activeProgress() = nullptr;
  enabled_ = false;
}

std::string ProgressLine::text(double done, double wall) const {
  const bool cells = unit_ == Unit::kCells;
  char buf[256];
  std::string s = label_ + ": ";
  if (cells) {
    std::snprintf(buf, sizeof(buf), "%.0f", done);
  } else {
    std::snprintf(buf, sizeof(buf), "%.1f", done);
  }
  s += buf;
  if (total_ > 0) {
    std::snprintf(buf, sizeof(buf), cells ? " / %.0f" : " / %.1f", total_);
    s += buf;
  }
  s += cells ? " cells" : " s of data";
  if (total_ > 0) {
    std::snprintf(buf, sizeof(buf), " (%.0f%%)", 100.0 * std::min(1.0, std::max(0.0, done / total_)));
    s += buf;
  }
  if (wall > 0 && done > 0) {
    if (cells) {
      std::snprintf(buf, sizeof(buf), ", %.2f cells/min", done / wall * 60.0);
    } else {
      std::snprintf(buf, sizeof(buf), ", %.1fx real time", done / wall);
    }
    s += buf;
    if (total_ > 0) s += ", ETA " + duration(std::max(0.0, total_ - done) * wall / done);
  }
  s += ", " + duration(wall) + " elapsed";
  return s;
}

void ProgressLine::draw() {
  if (static_cast<int>(getpid()) != owner_pid_) return;  // a forked bench child: not its line
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string line = text(done_, wall);
  const std::size_t cols = static_cast<std::size_t>(std::max(10, terminalColumns() - 1));
  if (line.size() > cols) line.resize(cols);
  std::fprintf(stderr, "\r%s\033[K", line.c_str());
  std::fflush(stderr);
  shown_ = true;
}

void ProgressLine::erase() {
  if (!shown_ || static_cast<int>(getpid()) != owner_pid_) return;
  std::fputs("\r\033[K", stderr);
  std::fflush(stderr);
  shown_ = false;
}

bool ProgressLine::eraseActive() {
  std::lock_guard<std::recursive_mutex> lock(terminalMutex());
  ProgressLine* p = activeProgress();
  if (!p || !p->shown_) return false;
  p->erase();
  return true;
}

void ProgressLine::redrawActive() {
  std::lock_guard<std::recursive_mutex> lock(terminalMutex());
  if (ProgressLine* p = activeProgress(); p && p->enabled_) p->draw();
}

namespace {
class ProgressAwareSink : public spdlog::sinks::base_sink<std::mutex> {
 public:
  explicit ProgressAwareSink(std::shared_ptr<spdlog::sinks::sink> inner) : inner_(std::move(inner)) {}

 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    std::lock_guard<std::recursive_mutex> lock(terminalMutex());
    const bool shown = ProgressLine::eraseActive();
    inner_->log(msg);
    inner_->flush();
    if (shown) ProgressLine::redrawActive();
  }
  void flush_() override { inner_->flush(); }
  void set_pattern_(const std::string& pattern) override { inner_->set_pattern(pattern); }
  void set_formatter_(std::unique_ptr<spdlog::formatter> f) override { inner_->set_formatter(std::move(f)); }

 private:
  std::shared_ptr<spdlog::sinks::sink> inner_;
};
}  // namespace

std::shared_ptr<spdlog::sinks::sink> progressAwareSink(std::shared_ptr<spdlog::sinks::sink> inner) {
  return std::make_shared<ProgressAwareSink>(std::move(inner));
}

void addQuietFlag(CLI::App* sub, bool& quiet) {
  sub->add_flag("--quiet,-q", quiet, "no progress line and no info logs (warnings and errors only)");
}

void applyQuiet(bool quiet) {
  if (quiet && spdlog::get_level() < spdlog::level::warn) spdlog::set_level(spdlog::level::warn);
}

double recordingProgressTotal(const RecordingReader& recording, double max_duration) {
  const double span = recording.span().seconds();
  if (max_duration > 0.0) return span > 0.0 ? std::min(span, max_duration) : max_duration;
  return span;
}

void followInDataTime(FeedOptions& options, ProgressLine& progress) {
  if (!progress.enabled()) return;
  options.on_message = [&progress, t0 = std::optional<double>(), n = std::size_t{0}](const SensorMessage& m) mutable {
    if (!t0) t0 = m.t;
    if (++n % 16 == 0) progress.update(m.t - *t0);
  };
}

}  // namespace lion::cli
