// The plot items of the Qwt views, by kind: plotcommon.h (quantities, rtti, factories),
// trajectoryitems.h (trajectories and their decimation), bandlineitems.h (the sticking band,
// vertical bands, straight lines), legenditems.h (legends and text boxes). The direction field
// is directionfielditem.h.
#pragma once

#include "ui/views/bandlineitems.h"
#include "ui/views/legenditems.h"
#include "ui/views/plotcommon.h"
#include "ui/views/trajectoryitems.h"
