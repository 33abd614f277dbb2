#pragma once
// The Gauss-Newton normal equations H dx = -g of the map refinement (map_refinement.h), solved
// by eliminating the path onto the landmarks (a Schur complement), with memory bounded by the
// map rather than by the length of the log.
//
// Structure: the variables are a chain of 3-blocks (the robot's poses, each joined by a factor
// only to its neighbours: H over them is block tridiagonal) and a few dense 3-blocks (the map's
// vehicles, and the odometry calibration), joined to the poses that observed them. Eliminating
// the chain is a block-tridiagonal solve (O(poses) memory); the reduced system over the
// landmarks, S = H_ll - H_lp H_pp^-1 H_pl, is dense (the chain couples every vehicle with every
// other) and solved by a dense LDL'. A general sparse Cholesky of the same H (the first version)
// fills in with every loop the path closes: 8 KB per pose on a 20,000-scan garage log, i.e. its
// memory grew with the distance driven. Here it is O(poses) with a small constant plus
// O(landmarks^2). Time per solve: O(landmarks x (poses + pose-landmark pairs) + landmarks^3).
#include <Eigen/Core>
#include <utility>
#include <vector>

namespace parkmap {

class ChainSchurSolver {
 public:
  using Mat3 = Eigen::Matrix3d;
  using Vec3 = Eigen::Vector3d;

  // `poses` chain blocks (indices 0 .. poses-1) and `landmarks` dense blocks (indices poses ..
  // poses+landmarks-1), H and g zero.
  ChainSchurSolver(int poses, int landmarks);

  int blocks() const { return poses_ + landmarks_; }

  // H(u, v) += h, for blocks u >= v (the lower triangle; H is symmetric). Two chain blocks
  // must be equal or adjacent (|u - v| <= 1): anything else is not a chain (std::logic_error).
  void add_hessian(int u, int v, const Mat3& h);
  // g(u) += r.
  void add_gradient(int u, const Vec3& r);

  // Solves H dx = -g; dx is 3 x blocks() long, in block order. False when H is not positive
  // definite (dx untouched).
  bool solve(Eigen::VectorXd& dx) const;

 private:
  struct Link {
    int landmark;  // 0-based landmark index
    Mat3 h;        // H(pose, landmark)
  };
  // The chain's block-tridiagonal factorisation (Thomas algorithm by blocks): D_i = A_ii -
  // W_i A_i,i-1', W_i = A_i,i-1 D_i-1^-1.
  bool factor_chain(std::vector<Mat3>& w, std::vector<Mat3>& d_inv) const;
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  // b := A^-1 b for the chain, b 3 x poses rows (a pose's 3 rows contiguous) and any number of
  // columns, given the factorisation; `first`: b is zero before that pose (the forward sweep
  // starts there).
  void chain_solve(const std::vector<Mat3>& w, const std::vector<Mat3>& d_inv, RowMatrix& b,
                   int first) const;

  int poses_ = 0, landmarks_ = 0;
  std::vector<Mat3> diagonal_;            // A_ii, then H_ll's diagonal blocks
  std::vector<Mat3> sub_;                 // A_i,i-1 (sub_[0] unused)
  std::vector<std::vector<Link>> links_;  // H(pose, landmark), per pose
  // H_ll's off-diagonal blocks (u > v, landmark indices): the refinement has none (no factor
  // joins two vehicles), so H_ll is not kept dense; S, which is, is built only in solve().
  std::vector<std::pair<std::pair<int, int>, Mat3>> landmark_pairs_;
  Eigen::VectorXd g_;
};

}  // namespace parkmap
