// Speed of the analyses (core/cycle.h, core/sweep.h, core/atlas.h) and of the map they rest on.
//   build/bin/bench_analyses --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
// Targets on the 2-core machine: a 64 × 64 atlas (ideal stiction) within 5 s on both cores, a
// 200-value sweep of the map's fixed points within 1 s, the 36-point Karnopp map at h = 1e-4 s
// within 10 ms on one core for every law.
#include "core/atlas.h"
#include "core/cycle.h"
#include "core/iteration_map.h"
#include "core/rk4_batch.h"
#include "core/sweep.h"

#include <benchmark/benchmark.h>

using namespace stickslip;

namespace {

void atlas(benchmark::State& state, Formulation f, int n) {
    Parameters p;  // Table 2, stiction, b = 0
    p.formulation = f;
    AtlasOptions o = defaultAtlasOptions(p);
    o.x.cells = o.y.cells = n;
    o.threads = 0;  // all cores
    int cycles = 0;
    for (auto _ : state) {
        const AtlasResult r = gainAtlas(p, o);
        cycles = 0;
        for (const AtlasCell& c : r.cells) cycles += c.kind == CellKind::LimitCycle;
        benchmark::DoNotOptimize(r.cells.data());
    }
    state.counters["cells"] = n * n;
    state.counters["cycling cells"] = cycles;
}

void sweep(benchmark::State& state, Formulation f, bool orbit) {
    Parameters p;
    p.formulation = f;
    SweepOptions o = defaultSweepOptions();
    o.row = findSweepRow("b");
    o.from = 0.0;
    o.to = 2.0;
    o.points = 200;
    o.orbit = orbit;
    long evaluations = 0;
    for (auto _ : state) {
        const SweepResult r = continueFixedPoints(p, o);
        evaluations = r.mapEvaluations;
        benchmark::DoNotOptimize(r.branches.data());
    }
    state.counters["map evaluations"] = double(evaluations);
}

void map36(benchmark::State& state, SlipLaw law, double step) {
    Parameters p;
    p.law = law;
    MapOptions o = defaultMapOptions(p);
    o.simulation.integrator = Integrator::RK4;
    o.simulation.step = step;
    o.threads = 1;  // one core
    o.findMapFixedPoints = false;
    for (auto _ : state) {
        const MapResult r = iterationMap(p, o);
        benchmark::DoNotOptimize(r.fit.a0);
    }
}

// The same 36 starts on one instruction set's kernel (core/rk4_batch_kernel.h): what the vector
// width buys. A kernel this processor lacks is skipped with a message.
void map36Kernel(benchmark::State& state, detail::BatchIsa isa) {
    if (!detail::available(isa)) {
        state.SkipWithError("this processor lacks the instruction set");
        return;
    }
    Parameters p;
    p.law = SlipLaw::Exponential;
    MapOptions o = defaultMapOptions(p);
    o.simulation.integrator = Integrator::RK4;
    o.simulation.step = 1e-4;
    std::vector<double> xs;
    for (int i = 0; i < o.points; ++i) xs.push_back(o.from + (o.to - o.from) * i / (o.points - 1));
    for (auto _ : state) {
        const std::vector<MapStep> r = detail::mapNextBatchRK4(p, xs, o.simulation, {}, isa);
        benchmark::DoNotOptimize(r.data());
    }
}

void cycle(benchmark::State& state, Formulation f) {
    Parameters p;
    p.formulation = f;
    const CycleOptions o = defaultCycleOptions(p);
    for (auto _ : state) {
        const CycleReport r = limitCycle(p, State(0, 0.1, 0), o);
        benchmark::DoNotOptimize(r.amplitude);
    }
}

void origin(benchmark::State& state, SlipLaw law) {
    Parameters p;
    p.law = law;
    const BandOriginOptions o = defaultBandOriginOptions(p);
    for (auto _ : state) {
        const BandOrigin r = bandOrigin(p, State(0, 0.2, 0), o);
        benchmark::DoNotOptimize(r.sweep.data());
    }
}

}  // namespace

BENCHMARK_CAPTURE(atlas, ideal_stiction_64x64_all_cores, Formulation::Ideal, 64)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(atlas, karnopp_stiction_32x32_all_cores, Formulation::KarnoppBand, 32)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(sweep, ideal_b_200_fixed_points, Formulation::Ideal, false)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(sweep, ideal_b_200_with_orbit_diagram, Formulation::Ideal, true)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(sweep, karnopp_rk4_b_200_fixed_points, Formulation::KarnoppBand, false)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(map36, coulomb_rk4_h1e-4_one_core, SlipLaw::Coulomb, 1e-4)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(map36, stiction_rk4_h1e-4_one_core, SlipLaw::Stiction, 1e-4)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(map36, exponential_rk4_h1e-4_one_core, SlipLaw::Exponential, 1e-4)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(map36Kernel, exponential_baseline, detail::BatchIsa::Baseline)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(map36Kernel, exponential_avx512f, detail::BatchIsa::Avx512)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cycle, table4_karnopp_rk4, Formulation::KarnoppBand)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cycle, table4_ideal_exact, Formulation::Ideal)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(origin, table4_stiction, SlipLaw::Stiction)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(origin, table3_coulomb, SlipLaw::Coulomb)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
