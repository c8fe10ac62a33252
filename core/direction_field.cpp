#include "core/direction_field.h"

#include "core/simulation.h"

#include <cmath>

namespace stickslip {

DirectionField directionField(const Parameters& p, double ySlice, double xLo, double xHi,
                              double vLo, double vHi, int columns, int rows) {
    DirectionField f;
    f.ySlice = ySlice;
    f.xLo = xLo;
    f.xHi = xHi;
    f.vLo = vLo;
    f.vHi = vHi;
    if (columns <= 0 || rows <= 0 || !(xHi > xLo) || !(vHi > vLo) || !std::isfinite(xHi - xLo) ||
        !std::isfinite(vHi - vLo))
        return f;
    f.columns = columns;
    f.rows = rows;
    f.arrows.reserve(std::size_t(columns) * std::size_t(rows));
    for (int r = 0; r < rows; ++r) {
        const double v = vLo + (vHi - vLo) * (r + 0.5) / rows;
        for (int c = 0; c < columns; ++c) {
            const double x = xLo + (xHi - xLo) * (c + 0.5) / columns;
            const State d = karnoppDerivative(p, State(ySlice, x, v));  // eqs. (2), (3)
            f.arrows.push_back({x, v, d[1], d[2]});
        }
    }
    return f;
}

}  // namespace stickslip
