// The README's parameter table is the output of `parkmap params --table` (issue 7: "generated
// from Params so it cannot drift"): this test fails when a default, range, unit or doc changes
// without the README being regenerated.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "tests/test_paths.h"

namespace parkmap::cli {
namespace {

// The table in README.md: from its header row to the first line that is not a table row.
std::string readme_table(const std::string& readme) {
  const std::string header = "| name | unit | default | range | meaning |";
  const auto start = readme.find(header);
  if (start == std::string::npos) return {};
  std::istringstream in(readme.substr(start));
  std::string line, table;
  while (std::getline(in, line) && !line.empty() && line.front() == '|') table += line + "\n";
  return table;
}

TEST(ReadmeParams, TableEqualsTheGeneratedOne) {
  std::ifstream file(test::source_dir() + "/README.md");
  ASSERT_TRUE(file) << "cannot read README.md in " << test::source_dir();
  std::stringstream readme;
  readme << file.rdbuf();

  std::ostringstream out, err;
  ASSERT_EQ(run_cli({"params", "--table"}, out, err), kExitOk) << err.str();

  EXPECT_EQ(readme_table(readme.str()), out.str())
      << "README.md's parameter table is stale: replace it with `parkmap params --table`";
}

}  // namespace
}  // namespace parkmap::cli
