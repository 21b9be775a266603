#include "app/lang/commands.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace knot::app {

namespace {

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// A file name argument: text, not empty.
OutputArgs filePositional(ParamDict& p, const std::string& what) {
  const Value& v = p.requirePositional(what);
  OutputArgs o;
  o.path = ParamDict::asText(v, "the file name of '" + p.command() + "'");
  o.loc = v.loc;
  if (o.path.empty()) throw ScriptError(v.loc, "the file name of '" + p.command() + "' is empty");
  return o;
}

std::string lowerExtension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  if (!e.empty() && e[0] == '.') e.erase(0, 1);
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

}  // namespace

KnotArgs decodeKnot(ParamDict& p) {
  KnotArgs k;
  const std::string kind = p.takeOneOf({"gauss", "dt"});
  if (kind == "gauss") k.kind = KnotArgs::Kind::Gauss;
  if (kind == "dt") k.kind = KnotArgs::Kind::DT;
  const char* what = k.kind == KnotArgs::Kind::Auto ? "a catalog name or a code: knot overhand, knot gauss \"1+ 2- 3+ 1- 2+ 3-\""
                                                    : "the code, quoted: knot gauss \"1+ 2- 3+ 1- 2+ 3-\"";
  k.spec = p.requirePositional(what);
  if (k.spec.isNumber()) {
    // A lone number is a one-entry code; keep its text.
    k.spec = Value::makeString(k.spec.toString(), k.spec.loc);
  }
  if (k.spec.text.empty()) throw ScriptError(k.spec.loc, "the knot's name or code is empty");
  k.cutLoc = k.spec.loc;
  if (const Value* c = p.find("cut")) k.cutLoc = c->loc;
  k.cut = static_cast<std::size_t>(p.getInt("cut", 0, 0, 1000000));
  p.finish();
  return k;
}

core::ResolvedKnot resolveKnotArgs(const KnotArgs& k) {
  const std::string& text = k.spec.text;
  auto cutOf = [&](const core::ClosedGaussCode& closed) {
    if (k.cut >= closed.size())
      throw ScriptError(k.cutLoc, "cut point " + std::to_string(k.cut) + " is out of range 0.." +
                                        std::to_string(closed.size() - 1));
    return closed.cut(k.cut);
  };
  if (k.kind == KnotArgs::Kind::Auto) {
    auto r = core::resolveKnot(text, k.cut);
    if (!r && r.error().subject == core::ErrorSubject::Cut) throwCoreError(r.error(), k.cutLoc);
    if (!r) throwCoreError(r.error(), k.spec);
    return r.value();
  }
  core::ResolvedKnot out;
  if (k.kind == KnotArgs::Kind::DT) {
    auto closed = core::parseDTCode(text);
    if (!closed) throwCoreError(closed.error(), k.spec);
    out.code.format = core::CodeFormat::DT;
    out.code.closed = closed.value();
    out.code.open = cutOf(closed.value());
    return out;
  }
  auto open = core::parseGaussCode(text);
  if (!open) throwCoreError(open.error(), k.spec);
  out.code.format = core::CodeFormat::Paper;
  out.code.open = open.value().normalized();
  if (k.cut != 0) out.code.open = cutOf(out.code.open.closure());
  return out;
}

const std::vector<std::string>& layoutMethods() {
  static const std::vector<std::string> m = {"balanced", "paper"};
  return m;
}

const std::vector<std::string>& paperSteps() {
  static const std::vector<std::string> s = {"exterior", "interior", "final"};
  return s;
}

LayoutArgs decodeLayout(ParamDict& p) {
  LayoutArgs a;
  a.loc = p.loc();
  const Value& m = p.requirePositional("a method: layout balanced, layout paper or layout aligned");
  static const std::vector<std::string> methods = {"balanced", "paper", "aligned"};
  a.method = ParamDict::asEnum(m, "the layout method", methods);
  if (a.method == "aligned") {
    // ALIGN (Algorithm 5, paper §5.4) of a weaving sequence of the better end (Algorithm 4).
    a.from = p.getEnum("from", layoutMethods(), "balanced");
    a.sequence = p.findInt("sequence", 1, 1000000).value_or(1);
  } else if (a.method == "paper") {
    a.looseRerouting = p.getEnum("rerouting", {"tight", "loose"}, "tight") == "loose";
    a.step = p.findEnum("step", paperSteps());
  } else {
    a.relax = p.findInt("relax", 0, 100000);
    a.removeBends = p.findBool("bends");
    a.tail = p.findNumber("tail");
    if (a.tail && *a.tail <= 0) throw ScriptError(p.find("tail")->loc, "option 'tail' of 'layout' must be positive");
  }
  p.finish();
  return a;
}

