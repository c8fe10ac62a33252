// The motion followed through its sticks: simulate() (core/simulation.h), except that a stick is
// never cut by the time budget. The stuck motion has a closed form (core/geometry.h,
// stickEndTime: the ideal model's t_sf, the Karnopp band's creep), so a stick is followed to its
// break-free, however long, and the budget `options.tEnd` bounds the time in motion only.
//
// Contract
// - Event-located engines (Dormand–Prince, exact): at a stick entry whose closed-form dwell is
//   longer than kJumpDwell of the budget, the run stops there and a new one starts just before
//   the break-free (1e-12 of the dwell earlier, so that the break-free is an event of the new run).
//   A stick that never ends (E_PD with v = 0, E_PID) ends the motion: stuckForGood.
// - Fixed-step RK4: a run that ends stuck at its budget is followed the same way (the engine's
//   step grid is kept otherwise, so up to that point its results are those of one simulate() run).
// - A start that is already stuck (no stick event) is followed the same way before the first run.
// - Each run after a followed stick has at least a quarter of the budget, so the motion simulated
//   in all is at most (1 + kMaxStickJumps / 4) budgets.
// - Events reach the observer with their time since the start (sticks followed included);
//   returning false stops the motion. Samples reach the sink the same way.
// - At most kMaxStickJumps jumps and sticks of at most kLongestStick s;
//   longer ones end the motion with longStick set.
#pragma once

#include "core/cancel.h"
#include "core/parameters.h"
#include "core/simulation.h"
#include "core/trajectory.h"

namespace stickslip {

constexpr double kJumpDwell = 0.05;
constexpr int kMaxStickJumps = 64;     // sticks followed in closed form per motion
constexpr double kLongestStick = 1e15; // s  // of the budget: sticks longer than this are followed in closed form

struct FollowResult {
    StopReason stopReason = StopReason::EndTime;  // of the last run (Settled when stuck for good)
    bool stoppedByObserver = false;
    bool endedStuck = false;     // the motion ended (budget or observer) while stuck
    State stuckState = State::Zero();  // the state at the last stick entry (or the stuck start)
    double stuckAt = -1.0;       // s, the time of that stick entry; -1 when the mass moves at the end
    bool stuckForGood = false;   // the last stick never ends
    double longStick = 0.0;      // s, a stick longer than kLongestStick that was not followed
    double endTime = 0.0;        // s since the start, sticks followed included
    double motionTime = 0.0;     // s simulated (the budget used)
    double jumped = 0.0;         // s of sticks followed on the closed form
    int runs = 0;
    Trajectory last;             // the last run's trajectory (its times start at that run's start)
    State endState = State::Zero();  // the state where the motion ended
    // The motion ended at its budget while slipping, at rest inside E_PID to within kRestTolerance
    // (of F_s/K_p in x, of F_s/K_p per second in v): it approaches the slip mode's own
    // equilibrium, which lies in E_PID, without ever sticking (comesToRest()).
    bool rests = false;
};
constexpr double kRestTolerance = 1e-7;
// At rest in E_PID: |x| and |v| within kRestTolerance of F_s/K_p (per second), |u| <= F_s.
bool atRestInEquilibrium(const Parameters& p, const State& z);

// Preconditions: validate(p, options).
FollowResult followMotion(const Parameters& p, const State& z0, const SimulationOptions& options,
                          const CancelToken& cancel, const EventObserver& observer,
                          const SampleSink& sink = {});

}  // namespace stickslip
