#include <gtest/gtest.h>

#include <sstream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/io/params_json.h"

namespace parkmap::cli {
namespace {

int run(const Argv& argv, std::string* out_text = nullptr, std::string* err_text = nullptr) {
  std::ostringstream out, err;
  const int rc = run_cli(argv, out, err);
  if (out_text) *out_text = out.str();
  if (err_text) *err_text = err.str();
  return rc;
}

TEST(RunCli, VersionHelpAndUnknownCommand) {
  std::string out, err;
  EXPECT_EQ(run({"--version"}, &out), kExitOk);
  EXPECT_EQ(out, std::string("parkmap ") + PARKMAP_VERSION + "\n");
  EXPECT_EQ(run({"--help"}, &out), kExitOk);
  EXPECT_NE(out.find("simulate"), std::string::npos);
  EXPECT_EQ(run({"frobnicate"}, nullptr, &err), kExitUsage);
  EXPECT_NE(err.find("unknown command 'frobnicate'"), std::string::npos);
  EXPECT_EQ(run({}), kExitUsage);
}

TEST(RunCli, ParamsDefaultsPrintsJsonOfTheDefaults) {
  std::string out;
  ASSERT_EQ(run({"params", "--defaults"}, &out), kExitOk);
  EXPECT_EQ(nlohmann::json::parse(out), params_to_json(Params{}));
}

TEST(RunCli, UnknownOptionIsAUsageError) {
  std::string err;
  EXPECT_EQ(run({"params", "--bogus"}, nullptr, &err), kExitUsage);
  EXPECT_NE(err.find("unknown option --bogus"), std::string::npos);
}

TEST(Args, ParsesValuesFlagsAndPositionals) {
  Args a({"log.txt", "--scan", "7", "--json", "--seed=3"}, {"scan", "seed"}, {"json"});
  EXPECT_EQ(a.positionals(), std::vector<std::string>{"log.txt"});
  EXPECT_EQ(a.integer("scan", 0), 7);
  EXPECT_EQ(a.integer("seed", 0), 3);
  EXPECT_TRUE(a.flag("json"));
  EXPECT_THROW(a.required("out"), UsageError);
  Args b({"--scan", "x"}, {"scan"}, {});
  EXPECT_THROW(b.integer("scan", 0), UsageError);
}

}  // namespace
}  // namespace parkmap::cli
