#include "app/lang/commands.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace knot::app {

namespace {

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

KnotCommand decodeKnot(ParamDict& p) {
  KnotCommand k;
  const std::string kind = p.takeOneOf({"gauss", "dt"});
  if (kind == "gauss") k.args.spec.notation = core::KnotNotation::Gauss;
  if (kind == "dt") k.args.spec.notation = core::KnotNotation::DT;
  const char* what = kind.empty() ? "a catalog name or a code: knot overhand, knot gauss \"1+ 2- 3+ 1- 2+ 3-\""
                                  : "the code, quoted: knot gauss \"1+ 2- 3+ 1- 2+ 3-\"";
  k.spec = p.requirePositional(what);
  if (k.spec.isNumber()) {
    // A lone number is a one-entry code; keep its text.
    k.spec = Value::makeString(k.spec.toString(), k.spec.loc);
  }
  if (k.spec.text.empty()) throw ScriptError(k.spec.loc, "the knot's name or code is empty");
  k.args.spec.text = k.spec.text;
  k.cutLoc = k.tableLoc = k.spec.loc;
  if (const Value* c = p.find("cut")) k.cutLoc = c->loc;
  k.args.spec.cut = static_cast<std::size_t>(p.getInt("cut", 0, 0, 1000000));
  if (const Value* t = p.find("table")) {
    k.tableLoc = t->loc;
    k.args.table = ParamDict::asText(*t, "the table of 'knot'");
  }
  k.args.column = p.findString("column");
  if (k.args.column && !k.args.table)
    throw ScriptError(p.find("column")->loc, "option 'column' of 'knot' needs table=\"FILE\"");
  p.finish();
  return k;
}

void throwKnotError(const core::Error& e, const KnotCommand& k) {
  if (e.subject == core::ErrorSubject::Cut) throwCoreError(e, k.cutLoc);
  if (e.subject == core::ErrorSubject::Table) throwCoreError(e, k.tableLoc);
  throwCoreError(e, k.spec);
}

const std::vector<std::string>& paperSteps() {
  static const std::vector<std::string> s = {"exterior", "interior", "final"};
  return s;
}

LayoutCommand decodeLayout(ParamDict& p) {
  LayoutCommand c;
  c.loc = p.loc();
  LayoutArgs& a = c.args;
  const Value& m =
      p.requirePositional("a method: layout balanced, layout paper, layout compact, layout minimal or layout aligned");
  static const std::vector<std::string> methods = {"balanced", "paper", "compact", "minimal", "aligned"};
  const std::string method = ParamDict::asEnum(m, "the layout method", methods);
  if (method == "aligned") {
    // ALIGN (Algorithm 5, paper §5.4) of a weaving sequence of the better end (Algorithm 4).
    a.layout.method = core::layoutMethodFromName(p.getEnum("from", core::layoutMethodNames(), "balanced"));
    a.align = core::AlignSpec{static_cast<int>(p.findInt("sequence", 1, 1000000).value_or(1) - 1), true};
  } else if (method == "paper") {
    a.layout.method = core::LayoutMethod::Paper;
    if (p.getEnum("rerouting", {"tight", "loose"}, "tight") == "loose") a.layout.paper.rerouting = core::PaperRerouting::Loose;
    if (auto step = p.findEnum("step", paperSteps())) {
      render::ConstructionStep s = render::ConstructionStep::Final;
      render::parseConstructionStep(*step, s);
      a.step = s;
    }
  } else if (method == "compact" || method == "minimal") {
    a.layout.method = method == "compact" ? core::LayoutMethod::Compact : core::LayoutMethod::Minimal;
  } else {
    a.layout.method = core::LayoutMethod::Balanced;
    if (auto relax = p.findInt("relax", 0, 100000)) a.layout.balanced.relaxIterations = static_cast<int>(*relax);
    if (auto bends = p.findBool("bends")) a.layout.balanced.removeBends = *bends;
    if (auto tail = p.findNumber("tail")) {
      if (*tail <= 0) throw ScriptError(p.find("tail")->loc, "option 'tail' of 'layout' must be positive");
      a.layout.balanced.tailLength = *tail;
    }
  }
  p.finish();
  return c;
}

LiftCommand decodeLift(ParamDict& p) {
  LiftCommand c;
  c.loc = p.loc();
  if (const Value* m = p.nextPositional())
    c.spec.kind = *core::liftKindFromName(ParamDict::asEnum(*m, "the lift method", {"polygonal", "smooth"}));
  if (c.spec.kind == core::LiftKind::Smooth)
    if (auto samples = p.findInt("samples", 1, 256)) c.spec.samples = static_cast<int>(*samples);
  p.finish();
  return c;
}

const std::vector<std::string>& viewNames() {
  static const std::vector<std::string> v = {"diagram", "lift", "both", "top"};
  return v;
}

render::View decodeView(ParamDict& p) {
  const Value& v = p.requirePositional("a view: diagram, lift, both or top");
  const std::string name = ParamDict::asEnum(v, "the view", viewNames());
  p.finish();
  return render::parseView(name).value();
}

std::vector<render::ScenePart> decodeParts(ParamDict& p) {
  std::vector<Value> vals = p.takeAllPositionals();
  if (vals.empty())
    throw ScriptError(p.loc(), "'" + p.command() + "' needs at least one part: " + joined(render::scenePartNames()));
  std::vector<render::ScenePart> out;
  for (const Value& v : vals)
    out.push_back(*render::scenePartFromName(ParamDict::asEnum(v, "a part to " + p.command(), render::scenePartNames())));
  p.finish();
  return out;
}

CameraArgs decodeCamera(ParamDict& p) {
  CameraArgs c;
  c.reset = p.takeWord("reset");
  c.fit = p.takeWord("fit");
  const std::string proj = p.takeOneOf({"ortho", "persp"});
  if (!proj.empty()) c.set.projection = proj == "ortho" ? render::Projection::Orthographic : render::Projection::Perspective;
  c.set.azimuth = p.findNumber("orbit");
  c.set.elevation = p.findNumber("elevation");
  if (c.set.elevation && (*c.set.elevation < -90 || *c.set.elevation > 90))
    throw ScriptError(p.find("elevation")->loc, "option 'elevation' of 'camera' must be in -90..90 degrees");
  c.set.distance = p.findNumber("distance");
  if (c.set.distance && *c.set.distance <= 0)
    throw ScriptError(p.find("distance")->loc, "option 'distance' of 'camera' must be positive");
  c.set.fov = p.findNumber("fov");
  if (c.set.fov && (*c.set.fov <= 1 || *c.set.fov >= 170))
    throw ScriptError(p.find("fov")->loc, "option 'fov' of 'camera' must be between 1 and 170 degrees");
  c.set.orthoHeight = p.findNumber("height");
  if (c.set.orthoHeight && *c.set.orthoHeight <= 0)
    throw ScriptError(p.find("height")->loc, "option 'height' of 'camera' must be positive");
  if (c.fit && (c.set.distance || c.set.orthoHeight))
    throw ScriptError(p.loc(), "'camera fit' frames the scene itself: give either fit or distance/height");
  p.finish();
  return c;
}

void applyCamera(render::SceneCamera& camera, const CameraArgs& c) {
  if (c.reset) camera = render::SceneCamera{};
  auto set = [](std::optional<double>& dst, const std::optional<double>& src) {
    if (src) dst = src;
  };
  set(camera.azimuth, c.set.azimuth);
  set(camera.elevation, c.set.elevation);
  set(camera.fov, c.set.fov);
  if (c.set.projection) camera.projection = c.set.projection;
  if (c.fit) {
    camera.distance.reset();
    camera.orthoHeight.reset();
  }
  set(camera.distance, c.set.distance);
  set(camera.orthoHeight, c.set.orthoHeight);
}

const std::vector<std::string>& styleColourNames() {
  static const std::vector<std::string> n = {"background", "rope",     "start",  "end",
                                             "diagram",    "exterior", "labels", "fingers"};
  return n;
}

const std::vector<std::string>& styleNumberNames() {
  static const std::vector<std::string> n = {"radius", "stroke", "label_size", "finger_size", "gap", "height_scale"};
  return n;
}

render::SceneStyle decodeStyle(ParamDict& p) {
  render::SceneStyle s;
  std::optional<render::Color>* colours[] = {&s.background, &s.rope,     &s.start,  &s.end,
                                             &s.diagram,    &s.exterior, &s.labels, &s.fingers};
  for (std::size_t i = 0; i < styleColourNames().size(); ++i)
    if (auto c = p.findColour(styleColourNames()[i])) *colours[i] = *c;
  std::optional<double>* numbers[] = {&s.radius, &s.stroke, &s.labelSize, &s.fingerSize, &s.gap, &s.heightScale};
  for (std::size_t i = 0; i < styleNumberNames().size(); ++i) {
    const std::string& name = styleNumberNames()[i];
    if (auto d = p.findNumber(name)) {
      if (*d <= 0) throw ScriptError(p.find(name)->loc, "option '" + name + "' of 'style' must be positive");
      if (name == "label_size")
        if (auto ok = checkLabelSize(*d); !ok) throw ScriptError(p.find(name)->loc, ok.error().message);
      *numbers[i] = *d;
    }
  }
  if (auto shape = p.findEnum("finger_shape", {"fingertip", "sphere"}))
    s.fingerShape = *shape == "sphere" ? render::FingerShape::Sphere : render::FingerShape::Fingertip;
  s.gradient = p.findBool("gradient");
  p.finish();
  if (s.empty()) throw ScriptError(p.loc(), "'style' needs at least one option, e.g. style rope=#c8553d radius=0.03");
  return s;
}

ImageSize decodeSize(ParamDict& p) {
  const Value& a = p.requirePositional("a size: size 1280x720 or size 1280 720");
  auto side = [](const Value& v, const std::string& what) {
    return static_cast<int>(ParamDict::asInt(v, what, 1, kMaxImageSide));
  };
  ImageSize s;
  if (a.isText()) {
    // 1280x720 is one word.
    auto parsed = parseImageSize(a.text);
    if (!parsed) throw ScriptError(a.loc, parsed.error().message);
    s = parsed.value();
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
    const std::string t = ParamDict::asEnum(v, "msaa", {"off", "on"});
    n = t == "on" ? 4 : 1;
  } else {
    auto checked = checkSamples(ParamDict::asInt(v, "msaa", 0, 16));
    if (!checked) throw ScriptError(v.loc, checked.error().message);
    n = checked.value();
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

ExportCommand decodeExport(ParamDict& p) {
  ExportCommand c;
  ExportArgs& e = c.args;
  if (p.takeWord("motion")) {
    static const std::vector<std::string> kinds = {"fold-sliding", "fold-fixed", "weave", "untangle"};
    const std::string kind = p.takeOneOf(kinds);
    if (kind.empty())
      throw ScriptError(p.loc(), "'export motion' needs a motion: export motion fold-sliding \"m.json\" (" +
                                     joined(kinds) + ")");
    e.motion.kind = core::parseMotionKind(kind).value();
    OutputArgs o = filePositional(p, "a file name: export motion fold-sliding \"m.json\"");
    e.path = o.path;
    c.loc = o.loc;
    e.format = ExportFormat::Motion;
    if (lowerExtension(e.path) != "json")
      throw ScriptError(o.loc, "the file name '" + e.path + "' does not end in .json");
    if (auto fps = p.findNumber("fps")) {
      auto checked = checkFps(*fps);
      if (!checked) throw ScriptError(p.find("fps")->loc, checked.error().message);
      e.motion.fps = *fps;
    }
    p.finish();
    return c;
  }
  const std::string format = p.takeOneOf(exportFormatNames());
  OutputArgs o = filePositional(p, "a file name: export svg \"diagram.svg\"");
  e.path = o.path;
  c.loc = o.loc;
  const std::string ext = lowerExtension(e.path);
  if (format.empty()) {
    auto f = exportFormatOfPath(e.path);
    if (!f)
      throw ScriptError(o.loc, "cannot tell the export format from '" + e.path + "': name one of " +
                                   joined(exportFormatNames()) + " (export glb \"rope.glb\")");
    e.format = *f;
  } else if (ext != format) {
    throw ScriptError(o.loc, "the file name '" + e.path + "' does not end in ." + format);
  } else {
    e.format = *exportFormatFromName(format);
  }
  p.finish();
  return c;
}

std::vector<PrintItem> decodePrint(ParamDict& p) {
  std::vector<Value> vals = p.takeAllPositionals();
  if (vals.empty()) throw ScriptError(p.loc(), "'print' needs something to print: print crossings, print \"text\"");
  std::vector<PrintItem> out;
  for (const Value& v : vals) {
    PrintItem it;
    it.loc = v.loc;
    if (v.type == Value::Type::Word && v.literal) {  // a word from a variable prints as text
      it.query = queryFromName(ParamDict::asEnum(v, "the value to print", queryNames()));
    } else {
      it.text = v.toString();
    }
    out.push_back(it);
  }
  p.finish();
  return out;
}

ExpectArgs decodeExpect(ParamDict& p) {
  ExpectArgs e;
  e.loc = p.loc();
  if (p.positionalCount() == 0) {
    // expect segments=15 exterior="1 4 5 6 7"
    for (const std::string& name : p.optionNames()) {
      const Value* v = p.find(name);
      const auto q = queryFromName(name);
      if (!q)
        throw ScriptError(v->loc, "'expect " + name + "=…' names no value that print knows" +
                                      didYouMean(name, queryNames()));
      e.values.push_back({*q, name, v->toString(), v->loc});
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

void throwSessionError(const core::Error& e, const SourceLoc& loc, const SettingLocations& settings,
                       const Session& session) {
  const bool input = e.kind == core::ErrorKind::Input;
  SourceLoc at = loc;
  if (input && e.subject == core::ErrorSubject::Layout && settings.layout.valid()) at = settings.layout;
  if (input && e.subject == core::ErrorSubject::Lift && settings.lift.valid()) at = settings.lift;
  const bool built = e.subject == core::ErrorSubject::Layout || e.subject == core::ErrorSubject::Lift ||
                     e.kind == core::ErrorKind::Internal || e.kind == core::ErrorKind::Refused;
  Diagnostic d{e.userSide() ? DiagnosticKind::Script : DiagnosticKind::Runtime, at, e.message, {}};
  if (built && session.hasKnot()) {
    d.notes.emplace_back(settings.knot, "the knot was chosen here");
    if (settings.layout.valid())
      d.notes.emplace_back(settings.layout, "the " + layoutName(session.layout()) + " layout was chosen here");
    if (settings.lift.valid())
      d.notes.emplace_back(settings.lift, std::string("the ") + core::liftKindName(session.lift().kind) + " lift was chosen here");
  }
  throw ScriptError(d);
}

std::string expectName(const ExpectArgs& e) {
  if (!e.golden.empty()) return e.golden;
  std::string name;
  for (const auto& v : e.values) {
    const bool quote = v.expected.empty() || v.expected.find(' ') != std::string::npos;
    name += (name.empty() ? "" : " ") + v.name + "=" + (quote ? "\"" + v.expected + "\"" : v.expected);
  }
  return name;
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
