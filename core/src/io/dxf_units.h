#pragma once
// The lengths a site plan is drawn in, by their $INSUNITS code, and a metre's
// worth of each (exact by definition: the international inch, foot, yard and
// mile; the US survey foot is 1200/3937 m). Astronomical and atomic units are
// left out: no site plan is drawn in them.

namespace haulpath::dxf {

struct DrawingUnit {
    long code;
    const char* name;
    double metres;
};

// The unit of an $INSUNITS code, or none for a code that is not a length of
// those.
const DrawingUnit* drawing_unit(long code);

}  // namespace haulpath::dxf
