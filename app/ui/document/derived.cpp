#include "document/derived.h"

namespace haulpath::ui {

const EnvelopeSet& Derived::envelopes(Document& doc) {
    if (envelopes_revision_ == doc.revision()) return envelopes_;
    envelopes_ = EnvelopeSet{};
    envelopes_.routes = route_envelopes(doc.scene(), doc.solution());
    for (const RouteEnvelopes& route : envelopes_.routes) {
        envelopes_.turntable_fill.push_back(trapezoids(route.turntable.outlines));
        envelopes_.reverse_fill.push_back(trapezoids(route.reverse.outlines));
    }
    envelopes_revision_ = doc.revision();
    return envelopes_;
}

const std::vector<std::vector<Trapezoid>>& Derived::barrierFills(const Document& doc) {
    if (barrier_fills_revision_ == doc.revision()) return barrier_fills_;
    barrier_fills_.clear();
    for (const Barrier& barrier : doc.scene().barriers) barrier_fills_.push_back(trapezoids({barrier.vertices}));
    barrier_fills_revision_ = doc.revision();
    return barrier_fills_;
}

const SensitivityCases& Derived::sensitivity(const Document& doc, bool may_work) {
    const bool fresh = sensitivity_revision_ == doc.revision();
    if (!fresh && may_work) {
        sensitivity_.groups = haulpath::sensitivity(doc.scene());
        sensitivity_.worked_out = true;
        sensitivity_revision_ = doc.revision();
    }
    sensitivity_.stale = sensitivity_revision_ != doc.revision();
    return sensitivity_;
}

}  // namespace haulpath::ui
