// Core speed: RK4 steps per second, and the default 36-point iteration map on one core.
//   build/bin/bench_core --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "core/iteration_map.h"
#include "core/simulation.h"

#include <benchmark/benchmark.h>

using namespace stickslip;

namespace {

void karnoppRK4(benchmark::State& state, SlipLaw law, bool record, double step = 1e-4) {
    Parameters p;
    p.law = law;
    SimulationOptions o;
    o.step = step;
    o.tEnd = 20.0;
    o.recordSamples = record;
    long steps = 0;
    for (auto _ : state) {
        const Trajectory tr = simulate(p, State(0, 0.2, 0), o);
        steps += tr.steps;
        benchmark::DoNotOptimize(tr.events.data());
    }
    state.counters["steps/s"] = benchmark::Counter(double(steps), benchmark::Counter::kIsRate);
}

void map36(benchmark::State& state, Formulation f, Integrator integrator, double step,
           bool fixedPoints) {
    Parameters p;  // Table 2, stiction, b = 0
    p.formulation = f;
    MapOptions o = defaultMapOptions(p);
    o.simulation.integrator = integrator;
    o.simulation.step = step;
    o.threads = 1;  // one core
    o.findMapFixedPoints = fixedPoints;
    for (auto _ : state) {
        const MapResult r = iterationMap(p, o);
        benchmark::DoNotOptimize(r.fit.a0);
    }
}

}  // namespace

BENCHMARK_CAPTURE(karnoppRK4, stiction_events_only, SlipLaw::Stiction, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(karnoppRK4, stiction_with_samples, SlipLaw::Stiction, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(karnoppRK4, coulomb_events_only, SlipLaw::Coulomb, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(karnoppRK4, exponential_events_only, SlipLaw::Exponential, false)->Unit(benchmark::kMillisecond);
// The paper's step: larger stage increments, so the exponential's series gives way to exp() more often.
BENCHMARK_CAPTURE(karnoppRK4, exponential_events_only_h1e-3, SlipLaw::Exponential, false, 1e-3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(map36, karnopp_rk4_h1e-4, Formulation::KarnoppBand, Integrator::RK4, 1e-4, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(map36, karnopp_rk4_h1e-4_with_map_fixed_points, Formulation::KarnoppBand, Integrator::RK4, 1e-4, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(map36, karnopp_rk4_h1e-3, Formulation::KarnoppBand, Integrator::RK4, 1e-3, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(map36, karnopp_dopri5, Formulation::KarnoppBand, Integrator::DormandPrince, 1e-3, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(map36, ideal_exact, Formulation::Ideal, Integrator::Exact, 1e-3, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(map36, ideal_exact_with_map_fixed_points, Formulation::Ideal, Integrator::Exact, 1e-3, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(map36, ideal_dopri5, Formulation::Ideal, Integrator::DormandPrince, 1e-3, false)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
