#include "bench_table1.h"

#include <spdlog/spdlog.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "lion/eval/evaluate.h"
#include "lion/io/tum.h"
#include "lion/sim/scenario.h"
#include "child_jobs.h"
#include "progress.h"
#include "sim_method_run.h"

namespace lion::cli {

namespace {

struct PaperCell {
  double t_m, t_percent, R_rad;
};

struct RunSpec {
  const char* scenario;
  const char* track;
  int run;
  double paper_distance, paper_duration;
  std::map<std::string, PaperCell> paper;  // the paper's Table 1
};

const std::vector<RunSpec>& runSpecs() {
  static const std::vector<RunSpec> specs = {
      {"tunnel-a1", "A", 1, 685, 1520,
       {{"wio", {130.50, 19.05, 1.60}}, {"scan-to-scan", {105.47, 15.40, 0.90}}, {"lion", {56.92, 8.31, 0.36}}}},
      {"tunnel-a2", "A", 2, 456, 1190,
       {{"wio", {114.00, 25.00, 1.28}}, {"scan-to-scan", {18.72, 4.11, 0.18}}, {"lion", {7.00, 1.53, 0.10}}}},
      {"tunnel-b1", "B", 1, 467, 1452,
       {{"wio", {78.21, 16.75, 0.99}}, {"scan-to-scan", {56.6, 12.14, 0.79}}, {"lion", {17.59, 3.77, 0.27}}}},
      {"tunnel-b2", "B", 2, 71, 246,
       {{"wio", {6.91, 9.79, 0.12}}, {"scan-to-scan", {4.55, 6.45, 0.27}}, {"lion", {3.78, 5.36, 0.05}}}},
  };
  return specs;
}

const char* displayName(const std::string& method) {
  if (method == "wio") return "Wheel-Inertial";
  if (method == "scan-to-scan") return "Scan-To-Scan";
  if (method == "lion") return "LION";
  if (method == "hero") return "HeRO";
  return method.c_str();
}

struct Cell {
  bool ok = false;
  std::string error;
  EvalResult eval;
  MethodRunStats stats;
  long child_peak_rss_kb = 0;
};

/// Runs one (run, method) in this (child) process; returns the exit status.
int childMain(const RunSpec& spec, const std::string& method, const Table1Options& o, const std::string& dir,
              bool write_gt) {
  std::filesystem::create_directories(dir);
  const std::string log = dir + "/log.txt";
  if (!std::freopen(log.c_str(), "w", stdout) || !std::freopen(log.c_str(), "a", stderr)) return 3;
  try {
    tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    const sim::Scenario scenario = sim::loadScenarioFile(sim::findScenario(spec.scenario), o.realism);
    MethodRunOptions mo;
    mo.method = method;
    mo.seed = o.seed;
    mo.duration = o.quick ? o.quick_duration : 0.0;
    mo.out_dir = dir;
    mo.write_ground_truth = write_gt;
    mo.config_overlay = o.config_overlay;
    const MethodRunStats s = runMethodOnSimulation(scenario, mo);
    std::printf("%s on %s: %.1f s of data in %.1f s wall, %zu outputs, median %.2f ms/scan\n", method.c_str(),
                spec.scenario, s.data_seconds, s.wall_seconds, s.outputs, s.scan_ms_median);
    std::fflush(stdout);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    std::fflush(stderr);
    return 2;
  }
}

std::string fmt(const char* f, double a) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), f, a);
  return buf;
}

/// One child process: a (run, method) pair and its output directory.
struct Job {
  std::size_t run;
  std::string method;
  std::string dir;
};

using Cells = std::map<std::pair<std::size_t, std::string>, Cell>;

std::string runDir(const Table1Options& o, const RunSpec& spec) { return (std::filesystem::path(o.out_dir) / spec.scenario).string(); }

std::vector<Job> makeJobs(const std::vector<RunSpec>& specs, const Table1Options& o) {
  std::vector<Job> jobs;
  for (std::size_t r = 0; r < specs.size(); ++r)
    for (const auto& m : o.methods) jobs.push_back({r, m, (std::filesystem::path(runDir(o, specs[r])) / m).string()});
  return jobs;
}

