#include "time_series.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace overmps::compare {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTol = 1e-12;
}  // namespace

double TimeSeries::at(double time) const {
  if (t.empty()) return kNaN;
  if (time < t.front() - kTol || time > t.back() + kTol) return kNaN;
  if (time <= t.front()) return v.front();
  if (time >= t.back()) return v.back();
  auto it = std::upper_bound(t.begin(), t.end(), time);
  std::size_t i = static_cast<std::size_t>(it - t.begin());  // t[i-1] <= time < t[i]
  double t0 = t[i - 1], t1 = t[i];
  if (t1 <= t0) return v[i];
  double w = (time - t0) / (t1 - t0);
  return v[i - 1] + w * (v[i] - v[i - 1]);
}

void normalise(TimeSeries& s) {
  std::vector<std::size_t> idx(s.t.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](auto a, auto b) { return s.t[a] < s.t[b]; });
  TimeSeries out;
  for (std::size_t k = 0; k < idx.size(); ++k) {
    double tt = s.t[idx[k]];
    if (!out.t.empty() && out.t.back() == tt) {
      out.v.back() = s.v[idx[k]];  // later sample of the same time wins
    } else {
      out.push(tt, s.v[idx[k]]);
    }
  }
  s = std::move(out);
}

std::vector<double> makeClock(double t0, double t1, double dt) {
  std::vector<double> c;
  if (!(dt > 0) || !(t1 >= t0)) return c;
  long k0 = static_cast<long>(std::ceil(t0 / dt - 1e-9));
  long k1 = static_cast<long>(std::floor(t1 / dt + 1e-9));
  for (long k = k0; k <= k1; ++k) c.push_back(static_cast<double>(k) * dt);
  return c;
}

std::vector<double> resample(const TimeSeries& s, const std::vector<double>& times) {
  std::vector<double> out;
  out.reserve(times.size());
  for (double tt : times) out.push_back(s.at(tt));
  return out;
}

std::optional<double> firstCrossing(const TimeSeries& s, double level, double from) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.t[i] < from) continue;
    if (s.v[i] >= level) {
      if (i == 0 || s.t[i - 1] < from || s.v[i - 1] >= level) return s.t[i];
      double w = (level - s.v[i - 1]) / (s.v[i] - s.v[i - 1]);
      return s.t[i - 1] + w * (s.t[i] - s.t[i - 1]);
    }
  }
  return std::nullopt;
}

Extremum maximum(const TimeSeries& s) {
  Extremum e{-std::numeric_limits<double>::infinity(), kNaN};
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.v[i] > e.value) e = {s.v[i], s.t[i]};
  return e;
}

}  // namespace overmps::compare
