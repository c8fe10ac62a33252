#include "core/display_trajectory.h"

#include <algorithm>
#include <cmath>

namespace stickslip {

std::size_t expectedSamples(const SimulationOptions& o) {
    if (!(o.step > 0.0) || !std::isfinite(o.tEnd / o.step)) return 0;
    return std::size_t(std::ceil(o.tEnd / o.step)) + 1;
}

std::size_t sampleBytes(const Trajectory& t) {
    return (t.t.capacity() + t.y.capacity() + t.x.capacity() + t.v.capacity() +
            t.friction.capacity() + t.u.capacity()) * sizeof(double) +
           t.mode.capacity() * sizeof(Mode);
}

namespace {

// A SampleSink that keeps every k-th sample, both sides of every mode change and the last one.
class Decimator {
public:
    Decimator(std::size_t stride, Trajectory& out) : stride_(std::max<std::size_t>(1, stride)), out_(out) {}

    void operator()(double t, const State& z, double f, double u, Mode m) {
        const bool modeChange = index_ > 0 && m != lastMode_;
        if (modeChange && !lastKept_) append(lastT_, lastZ_, lastF_, lastU_, lastMode_);
        const bool keep = index_ % stride_ == 0 || modeChange;
        if (keep) append(t, z, f, u, m);
        lastKept_ = keep;
        lastT_ = t;
        lastZ_ = z;
        lastF_ = f;
        lastU_ = u;
        lastMode_ = m;
        ++index_;
    }

    void finish() {
        if (index_ > 0 && !lastKept_) append(lastT_, lastZ_, lastF_, lastU_, lastMode_);
    }

private:
    void append(double t, const State& z, double f, double u, Mode m) { out_.append(t, z, f, u, m); }

    std::size_t stride_;
    Trajectory& out_;
    std::size_t index_ = 0;
    bool lastKept_ = false;
    double lastT_ = 0.0, lastF_ = 0.0, lastU_ = 0.0;
    State lastZ_ = State::Zero();
    Mode lastMode_ = Mode::Stick;
};

}  // namespace

Trajectory simulateForDisplay(const Parameters& p, const State& z0, const SimulationOptions& options,
                              const CancelToken& cancel, std::size_t budget) {
    const std::size_t expected = expectedSamples(options);
    budget = std::max<std::size_t>(budget, 2);
    if (!options.recordSamples || expected <= budget) return simulate(p, z0, options, cancel);
    const std::size_t stride = (expected + budget - 1) / budget;
    Trajectory samples;
    samples.reserve(budget + 64);
    Decimator decimator(stride, samples);
    Trajectory run = simulate(p, z0, options, cancel, {},
                              [&decimator](double t, const State& z, double f, double u, Mode m) {
                                  decimator(t, z, f, u, m);
                              });
    decimator.finish();
    // The mode changes may have grown the arrays past the reserve: give back what is not used.
    for (auto* column : {&samples.t, &samples.y, &samples.x, &samples.v, &samples.friction, &samples.u})
        column->shrink_to_fit();
    samples.mode.shrink_to_fit();
    run.t = std::move(samples.t);
    run.y = std::move(samples.y);
    run.x = std::move(samples.x);
    run.v = std::move(samples.v);
    run.friction = std::move(samples.friction);
    run.u = std::move(samples.u);
    run.mode = std::move(samples.mode);
    return run;
}

}  // namespace stickslip
