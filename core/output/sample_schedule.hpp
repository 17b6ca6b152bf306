// When the next sample of a series is due. Every writer (frames, series.csv,
// probes, body series) samples at the first step that reaches 0, every,
// 2 every, ... of simulated time, within `slack`, and then moves its next
// time past the step's time by adding `every` (a sum, so the times are those
// of the uninterrupted run to the last bit).
#pragma once

namespace swell {

// The next sample time after a step at `time` was sampled or found not due:
// the first of 0, every, every + every, ... beyond time + slack. This is also
// what a run resumed at `time` must start from; `every` 0 (every step) gives 0.
inline double next_sample_time(double every, double time, double slack) {
    double next = 0;
    if (every > 0)
        while (next <= time + slack)
            next += every;
    return next;
}

}  // namespace swell
