#include "bench_ablation.h"

#include <spdlog/spdlog.h>
#include <tbb/global_control.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "child_jobs.h"
#include "progress.h"
#include "lion/eval/evaluate.h"
#include "lion/io/tum.h"
#include "lion/sim/realism.h"
#include "lion/sim/scenario.h"
#include "sim_method_run.h"

namespace lion::cli {

namespace {

/// A row of the table: a realism profile, or the ideal profile with one source on.
struct Row {
  std::string name;     ///< "ideal", a source name, or "field"
  std::string keys;     ///< the source's scenario keys ("" for the profiles)
  std::string summary;
};

std::vector<Row> makeRows(const AblationOptions& o) {
  std::vector<Row> rows{{"ideal", "", "every field source off"}};
  if (o.sources.empty()) {
    for (const sim::RealismSource& s : sim::realismSources()) rows.push_back({s.name, s.keys, s.summary});
  } else {
    for (const std::string& name : o.sources) {
      const sim::RealismSource* s = sim::findRealismSource(name);
      if (s == nullptr) throw std::invalid_argument("no field error source named '" + name + "'");
      rows.push_back({s->name, s->keys, s->summary});
    }
  }
  rows.push_back({"field", "", "every source at its field magnitude"});
  return rows;
}

/// The scenario of a row: the file read over the ideal profile, then the row's source on.
sim::Scenario rowScenario(const AblationOptions& o, const Row& row) {
  const std::string path = sim::findScenario(o.scenario);
  if (row.name == "ideal" || row.name == "field") return sim::loadScenarioFile(path, row.name);
  sim::Scenario s = sim::loadScenarioFile(path, "ideal");
  sim::findRealismSource(row.name)->enable(s);
  return s;
}

int childMain(const AblationOptions& o, const Row& row, const std::string& method, const std::string& dir,
              bool write_gt) {
  std::filesystem::create_directories(dir);
  const std::string log = dir + "/log.txt";
  if (!std::freopen(log.c_str(), "w", stdout) || !std::freopen(log.c_str(), "a", stderr)) return 3;
  try {
    tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    MethodRunOptions mo;
    mo.method = method;
    mo.seed = o.seed;
    mo.duration = o.duration;
    mo.out_dir = dir;
    mo.write_ground_truth = write_gt;
    mo.config_overlay = o.config_overlay;
    const MethodRunStats s = runMethodOnSimulation(rowScenario(o, row), mo);
    std::printf("%s on %s (%s): %.1f s of data in %.1f s wall\n", method.c_str(), o.scenario.c_str(),
                row.name.c_str(), s.data_seconds, s.wall_seconds);
    std::fflush(stdout);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    std::fflush(stderr);
    return 2;
  }
}

struct Cell {
  bool ok = false;
  double t_percent = 0.0, t_m = 0.0, path_length = 0.0;
};

std::string fmt(const char* f, double a) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), f, a);
  return buf;
}

std::string cellText(const Cell& c) { return c.ok ? fmt("%.2f", c.t_percent) : std::string("failed"); }

std::string markdown(const AblationOptions& o, const std::vector<Row>& rows, const std::map<std::pair<std::size_t, std::string>, Cell>& cells) {
  std::ostringstream md;
  md << "# Field error sources, one at a time: `" << o.scenario << "`, first " << fmt("%.0f", o.duration)
     << " s, seed " << o.seed << "\n\nt(%): drift, position RMSE over path length (`lion eval`).\n\n| row | keys |";
  for (const auto& m : o.methods) md << " " << m << " t(%) |";
  md << "\n|---|---|";
  for (std::size_t k = 0; k < o.methods.size(); ++k) md << "---|";
  md << "\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    md << "| " << rows[r].name << " | " << (rows[r].keys.empty() ? rows[r].summary : "`" + rows[r].keys + "`") << " |";
    for (const auto& m : o.methods) md << " " << cellText(cells.at({r, m})) << " |";
    md << "\n";
  }
  return md.str();
}

}  // namespace

bool runAblation(const AblationOptions& o) {
  namespace fs = std::filesystem;
  const std::vector<Row> rows = makeRows(o);
  if (o.methods.empty()) throw std::invalid_argument("no method to run");
  fs::create_directories(o.out_dir);
  struct Job {
    std::size_t row;
    std::string method;
    std::string dir;
  };
  std::vector<Job> jobs;
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (const auto& m : o.methods) jobs.push_back({r, m, (fs::path(o.out_dir) / rows[r].name / m).string()});
  std::printf("lion bench ablation: %s, %.0f s, %zu rows x %zu methods, %d at a time, outputs in %s\n",
              o.scenario.c_str(), o.duration, rows.size(), o.methods.size(), o.jobs, o.out_dir.c_str());
  const auto wall0 = std::chrono::steady_clock::now();
  std::map<std::pair<std::size_t, std::string>, Cell> cells;
  ChildJobs pool;
  pool.count = jobs.size();
  pool.parallel = o.jobs;
  pool.child = [&](std::size_t i) {
    return childMain(o, rows[jobs[i].row], jobs[i].method, jobs[i].dir, jobs[i].method == o.methods.front());
  };
  ProgressLine progress("bench ablation", ProgressLine::Unit::kCells, static_cast<double>(jobs.size()),
                        ProgressLine::wanted(o.quiet));
  std::size_t finished = 0;
  pool.done = [&](std::size_t i, bool ok, long) {
    progress.eraseActive();
    cells[{jobs[i].row, jobs[i].method}].ok = ok;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    std::printf("  [%6.0f s] %-28s %-13s %s\n", elapsed, rows[jobs[i].row].name.c_str(), jobs[i].method.c_str(),
                ok ? "done" : ("FAILED: see " + jobs[i].dir + "/log.txt").c_str());
    std::fflush(stdout);
    progress.update(static_cast<double>(++finished), true);
  };
  progress.update(0.0, true);
  runChildJobs(pool);
  progress.finish();
  bool all_ok = true;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (const auto& m : o.methods) {
      Cell& c = cells[{r, m}];
      if (!c.ok) {
        all_ok = false;
        continue;
      }
      try {
        const fs::path dir = fs::path(o.out_dir) / rows[r].name;
        const EvalResult e = evaluate(readTum((dir / "groundtruth.tum").string()), readTum((dir / m / "odometry.tum").string()),
                                      EvalConfig{});
        c.t_percent = e.paper.t_percent;
        c.t_m = e.paper.t_m;
        c.path_length = e.paper.path_length;
      } catch (const std::exception& e) {
        c.ok = false;
        all_ok = false;
        spdlog::error("ablation: {} {}: {}", rows[r].name, m, e.what());
      }
    }
  }
  const std::string md = markdown(o, rows, cells);
  std::ostringstream csv;
  csv << "row,method,path_length_m,t_m,t_percent\n";
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (const auto& m : o.methods) {
      const Cell& c = cells.at({r, m});
      if (c.ok) csv << rows[r].name << "," << m << "," << fmt("%.2f", c.path_length) << "," << fmt("%.4f", c.t_m) << ","
                    << fmt("%.4f", c.t_percent) << "\n";
    }
  std::printf("\n%s\n", md.c_str());
  std::ofstream(fs::path(o.out_dir) / "ablation.md") << md;
  std::ofstream(fs::path(o.out_dir) / "ablation.csv") << csv.str();
  std::printf("total wall time %.0f s; wrote %s/ablation.md and ablation.csv\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(), o.out_dir.c_str());
  return all_ok;
}

}  // namespace lion::cli
