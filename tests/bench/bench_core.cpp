// Core speed: RK4 steps per second, the default 36-point iteration map on one core, and the
// numbers of the command line's samples CSV.
//   build/bin/bench_core --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "core/iteration_map.h"
#include "core/simulation.h"

#include "number_format.h"

#include <benchmark/benchmark.h>

#include <charconv>
#include <memory>
#include <vector>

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

// The 1,000,005 numbers of `stickslip simulate --step 1e-4 --t-end 20` (t, y, x, v, friction of
// 200,001 samples) written with 10 significant digits, as the samples CSV writes them.
const std::vector<double>& sampleNumbers() {
    static const std::vector<double> numbers = [] {
        Parameters p;
        SimulationOptions o;
        o.step = 1e-4;
        o.tEnd = 20.0;
        const Trajectory tr = simulate(p, State(0, 0.2, 0), o);
        std::vector<double> all;
        for (const std::vector<double>* column : {&tr.t, &tr.y, &tr.x, &tr.v, &tr.friction})
            all.insert(all.end(), column->begin(), column->end());
        return all;
    }();
    return numbers;
}

char* libraryG10(char* out, double v) {
    return std::to_chars(out, out + cli::kMaxNumberChars, v, std::chars_format::general, 10).ptr;
}

void csvNumbers(benchmark::State& state, char* (*format)(char*, double)) {
    const std::vector<double>& numbers = sampleNumbers();
    std::unique_ptr<char[]> text(new char[numbers.size() * (cli::kMaxNumberChars + 16)]);
    for (auto _ : state) {
        char* p = text.get();
        for (const double v : numbers) {
            p = format(p, v);
            *p++ = ',';
        }
        benchmark::DoNotOptimize(p);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * numbers.size()));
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
// The samples CSV's 10-digit numbers: the command line's formatter, and the library's
// std::to_chars(general, 10) beside it (printf's "%.10g", correctly rounded).
BENCHMARK_CAPTURE(csvNumbers, formatShortG10, cli::formatShortG10)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(csvNumbers, to_chars_general_10, libraryG10)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
