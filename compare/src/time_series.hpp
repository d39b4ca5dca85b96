#pragma once
// A sampled signal v(t) with increasing (possibly uneven) time stamps, and the resampling
// helpers all metrics use: linear interpolation onto a common clock, no time shift.
#include <optional>
#include <string>
#include <vector>

namespace overmps::compare {

struct TimeSeries {
  std::vector<double> t;
  std::vector<double> v;

  bool empty() const { return t.empty(); }
  std::size_t size() const { return t.size(); }
  double tBegin() const { return t.front(); }
  double tEnd() const { return t.back(); }
  void push(double time, double value) {
    t.push_back(time);
    v.push_back(value);
  }

  /// Linear interpolation at `time`; NaN outside [tBegin(), tEnd()] (1e-12 s tolerance).
  double at(double time) const;
};

/// Stable-sorts by time and keeps, for equal time stamps, the last sample (restart overrides).
void normalise(TimeSeries& s);

/// The common clock of period dt on [t0, t1]: t_k = k * dt for every integer k with
/// t0 <= k dt <= t1 (so 1 kHz clocks of different signals share their samples exactly).
std::vector<double> makeClock(double t0, double t1, double dt);

/// Values of `s` at `times` by linear interpolation (NaN outside the range of s).
std::vector<double> resample(const TimeSeries& s, const std::vector<double>& times);

/// First time t >= from at which the signal reaches `level` from below:
/// the first sample pair with v[i-1] < level <= v[i], located by linear interpolation
/// (or t[0] itself when v[0] >= level and t[0] >= from). Empty when never reached.
std::optional<double> firstCrossing(const TimeSeries& s, double level, double from = -1e300);

struct Extremum {
  double value = 0;
  double time = 0;
};

/// The largest sample (first one on ties) and its time stamp; raw samples, no interpolation.
Extremum maximum(const TimeSeries& s);

}  // namespace overmps::compare
