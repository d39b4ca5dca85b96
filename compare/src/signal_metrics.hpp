#pragma once
// Metrics of probe signals. Every comparison resamples both signals onto the common clock
// t_k = k * dt (dt = 1 ms, 1 kHz) by linear interpolation over the time range both cover;
// there is no time shift of any signal.
#include <optional>

#include "time_series.hpp"

namespace overmps::compare {

struct MetricParams {
  double clock_dt = 1e-3;        ///< common clock period [s]
  double onset_level = 1000.0;   ///< pressure onset threshold [Pa]
  double window_before = 0.02;   ///< impact window starts this long before the reference onset
  double window_after = 0.10;    ///< ... and ends this long after it [s]
  double arrival_rise = 0.01;    ///< height arrival: first rise above initial + this [m]
  double box_width = 1e-3;       ///< pressure box mean: the sensor's sampling interval [s]
  double impulse_window = 0.05;  ///< pressure impulse: over this long from the signal's own onset [s]
};

/// Pressure signal on its own.
///  peak       = max_i p(t_i) over the raw samples, peak_time = its t_i
///  onset_time = first time p reaches onset_level (1 kPa), linear interpolation between the
///               two samples around the crossing; empty if never reached
///  peak_box   = max over the raw sample times t_i of the box mean
///               (1/w) int_{t_i - w/2}^{t_i + w/2} p dt of the linearly interpolated signal,
///               w = box_width (1 ms: what a 1 kHz sensor reports); peak_box_time = its t_i
///  raw_over_box = peak / peak_box: near 1 for a resolved load, large for a spike of a step
///               or two (a filter that hides a spike is not a fix: the ratio shows it)
///  impulse    = int_{onset}^{onset + impulse_window} p dt of the linearly interpolated signal,
///               from its own onset: the strength of the impact whatever its lag and however
///               it is spread over the window (a 1 ms spike and a sustained load of the same
///               peak differ here); empty without an onset or if the window leaves the signal
struct PressureStats {
  double peak = 0, peak_time = 0;
  std::optional<double> onset_time;
  double peak_box = 0, peak_box_time = 0;
  std::optional<double> raw_over_box;
  std::optional<double> impulse;
};

/// The box mean of s over [t - w/2, t + w/2] (linear interpolation; NaN where the window
/// leaves the signal's range).
double boxMean(const TimeSeries& s, double t, double w);
PressureStats pressureStats(const TimeSeries& p, const MetricParams& mp = {});

/// A pressure signal s against a reference r (experiment or VOF).
///  peak_rel_error  = |peak_s - peak_r| / |peak_r|
///  peak_ratio      = peak_s / peak_r
///  peak_time_error = peak_time_s - peak_time_r            (signed, s)
///  onset_time_error= onset_s - onset_r                    (signed, s; empty if either is)
///  impact window W = [onset_r - window_before, onset_r + window_after] intersected with the
///                    range both signals cover, clock t_k in W (1 kHz):
///  window_rms_error = sqrt(mean_k (s(t_k) - r(t_k))^2) / |peak_r|
///  window_mae       = mean_k |s(t_k) - r(t_k)| / |peak_r|
///  (window metrics empty if the reference has no onset or W holds no clock sample)
///  peak_box_rel_error, peak_box_ratio: the same for the 1 ms box-mean peaks
///  impulse_ratio   = impulse_s / impulse_r (each from its own onset; empty if either is)
struct PressureComparison {
  double peak_rel_error = 0, peak_ratio = 0, peak_time_error = 0;
  double peak_box_rel_error = 0, peak_box_ratio = 0;
  std::optional<double> impulse_ratio;
  std::optional<double> onset_time_error;
  std::optional<double> window_rms_error, window_mae;
  std::optional<double> window_begin, window_end;
  std::size_t window_samples = 0;
};
PressureComparison comparePressure(const TimeSeries& s, const TimeSeries& r, const MetricParams& mp = {});

/// Height signal on its own.
///  initial      = h(t_0), the first sample
///  arrival_time = first time h reaches initial + arrival_rise (interpolated); empty if never
///  max, max_time = largest raw sample and its time
struct HeightStats {
  double initial = 0, max = 0, max_time = 0;
  std::optional<double> arrival_time;
};
HeightStats heightStats(const TimeSeries& h, const MetricParams& mp = {});

/// A height signal s against a reference r, over the common range [max(t0), min(t1)] at 1 kHz:
///  nmae             = mean_k |s(t_k) - r(t_k)| / max_k r(t_k)   (normalised mean abs error)
///  arrival_time_error = arrival_s - arrival_r  (signed; empty if either is)
///  max_rel_error    = |max_s - max_r| / |max_r|, max_time_error = max_time_s - max_time_r
///  (max of both taken from raw samples within the common range)
struct HeightComparison {
  std::optional<double> nmae;
  std::optional<double> arrival_time_error;
  double max_rel_error = 0, max_time_error = 0;
  double t_begin = 0, t_end = 0;
  std::size_t samples = 0;
};
HeightComparison compareHeight(const TimeSeries& s, const TimeSeries& r, const MetricParams& mp = {});

/// The part of a series within [t0, t1] (raw samples).
TimeSeries clip(const TimeSeries& s, double t0, double t1);

}  // namespace overmps::compare
