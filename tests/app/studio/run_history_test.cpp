// The run's per-scan samples: the runner records one for every scan it steps (catch-ups
// included), a reset starts a new generation, reads clamp to what was stepped.
#include "app/studio/run_history.h"

#include <gtest/gtest.h>

#include "app/studio/pipeline_runner.h"
#include "tests/app/studio/studio_test_helpers.h"

namespace parkmap::studio {
namespace {

TEST(RunHistory, SetReadAndReset) {
  RunHistory h;
  const uint64_t g0 = h.generation();
  RunSample s;
  s.t_s = 1.5;
  s.neff = 42.0;
  s.valid = true;
  h.set(3, s);
  const auto all = h.samples(0, 10);
  ASSERT_EQ(all.size(), 4u);  // scans 0..3; 0..2 not stepped
  EXPECT_FALSE(all[0].valid);
  EXPECT_TRUE(all[3].valid);
  EXPECT_DOUBLE_EQ(all[3].neff, 42.0);
  EXPECT_EQ(h.samples(3, 3).size(), 1u);
  EXPECT_TRUE(h.samples(5, 9).empty());
  EXPECT_TRUE(h.samples(2, 1).empty());
  h.reset();
  EXPECT_NE(h.generation(), g0);
  EXPECT_TRUE(h.samples(0, 10).empty());
}

TEST(RunHistory, TheRunnerRecordsEveryScanItSteps) {
  LoadedLog log;
  for (int i = 0; i < 60; ++i) append_record(log, test::room_record(i));
  Params p;
  p.slam.particles = 10;
  PipelineRunner runner(p);
  const auto frame = runner.frame_at(log, 45);  // one catch-up, one frame returned
  ASSERT_TRUE(frame);
  const auto samples = runner.history()->samples(0, 59);
  ASSERT_EQ(samples.size(), 46u);
  for (size_t i = 0; i < samples.size(); ++i) {
    EXPECT_TRUE(samples[i].valid) << i;
    // Room log: scan i at t = 100 + 0.1 i; times are since the first scan.
    EXPECT_NEAR(samples[i].t_s, 0.1 * static_cast<double>(i), 1e-9) << i;
    EXPECT_GT(samples[i].neff, 0.0) << i;
  }
  EXPECT_DOUBLE_EQ(samples.back().neff, frame->neff);
  const uint64_t g = runner.history()->generation();
  runner.reset(p);
  EXPECT_NE(runner.history()->generation(), g);
  EXPECT_TRUE(runner.history()->samples(0, 59).empty());
}

}  // namespace
}  // namespace parkmap::studio
