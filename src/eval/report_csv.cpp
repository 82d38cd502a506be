// The per-method CSV files read by `lion report` (apps/lion/run_writer.cpp writes them):
// observability.csv, extrinsics.csv, switches.csv, health.csv. Columns are found by their
// header name.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "lion/eval/report.h"

namespace lion {
namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

/// A CSV file: the header, and each non-empty line with its line number.
class CsvFile {
 public:
  CsvFile(const std::string& path, const std::vector<std::string>& required) : path_(path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open '" + path + "'");
    std::string line;
    int lineno = 0;
    while (std::getline(in, line)) {
      ++lineno;
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      if (header_.empty()) {
        header_ = splitCsv(line);
        for (std::string& h : header_) {
          const auto a = h.find_first_not_of(" #"), b = h.find_last_not_of(' ');
          h = a == std::string::npos ? "" : h.substr(a, b - a + 1);
        }
        continue;
      }
      rows_.push_back({lineno, splitCsv(line)});
    }
    if (header_.empty()) throw std::runtime_error(path + ": empty file (no header line)");
    for (const std::string& name : required) column(name);
  }

  /// header_.size() when absent.
  std::size_t find(const std::string& name) const {
    for (std::size_t i = 0; i < header_.size(); ++i) {
      if (header_[i] == name) return i;
    }
    return header_.size();
  }
  bool has(const std::string& name) const { return find(name) < header_.size(); }

  std::size_t column(const std::string& name) const {
    if (has(name)) return find(name);
    throw std::runtime_error(path_ + ":1: no column '" + name + "' in the header");
  }

  struct Row {
    int line;
    std::vector<std::string> fields;
  };
  const std::vector<Row>& rows() const { return rows_; }

  const std::string& text(const Row& row, std::size_t col) const {
    if (col >= row.fields.size()) {
      throw std::runtime_error(path_ + ":" + std::to_string(row.line) + ": expected " +
                               std::to_string(header_.size()) + " fields, found " + std::to_string(row.fields.size()));
    }
    return row.fields[col];
  }

  double number(const Row& row, std::size_t col) const {
    const std::string& s = text(row, col);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    while (end && (*end == ' ' || *end == '\t')) ++end;
    if (s.empty() || end == s.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
      throw std::runtime_error(path_ + ":" + std::to_string(row.line) + ": column '" + header_[col] +
                               "': not a finite number: '" + s + "'");
    }
    return v;
  }

  /// As number(), but "nan" (a value the writer leaves undefined) is accepted.
  double numberOrNan(const Row& row, std::size_t col) const {
    const std::string& s = text(row, col);
    if (s == "nan" || s == "-nan" || s == "NaN") return std::nan("");
    return number(row, col);
  }

 private:
  std::string path_;
  std::vector<std::string> header_;
  std::vector<Row> rows_;
};

}  // namespace

std::vector<ObservabilitySample> readObservabilityCsv(const std::string& path) {
  const std::vector<std::string> names{"t",       "kappa",   "lambda_min", "lambda_mid", "lambda_max",
                                       "e_min_x", "e_min_y", "e_min_z",    "e_mid_x",    "e_mid_y",
                                       "e_mid_z", "e_max_x", "e_max_y",    "e_max_z"};
  const CsvFile csv(path, names);
  std::vector<std::size_t> col;
  for (const std::string& n : names) col.push_back(csv.column(n));
  std::vector<ObservabilitySample> out;
  for (const auto& row : csv.rows()) {
    ObservabilitySample s;
    s.t = csv.number(row, col[0]);
    s.kappa = csv.number(row, col[1]);
    for (int i = 0; i < 3; ++i) s.eigenvalues[i] = csv.number(row, col[2 + i]);
    for (int j = 0; j < 3; ++j) {
      for (int i = 0; i < 3; ++i) s.eigenvectors(i, j) = csv.number(row, col[5 + 3 * j + i]);
    }
    if (csv.has("kappa_schur")) s.kappa_schur = csv.number(row, csv.find("kappa_schur"));
    if (csv.has("degenerate")) s.degenerate = csv.number(row, csv.find("degenerate")) != 0.0;
    out.push_back(s);
  }
  return out;
}

std::vector<ExtrinsicSample> readExtrinsicsCsv(const std::string& path) {
  const std::vector<std::string> names{"t", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};
  const CsvFile csv(path, names);
  std::vector<std::size_t> col;
  for (const std::string& n : names) col.push_back(csv.column(n));
  std::vector<ExtrinsicSample> out;
  for (const auto& row : csv.rows()) {
    ExtrinsicSample s;
    s.t = csv.number(row, col[0]);
    s.translation = Vec3(csv.number(row, col[1]), csv.number(row, col[2]), csv.number(row, col[3]));
    s.rotation = Quat(csv.number(row, col[7]), csv.number(row, col[4]), csv.number(row, col[5]), csv.number(row, col[6]));
    if (std::abs(s.rotation.norm() - 1.0) > 1e-3) {
      throw std::runtime_error(path + ":" + std::to_string(row.line) + ": quaternion is not unit");
    }
    out.push_back(s);
  }
  return out;
}

std::vector<SwitchEvent> readSwitchesCsv(const std::string& path) {
  const CsvFile csv(path, {"t", "from", "to", "reason"});
  const std::size_t ct = csv.column("t"), cf = csv.column("from"), cto = csv.column("to"), cr = csv.column("reason");
  std::vector<SwitchEvent> out;
  for (const auto& row : csv.rows()) {
    SwitchEvent s;
    s.t = csv.number(row, ct);
    s.from = csv.text(row, cf);
    s.to = csv.text(row, cto);
    // The reason is the last column; a stray comma in it is kept.
    for (std::size_t i = cr; i < row.fields.size(); ++i) s.reason += (i > cr ? "," : "") + row.fields[i];
    out.push_back(s);
  }
  return out;
}

std::vector<HealthSample> readHealthCsv(const std::string& path) {
  const CsvFile csv(path, {"t", "state", "kappa", "frontend_ms", "backend_ms", "reason"});
  const std::size_t ct = csv.column("t"), cs = csv.column("state"), ck = csv.column("kappa"),
                    cf = csv.column("frontend_ms"), cb = csv.column("backend_ms"), cr = csv.column("reason");
  std::vector<HealthSample> out;
  for (const auto& row : csv.rows()) {
    HealthSample h;
    h.t = csv.number(row, ct);
    h.state = csv.text(row, cs);
    h.kappa = csv.numberOrNan(row, ck);
    h.frontend_ms = csv.numberOrNan(row, cf);
    h.backend_ms = csv.numberOrNan(row, cb);
    // The reason is the last column; a stray comma in it is kept.
    for (std::size_t i = cr; i < row.fields.size(); ++i) h.reason += (i > cr ? "," : "") + row.fields[i];
    out.push_back(h);
  }
  return out;
}

}  // namespace lion
