// The Schur-complement solver of the refinement's normal equations (core/mapping/
// chain_schur_solver.h) against a dense solve of the same system.
#include "core/mapping/chain_schur_solver.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <stdexcept>

namespace parkmap {
namespace {

using Mat3 = Eigen::Matrix3d;

// A random positive definite system with the refinement's structure: `poses` chained by
// factors over neighbours, each landmark seen from a few random poses, and (optionally) a
// factor joining two landmarks. Built twice: into the solver and into a dense H.
struct RandomSystem {
  RandomSystem(int poses, int landmarks, bool landmark_pair, unsigned seed)
      : solver(poses, landmarks),
        h(Eigen::MatrixXd::Zero(3 * (poses + landmarks), 3 * (poses + landmarks))),
        g(Eigen::VectorXd::Zero(3 * (poses + landmarks))) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> pick_pose(0, poses - 1);
    // A 3-residual over blocks a > b (or a unary, a == b), shaped like a relative-pose factor
    // (d r / d a ~ -d r / d b ~ I): random Jacobians would make a long chain ill-conditioned
    // beyond any solver.
    auto factor = [&](int a, int b) {
      const Eigen::Vector3d r = Eigen::Vector3d::Random();
      const Mat3 ja = Mat3::Identity() + 0.3 * Mat3::Random();
      const Mat3 jb = -Mat3::Identity() + 0.3 * Mat3::Random();
      add(a, a, ja.transpose() * ja);
      solver.add_gradient(a, ja.transpose() * r);
      g.segment<3>(3 * a) += ja.transpose() * r;
      if (a == b) return;
      add(b, b, jb.transpose() * jb);
      add(a, b, ja.transpose() * jb);
      solver.add_gradient(b, jb.transpose() * r);
      g.segment<3>(3 * b) += jb.transpose() * r;
    };
    factor(0, 0);  // an anchor: makes the chain, hence H, positive definite
    for (int i = 1; i < poses; ++i) factor(i, i - 1);
    for (int l = 0; l < landmarks; ++l)
      for (int k = 0; k < 4; ++k) factor(poses + l, pick_pose(rng));
    if (landmark_pair && landmarks >= 2) factor(poses + landmarks - 1, poses);
  }
  void add(int u, int v, const Mat3& b) {
    solver.add_hessian(u, v, b);
    h.block<3, 3>(3 * u, 3 * v) += b;
    if (u != v) h.block<3, 3>(3 * v, 3 * u) += b.transpose();
  }
  ChainSchurSolver solver;
  Eigen::MatrixXd h;
  Eigen::VectorXd g;
};

TEST(ChainSchurSolver, SolvesTheNormalEquationsAsADenseSolveDoes) {
  for (const bool pair : {false, true}) {
    RandomSystem sys(60, 9, pair, 3);
    Eigen::VectorXd dx;
    ASSERT_TRUE(sys.solver.solve(dx));
    const Eigen::VectorXd expected = sys.h.ldlt().solve(-sys.g);
    ASSERT_EQ(dx.size(), expected.size());
    EXPECT_LT((dx - expected).norm(), 1e-8 * (1.0 + expected.norm())) << "landmark pair " << pair;
    EXPECT_LT((sys.h * dx + sys.g).norm(), 1e-8 * (1.0 + sys.g.norm()));
  }
}

TEST(ChainSchurSolver, ALandmarkSeenByNoPoseKeepsItsOwnBlock) {
  ChainSchurSolver solver(2, 2);
  solver.add_hessian(0, 0, 2.0 * Mat3::Identity());
  solver.add_hessian(1, 1, 2.0 * Mat3::Identity());
  solver.add_hessian(1, 0, -1.0 * Mat3::Identity());
  solver.add_hessian(2, 0, 0.5 * Mat3::Identity());  // landmark 0 seen from pose 0
  solver.add_hessian(2, 2, 1.0 * Mat3::Identity());
  solver.add_hessian(3, 3, 4.0 * Mat3::Identity());  // landmark 1: a prior only
  solver.add_gradient(3, Eigen::Vector3d(4.0, -8.0, 2.0));
  Eigen::VectorXd dx;
  ASSERT_TRUE(solver.solve(dx));
  EXPECT_TRUE(dx.segment<3>(9).isApprox(Eigen::Vector3d(-1.0, 2.0, -0.5)));
  EXPECT_LT(dx.head<9>().norm(), 1e-12);
}

TEST(ChainSchurSolver, RefusesASystemThatIsNotPositiveDefinite) {
  ChainSchurSolver chain(3, 1);  // the middle pose has no information at all
  chain.add_hessian(0, 0, Mat3::Identity());
  chain.add_hessian(2, 2, Mat3::Identity());
  chain.add_hessian(3, 3, Mat3::Identity());
  Eigen::VectorXd dx = Eigen::VectorXd::Constant(12, 7.0);
  EXPECT_FALSE(chain.solve(dx));
  EXPECT_EQ(dx, Eigen::VectorXd::Constant(12, 7.0));

  ChainSchurSolver reduced(1, 1);  // the chain is fine, the landmark is not
  reduced.add_hessian(0, 0, Mat3::Identity());
  reduced.add_hessian(1, 0, Mat3::Identity());
  reduced.add_hessian(1, 1, Mat3::Identity());  // S = 1 - 1 = 0
  EXPECT_FALSE(reduced.solve(dx));
}

TEST(ChainSchurSolver, AChainWithoutLandmarksIsATridiagonalSolve) {
  RandomSystem sys(30, 0, false, 5);
  Eigen::VectorXd dx;
  ASSERT_TRUE(sys.solver.solve(dx));
  EXPECT_LT((sys.h * dx + sys.g).norm(), 1e-8 * (1.0 + sys.g.norm()));
}

TEST(ChainSchurSolver, RejectsPosesThatAreNotNeighbours) {
  ChainSchurSolver solver(4, 1);
  EXPECT_THROW(solver.add_hessian(3, 1, Mat3::Identity()), std::logic_error);
  EXPECT_THROW(solver.add_hessian(1, 2, Mat3::Identity()), std::logic_error);  // upper triangle
  EXPECT_NO_THROW(solver.add_hessian(2, 1, Mat3::Identity()));
  EXPECT_NO_THROW(solver.add_hessian(4, 0, Mat3::Identity()));
}

}  // namespace
}  // namespace parkmap
