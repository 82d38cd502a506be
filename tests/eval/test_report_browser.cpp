// The report in a real browser: headless Chromium loads it with no console message or
// uncaught error, and its screenshot is a PNG of the window's size that is not blank.
// Chromium runs in its own process group, killed as a whole after it exits or after a
// timeout. Skipped only when no Chromium is installed.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "lion/eval/report.h"
#include "report_fixture.h"

namespace lion {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 1280, kHeight = 2000;
constexpr double kTimeoutSeconds = 60.0;

std::string findChromium() {
  if (const char* env = std::getenv("LION_CHROMIUM")) return env;
  for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser", "/usr/bin/google-chrome"}) {
    if (::access(p, X_OK) == 0) return p;
  }
  return "";
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct BrowserRun {
  bool timed_out = false;
  int status = -1;
  std::string log;  ///< stderr of chromium
};

/// Runs chromium headless on `page`, screenshot to `png`; its whole process group is
/// killed afterwards (and at the timeout).
BrowserRun runChromium(const std::string& chromium, const fs::path& page, const fs::path& png, const fs::path& work) {
  const fs::path log = work / "chromium.log";
  const fs::path profile = work / "profile";
  std::vector<std::string> args{chromium,
                                "--headless",
                                "--disable-gpu",
                                "--no-first-run",
                                "--no-default-browser-check",
                                "--disable-extensions",
                                "--disable-crash-reporter",
                                "--disable-breakpad",
                                "--hide-scrollbars",
                                "--user-data-dir=" + profile.string(),
                                "--screenshot=" + png.string(),
                                "--window-size=" + std::to_string(kWidth) + "," + std::to_string(kHeight),
                                "--enable-logging=stderr",
                                "--v=0",
                                "file://" + fs::absolute(page).string()};
  if (::geteuid() == 0) args.insert(args.begin() + 1, "--no-sandbox");
  BrowserRun run;
  const pid_t pid = ::fork();
  if (pid < 0) return run;
  if (pid == 0) {
    ::setpgid(0, 0);
    if (!std::freopen(log.c_str(), "w", stderr) || !std::freopen("/dev/null", "w", stdout)) ::_exit(126);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid);
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  for (;;) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > kTimeoutSeconds) {
      run.timed_out = true;
      ::kill(-pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ::kill(-pid, SIGKILL);  // helpers (renderer, GPU, zygote) still in the group
  run.status = status;
  run.log = readFile(log);
  std::error_code ec;
  fs::remove_all(profile, ec);
  return run;
}

/// The DOM of `page` after its scripts ran (chromium --dump-dom), "" on failure.
std::string dumpDom(const std::string& chromium, const fs::path& page, const fs::path& work) {
  const fs::path out = work / "dom.html";
  std::string cmd = chromium + (::geteuid() == 0 ? " --no-sandbox" : "") +
                    " --headless --disable-gpu --no-first-run --disable-extensions --disable-crash-reporter"
                    " --user-data-dir=" + (work / "profile-dom").string() + " --dump-dom file://" +
                    fs::absolute(page).string() + " >" + out.string() + " 2>/dev/null";
  cmd = "timeout -s KILL " + std::to_string(static_cast<int>(kTimeoutSeconds)) + " " + cmd;
  if (std::system(cmd.c_str()) != 0) return "";
  std::error_code ec;
  fs::remove_all(work / "profile-dom", ec);
  return readFile(out);
}

/// The lines of chromium's log that are page console messages or uncaught errors.
std::string consoleLines(const std::string& log) {
  std::string out;
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find(":CONSOLE") != std::string::npos || line.find("Uncaught") != std::string::npos) out += line + "\n";
  }
  return out;
}

