// Trajectories recorded for display with bounded memory. A run may have up to 2e7 samples
// (t_end / step, validate()); at 49 bytes a sample that is about 1 GB. For display a run keeps at
// most about `budget` samples: every k-th one (k = ceil(expected samples / budget)) plus both
// samples around every change of mode (so stick and slip runs keep their exact ends) and the last
// one. Events are all kept. With fewer samples than the budget nothing is dropped.
#pragma once

#include "core/cancel.h"
#include "core/parameters.h"
#include "core/simulation.h"
#include "core/trajectory.h"

#include <cstddef>

namespace stickslip {

// Samples kept per displayed trajectory at most (plus mode changes): 50 000 samples, 2.45 MB.
constexpr std::size_t displaySampleBudget = 50000;
// Bytes one recorded sample takes (t, y, x, v, F_d, u and the mode).
constexpr std::size_t bytesPerSample = 6 * sizeof(double) + sizeof(Mode);

// The samples a run of these options records at most before decimation (t_end / step + 1).
std::size_t expectedSamples(const SimulationOptions& options);

// simulate() with the samples decimated to `budget` as described above. Trajectory::steps and the
// events are those of the full run.
Trajectory simulateForDisplay(const Parameters& p, const State& z0, const SimulationOptions& options,
                              const CancelToken& cancel = {},
                              std::size_t budget = displaySampleBudget);

// The memory the sample arrays of a trajectory hold (capacity, not size), in bytes.
std::size_t sampleBytes(const Trajectory& t);

}  // namespace stickslip
