// Which layers and parameters apply to a log: vehicle logs lose the tree layers and parameters,
// tree logs the vehicle detection's, logs without GPS the GPS layer; every parameter named
// exists (a renamed option would otherwise silently stay enabled).
#include "app/studio/log_applicability.h"

#include <gtest/gtest.h>

#include "widgets/param_model.h"

namespace parkmap::studio {
namespace {

TEST(LogApplicability, LayersOfAVehicleLogWithoutGps) {
  const LogTraits vehicles{LandmarkKind::kVehicles, false};
  EXPECT_FALSE(layer_inapplicable_reason(LayerId::kTrunks, vehicles).isEmpty());
  EXPECT_TRUE(layer_inapplicable_reason(LayerId::kGps, vehicles).contains("GPS"));
  EXPECT_TRUE(layer_inapplicable_reason(LayerId::kTruth, vehicles).contains("Open truth"));
  EXPECT_TRUE(
      layer_inapplicable_reason(LayerId::kTruth, {LandmarkKind::kVehicles, false, true}).isEmpty());
  for (const LayerId id : {LayerId::kAccepted, LayerId::kRejected, LayerId::kHypotheses,
                           LayerId::kSegments, LayerId::kMap, LayerId::kScan, LayerId::kGrid})
    EXPECT_TRUE(layer_inapplicable_reason(id, vehicles).isEmpty()) << layer_info(id).name;
}

TEST(LogApplicability, TheReferenceMapLayersNeedAReferenceMap) {
  LogTraits traits{LandmarkKind::kVehicles, false};
  for (const LayerId id : {LayerId::kChanges, LayerId::kBays})
    EXPECT_TRUE(layer_inapplicable_reason(id, traits).contains("Open reference map"))
        << layer_info(id).name;
  traits.has_reference = true;
  for (const LayerId id : {LayerId::kChanges, LayerId::kBays})
    EXPECT_TRUE(layer_inapplicable_reason(id, traits).isEmpty()) << layer_info(id).name;
}

TEST(LogApplicability, LayersOfATreeLogWithGps) {
  const LogTraits trees{LandmarkKind::kTrees, true};
  EXPECT_TRUE(layer_inapplicable_reason(LayerId::kTrunks, trees).isEmpty());
  EXPECT_TRUE(layer_inapplicable_reason(LayerId::kGps, trees).isEmpty());
  for (const LayerId id : {LayerId::kAccepted, LayerId::kRejected, LayerId::kHypotheses,
                           LayerId::kSegments, LayerId::kTruth})
    EXPECT_FALSE(layer_inapplicable_reason(id, trees).isEmpty()) << layer_info(id).name;
  EXPECT_TRUE(layer_inapplicable_reason(LayerId::kMap, trees).isEmpty());
}

TEST(LogApplicability, VehicleLogsDisableExactlyTheTreeGroup) {
  const auto off = inapplicable_params(LandmarkKind::kVehicles);
  const ParamModel model;
  for (const ParamField& f : model.fields())
    EXPECT_EQ(off.count(f.dotted()) == 1, f.group == "tree") << f.dotted();
}

TEST(LogApplicability, TreeLogsDisableTheVehicleDetectorAndWhatTreesReplace) {
  const auto off = inapplicable_params(LandmarkKind::kTrees);
  const ParamModel model;
  for (const auto& [dotted, why] : off) {
    EXPECT_TRUE(model.find(dotted).has_value()) << dotted << " is not a parameter";
    EXPECT_FALSE(why.isEmpty()) << dotted;
  }
  for (const char* name :
       {"histogram.peak_threshold", "gating.support_threshold", "vehicle.length_m",
        "segmentation.min_points", "structure.side_continuation_m", "slam.association_radius_m",
        "slam.obs_sigma_xy_m", "mapping.rescue_noise_scale"})
    EXPECT_EQ(off.count(name), 1u) << name;
  EXPECT_TRUE(off.at("slam.association_radius_m").contains("tree.association_radius_m"));
  // What trees use stays editable.
  for (const char* name : {"tree.max_range_m", "slam.particles", "slam.association_gate",
                           "mapping.min_observations", "pipeline.landmarks", "grid.enabled"})
    EXPECT_EQ(off.count(name), 0u) << name;
}

TEST(LogApplicability, LandmarksResolveAgainstTheLogsSuggestion) {
  Params p;
  p.pipeline.landmarks = -1;
  EXPECT_EQ(resolved_landmarks(p, LandmarkKind::kTrees), LandmarkKind::kTrees);
  EXPECT_EQ(resolved_landmarks(p, LandmarkKind::kVehicles), LandmarkKind::kVehicles);
  p.pipeline.landmarks = 0;
  EXPECT_EQ(resolved_landmarks(p, LandmarkKind::kTrees), LandmarkKind::kVehicles);
  p.pipeline.landmarks = 1;
  EXPECT_EQ(resolved_landmarks(p, LandmarkKind::kVehicles), LandmarkKind::kTrees);
}

}  // namespace
}  // namespace parkmap::studio