std::uint32_t be32(const std::string& s, std::size_t at) {
  return (std::uint32_t(std::uint8_t(s[at])) << 24) | (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
}

struct PngInfo {
  bool valid = false;
  std::uint32_t width = 0, height = 0;
  std::size_t idat_bytes = 0;
};

PngInfo parsePng(const std::string& png) {
  PngInfo info;
  if (png.size() < 33 || png.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return info;
  for (std::size_t at = 8; at + 12 <= png.size();) {
    const std::uint32_t len = be32(png, at);
    const std::string type = png.substr(at + 4, 4);
    if (at + 12 + len > png.size()) return info;
    if (type == "IHDR") info.width = be32(png, at + 8), info.height = be32(png, at + 12);
    if (type == "IDAT") info.idat_bytes += len;
    if (type == "IEND") info.valid = true;
    at += 12 + len;
  }
  return info;
}

/// Share of the inflated (filtered) image bytes that are neither 0 nor 255: about 0 for a
/// blank page (rows equal, filters give zeros), clearly above for drawn content. Python's
/// zlib decodes; -1 when python3 is not there.
double contentShare(const fs::path& png, const fs::path& work) {
  if (::access("/usr/bin/python3", X_OK) != 0) return -1.0;
  const fs::path script = work / "png_content.py";
  std::ofstream(script) << "import struct, sys, zlib\n"
                           "d = open(sys.argv[1], 'rb').read()\n"
                           "i, idat = 8, b''\n"
                           "while i < len(d):\n"
                           "    n = struct.unpack('>I', d[i:i + 4])[0]\n"
                           "    if d[i + 4:i + 8] == b'IDAT': idat += d[i + 8:i + 8 + n]\n"
                           "    i += 12 + n\n"
                           "raw = zlib.decompress(idat)\n"
                           "print(1.0 - (raw.count(0) + raw.count(255)) / len(raw))\n";
  const std::string cmd = "/usr/bin/python3 " + script.string() + " " + png.string();
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return -1.0;
  char buf[64] = {0};
  const bool ok = std::fgets(buf, sizeof(buf), pipe) != nullptr;
  ::pclose(pipe);
  return ok ? std::atof(buf) : -1.0;
}

class ReportBrowser : public ::testing::Test {
 protected:
  void SetUp() override {
    chromium_ = findChromium();
    if (chromium_.empty()) {
      GTEST_SKIP() << "Chromium is not installed (looked for /usr/bin/chromium, chromium-browser, google-chrome, "
                      "$LION_CHROMIUM); scripts/install-deps.sh installs it";
    }
    dir_ = testing::reportTestDir("test_report_browser");
  }
  /// Writes runs into dir_/runs (write_runs), renders their report and loads it in Chromium:
  /// it must exit 0 without console lines and leave a screenshot that is not blank (a blank
  /// 1280x2000 page compresses to a few kB; tables, text and plots to far more).
  void renderAndCheck(void (*write_runs)(const fs::path&), PngInfo& info) {
    const fs::path runs = dir_ / "runs";
    write_runs(runs);
    const ReportOptions options;
    const fs::path page = runs / "report.html";
    writeReportFile(page.string(), renderReportHtml(loadReportData(runs.string(), options), options));
    const fs::path png = dir_ / "report.png";
    const BrowserRun run = runChromium(chromium_, page, png, dir_);
    ASSERT_FALSE(run.timed_out) << "chromium did not finish within " << kTimeoutSeconds << " s\n" << run.log;
    EXPECT_TRUE(WIFEXITED(run.status) && WEXITSTATUS(run.status) == 0) << run.log;
    EXPECT_EQ(consoleLines(run.log), "");
    ASSERT_TRUE(fs::exists(png)) << run.log;
    info = parsePng(readFile(png));
    ASSERT_TRUE(info.valid);
    EXPECT_GT(info.idat_bytes, 60000u);
    const double share = contentShare(png, dir_);
    if (share >= 0.0) {
      EXPECT_GT(share, 0.01);
    }
  }
  std::string chromium_;
  fs::path dir_;
};

TEST_F(ReportBrowser, LoadsWithoutConsoleErrorsAndRendersTheFigures) {
  PngInfo info;
  ASSERT_NO_FATAL_FAILURE(renderAndCheck(testing::writeReportFixture, info));
  EXPECT_EQ(info.width, static_cast<std::uint32_t>(kWidth));
  EXPECT_EQ(info.height, static_cast<std::uint32_t>(kHeight));
}

// The report of real runs without ground truth (the run's own figures) renders as well,
// and the page Chromium built holds every section (its DOM, dumped after the scripts ran).
TEST_F(ReportBrowser, TheReportWithoutGroundTruthRenders) {
  PngInfo info;
  ASSERT_NO_FATAL_FAILURE(renderAndCheck(testing::writeRunFixtureWithoutGroundTruth, info));
  const fs::path page = dir_ / "runs" / "report.html";
  const std::string dom = dumpDom(chromium_, page, dir_);
  ASSERT_FALSE(dom.empty()) << "chromium --dump-dom gave nothing";
  for (const char* id : {"fig-top", "fig-side", "fig-speed", "fig-kappa", "fig-health", "fig-source", "fig-cost",
                         "fig-extrinsics-0", "no-ground-truth"}) {
    EXPECT_NE(dom.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
  }
  EXPECT_NE(dom.find("class=\"band\""), std::string::npos);  // the degenerate stretch
  EXPECT_NE(dom.find("class=\"readout\""), std::string::npos);  // added by the page's script: it ran
  EXPECT_EQ(dom.find("id=\"fig-position-error\""), std::string::npos);
}

// The check above would see a broken page: a script error is reported on the log.
TEST_F(ReportBrowser, AScriptErrorIsDetected) {
  const fs::path page = dir_ / "broken.html";
  std::ofstream(page) << "<!DOCTYPE html><html><head><title>x</title></head><body><p>x</p>"
                         "<script>undefinedFunction();</script></body></html>";
  const fs::path png = dir_ / "broken.png";
  const BrowserRun run = runChromium(chromium_, page, png, dir_);
  ASSERT_FALSE(run.timed_out) << run.log;
  EXPECT_NE(consoleLines(run.log).find("undefinedFunction"), std::string::npos) << run.log;
  ASSERT_TRUE(fs::exists(png));
  const double share = contentShare(png, dir_);
  if (share >= 0.0) {
    EXPECT_LT(share, 0.01);  // an almost empty page stays below the threshold
  }
  EXPECT_LT(parsePng(readFile(png)).idat_bytes, 60000u);
}

}  // namespace
}  // namespace lion
