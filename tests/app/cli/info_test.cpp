#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "tests/test_paths.h"

namespace parkmap::cli {
namespace {

namespace fs = std::filesystem;

int run(const Argv& argv, std::string* out_text = nullptr, std::string* err_text = nullptr) {
  std::ostringstream out, err;
  const int rc = run_cli(argv, out, err);
  if (out_text) *out_text = out.str();
  if (err_text) *err_text = err.str();
  return rc;
}

class InfoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("parkmap-info-test-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string p = (dir_ / name).string();
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  fs::path dir_;
};

std::string flaser(int n, double t) {
  std::string s = "FLASER " + std::to_string(n);
  for (int i = 0; i < n; ++i) s += " 2.5";
  return s + " 0 0 0 0 0 0 " + std::to_string(t) + " host 0\n";
}

TEST_F(InfoTest, SummarisesTheIntelLog) {
  PARKMAP_REAL_DATA(log, "carmen/intel-corrected.log.gz");
  std::string out;
  ASSERT_EQ(run({"info", log}, &out), kExitOk);
  EXPECT_NE(out.find("format:                 CARMEN\n"), std::string::npos) << out;
  EXPECT_NE(out.find("scans:                  910\n"), std::string::npos) << out;
  EXPECT_NE(out.find("beams:                  180 (constant)\n"), std::string::npos) << out;
  EXPECT_NE(out.find("field of view:          179.00 deg\n"), std::string::npos) << out;
  EXPECT_NE(out.find("angular resolution:     1.000 deg\n"), std::string::npos) << out;
  EXPECT_NE(out.find("odometry:               yes (910 of 910 scans)\n"), std::string::npos) << out;
  EXPECT_NE(out.find("skipped lines:          0\n"), std::string::npos) << out;
  EXPECT_NE(out.find("landmarks suggested:    vehicles\n"), std::string::npos) << out;
}

TEST_F(InfoTest, ReportsChangingBeamsAndSkippedLinesWithDiagnosticsOnStderr) {
  const std::string log =
      write("mixed.log", flaser(180, 1.0) + "FLASER 180 1 2\n" + flaser(361, 3.5));
  std::string out, err;
  ASSERT_EQ(run({"info", log}, &out, &err), kExitOk);
  EXPECT_NE(out.find("scans:                  2\n"), std::string::npos) << out;
  EXPECT_NE(out.find("beams:                  180..361 (changes)\n"), std::string::npos) << out;
  EXPECT_NE(out.find("duration:               2.5 s\n"), std::string::npos) << out;
  EXPECT_NE(out.find("skipped lines:          1\n"), std::string::npos) << out;
  EXPECT_NE(err.find(log + ":2: FLASER with 180 beams: expected 191 fields"), std::string::npos)
      << err;
}

TEST_F(InfoTest, JsonOutput) {
  const std::string log = write("a.log", flaser(181, 1.0) + flaser(181, 2.0) + "NEFF 3\n");
  std::string out;
  ASSERT_EQ(run({"info", log, "--json"}, &out), kExitOk);
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["format"], "CARMEN");
  EXPECT_EQ(j["scans"], 2);
  EXPECT_EQ(j["beams"]["min"], 181);
  EXPECT_EQ(j["beams_change"], false);
  EXPECT_DOUBLE_EQ(j["field_of_view_deg"]["max"].get<double>(), 180.0);
  EXPECT_DOUBLE_EQ(j["duration_s"].get<double>(), 1.0);
  EXPECT_EQ(j["scans_with_odometry"], 2);
  EXPECT_EQ(j["skipped_lines"], 0);
  EXPECT_EQ(j["ignored_lines"], 1);
  EXPECT_EQ(j["landmarks"], "vehicles");
}

TEST_F(InfoTest, VictoriaParkSuggestsTrees) {
  PARKMAP_REAL_DATA(zip, "victoria_park/victoria_park_ascii.zip");
  std::string out;
  ASSERT_EQ(run({"info", zip, "--json"}, &out), kExitOk);
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["scans"], 7230);
  EXPECT_EQ(j["beams"]["max"], 361);
  EXPECT_EQ(j["landmarks"], "trees");
  EXPECT_EQ(j["format"], "Victoria Park");
}

TEST_F(InfoTest, ExitCodes) {
  std::string err;
  EXPECT_EQ(run({"info"}, nullptr, &err), kExitUsage);
  EXPECT_EQ(run({"info", "/nonexistent/parkmap.log"}, nullptr, &err), kExitIo);
  EXPECT_NE(err.find("/nonexistent/parkmap.log"), std::string::npos) << err;
  EXPECT_EQ(run({"info", write("notes.txt", "hello\n")}, nullptr, &err), kExitBadInput);
  EXPECT_NE(err.find("unknown log format"), std::string::npos) << err;
  EXPECT_EQ(run({"info", write("odom_only.log", "ODOM 0 0 0 0 0 0 1 h 1\n")}, nullptr, &err),
            kExitBadInput);
  EXPECT_NE(err.find("no scans"), std::string::npos) << err;
}

TEST_F(InfoTest, TruncatedGzipIsBadInput) {
  std::string text;
  for (int i = 0; i < 300; ++i) text += flaser(180, i + 1.0);
  const std::string full = (dir_ / "full.gz").string();
  gzFile f = gzopen(full.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  gzwrite(f, text.data(), static_cast<unsigned>(text.size()));
  gzclose(f);
  std::ifstream in(full, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string cut = write("cut.log.gz", bytes.substr(0, bytes.size() / 2));
  std::string err;
  EXPECT_EQ(run({"info", cut}, nullptr, &err), kExitBadInput);
  EXPECT_NE(err.find(cut + ":"), std::string::npos) << err;
  EXPECT_NE(err.find("truncated"), std::string::npos) << err;
}

}  // namespace
}  // namespace parkmap::cli
