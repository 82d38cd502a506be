#include "lion/estimator/health_episodes.h"

#include <spdlog/spdlog.h>

#include "lion/core/log_time.h"

namespace lion {
namespace {

std::size_t index(HealthEvent e) { return static_cast<std::size_t>(e); }

}  // namespace

std::string shortName(HealthEvent e) {
  switch (e) {
    case HealthEvent::kLowObservability: return "low observability";
    case HealthEvent::kLidarRejected: return "lidar rejected";
    case HealthEvent::kLidarGap: return "lidar gap";
    case HealthEvent::kImplausibleMotion: return "implausible motion";
    case HealthEvent::kDeadReckoning: return "dead reckoning";
    default: break;
  }
  std::string s = toString(e);
  const auto cut = s.find_first_of("(:");
  if (cut != std::string::npos) s.erase(cut);
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

bool isScanEpisodeEvent(HealthEvent e) {
  return e == HealthEvent::kLowObservability || e == HealthEvent::kLidarRejected || e == HealthEvent::kLidarGap ||
         e == HealthEvent::kImplausibleMotion || e == HealthEvent::kDeadReckoning;
}

HealthEpisodes::HealthEpisodes(const HealthEpisodeConfig& config) : config_(config) {}

void HealthEpisodes::scan(double t, HealthState state, HealthEvent event, const std::string& reason) {
  ++scans_;
  for (std::size_t i = 0; i < kNumHealthEvents; ++i) {
    const auto e = static_cast<HealthEvent>(i);
    if (open_[i].open && e != event && t - open_[i].t_last > config_.merge_gap) close(e);
  }
  if (!isScanEpisodeEvent(event)) return;
  Open& o = open_[index(event)];
  if (o.open && t - o.t_last > config_.merge_gap) close(event);
  if (!o.open) {
    HealthEpisodeTotals& tot = totals_[index(event)];
    tot.event = event;
    o = Open{true, t, t, 0, scans_, scans_, tot.stretches < config_.logged_per_state};
    ++tot.stretches;
    if (o.logged) {
      spdlog::warn("{} from {}: {} (health {}){}", shortName(event), sinceStartAndStamp(t), reason, toString(state),
                   tot.stretches == config_.logged_per_state ? "; later stretches are counted in the summary only" : "");
    } else {
      ++tot.unlogged;
    }
  }
  o.t_last = t;
  o.scan_index_last = scans_;
  ++o.scans;
}

void HealthEpisodes::close(HealthEvent e) {
  Open& o = open_[index(e)];
  if (!o.open) return;
  o.open = false;
  HealthEpisodeTotals& tot = totals_[index(e)];
  tot.scans += o.scans;
  const double d = o.t_last - o.t_begin;
  if (tot.scans == o.scans || d > tot.longest_end - tot.longest_begin) {  // the first one closed, or longer
    tot.longest_begin = o.t_begin;
    tot.longest_end = o.t_last;
  }
  tot.seconds += d;
  if (o.logged && o.scans > 1) {
    spdlog::info("{} from {} to {} ({:.1f} s): {} of {} scans", shortName(e), sinceStart(o.t_begin),
                 sinceStart(o.t_last), d, o.scans, o.scan_index_last - o.scan_index_begin + 1);
  }
}

void HealthEpisodes::finish() {
  for (std::size_t i = 0; i < kNumHealthEvents; ++i) close(static_cast<HealthEvent>(i));
  for (const HealthEpisodeTotals& tot : totals_) {
    if (tot.unlogged == 0) continue;
    spdlog::info("{}: {} stretches in all ({} not logged one by one), {} scans, {:.1f} s", shortName(tot.event),
                 tot.stretches, tot.unlogged, tot.scans, tot.seconds);
  }
}

std::vector<HealthEpisodeTotals> HealthEpisodes::totals() const {
  std::vector<HealthEpisodeTotals> out;
  for (const HealthEpisodeTotals& tot : totals_) {
    if (tot.stretches > 0) out.push_back(tot);
  }
  return out;
}

}  // namespace lion
