// The plot items of the Qwt views, by kind: plotcommon.h (quantities, rtti, factories),
// trajectoryitems.h (trajectories and their decimation), bandlineitems.h (the sticking band,
// vertical bands, straight lines), legenditems.h (legends and text boxes). The direction field
// is directionfielditem.h.
#pragma once

#include "ui/views/items/band_line_items.h"
#include "ui/views/items/legend_items.h"
#include "ui/views/items/plot_common.h"
#include "ui/views/items/trajectory_items.h"