LiftArgs decodeLift(ParamDict& p) {
  LiftArgs a;
  a.loc = p.loc();
  if (const Value* m = p.nextPositional()) a.method = ParamDict::asEnum(*m, "the lift method", {"polygonal", "smooth"});
  if (a.method == "smooth") a.samples = p.findInt("samples", 1, 256);
  p.finish();
  return a;
}

const std::vector<std::string>& viewNames() {
  static const std::vector<std::string> v = {"diagram", "lift", "both", "top"};
  return v;
}

std::string decodeView(ParamDict& p) {
  const Value& v = p.requirePositional("a view: diagram, lift, both or top");
  std::string name = ParamDict::asEnum(v, "the view", viewNames());
  p.finish();
  return name;
}

const std::vector<std::string>& sceneParts() {
  static const std::vector<std::string> parts = {"diagram", "rope",     "fingers", "labels",  "cells",
                                                 "grid",    "axes",     "exterior", "ends",   "vertices",
                                                 "dragline"};
  return parts;
}

std::vector<std::string> decodeParts(ParamDict& p) {
  std::vector<Value> vals = p.takeAllPositionals();
  if (vals.empty())
    throw ScriptError(p.loc(), "'" + p.command() + "' needs at least one part: " + joined(sceneParts()));
  std::vector<std::string> out;
  for (const Value& v : vals) out.push_back(ParamDict::asEnum(v, "a part to " + p.command(), sceneParts()));
  p.finish();
  return out;
}

CameraArgs decodeCamera(ParamDict& p) {
  CameraArgs c;
  c.reset = p.takeWord("reset");
  c.fit = p.takeWord("fit");
  std::string proj = p.takeOneOf({"ortho", "persp"});
  if (!proj.empty()) c.ortho = proj == "ortho";
  c.orbit = p.findNumber("orbit");
  c.elevation = p.findNumber("elevation");
  if (c.elevation && (*c.elevation < -90 || *c.elevation > 90))
    throw ScriptError(p.find("elevation")->loc, "option 'elevation' of 'camera' must be in -90..90 degrees");
  c.distance = p.findNumber("distance");
  if (c.distance && *c.distance <= 0)
    throw ScriptError(p.find("distance")->loc, "option 'distance' of 'camera' must be positive");
  c.fov = p.findNumber("fov");
  if (c.fov && (*c.fov <= 1 || *c.fov >= 170))
    throw ScriptError(p.find("fov")->loc, "option 'fov' of 'camera' must be between 1 and 170 degrees");
  c.height = p.findNumber("height");
  if (c.height && *c.height <= 0)
    throw ScriptError(p.find("height")->loc, "option 'height' of 'camera' must be positive");
  if (c.fit && (c.distance || c.height))
    throw ScriptError(p.loc(), "'camera fit' frames the scene itself: give either fit or distance/height");
  p.finish();
  return c;
}

const std::vector<std::string>& styleColourNames() {
  static const std::vector<std::string> n = {"background", "rope",     "start",  "end",
                                             "diagram",    "exterior", "labels", "fingers"};
  return n;
}

const std::vector<std::string>& styleNumberNames() {
  static const std::vector<std::string> n = {"radius", "stroke", "label_size", "finger_size", "gap"};
  return n;
}

StyleArgs decodeStyle(ParamDict& p) {
  StyleArgs s;
  for (const std::string& name : styleColourNames())
    if (auto c = p.findColour(name)) s.colours[name] = *c;
  for (const std::string& name : styleNumberNames()) {
    if (auto d = p.findNumber(name)) {
      if (*d <= 0) throw ScriptError(p.find(name)->loc, "option '" + name + "' of 'style' must be positive");
      s.numbers[name] = *d;
    }
  }
  s.fingerShape = p.findEnum("finger_shape", {"fingertip", "sphere"});
  s.gradient = p.findBool("gradient");
  p.finish();
  if (s.colours.empty() && s.numbers.empty() && !s.fingerShape && !s.gradient)
    throw ScriptError(p.loc(), "'style' needs at least one option, e.g. style rope=#c8553d radius=0.03");
  return s;
}

