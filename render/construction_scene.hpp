#pragma once
// The paper layout's construction drawn step by step, for the paper's Figs. 3, 5 and 6:
// the exterior crossings on the unit circle (Algorithms 1 and 2), the crossings V joined
// to them on the circle of radius 1/2 (Algorithm 3), and the straight-line diagram with
// one vertex per pass before Lemma 9's rerouting.

#include <string>

#include "core/diagram/layout_paper.hpp"
#include "render/scene.hpp"

namespace knot::render {

// The construction steps that can be drawn, in order.
enum class ConstructionStep {
  Exterior,  // Fig. 3: exterior crossings placed and joined where adjacent in the code
  Interior,  // Fig. 5: + the crossings V on smaller circles, joined to their anchors
  Final,     // Fig. 6: the straight-line diagram, one vertex per pass (2k − 1 segments)
};

// Parses "exterior", "interior" or "final".
bool parseConstructionStep(const std::string& name, ConstructionStep& step);

// A flat scene (z = 0, seen from above) of the construction up to `step`. `code` is the
// normalised code the trace was made for; `style` gives colours, label size and stroke.
// Throws nothing; an incomplete trace draws what it has.
Scene constructionScene(const core::PaperLayoutTrace& trace, const core::GaussCode& code,
                                ConstructionStep step, const DiagramStyle& style);

}  // namespace knot::render
