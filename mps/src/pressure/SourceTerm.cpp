#include "pressure/SourceTerm.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "operators/Operators.hpp"

namespace overmps {

void MixedSource::compute(const SourceInput& in, std::vector<double>& s) const {
  const double rho = in.density, dt = in.dt_source;
  const double n0 = in.c.n0;
  const long rows = long(in.rows.size());
#pragma omp parallel for schedule(static)
  for (long q = 0; q < rows; ++q) {
    const std::size_t i = std::size_t(in.rows[q]);
    if (!in.unknown[i]) continue;
    const double div =
        ops::divergence(in.parts.pos, in.parts.vel, in.nl, in.c, i, ops::Stored{in.pair_w.data() + in.nl.start[i]});
    s[i] = (1.0 - gamma_) * rho / dt * div - gamma_ * rho / (dt * dt) * in.densityExcess(i) / n0;
  }
}

void HighOrderSource::compute(const SourceInput& in, std::vector<double>& s) const {
  const double rho = in.density, dt = in.dt_source;
  const double n0 = in.c.n0;
  const auto& x = in.parts.pos;
  const auto& u = in.parts.vel;
  const long rows = long(in.rows.size());
#pragma omp parallel for schedule(static)
  for (long q = 0; q < rows; ++q) {
    const std::size_t i = std::size_t(in.rows[q]);
    if (!in.unknown[i]) continue;
    double dndt = 0;
    for (auto j : in.nl.of(i)) {
      const Vec3 r = x[j] - x[i];
      const double d = r.norm();
      if (d <= 0) continue;
      dndt += in.c.w_n.derivative(d) * r.dot(u[j] - u[i]) / d;
    }
    double rate = dndt / in.c.n_rate;
    if (ecs_) {
      const double e = in.densityExcess(i) / n0;
      rate += std::abs(e) * dndt / in.c.n_rate + std::abs(dndt / in.c.n_rate) * e;
    }
    s[i] = -rho / dt * rate;
  }
}

std::unique_ptr<SourceTerm> makeSourceTerm(Source source, double gamma) {
  switch (source) {
    case Source::HighOrder:
      return std::make_unique<HighOrderSource>(false);
    case Source::HighOrderEcs:
      return std::make_unique<HighOrderSource>(true);
    case Source::Mixed:
      break;
  }
  return std::make_unique<MixedSource>(gamma);
}

}  // namespace overmps
