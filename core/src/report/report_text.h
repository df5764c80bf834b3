#pragma once
// Numbers and labels as every text report writes them: fixed or shortest
// decimals that ignore the locale, and the names of routes, gears and the cost
// column (internal to core).
#include <string>

#include "haulpath/geom/path.h"
#include "haulpath/scene/solution.h"

namespace haulpath::report_text {

// Lengths in text reports and crossing descriptions: to the decimetre.
constexpr int kLengthDecimals = 1;

// Fixed-point text with `decimals` digits; a value that rounds to zero prints
// unsigned ("0.0", never "-0.0"); "nan", "inf", "-inf" for the rest.
std::string fixed(double value, int decimals);
// Shortest fixed-point text that reads back as the same double, never an exponent.
std::string shortest(double value);

const char* gear_name(Gear gear);
// "West -> Front".
std::string route_label(const RouteResult& route);
// "cost AUD" in the table, "cost_AUD" in the CSV header; just "cost" without a currency.
std::string cost_label(const std::string& currency, char separator);

// RFC 4180: a field with a comma, quote or line break is quoted, quotes doubled.
std::string csv_field(const std::string& text);

}  // namespace haulpath::report_text