SizeArgs decodeSize(ParamDict& p) {
  SizeArgs s;
  const Value& a = p.requirePositional("a size: size 1280x720 or size 1280 720");
  auto side = [](const Value& v, const std::string& what) {
    return static_cast<int>(ParamDict::asInt(v, what, 1, kMaxImageSide));
  };
  if (a.isText()) {
    // 1280x720 is one word.
    std::size_t x = a.text.find('x');
    auto digits = [](const std::string& t) {
      return !t.empty() && std::all_of(t.begin(), t.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
    };
    if (x == std::string::npos || !digits(a.text.substr(0, x)) || !digits(a.text.substr(x + 1)))
      throw ScriptError(a.loc, "the size must be WIDTHxHEIGHT, e.g. 1280x720, not '" + a.text + "'");
    long w = std::stol(a.text.substr(0, std::min<std::size_t>(x, 9)));
    long h = std::stol(a.text.substr(x + 1, 9));
    s.width = side(Value::makeNumber(static_cast<double>(w), a.loc), "the width");
    s.height = side(Value::makeNumber(static_cast<double>(h), a.loc), "the height");
  } else {
    s.width = side(a, "the width");
    const Value& b = p.requirePositional("a height after the width: size 1280 720");
    s.height = side(b, "the height");
  }
  p.finish();
  return s;
}

int decodeMsaa(ParamDict& p) {
  const Value& v = p.requirePositional("a sample count: msaa 4, or msaa off");
  int n = 0;
  if (v.isText()) {
    std::string t = ParamDict::asEnum(v, "msaa", {"off", "on"});
    n = t == "on" ? 4 : 1;
  } else {
    n = static_cast<int>(ParamDict::asInt(v, "msaa", 0, 16));
    if (n == 0) n = 1;
    if (n != 1 && n != 2 && n != 4 && n != 8 && n != 16)
      throw ScriptError(v.loc, "msaa takes 0 or 1 (off), 2, 4, 8 or 16 samples, not " + std::to_string(n));
  }
  p.finish();
  return n;
}

OutputArgs decodeRender(ParamDict& p) {
  OutputArgs o = filePositional(p, "a file name: render \"out.png\"");
  if (lowerExtension(o.path) != "png")
    throw ScriptError(o.loc, "'render' writes PNG files; the name must end in .png (for meshes and SVG use 'export')");
  p.finish();
  return o;
}

const std::vector<std::string>& exportFormats() {
  static const std::vector<std::string> f = {"svg", "obj", "glb", "stl", "ply", "json"};
  return f;
}

ExportArgs decodeExport(ParamDict& p) {
  ExportArgs e;
  if (p.takeWord("motion")) {
    static const std::vector<std::string> kinds = {"fold-sliding", "fold-fixed", "weave", "untangle"};
    e.motion = p.takeOneOf(kinds);
    if (e.motion.empty())
      throw ScriptError(p.loc(), "'export motion' needs a motion: export motion fold-sliding \"m.json\" (" +
                                     joined(kinds) + ")");
    OutputArgs o = filePositional(p, "a file name: export motion fold-sliding \"m.json\"");
    e.path = o.path;
    e.loc = o.loc;
    e.format = "json";
    if (lowerExtension(e.path) != "json")
      throw ScriptError(o.loc, "the file name '" + e.path + "' does not end in .json");
    if (auto fps = p.findNumber("fps")) {
      if (!(*fps > 0) || *fps > 1000) throw ScriptError(p.find("fps")->loc, "fps must be between 0 and 1000");
      e.fps = *fps;
    }
    p.finish();
    return e;
  }
  e.format = p.takeOneOf(exportFormats());
  OutputArgs o = filePositional(p, "a file name: export svg \"diagram.svg\"");
  e.path = o.path;
  e.loc = o.loc;
  const std::string ext = lowerExtension(e.path);
  if (e.format.empty()) {
    if (!contains(exportFormats(), ext))
      throw ScriptError(o.loc, "cannot tell the export format from '" + e.path + "': name one of " +
                                   joined(exportFormats()) + " (export glb \"rope.glb\")");
    e.format = ext;
  } else if (ext != e.format) {
    throw ScriptError(o.loc, "the file name '" + e.path + "' does not end in ." + e.format);
  }
  p.finish();
  return e;
}

const std::vector<std::string>& printQueries() {
  static const std::vector<std::string> q = {
      "name",     "code",  "closed",   "crossings", "units",     "layout",   "segments", "vertices", "fingers",
      "bounds",   "used",  "quality",  "certified", "exterior",  "lift",     "view",     "size",     "camera",
      "aligned"};
  return q;
}

bool queryNeedsKnot(const std::string& query) { return query != "view" && query != "size" && query != "camera"; }

std::vector<PrintItem> decodePrint(ParamDict& p) {
  std::vector<Value> vals = p.takeAllPositionals();
  if (vals.empty()) throw ScriptError(p.loc(), "'print' needs something to print: print crossings, print \"text\"");
  std::vector<PrintItem> out;
  for (const Value& v : vals) {
    PrintItem it;
    it.loc = v.loc;
    if (v.type == Value::Type::Word && v.literal) {  // a word from a variable prints as text
      it.query = true;
      it.name = ParamDict::asEnum(v, "the value to print", printQueries());
    } else {
      it.name = v.toString();
    }
    out.push_back(it);
  }
  p.finish();
  return out;
}

const std::vector<std::string>& tolerancePresetNames() {
  static const std::vector<std::string> n = {"exact", "strict", "default"};
  return n;
}

std::optional<Tolerance> tolerancePreset(const std::string& name) {
  Tolerance t;
  t.preset = name;
  if (name == "exact") {
    t.channelDelta = 0;
    t.maxPixels = 0;
    t.maxRatio = 0;
  } else if (name == "strict") {
    t.channelDelta = 1;
    t.maxPixels = 0;
    t.maxRatio = 0;
  } else if (name != "default") {
    return std::nullopt;
  }
  return t;
}

ExpectArgs decodeExpect(ParamDict& p) {
  ExpectArgs e;
  e.loc = p.loc();
  if (p.positionalCount() == 0) {
    // expect segments=15 exterior="1 4 5 6 7"
    for (const std::string& name : p.optionNames()) {
      const Value* v = p.find(name);
      if (std::find(printQueries().begin(), printQueries().end(), name) == printQueries().end())
        throw ScriptError(v->loc, "'expect " + name + "=…' names no value that print knows" +
                                      didYouMean(name, printQueries()));
      e.values.push_back({name, v->toString(), v->loc});
    }
    if (e.values.empty())
      throw ScriptError(p.loc(), "'expect' needs golden \"name.png\" or values to check, e.g. expect segments=15");
    p.finish();
    return e;
  }
  const Value& what = p.requirePositional("what to expect: expect golden \"name.png\"");
  ParamDict::asEnum(what, "'expect'", {"golden"});
  OutputArgs o = filePositional(p, "a golden file name: expect golden \"name.png\"");
  if (lowerExtension(o.path) != "png") throw ScriptError(o.loc, "a golden frame is a .png file");
  e.golden = o.path;
  e.loc = o.loc;
  if (auto preset = p.findEnum("tolerance", tolerancePresetNames())) e.tolerance = *tolerancePreset(*preset);
  if (auto c = p.findInt("channel", 0, 255)) e.tolerance.channelDelta = static_cast<int>(*c);
  if (auto n = p.findInt("pixels", 0, 1000000000)) e.tolerance.maxPixels = static_cast<std::size_t>(*n);
  if (auto r = p.findNumber("ratio")) {
    if (*r < 0 || *r > 1) throw ScriptError(p.find("ratio")->loc, "option 'ratio' of 'expect' must be in 0..1");
    e.tolerance.maxRatio = *r;
  }
  p.finish();
  return e;
}

void SceneSettings::apply(const CameraArgs& c) {
  if (c.reset) camera = CameraArgs{};
  auto set = [](std::optional<double>& dst, const std::optional<double>& src) {
    if (src) dst = src;
  };
  set(camera.orbit, c.orbit);
  set(camera.elevation, c.elevation);
  set(camera.fov, c.fov);
  if (c.ortho) camera.ortho = c.ortho;
  if (c.fit) {
    camera.distance.reset();
    camera.height.reset();
  }
  set(camera.distance, c.distance);
  set(camera.height, c.height);
}

void SceneSettings::apply(const StyleArgs& s) {
  for (const auto& [k, v] : s.colours) style.colours[k] = v;
  for (const auto& [k, v] : s.numbers) style.numbers[k] = v;
  if (s.fingerShape) style.fingerShape = s.fingerShape;
  if (s.gradient) style.gradient = s.gradient;
  // A plain rope colour means no gradient, unless gradient was asked for in the same breath.
  if (s.colours.count("rope") && !s.gradient) style.gradient = false;
}

bool SceneSettings::shown(const std::string& part, bool def) const {
  auto it = parts.find(part);
  return it == parts.end() ? def : it->second;
}

void throwCoreError(const core::Error& e, const SourceLoc& loc, const std::string& prefix) {
  DiagnosticKind kind = e.userSide() ? DiagnosticKind::Script : DiagnosticKind::Runtime;
  throw ScriptError(loc, prefix + e.message, kind);
}

void throwCoreError(const core::Error& e, const Value& v, const std::string& prefix) {
  SourceLoc at = v.loc;
  if (e.offset && v.literal && v.type == Value::Type::String && *e.offset < v.text.size()) {
    // Point into the quoted text: one column past the opening quote.
    at.col += 1 + static_cast<int>(*e.offset);
    at.offset += 1 + *e.offset;
    at.length = std::max<std::size_t>(e.length, 1);
  }
  throwCoreError(e, at, prefix);
}

}  // namespace knot::app
