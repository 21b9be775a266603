#pragma once
// What to build from a knot, as plain data: which knot (name or code, notation, cut,
// table), which layout, ALIGN or not, which lift, and which tying motion. The front ends
// (scripts and the command line) decode their arguments into these structs, and
// core/pipeline/pipeline.hpp builds them; the defaults here are every command's.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/codes/knot_table.hpp"
#include "core/diagram/layout_balanced.hpp"
#include "core/diagram/layout_compact.hpp"
#include "core/diagram/layout_paper.hpp"
#include "core/motion/motion.hpp"

namespace knot::core {

// How the knot's text is read.
enum class KnotNotation {
  Auto,   // a catalog or table name, or a code in any notation (docs/notation.md)
  Gauss,  // an open-string Gauss code in the paper's, O/U or signed notation
  DT,     // a Dowker–Thistlethwaite code
};

// Which knot.
struct KnotSpec {
  std::string text;                          // a name or a code
  // The open code itself, when the caller has one (a generated code): then `text` is not
  // read, and the cut applies to the code's closure.
  std::optional<GaussCode> code;
  KnotNotation notation = KnotNotation::Auto;
  std::size_t cut = 0;                       // closed codes: cut just before this pass
  std::shared_ptr<const KnotTable> table;    // a user table whose names are looked up first
};

// The straight-line layouts (docs/diagrams.md).
enum class LayoutMethod {
  Balanced,  // the planar embedding drawn with relaxed, readable straight segments
  Paper,     // the paper's construction: Algorithms 1–3 and Lemma 9
  Compact,   // the balanced drawing within 2k − 1 segments (Lemma 9's bound), readable
  Minimal,   // a search for fewer segments than 2k − 1 (k ≤ 10), towards Lemma 4's bound
};

// "balanced", "paper", "compact" or "minimal".
const char* layoutMethodName(LayoutMethod m);
// The method called `name`, if any.
std::optional<LayoutMethod> layoutMethodFromName(std::string_view name);
// Every layout's name, in documentation order.
const std::vector<std::string>& layoutMethodNames();

// The layout every command uses when none is given.
constexpr LayoutMethod kDefaultLayout = LayoutMethod::Balanced;

// How the diagram is laid out.
struct LayoutSpec {
  // The method; unset means kDefaultLayout, and lets a tying motion that does not
  // certify on it try the next of motionOrder (pipeline.hpp, planMotionFor).
  std::optional<LayoutMethod> method;
  // Without a method, the layouts a tying motion tries, in order: the default first.
  std::vector<LayoutMethod> motionOrder = {kDefaultLayout, LayoutMethod::Paper};
  BalancedOptions balanced;   // balanced only
  PaperLayoutOptions paper;   // paper only
  CompactOptions compact;     // compact (and minimal, which starts from it)
  bool keepTrace = false;     // paper: keep the construction's steps (Figs. 3, 5, 6)

  LayoutMethod chosen() const { return method.value_or(kDefaultLayout); }
};

// ALIGN (Algorithm 5) on top of the layout: the diagram built is the aligned one.
struct AlignSpec {
  int sequence = 0;      // which weaving sequence of the better end (0 = the first)
  bool readable = true;  // AlignOptions::readable: spread out for reading
};

// How the diagram is lifted to 3D (paper §3.3).
enum class LiftKind {
  Polygonal,  // Theorem 11's chain, z = ±1 at the passes
  Smooth,     // a smooth rope for rendering, heights blended between the passes
};

// "polygonal" or "smooth".
const char* liftKindName(LiftKind k);
std::optional<LiftKind> liftKindFromName(std::string_view name);

// Which lift.
struct LiftSpec {
  LiftKind kind = LiftKind::Polygonal;
  int samples = 8;  // smooth: pieces per segment
};

// Everything a diagram and its lift are built from.
struct BuildSpec {
  KnotSpec knot;
  LayoutSpec layout;
  std::optional<AlignSpec> align;
  LiftSpec lift;
};

// A tying motion to plan (paper §4–§6).
struct MotionSpec {
  MotionKind kind = MotionKind::FoldSliding;
  double fps = 30;  // the certificate's frame rate: it checks at least every frame
};

}  // namespace knot::core
