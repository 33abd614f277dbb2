#include "core/mapping/chain_schur_solver.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <stdexcept>
#include <utility>

namespace parkmap {

ChainSchurSolver::ChainSchurSolver(int poses, int landmarks)
    : poses_(poses),
      landmarks_(landmarks),
      diagonal_(static_cast<size_t>(poses + landmarks), Mat3::Zero()),
      sub_(static_cast<size_t>(poses), Mat3::Zero()),
      links_(static_cast<size_t>(poses)),
      g_(Eigen::VectorXd::Zero(3 * (poses + landmarks))) {}

void ChainSchurSolver::add_hessian(int u, int v, const Mat3& h) {
  if (u < v || v < 0 || u >= blocks()) throw std::logic_error("ChainSchurSolver: bad block pair");
  if (u == v) {
    diagonal_[static_cast<size_t>(u)] += h;
  } else if (v >= poses_) {
    const std::pair<int, int> key{u - poses_, v - poses_};
    for (auto& [k, b] : landmark_pairs_)
      if (k == key) {
        b += h;
        return;
      }
    landmark_pairs_.push_back({key, h});
  } else if (u >= poses_) {
    // H(landmark, pose) = H(pose, landmark)'; kept by pose, where the elimination reads it.
    const int landmark = u - poses_;
    std::vector<Link>& links = links_[static_cast<size_t>(v)];
    for (Link& l : links)
      if (l.landmark == landmark) {
        l.h += h.transpose();
        return;
      }
    links.push_back({landmark, h.transpose()});
  } else if (u == v + 1) {
    sub_[static_cast<size_t>(u)] += h;
  } else {
    throw std::logic_error("ChainSchurSolver: poses joined that are not neighbours");
  }
}

void ChainSchurSolver::add_gradient(int u, const Vec3& r) { g_.segment<3>(3 * u) += r; }

bool ChainSchurSolver::factor_chain(std::vector<Mat3>& w, std::vector<Mat3>& d_inv) const {
  w.assign(static_cast<size_t>(poses_), Mat3::Zero());
  d_inv.assign(static_cast<size_t>(poses_), Mat3::Zero());
  for (size_t i = 0; i < static_cast<size_t>(poses_); ++i) {
    Mat3 d = diagonal_[i];
    if (i > 0) {
      w[i] = sub_[i] * d_inv[i - 1];
      d -= w[i] * sub_[i].transpose();
    }
    // Every D_i is a Schur complement of H's chain block: positive definite iff H's is.
    const Eigen::LLT<Mat3> llt(d);
    if (llt.info() != Eigen::Success) return false;
    d_inv[i] = llt.solve(Mat3::Identity());
  }
  return true;
}

void ChainSchurSolver::chain_solve(const std::vector<Mat3>& w, const std::vector<Mat3>& d_inv,
                                   RowMatrix& b, int first) const {
  const Eigen::Index n = poses_;
  if (n == 0) return;
  // Forward sweep (L z = b, L unit lower bidiagonal with blocks W_i); z is zero before `first`.
  for (Eigen::Index i = first + 1; i < n; ++i)
    b.middleRows<3>(3 * i).noalias() -=
        w[static_cast<size_t>(i)].lazyProduct(b.middleRows<3>(3 * i - 3));
  // Backward sweep (U x = z, U upper bidiagonal with D_i and A_i,i+1 = A_i+1,i').
  RowMatrix t = b.middleRows<3>(3 * n - 3);
  b.middleRows<3>(3 * n - 3).noalias() = d_inv[static_cast<size_t>(n - 1)].lazyProduct(t);
  for (Eigen::Index i = n - 1; i-- > 0;) {
    t = b.middleRows<3>(3 * i);
    t.noalias() -=
        sub_[static_cast<size_t>(i + 1)].transpose().lazyProduct(b.middleRows<3>(3 * i + 3));
    b.middleRows<3>(3 * i).noalias() = d_inv[static_cast<size_t>(i)].lazyProduct(t);
  }
}

bool ChainSchurSolver::solve(Eigen::VectorXd& dx) const {
  std::vector<Mat3> w, d_inv;
  if (!factor_chain(w, d_inv)) return false;
  const int m = 3 * landmarks_;
  const Eigen::VectorXd gl = g_.tail(m);

  // S = H_ll - B' A^-1 B, a chunk of landmark columns at a time: Y = A^-1 B_chunk (O(poses)
  // memory), then S(c', chunk) -= B(:, c')' Y over the lower triangle (c' from the chunk on).
  // Chunks of several landmarks make the sweeps and the products 3 x 3k instead of 3 x 3.
  constexpr int kChunk = 8;
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(m, m);
  for (int c = 0; c < landmarks_; ++c)
    s.block<3, 3>(3 * c, 3 * c) = diagonal_[static_cast<size_t>(poses_ + c)];
  for (const auto& [key, h] : landmark_pairs_) s.block<3, 3>(3 * key.first, 3 * key.second) = h;
  RowMatrix y(3 * poses_, 3 * kChunk);
  for (int c0 = 0; c0 < landmarks_; c0 += kChunk) {
    const int k = std::min(kChunk, landmarks_ - c0);
    y.setZero();
    int first = poses_;
    for (size_t i = 0; i < links_.size(); ++i)
      for (const Link& l : links_[i])
        if (l.landmark >= c0 && l.landmark < c0 + k) {
          y.block<3, 3>(3 * static_cast<Eigen::Index>(i), 3 * (l.landmark - c0)) = l.h;
          first = std::min(first, static_cast<int>(i));
        }
    if (first == poses_) continue;  // B_chunk = 0: S's columns are H_ll's
    chain_solve(w, d_inv, y, first);
    for (size_t i = 0; i < links_.size(); ++i)
      for (const Link& l : links_[i])
        if (l.landmark >= c0)
          s.block(3 * l.landmark, 3 * c0, 3, 3 * k).noalias() -=
              l.h.transpose().lazyProduct(y.block(3 * static_cast<Eigen::Index>(i), 0, 3, 3 * k));
  }

  // The reduced right-hand side: S x_l = -(g_l - B' A^-1 g_p).
  RowMatrix yg = g_.head(3 * poses_);
  chain_solve(w, d_inv, yg, 0);
  Eigen::VectorXd rl = gl;
  for (size_t i = 0; i < links_.size(); ++i)
    for (const Link& l : links_[i])
      rl.segment<3>(3 * l.landmark) -=
          l.h.transpose() * yg.middleRows<3>(3 * static_cast<Eigen::Index>(i));
  Eigen::VectorXd xl = Eigen::VectorXd::Zero(m);
  if (m > 0) {
    // In place: S is the one O(landmarks^2) matrix. Cholesky (blocked in Eigen, unlike its
    // LDL', which was 4x slower at 600 vehicles), since S is positive definite when H is.
    const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(s);
    if (llt.info() != Eigen::Success) return false;
    // Positive definite: every pivot positive, and not lost in round-off against the largest (a
    // singular S can pass with a 1e-17 pivot, and its solve would be noise; the refinement's
    // weakest genuine pivot, an unobserved vehicle's 1e-6 prior, is ~1e-11 of the largest).
    const Eigen::VectorXd pivots = s.diagonal().cwiseAbs2();
    if (!(pivots.minCoeff() > 1e-14 * pivots.maxCoeff())) return false;
    xl = llt.solve(-rl);
  }

  // Back to the poses: A x_p = -g_p - B x_l.
  RowMatrix xp = -g_.head(3 * poses_);
  for (size_t i = 0; i < links_.size(); ++i)
    for (const Link& l : links_[i])
      xp.middleRows<3>(3 * static_cast<Eigen::Index>(i)) += -l.h * xl.segment<3>(3 * l.landmark);
  chain_solve(w, d_inv, xp, 0);
  Eigen::VectorXd out(g_.size());
  out.head(3 * poses_) = xp.col(0);
  out.tail(m) = xl;
  if (!out.allFinite()) return false;
  dx = std::move(out);
  return true;
}

}  // namespace parkmap
