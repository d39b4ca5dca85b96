#include "viscosity/ResidualViscosity.hpp"

#include <Eigen/Eigenvalues>

#include "viscosity/WallSlip.hpp"

namespace overmps {

namespace {
using Mat3 = Eigen::Matrix3d;
// Eigen-directions whose weight is below this share of a full lattice's (n0_lap / d) are not
// fitted: along them the neighbourhood has too few particles to tell a gradient from noise.
constexpr double kSupported = 0.05;
}  // namespace

Vec3 ResidualViscosity::accel(const Particles& parts, const NeighborList& nl, const LevelConstants& c,
                              std::size_t i) const {
  const auto& x = parts.pos;
  const auto& u = parts.vel;
  const auto row = nl.of(i);
  Mat3 a = Mat3::Zero(), b = Mat3::Zero();
  for (auto j : row) {
    if (parts.kind[j] != Kind::Fluid) continue;
    const Vec3 r = x[j] - x[i];
    const double r2 = r.squaredNorm();
    const double w = r2 > 0 ? c.w_lap(std::sqrt(r2)) : 0.0;
    if (w <= 0) continue;
    a.noalias() += (w / r2) * r * r.transpose();
    b.noalias() += (w / r2) * (u[j] - u[i]) * r.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Mat3> eig;
  eig.computeDirect(a);
  const double floor = kSupported * c.n0_lap / LevelConstants::d;
  Vec3 inv = Vec3::Zero();
  for (int k = 0; k < 3; ++k)
    if (eig.eigenvalues()[k] > floor) inv[k] = 1.0 / eig.eigenvalues()[k];
  const Mat3 g = b * eig.eigenvectors() * inv.asDiagonal() * eig.eigenvectors().transpose();
  Vec3 s = Vec3::Zero();
  for (auto j : row) {
    const bool fluid = parts.kind[j] == Kind::Fluid;
    if (!fluid && (!walls_ || slip_)) continue;
    const Vec3 r = x[j] - x[i];
    const double r2 = r.squaredNorm();
    const double w = r2 > 0 ? c.w_lap(std::sqrt(r2)) : 0.0;
    if (w <= 0) continue;
    s += fluid ? Vec3(w * (u[j] - u[i] - g * r)) : Vec3(w * (u[j] - u[i]));
  }
  const Vec3 a_fluid = nu_ * 2.0 * LevelConstants::d / (c.n0_lap * c.lambda) * s;
  return walls_ && slip_ ? Vec3(a_fluid + nu_ * viscosity::wallSlipTerm(parts, nl, c, i)) : a_fluid;
}

}  // namespace overmps
