#include "dxf_units.h"

namespace haulpath::dxf {

namespace {

constexpr DrawingUnit kDrawingUnits[] = {
    {1, "inches", 0.0254},          {2, "feet", 0.3048},
    {3, "miles", 1609.344},         {4, "millimetres", 0.001},
    {5, "centimetres", 0.01},       {6, "metres", 1.0},
    {7, "kilometres", 1000.0},      {9, "mils", 0.0000254},
    {10, "yards", 0.9144},          {14, "decimetres", 0.1},
    {15, "decametres", 10.0},       {16, "hectometres", 100.0},
    {21, "US survey feet", 1200.0 / 3937.0}, {22, "US survey inches", 100.0 / 3937.0},
    {23, "US survey yards", 3600.0 / 3937.0}, {24, "US survey miles", 6336000.0 / 3937.0},
};

}  // namespace

const DrawingUnit* drawing_unit(long code) {
    for (const DrawingUnit& unit : kDrawingUnits)
        if (unit.code == code) return &unit;
    return nullptr;
}

}  // namespace haulpath::dxf
