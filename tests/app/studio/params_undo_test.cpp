// ParamsUndo: each applied tune can be undone, the last first, back to the params before it.
#include "app/studio/params_undo.h"

#include <gtest/gtest.h>

namespace parkmap::studio {
namespace {

TEST(ParamsUndo, UndoesTheAppliesLastFirst) {
  ParamsUndo undo;
  EXPECT_FALSE(undo.can_undo());
  EXPECT_FALSE(undo.pop().has_value());
  Params a, b;
  a.gating.support_threshold = 0.28;
  b.gating.support_threshold = 0.15;
  undo.push(a);  // the params before the first apply
  undo.push(b);  // before the second
  EXPECT_EQ(undo.size(), 2u);
  const auto first = undo.pop();
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->gating.support_threshold, 0.15);
  const auto second = undo.pop();
  ASSERT_TRUE(second.has_value());
  EXPECT_EQ(second->gating.support_threshold, 0.28);
  EXPECT_FALSE(undo.can_undo());
}

}  // namespace
}  // namespace parkmap::studio
