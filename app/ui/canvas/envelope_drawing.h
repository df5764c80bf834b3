#pragma once
// The swept envelopes on the canvas ("Show: envelope"): the region each
// route's body covers, a translucent band in the route's colour edged by its
// outline. The envelopes themselves are the document's (document/derived.h).
#include <vector>

#include <imgui.h>

#include "canvas/variant_shown.h"
#include "canvas/view.h"
#include "document/derived.h"

namespace haulpath::ui {

// Each route's envelopes in its colour, for the variants shown.
void drawEnvelopes(ImDrawList* draw, const View& view, const EnvelopeSet& envelopes, VariantShown shown,
                   const std::vector<int>& colour_of_route);

}  // namespace haulpath::ui
