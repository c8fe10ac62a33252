// The direction field of the (x, v) plane: the vector (x', v') of eq. (2) with the Karnopp
// friction of eq. (3) on a regular grid. Under PD control it is the whole phase space's field;
// under PID it depends on y too, and the field is the slice at a given y.
#pragma once

#include "core/parameters.h"

#include <vector>

namespace stickslip {

struct FieldArrow {
    double x = 0.0, v = 0.0;     // grid point (m, m/s)
    double dx = 0.0, dv = 0.0;   // (x', v') there (m/s, m/s²); both 0 where the state rests
};

struct DirectionField {
    double ySlice = 0.0;         // the y of the slice (m·s; irrelevant under PD)
    double xLo = 0.0, xHi = 0.0, vLo = 0.0, vHi = 0.0;  // the region covered
    int columns = 0, rows = 0;
    std::vector<FieldArrow> arrows;  // row by row, columns * rows of them
};

// The field on columns x rows cell centres of [xLo, xHi] x [vLo, vHi]. Empty for an empty region
// or grid.
DirectionField directionField(const Parameters& p, double ySlice, double xLo, double xHi,
                              double vLo, double vHi, int columns, int rows);

}  // namespace stickslip
