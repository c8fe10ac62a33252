// The cobweb of the iteration map: x_0, x_1 = map(x_0), x_2 = map(x_1), ... drawn as the staircase
// (x_0, x_0) -> (x_0, x_1) -> (x_1, x_1) -> (x_1, x_2) -> ... between the map and the diagonal.
// The map between its computed points is their piecewise-linear interpolation; a start outside
// the points iterates the quadratic fit instead, and only while the iterates stay within
// CobwebOptions::fitReach map ranges of the range it was fitted on: beyond it the fit says
// nothing of the map (iterated, a quadratic grows without bound, 1e183 m within 60 steps).
#pragma once

#include "core/iteration_map.h"

#include <utility>
#include <vector>

namespace stickslip {

// Piecewise-linear interpolation of the returned points (x_i, x_{i+1}) of a map, sorted by x_i.
class MapInterpolant {
public:
    explicit MapInterpolant(const MapResult& map);
    // True when x lies within the returned points (at least two of them).
    bool covers(double x) const;
    // The interpolated x_{i+1}; clamps to the end values outside the points.
    double operator()(double x) const;
    const std::vector<std::pair<double, double>>& points() const { return points_; }

private:
    std::vector<std::pair<double, double>> points_;
};

struct CobwebOptions {
    int maxSteps = 60;         // iterations at most
    double tolerance = 1e-5;   // stop when a step moves less than this fraction of the map's range
    double fitReach = 1.0;     // on the fit: stop before an iterate leaves [from, to] widened by this many ranges
};

struct Cobweb {
    std::vector<std::pair<double, double>> path;  // (x_i, x_{i+1}) vertices, starting on the diagonal
    bool onPoints = false;     // true: iterated the interpolated points; false: the fit
    int steps = 0;             // iterations done
};

// Empty path when neither the points cover x0 nor the fit is valid.
Cobweb cobweb(const MapResult& map, double x0, const CobwebOptions& options = {});

}  // namespace stickslip