/// Runs the jobs, at most o.jobs child processes at a time; a cell per job with whether its
/// child succeeded and its peak memory.
Cells runJobs(const std::vector<RunSpec>& specs, const std::vector<Job>& jobs, const Table1Options& o,
              std::chrono::steady_clock::time_point wall0) {
  Cells cells;
  ChildJobs pool;
  pool.count = jobs.size();
  pool.parallel = o.jobs;
  pool.child = [&](std::size_t i) {
    const Job& j = jobs[i];
    return childMain(specs[j.run], j.method, o, j.dir, j.method == o.methods.front());
  };
  ProgressLine progress("bench table1", ProgressLine::Unit::kCells, static_cast<double>(jobs.size()),
                        ProgressLine::wanted(o.quiet));
  std::size_t finished = 0;
  pool.done = [&](std::size_t i, bool ok, long peak_rss_kb) {
    progress.eraseActive();
    const Job& j = jobs[i];
    Cell& c = cells[{j.run, j.method}];
    c.child_peak_rss_kb = peak_rss_kb;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (ok) {
      c.ok = true;
      std::printf("  [%6.0f s] %-10s %-13s done\n", elapsed, specs[j.run].scenario, j.method.c_str());
    } else {
      c.error = "failed (see " + j.dir + "/log.txt)";
      std::printf("  [%6.0f s] %-10s %-13s FAILED: see %s/log.txt\n", elapsed, specs[j.run].scenario,
                  j.method.c_str(), j.dir.c_str());
    }
    std::fflush(stdout);
    progress.update(static_cast<double>(++finished), true);
  };
  progress.update(0.0, true);
  runChildJobs(pool);
  progress.finish();
  return cells;
}

/// Reads each successful cell's stats and scores its odometry against the run's ground
/// truth; false when a cell failed (in its child or here).
bool evaluateCells(const std::vector<RunSpec>& specs, const Table1Options& o, Cells& cells) {
  bool all_ok = true;
  for (std::size_t r = 0; r < specs.size(); ++r) {
    std::optional<Trajectory> gt;
    const std::string gt_path = runDir(o, specs[r]) + "/groundtruth.tum";
    for (const auto& m : o.methods) {
      Cell& c = cells[{r, m}];
      if (!c.ok) {
        all_ok = false;
        continue;
      }
      try {
        if (!gt) gt = readTum(gt_path);
        const std::string dir = runDir(o, specs[r]) + "/" + m;
        c.stats = readStats(dir + "/stats.yaml");
        c.eval = evaluate(*gt, readTum(dir + "/odometry.tum"), EvalConfig{});
      } catch (const std::exception& e) {
        c.ok = false;
        c.error = e.what();
        all_ok = false;
        spdlog::error("table1: {} {}: {}", specs[r].scenario, m, e.what());
      }
    }
  }
  return all_ok;
}

/// The paper's cell of (run, method), or zeros when the paper has none.
std::pair<bool, PaperCell> paperCell(const RunSpec& spec, const std::string& method) {
  const auto it = spec.paper.find(method);
  return it == spec.paper.end() ? std::pair<bool, PaperCell>{false, {0, 0, 0}} : std::pair<bool, PaperCell>{true, it->second};
}

/// Path length and duration of a run, from the first method's evaluation (0 if it failed).
std::pair<double, double> runExtent(const Cells& cells, std::size_t r, const Table1Options& o) {
  const Cell& any = cells.at({r, o.methods.front()});
  return any.ok ? std::pair<double, double>{any.eval.paper.path_length, any.eval.paper.duration}
                : std::pair<double, double>{0.0, 0.0};
}

/// The table in the paper's layout, ours beside the paper's, as markdown.
std::string markdownTable(const std::vector<RunSpec>& specs, const Table1Options& o, const Cells& cells) {
  std::ostringstream md;
  md << "# Table 1 on the simulated Tunnel runs" << (o.quick ? " (quick: shortened runs)" : "") << "\n\n";
  md << "Realism: " << (o.realism.empty() ? std::string("the scenario files' (`realism:` key)") : o.realism) << ".\n\n";
  md << "Each cell: ours / [paper]. t(m): position RMSE, t(%): drift, R(rad): attitude RMSE "
        "(include/lion/eval/paper_metrics.h).\n\n";
  md << "| Algorithm |";
  for (std::size_t r = 0; r < specs.size(); ++r) {
    const auto [dist, dur] = runExtent(cells, r, o);
    md << " Track " << specs[r].track << " Run " << specs[r].run << " (" << fmt("%.0f", dist) << " m, "
       << fmt("%.0f", dur) << " s; paper " << specs[r].paper_distance << " m, " << specs[r].paper_duration
       << " s) t(m) | t(%) | R(rad) |";
  }
  md << "\n|---|";
  for (std::size_t k = 0; k < specs.size(); ++k) md << "---|---|---|";
  md << "\n";
  for (const auto& m : o.methods) {
    md << "| " << displayName(m) << " |";
    for (std::size_t r = 0; r < specs.size(); ++r) {
      const Cell& c = cells.at({r, m});
      const auto [has_paper, p] = paperCell(specs[r], m);
      if (!c.ok) {
        md << " failed | | |";
        continue;
      }
      const auto& e = c.eval.paper;
      md << " " << fmt("%.2f", e.t_m) << (has_paper ? fmt(" [%.2f]", p.t_m) : "") << " | " << fmt("%.2f", e.t_percent)
         << (has_paper ? fmt(" [%.2f]", p.t_percent) : "") << " | " << fmt("%.3f", e.R_rad)
         << (has_paper ? fmt(" [%.2f]", p.R_rad) : "") << " |";
    }
    md << "\n";
  }
  return md.str();
}

