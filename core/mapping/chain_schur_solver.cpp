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

template <int K>
void ChainSchurSolver::chain_solve(const std::vector<Mat3>& w, const std::vector<Mat3>& d_inv,
                                   std::vector<Eigen::Matrix<double, 3, K>>& b, int first) const {
  const size_t n = static_cast<size_t>(poses_);
  if (n == 0) return;
  // Forward sweep (L z = b, L unit lower bidiagonal with blocks W_i); z is zero before `first`.
  for (size_t i = static_cast<size_t>(first) + 1; i < n; ++i) b[i] -= w[i] * b[i - 1];
  // Backward sweep (U x = z, U upper bidiagonal with D_i and A_i,i+1 = A_i+1,i').
  b[n - 1] = d_inv[n - 1] * b[n - 1];
  for (size_t i = n - 1; i-- > 0;) b[i] = d_inv[i] * (b[i] - sub_[i + 1].transpose() * b[i + 1]);
}

bool ChainSchurSolver::solve(Eigen::VectorXd& dx) const {
  std::vector<Mat3> w, d_inv;
  if (!factor_chain(w, d_inv)) return false;
  const int m = 3 * landmarks_;
  const auto gp = [&](size_t i) { return g_.segment<3>(3 * static_cast<Eigen::Index>(i)); };
  const Eigen::VectorXd gl = g_.tail(m);

  // Each landmark's column block of the pose-landmark coupling B, by pose (in pose order).
  std::vector<std::vector<std::pair<size_t, const Mat3*>>> column(static_cast<size_t>(landmarks_));
  for (size_t i = 0; i < links_.size(); ++i)
    for (const Link& l : links_[i]) column[static_cast<size_t>(l.landmark)].push_back({i, &l.h});

  // S = H_ll - B' A^-1 B, one landmark column block at a time: Y = A^-1 B_c (O(poses) memory),
  // then S(c', c) -= B(:, c')' Y over the lower triangle c' >= c.
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(m, m);
  for (int c = 0; c < landmarks_; ++c)
    s.block<3, 3>(3 * c, 3 * c) = diagonal_[static_cast<size_t>(poses_ + c)];
  for (const auto& [key, h] : landmark_pairs_) s.block<3, 3>(3 * key.first, 3 * key.second) = h;
  std::vector<Mat3> y(static_cast<size_t>(poses_));
  for (int c = 0; c < landmarks_; ++c) {
    const auto& col = column[static_cast<size_t>(c)];
    if (col.empty()) continue;  // B_c = 0: S's column is H_ll's
    std::fill(y.begin(), y.end(), Mat3::Zero());
    for (const auto& [i, h] : col) y[i] = *h;
    chain_solve<3>(w, d_inv, y, static_cast<int>(col.front().first));
    for (size_t i = 0; i < links_.size(); ++i)
      for (const Link& l : links_[i])
        if (l.landmark >= c) s.block<3, 3>(3 * l.landmark, 3 * c) -= l.h.transpose() * y[i];
  }

  // The reduced right-hand side: S x_l = -(g_l - B' A^-1 g_p).
  std::vector<Vec3> yg(static_cast<size_t>(poses_));
  for (size_t i = 0; i < yg.size(); ++i) yg[i] = gp(i);
  chain_solve<1>(w, d_inv, yg, 0);
  Eigen::VectorXd rl = gl;
  for (size_t i = 0; i < links_.size(); ++i)
    for (const Link& l : links_[i]) rl.segment<3>(3 * l.landmark) -= l.h.transpose() * yg[i];
  Eigen::VectorXd xl = Eigen::VectorXd::Zero(m);
  if (m > 0) {
    // In place: S is the one O(landmarks^2) matrix.
    const Eigen::LDLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> ldlt(s);
    // Positive definite: every pivot positive, and not lost in round-off against the largest
    // (a singular S passes LDL' with a zero, or a 1e-17, pivot, and its solve would be a
    // pseudo-inverse; the refinement's weakest genuine pivot, an unobserved vehicle's 1e-6
    // prior, is ~1e-11 of the largest).
    if (ldlt.info() != Eigen::Success) return false;
    const Eigen::VectorXd d = ldlt.vectorD();
    if (!(d.minCoeff() > 1e-14 * d.cwiseAbs().maxCoeff())) return false;
    xl = ldlt.solve(-rl);
  }

  // Back to the poses: A x_p = -g_p - B x_l.
  std::vector<Vec3> xp(static_cast<size_t>(poses_));
  for (size_t i = 0; i < xp.size(); ++i) {
    xp[i] = -gp(i);
    for (const Link& l : links_[i]) xp[i] -= l.h * xl.segment<3>(3 * l.landmark);
  }
  chain_solve<1>(w, d_inv, xp, 0);
  Eigen::VectorXd out(g_.size());
  for (size_t i = 0; i < xp.size(); ++i) out.segment<3>(3 * static_cast<Eigen::Index>(i)) = xp[i];
  out.tail(m) = xl;
  if (!out.allFinite()) return false;
  dx = std::move(out);
  return true;
}

}  // namespace parkmap
