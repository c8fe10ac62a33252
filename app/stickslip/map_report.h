// Text and JSON forms of an iteration-map result, shared by `map` and `tables`.
#pragma once

#include "core/iteration_map.h"

#include <string>

namespace stickslip::cli {

class JsonWriter;

// Inside an open object: "parameters": {m, fs, fk, b, v0, kp, ki, kd, alpha, model, control,
// formulation, integrator, step}, keys named as the command-line options; the integrator is the
// one Automatic resolves to.
void writeParametersJson(JsonWriter& json, const Parameters& p, const SimulationOptions& o);
// Inside an open object: "points", "fit", "fit_fixed_point", "fixed_points". A point that did not
// return to S1 has "next": null and "returned": false; a missing fit or fit fixed point has null
// members.
void writeMapResultJson(JsonWriter& json, const MapResult& result);

// The whole `map` report: model line, the table of x_i and x_{i+1}, the fit, the fit's fixed
// point x ± ε and the map's own fixed points with slope and stability.
std::string mapReportText(const MapResult& result);

// One line for a model: "Stiction + viscous, PID, Karnopp band (α = 0.001 m/s), RK4 h = 0.001 s".
std::string modelSummary(const Parameters& p, const SimulationOptions& o);
// "0.21874 (slope 0.826, stable); …" or "none found".
std::string fixedPointsSummary(const std::vector<FixedPoint>& fixedPoints, int digits = 4);

}  // namespace stickslip::cli