/// One line per successful (run, method): metrics, cost and the paper's numbers.
std::string csvTable(const std::vector<RunSpec>& specs, const Table1Options& o, const Cells& cells) {
  std::ostringstream csv;
  csv << "run,track,run_number,method,distance_m,duration_s,t_m,t_percent,R_rad,final_error_m,ate_rmse_m,"
         "scan_ms_median,scan_ms_p90,output_us_median,peak_rss_mb,wall_s,paper_t_m,paper_t_percent,paper_R_rad\n";
  for (const auto& m : o.methods) {
    for (std::size_t r = 0; r < specs.size(); ++r) {
      const Cell& c = cells.at({r, m});
      if (!c.ok) continue;
      const PaperCell p = paperCell(specs[r], m).second;
      const auto& e = c.eval.paper;
      char line[512];
      std::snprintf(line, sizeof(line),
                    "%s,%s,%d,%s,%.2f,%.1f,%.4f,%.4f,%.5f,%.4f,%.4f,%.3f,%.3f,%.3f,%.1f,%.1f,%.2f,%.2f,%.2f\n",
                    specs[r].scenario, specs[r].track, specs[r].run, m.c_str(), e.path_length, e.duration, e.t_m,
                    e.t_percent, e.R_rad, e.final_position_error, c.eval.ate.translation.rmse, c.stats.scan_ms_median,
                    c.stats.scan_ms_p90, c.stats.output_us_median, c.child_peak_rss_kb / 1024.0, c.stats.wall_seconds,
                    p.t_m, p.t_percent, p.R_rad);
      csv << line;
    }
  }
  return csv.str();
}

/// The table on stdout, ours with the paper's in brackets.
void printTable(const std::vector<RunSpec>& specs, const Table1Options& o, const Cells& cells) {
  std::printf("\nTable 1 on the simulated Tunnel runs%s: ours  [paper]\n", o.quick ? " (QUICK: shortened runs)" : "");
  std::printf("%-15s", "");
  for (const auto& s : specs) std::printf("| Track %s Run %d %-20s", s.track, s.run, "");
  std::printf("\n%-15s", "");
  for (std::size_t r = 0; r < specs.size(); ++r) {
    const auto [dist, dur] = runExtent(cells, r, o);
    char head[64];
    std::snprintf(head, sizeof(head), "(%.0f m, %.0f s)", dist, dur);
    std::printf("| %-33s", head);
  }
  std::printf("\n%-15s", "Algorithm");
  for (std::size_t r = 0; r < specs.size(); ++r) std::printf("| %-10s %-10s %-11s", "t(m)", "t(%)", "R(rad)");
  std::printf("\n");
  for (const auto& m : o.methods) {
    std::printf("%-15s", displayName(m));
    for (std::size_t r = 0; r < specs.size(); ++r) {
      const Cell& c = cells.at({r, m});
      const auto [has_paper, p] = paperCell(specs[r], m);
      if (!c.ok) {
        std::printf("| %-33s", "failed");
        continue;
      }
      const auto& e = c.eval.paper;
      std::printf("| %-10s %-10s %-11s", (fmt("%.2f", e.t_m) + (has_paper ? fmt("[%.0f]", p.t_m) : "")).c_str(),
                  (fmt("%.2f", e.t_percent) + (has_paper ? fmt("[%.1f]", p.t_percent) : "")).c_str(),
                  (fmt("%.3f", e.R_rad) + (has_paper ? fmt("[%.2f]", p.R_rad) : "")).c_str());
    }
    std::printf("\n");
  }
}

/// Cost per (run, method): printed, and returned as a markdown section.
std::string costSection(const std::vector<RunSpec>& specs, const Table1Options& o, const Cells& cells) {
  std::ostringstream md;
  md << "\n## Cost per run (one thread per run)\n\n| run | method | median ms/scan | p90 ms/scan | median us/output | "
        "peak memory (MB) | wall (s) |\n|---|---|---|---|---|---|---|\n";
  std::printf("\ncost (one thread each):\n");
  for (std::size_t r = 0; r < specs.size(); ++r) {
    for (const auto& m : o.methods) {
      const Cell& c = cells.at({r, m});
      if (!c.ok) continue;
      std::printf("  %-10s %-13s median %6.2f ms/scan (p90 %6.2f), %6.2f us/output, peak %7.1f MB, wall %7.1f s\n",
                  specs[r].scenario, m.c_str(), c.stats.scan_ms_median, c.stats.scan_ms_p90, c.stats.output_us_median,
                  c.child_peak_rss_kb / 1024.0, c.stats.wall_seconds);
      md << "| " << specs[r].scenario << " | " << m << " | " << fmt("%.2f", c.stats.scan_ms_median) << " | "
         << fmt("%.2f", c.stats.scan_ms_p90) << " | " << fmt("%.2f", c.stats.output_us_median) << " | "
         << fmt("%.1f", c.child_peak_rss_kb / 1024.0) << " | " << fmt("%.1f", c.stats.wall_seconds) << " |\n";
    }
  }
  return md.str();
}

/// The methods of each run ordered by t(%), beside the paper's order of the same methods
/// (a comparison, not a pass/fail test): printed, and returned as a markdown section.
std::string orderingSection(const std::vector<RunSpec>& specs, const Table1Options& o, const Cells& cells) {
  std::ostringstream md;
  md << "\n## Ordering by t(%) (ours; the paper's)\n\n";
  std::printf("\nordering by t(%%) (ours; the paper's):\n");
  for (std::size_t r = 0; r < specs.size(); ++r) {
    std::vector<std::pair<double, std::string>> ours, paper;
    for (const auto& m : o.methods) {
      const Cell& c = cells.at({r, m});
      if (c.ok) ours.emplace_back(c.eval.paper.t_percent, m);
      const auto [has_paper, p] = paperCell(specs[r], m);
      if (has_paper) paper.emplace_back(p.t_percent, m);
    }
    std::sort(ours.begin(), ours.end());
    std::sort(paper.begin(), paper.end());
    std::string line;
    for (std::size_t k = 0; k < ours.size(); ++k) {
      line += (k ? " < " : "") + std::string(displayName(ours[k].second)) + " " + fmt("%.2f", ours[k].first);
    }
    if (ours.empty()) line = "no method evaluated";
    line += "; paper: ";
    for (std::size_t k = 0; k < paper.size(); ++k) line += (k ? " < " : "") + std::string(displayName(paper[k].second));
    if (paper.empty()) line += "none of these methods";
    std::printf("  %-10s %s\n", specs[r].scenario, line.c_str());
    md << "- " << specs[r].scenario << ": " << line << "\n";
  }
  return md.str();
}

}  // namespace

bool runTable1(const Table1Options& o) {
  namespace fs = std::filesystem;
  fs::create_directories(o.out_dir);
  const auto& specs = runSpecs();
  const std::vector<Job> jobs = makeJobs(specs, o);
  std::printf("lion bench table1: %zu runs x %zu methods%s, realism %s, %d at a time, outputs in %s\n", specs.size(),
              o.methods.size(), o.quick ? " (quick: shortened runs)" : "",
              o.realism.empty() ? "of the scenario files" : o.realism.c_str(), o.jobs, o.out_dir.c_str());
  std::fflush(stdout);
  const auto wall0 = std::chrono::steady_clock::now();
  Cells cells = runJobs(specs, jobs, o, wall0);
  const double total_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const bool all_ok = evaluateCells(specs, o, cells);

  printTable(specs, o, cells);
  std::string md = markdownTable(specs, o, cells);
  md += costSection(specs, o, cells);
  md += orderingSection(specs, o, cells);
  md += "\nTotal wall time: " + fmt("%.0f", total_wall) + " s\n";
  std::printf("\ntotal wall time %.0f s; wrote %s/table1.md and %s/table1.csv\n", total_wall, o.out_dir.c_str(),
              o.out_dir.c_str());
  std::ofstream(fs::path(o.out_dir) / "table1.md") << md;
  std::ofstream(fs::path(o.out_dir) / "table1.csv") << csvTable(specs, o, cells);
  return all_ok;
}

}  // namespace lion::cli
