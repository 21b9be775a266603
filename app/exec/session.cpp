#include "app/exec/session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <ostream>
#include <thread>

#include "app/exec/analyze_report.hpp"
#include "app/exec/animate_render.hpp"
#include "app/exec/animation.hpp"
#include "app/exec/interrupt.hpp"
#include "app/exec/tying.hpp"
#include "core/diagram/bounds.hpp"
#include "app/exec/values.hpp"
#include "render/mesh_export.hpp"
#include "render/output_file.hpp"
#include "render/svg_export.hpp"
#include "render/video_writer.hpp"
#include "core/base/plural.hpp"

namespace knot::app {

namespace fs = std::filesystem;
using render::outputName;
using core::Error;
using core::Result;

Result<std::unique_ptr<render::Renderer>> environmentRenderer() { return render::Renderer::fromEnvironment(); }

std::string layoutName(const LayoutArgs& l) {
  return l.align ? "aligned" : core::layoutMethodName(l.layout.chosen());
}

const std::vector<std::string>& exportFormatNames() {
  static const std::vector<std::string> f = {"svg", "obj", "glb", "stl", "ply", "json"};
  return f;
}

std::optional<ExportFormat> exportFormatFromName(const std::string& name) {
  static const ExportFormat formats[] = {ExportFormat::Svg, ExportFormat::Obj, ExportFormat::Glb,
                                         ExportFormat::Stl, ExportFormat::Ply, ExportFormat::Json};
  const auto& names = exportFormatNames();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return formats[i];
  return std::nullopt;
}

std::optional<ExportFormat> exportFormatOfPath(const std::string& path) {
  std::string e = fs::path(path).extension().string();
  if (!e.empty() && e[0] == '.') e.erase(0, 1);
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return exportFormatFromName(e);
}


const std::vector<std::string>& queryNames() {
  static const std::vector<std::string> q = {
      "name",     "code",  "closed",   "crossings", "units",     "layout",   "segments", "vertices", "fingers",
      "bounds",   "used",  "quality",  "certified", "exterior",  "lift",     "view",     "size",     "camera",
      "aligned"};
  return q;
}

std::optional<Query> queryFromName(const std::string& name) {
  const auto& names = queryNames();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<Query>(i);
  return std::nullopt;
}

bool queryNeedsKnot(Query q) { return q != Query::View && q != Query::Size && q != Query::Camera; }

Result<std::shared_ptr<const core::KnotTable>> loadTable(const std::string& path,
                                                         const std::optional<std::string>& column) {
  core::KnotTableOptions options;
  if (column) options.column = *column;
  auto t = core::loadKnotTable(path, options);
  if (!t) return t.error().about(core::ErrorSubject::Table);
  return std::make_shared<const core::KnotTable>(std::move(t).value());
}

Result<core::ResolvedKnot> resolveKnotArgs(const KnotArgs& args, bool realizable) {
  core::BuildSpec spec;
  spec.knot = args.spec;
  if (args.table) {
    auto t = loadTable(*args.table, args.column);
    if (!t) return t.error();
    spec.knot.table = t.value();
  } else if (args.column) {
    return Error::input("a table column needs a table (--table FILE, or table= in a script)")
        .about(core::ErrorSubject::Table);
  }
  auto knot = core::resolveKnot(spec.knot);
  if (!knot) return knot.error();
  if (args.cutGiven && knot->name.empty() && !knot->code.closed && !args.spec.code)
    return Error::input("the cut applies to closed codes (DT, signed integers, PD codes) and names; '" +
                        shown(args.spec.text) + "' is an open code, cut already")
        .about(core::ErrorSubject::Cut);
  if (realizable)
    if (auto ok = core::checkRealizable(knot->code.open); !ok) return ok.error();
  return knot;
}

Session::Session(SessionOptions options) : options_(std::move(options)) {}
Session::~Session() = default;

Result<KnotArgs> withTableLoaded(const KnotArgs& args) {
  KnotArgs loaded = args;
  if (args.table) {
    auto t = loadTable(*args.table, args.column);
    if (!t) return t.error();
    loaded.spec.table = t.value();
    loaded.table.reset();
    loaded.column.reset();
  }
  return loaded;
}

Result<void> Session::setKnot(const KnotArgs& args) {
  auto loaded = withTableLoaded(args);
  if (!loaded) return loaded.error();
  auto knot = resolveKnotArgs(loaded.value(), true);
  if (!knot) return knot.error();
  knotArgs_ = loaded.value();
  knot_ = std::move(knot).value();
  built_.reset();
  return core::success();
}

void Session::setLayout(const LayoutArgs& layout) {
  layout_ = layout;
  // The paper construction's steps, for `print exterior` and the step figures.
  layout_.layout.keepTrace = true;
  built_.reset();
}

void Session::setLift(const core::LiftSpec& lift) {
  lift_ = lift;
  built_.reset();
}

core::BuildSpec Session::buildSpec() const {
  core::BuildSpec spec;
  spec.knot = knotArgs_.spec;
  spec.layout = layout_.layout;
  spec.align = layout_.align;
  spec.lift = lift_;
  return spec;
}

Result<void> Session::checkBuild() const {
  if (!knot_) return Error::input("this needs a knot first (e.g. knot overhand)");
  auto ok = core::checkSpec(buildSpec());
  if (!ok) return ok.error();
  return core::success();
}

Result<void> Session::checkImage() const {
  if (auto ok = checkImageBudget(scene_.width, scene_.height, scene_.samples); !ok) return ok.error();
  return render::checkSceneStep(scene_, layout_.step);
}

Result<void> Session::checkQuery(Query q) const {
  if (!queryNeedsKnot(q)) return core::success();
  if (!knot_)
    return Error::input("'print " + queryNames()[static_cast<std::size_t>(q)] + "' needs a knot first (e.g. knot overhand)");
  if (q == Query::Aligned && !layout_.align)
    return Error::input("'print aligned' needs 'layout aligned' (ALIGN, Algorithm 5)").about(core::ErrorSubject::Layout);
  return core::success();
}

Result<const core::BuildResult*> Session::build() {
  if (!knot_) return Error::input("this needs a knot first (e.g. knot overhand)");
  if (!built_) {
    auto b = core::build(buildSpec());
    if (!b) return b.error();
    built_ = std::move(b).value();
  }
  return &*built_;
}

Result<render::Renderer*> Session::renderer() {
  if (!renderer_) {
    auto r = options_.renderer();
    if (!r) return r.error().prefixed("cannot render: ");
    renderer_ = std::move(r).value();
  }
  return renderer_.get();
}

Result<render::Image> Session::image(const render::Camera* liftCamera) {
  if (auto ok = checkImage(); !ok) return ok.error();
  auto b = build();
  if (!b) return b.error();
  auto r = renderer();
  if (!r) return r.error();
  auto img = render::renderScene(**r, {**b, layout_.step}, scene_, liftCamera);
  if (!img) return img.error().userSide() ? img.error() : img.error().prefixed("cannot render: ");
  return img;
}

Result<render::Camera> Session::liftCamera() {
  auto b = build();
  if (!b) return b.error();
  const render::Scene s = render::buildScene({**b, layout_.step}, scene_, render::View::Lift);
  return render::sceneCamera(s, scene_, render::View::Lift,
                             double(render::liftViewWidth(scene_)) / render::pictureHeight(scene_));
}

std::string Session::outputPath(const std::string& path) const {
  fs::path p(path);
  if (p.is_relative()) p = fs::path(options_.outDir) / p;
  return p.lexically_normal().string();
}

Result<std::string> Session::prepareOutput(const std::string& path) const {
  if (path.empty()) return Error::input("the output file name is empty");
  if (render::isStandardOutput(path)) return path;  // "-": standard output, whatever the folder
  const std::string out = outputPath(path);
  if (auto ok = render::checkOutputTarget(out); !ok) return ok.error();
  if (auto ok = render::createParentFolders(out); !ok) return ok.error();
  return out;
}

namespace {

// The lower-case extension of a file name, without its dot.
std::string extensionOf(const std::string& path) {
  std::string e = fs::path(path).extension().string();
  if (!e.empty() && e[0] == '.') e.erase(0, 1);
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

}  // namespace

Result<Written> Session::writeImage(const std::string& path) {
  if (extensionOf(path) != "png" && !render::isStandardOutput(path))
    return Error::input("'" + shown(path) + "': images are written as PNG; the name must end in .png (SVG and meshes: export)");
  auto img = image();
  if (!img) return img.error();
  auto out = prepareOutput(path);
  if (!out) return out.error();
  if (auto ok = render::writePng(*img, *out); !ok) return ok.error();
  written_.push_back(*out);
  const core::BuildResult& b = *built_;
  return Written{*out, "wrote " + outputName(*out) + " (" + std::to_string(img->width) + "x" + std::to_string(img->height) +
                           ", view " + render::viewName(scene_.view) + ", " + b.diagram.method + " layout, " +
                           core::counted(b.diagram.code.crossingCount(), "crossing") + ")"};
}

Result<std::string> Session::analysisJson() {
  auto b = build();
  if (!b) return b.error();
  return analyzeJson(analyzeReport(**b)).dump() + "\n";
}

Result<Written> Session::exportFile(const ExportArgs& e) {
  auto b = build();
  if (!b) return b.error();
  const int k = (*b)->diagram.code.crossingCount();
  std::string detail;
  if (e.format == ExportFormat::Motion) {
    auto planned = planMotion(e.motion);
    if (!planned) return planned.error();
    return writeMotion(e.path, planned.value());
  }
  auto out = prepareOutput(e.path);
  if (!out) return out.error();
  if (e.format == ExportFormat::Svg) {
    const render::ViewOptions o = scene_.viewOptions(lift_.kind == core::LiftKind::Smooth);
    render::SvgOptions so;
    so.width = o.width;
    so.height = o.height;
    so.background = o.background;
    if (auto ok = render::writeDiagramSvg((*b)->diagram, o.diagramStyle, *out, so); !ok) return ok.error();
    detail = "SVG diagram, " + core::counted(k, "crossing");
  } else if (e.format == ExportFormat::Json) {
    auto json = analysisJson();
    if (!json) return json.error();
    if (auto ok = render::writeFileAtomic(*out, *json); !ok) return ok.error();
    detail = "the analysis as JSON";
  } else {
    // The format is the one asked for (a name's suffix, or --format for standard output).
    const render::MeshFormat format = e.format == ExportFormat::Obj   ? render::MeshFormat::Obj
                                      : e.format == ExportFormat::Glb ? render::MeshFormat::Glb
                                      : e.format == ExportFormat::Stl ? render::MeshFormat::Stl
                                                                      : render::MeshFormat::Ply;
    // Meshes are the rope and its fingers, at true heights unless a height scale is set.
    render::SceneSpec spec = scene_;
    spec.view = render::View::Lift;
    spec.parts[render::ScenePart::Grid] = false;
    spec.parts[render::ScenePart::Axes] = false;
    if (!spec.style.heightScale) spec.style.heightScale = 1;
    auto stats = render::exportMeshes(render::buildScene({**b, std::nullopt}, spec, render::View::Lift), *out,
                                      format);
    if (!stats) return stats.error();
    detail = std::to_string(stats->meshes) + " mesh" + (stats->meshes == 1 ? "" : "es") + ", " +
             std::to_string(stats->vertices) + " vertices, " + std::to_string(stats->faces) + " triangles";
  }
  written_.push_back(*out);
  return Written{*out, "wrote " + outputName(*out) + " (" + detail + ")"};
}

namespace {

// Rendering threads of an animation when the caller gave no number: KNOT_RENDER_THREADS
// (1 or 2), else two where the machine has two cores or more (docs/performance.md: one
// renderer leaves a sixth of two cores idle). Never more: a renderer has one twin
// (render::Renderer::parallelTwin).
Result<int> defaultRenderThreads() {
  const char* v = std::getenv("KNOT_RENDER_THREADS");
  if (!v || !*v) return std::thread::hardware_concurrency() >= 2 ? 2 : 1;
  if (std::strcmp(v, "1") == 0) return 1;
  if (std::strcmp(v, "2") == 0) return 2;
  return Error::input(std::string("KNOT_RENDER_THREADS: '") + v + "' is not 1 or 2 (the threads that render an animation)");
}

std::string fmt(double x, const char* spec = "%.4g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, spec, x);
  return buf;
}

std::string labels(const std::vector<int>& v) {
  std::string out;
  for (int c : v) out += (out.empty() ? "" : " ") + std::to_string(c);
  return out;
}

}  // namespace

Result<std::string> Session::query(Query q) {
  if (auto ok = checkQuery(q); !ok) return ok.error();
  const render::SceneSpec& spec = scene_;
  switch (q) {
    case Query::View: return render::viewName(spec.view);
    case Query::Size: return std::to_string(spec.width) + "x" + std::to_string(spec.height);
    case Query::Camera: {
      const render::ViewOptions o = spec.viewOptions(false);
      const render::SceneCamera& c = spec.camera;
      std::string s = "orbit=" + fmt(o.azimuthDeg) + " elevation=" + fmt(o.elevationDeg);
      if (c.distance) s += " distance=" + fmt(*c.distance);
      if (c.orthoHeight) s += " height=" + fmt(*c.orthoHeight);
      if (!c.distance && !c.orthoHeight) s += " fit";
      if (c.fov) s += " fov=" + fmt(*c.fov);
      s += o.projection == render::Projection::Orthographic ? " ortho" : " persp";
      return s;
    }
    default: break;
  }
  if (!knot_) return Error::input("this needs a knot first (e.g. knot overhand)");
  const core::GaussCode& code = knot_->code.open;
  switch (q) {
    case Query::Name: return knot_->name.empty() ? std::string("(code)") : knot_->name;
    case Query::Code: return code.toString();
    case Query::Closed: return code.closure().toString(core::Notation::Signed);
    case Query::Crossings: return std::to_string(code.crossingCount());
    case Query::Units: return std::to_string(code.knotUnits().size());
    default: break;
  }
  auto built = build();
  if (!built) return built.error();
  const core::BuildResult& b = **built;
  switch (q) {
    case Query::Layout: return b.diagram.method;
    case Query::Segments: return std::to_string(b.diagram.segmentCount());
    case Query::Vertices: return std::to_string(b.diagram.vertices.size());
    case Query::Fingers: return std::to_string(core::graspUse(b.diagram).fingers);
    case Query::Bounds: {
      const core::GraspBounds g = core::graspBounds(code.crossingCount());
      return "segments=" + std::to_string(g.segmentsLower) + ".." + std::to_string(g.segmentsUpper) +
             " fingers=" + std::to_string(g.fingersLower) + ".." + std::to_string(g.fingersUpper) +
             " fold_links=" + std::to_string(g.foldLinks) + " fold_fingers=" + std::to_string(g.foldFingers) +
             " sliding_fingers=" + std::to_string(g.slidingFingers);
    }
    case Query::Used: {
      const core::GraspUse u = core::graspUse(b.diagram);
      return "segments=" + std::to_string(u.segments) + " fingers=" + std::to_string(u.fingers) +
             " within_bounds=" + (u.segmentsWithinBounds && u.fingersWithinBounds ? "yes" : "no");
    }
    case Query::Quality:
      return "min_angle=" + fmt(b.diagram.quality.minCrossingAngleDeg, "%.1f") +
             " min_clearance=" + fmt(b.diagram.quality.minClearance);
    case Query::Certified:
      return std::string("diagram=") + (b.diagram.certified ? "yes" : "no") + " lift=" + (b.lift.certified ? "yes" : "no");
    case Query::Exterior: {
      // Algorithm 1 (paper §3.2): the exterior crossings, from the paper layout's trace.
      const core::PaperLayoutTrace trace = b.trace ? *b.trace : core::paperConstruction(code);
      if (trace.exteriorCrossings.empty())
        return Error::runtime("Algorithm 1 found no exterior crossings for this code" +
                              (trace.failure.empty() ? std::string() : ": " + trace.failure));
      return labels(trace.exteriorCrossings);
    }
    case Query::Lift: return b.lift.method + " " + std::to_string(b.lift.vertices.size()) + " vertices";
    case Query::Aligned: {
      if (!b.aligned) return Error::internal("Session::query(): the aligned layout has no ALIGN result");
      const core::AlignedDiagram& a = *b.aligned;
      std::string out = labels(a.aligned);
      out += " (" + a.method + ", " + std::to_string(a.segments) + " segments, Lemma 18: " +
             std::to_string(a.segmentBound) + ")";
      if (!a.unaligned.empty()) out += " left off: " + std::to_string(a.unaligned.size());
      return out;
    }
    default: break;
  }
  return Error::internal("Session::query(): no such query");
}

Result<MotionReport> Session::planMotion(const core::MotionSpec& spec) {
  if (!knot_) return Error::input("this needs a knot first (e.g. knot overhand)");
  core::BuildSpec b = buildSpec();
  auto planned = core::planMotionFor(b, spec);
  if (!planned) return planned.error();
  MotionReport r;
  r.built = std::move(planned).value();
  if (!layout_.layout.method && r.built.build.layout != core::kDefaultLayout) {
    // Why the default layout was not used.
    const std::string name = core::layoutMethodName(core::kDefaultLayout);
    bool planned = false, certified = false;
    for (const core::Attempt& a : r.built.attempts) {
      if (a.layout != core::kDefaultLayout) continue;
      planned = planned || a.motion.has_value();
      certified = certified || a.succeeded;
    }
    const std::string kept = spec.kind == core::MotionKind::FoldFixed ? "a fixed-finger fold keeps the layout with the fewest links"
                             : spec.kind == core::MotionKind::Untangle
                                 ? "on the " + name + " layout the untangle could only be pulled through"
                                 : "the motion on the " + name + " layout was not kept";
    // A fixed-finger fold stops certifying a layout once it cannot beat the fewest links
    // found (planMotionFor), so a planned default layout lost on links.
    const bool lost = certified || (planned && spec.kind == core::MotionKind::FoldFixed);
    r.fewerLinksKept = lost && spec.kind == core::MotionKind::FoldFixed;
    r.layoutNote = lost      ? kept
                   : planned ? "the motion on the " + name + " layout does not certify"
                             : "the " + name + " layout fails for this code";
  }
  return r;
}

Result<Written> Session::writeMotion(const std::string& path, const MotionReport& report) {
  if (extensionOf(path) != "json" && !render::isStandardOutput(path))
    return Error::input("'" + shown(path) + "': a motion is written as JSON; the name must end in .json");
  auto out = prepareOutput(path);
  if (!out) return out.error();
  if (auto ok = render::writeFileAtomic(*out, core::motionJson(report.built.planned).dump() + "\n"); !ok)
    return ok.error();
  written_.push_back(*out);
  return Written{*out, "wrote " + outputName(*out) + " (the certified motion)"};
}

core::CameraPose Session::startPose() const {
  const render::ViewOptions view = scene_.viewOptions(false);
  core::CameraPose start;
  start.azimuth = view.azimuthDeg;
  start.elevation = view.elevationDeg;
  if (scene_.camera.fov) start.fov = *scene_.camera.fov;
  start.distance = scene_.camera.distance.value_or(0);
  return start;
}

Result<void> Session::checkAnimate(const AnimateArgs& a) const {
  if (auto ok = checkImageBudget(scene_.width, scene_.height, scene_.samples); !ok) return ok.error();
  if (a.motionJson && extensionOf(*a.motionJson) != "json")
    return Error::input("'" + shown(*a.motionJson) + "': a motion is written as JSON; the name must end in .json");
  if (scene_.view != render::View::Lift)
    return Error::input("animate draws the lift view; say 'view lift' before it (view " + render::viewName(scene_.view) +
                        " is not animated)");
  if (a.outputs.empty()) return Error::input("animate needs an output (out.mp4, .gif, .webm or frames/%04d.png)");
  for (const std::string& o : a.outputs)
    if (auto kind = render::videoKindForPath(o); !kind) return kind.error();
  // Motion, parameters and frame range are checked before any layout or rendering.
  if (auto early = planAnimation(optionsForEarlyCheck(a.options), core::CameraPose{}); !early) return early.error();
  if (a.motionJson && !isTyingMotion(a.options.motion))
    return Error::input("the motion JSON needs a tying motion (fold-sliding, fold-fixed, weave, untangle)");
  // A tying motion draws the rope it certified, straight between its fingers.
  if (isTyingMotion(a.options.motion) && lift_.kind == core::LiftKind::Smooth)
    return Error::input("a tying motion draws the rope it certified, straight between its fingers; the smooth lift "
                        "(--smooth, 'lift smooth') is drawn by render and the camera motions only");
  return checkBuild();
}

namespace {

// The web size of a GIF written alone (a 640-pixel-wide frame of the spec's shape, 15
// fps) when neither size nor fps was given: the default 1280x720 at 30 fps makes a GIF of
// many megabytes. Returns the note to print, or nothing.
std::optional<std::string> webGifSize(const AnimateArgs& a, render::SceneSpec& scene, AnimateOptions& options) {
  if (a.outputs.empty()) return std::nullopt;
  for (const std::string& o : a.outputs) {
    auto kind = render::videoKindForPath(o);
    if (!kind || *kind != render::VideoKind::Gif) return std::nullopt;
  }
  if (scene.sizeGiven && options.fpsGiven) return std::nullopt;
  std::string what;
  if (!scene.sizeGiven && scene.width > kWebGifWidth) {
    const int h = std::max(2, int(std::lround(double(kWebGifWidth) * scene.height / scene.width / 2)) * 2);
    scene.height = h;
    scene.width = kWebGifWidth;
    what = std::to_string(scene.width) + "x" + std::to_string(scene.height);
  }
  if (!options.fpsGiven && options.fps > kWebGifFps) {
    options.fps = kWebGifFps;
    what += (what.empty() ? "" : ", ") + std::string("15 fps");
  }
  if (what.empty()) return std::nullopt;
  return "note: a GIF alone is written at web size (" + what + "); --size and --fps (size, fps= in scripts) choose others";
}

}  // namespace

Result<Session::PreparedAnimation> Session::prepareAnimation(AnimateArgs a) {
  if (auto ok = checkAnimate(a); !ok) return ok.error();
  if (a.renderThreads <= 0) {
    auto n = defaultRenderThreads();
    if (!n) return n.error();
    a.renderThreads = *n;
  }
  const bool tying = isTyingMotion(a.options.motion);
  auto built = build();
  if (!built) return built.error();
  PreparedAnimation prepared;
  std::vector<std::string>& lines = prepared.lines;
  // The spec this animation draws: a GIF alone at web size, depth cues on for tying.
  render::SceneSpec spec = scene_;
  if (auto note = webGifSize(a, spec, a.options)) lines.push_back(*note);
  if (tying && !spec.style.shadows) spec.style.shadows = true;
  render::ViewOptions view = spec.viewOptions(lift_.kind == core::LiftKind::Smooth);
  render::Scene scene = render::buildScene({**built, layout_.step}, spec, render::View::Lift);
  core::CameraPose start = startPose();
  start.distance = core::CameraPose{}.distance;
  // A tying motion is planned and certified before any frame is drawn.
  std::shared_ptr<TyingSetup> setup;
  if (tying) {
    auto kind = core::parseMotionKind(a.options.motion);
    if (!kind) return kind.error();
    auto planned = planMotion({*kind, a.options.fps});
    if (!planned) return planned.error();
    a.options.subject = knotSubject(planned->built.build.knot);
    setup = std::make_shared<TyingSetup>(prepareTying(std::move(planned->built.planned), view));
    a.options.tying = setup->motion;
    if (!spec.camera.azimuth) start.azimuth = tyingAzimuth(*setup->motion, start.azimuth);
    if (!spec.camera.elevation) start.elevation = kTyingElevation;
  }
  AnimationLook look;
  look.settings.width = view.width;
  look.settings.height = view.height;
  look.settings.background = view.background;
  look.settings.samples = view.samples;
  look.projection = view.projection;
  look.captions = a.captions;
  look.title = spec.title;
  // The bands take their share of the frame first: the camera is fitted to the picture.
  // Only the keyframes count here, so camera keys whose distance waits for the fitting
  // get a stand-in.
  AnimateOptions captionsOnly = a.options;
  for (core::CameraKey& k : captionsOnly.cameraKeys)
    if (!(k.pose.distance > 0)) k.pose.distance = 1;
  auto early = planAnimation(captionsOnly, start);
  if (!early) return early.error();
  auto bands = frameBands(early->timeline, look);
  if (!bands) return bands.error();
  const double aspect = double(view.width) / bands->pictureHeight;
  auto plan = planForScene(a.options, setup ? setup->bounds : scene, start, aspect);
  if (!plan) return plan.error();
  AnimationJob& job = prepared.job;
  job.timeline = plan->timeline;
  job.range = plan->range;
  for (const std::string& o : a.outputs) {
    auto out = prepareOutput(o);
    if (!out) return out.error();
    job.outputs.push_back(*out);
  }
  if (a.motionJson) {
    auto out = prepareOutput(*a.motionJson);
    if (!out) return out.error();
    prepared.motionJson = *out;
  }
  job.video.width = view.width;
  job.video.height = view.height;
  job.video.h264Crf = a.crf;
  job.video.standardOutputKind = a.standardOutputKind;
  if (!a.preset.empty()) job.video.h264Preset = a.preset;
  job.progress = a.progress;
  job.overlapEncoding = a.overlapEncoding;
  auto r = renderer();
  if (!r) return r.error();
  auto shared = std::make_shared<const render::Scene>(std::move(scene));
  auto sourceFor = [plan = *plan, setup, shared, view, look](render::Renderer& with) {
    return setup ? tyingFrames(with, plan, *setup, view, look) : renderedFrames(with, shared, plan, look);
  };
  prepared.frames = sourceFor(**r);
  prepared.setup = setup;
  // A second rendering thread draws with the renderer's twin (render::Renderer::
  // parallelTwin: the same pixels on the other GL back end's screen); where there is none,
  // its maker fails in that thread and this thread renders every frame.
  job.renderThreads = std::clamp(a.renderThreads, 1, 2);
  if (job.renderThreads > 1) {
    // The twin opens its screen in its own thread, after this returns: with no rasterizer
    // threads of its own (render::TwinRasterizerThreads; the first renderer's screen is
    // open already and keeps its threads). Set here, before any thread of the job starts.
    prepared.twinThreads = std::make_shared<const render::TwinRasterizerThreads>();
    prepared.moreFrames = [primary = *r, sourceFor]() -> Result<FrameSource> {
      auto made = primary->parallelTwin();
      if (!made) return made.error();
      // Both destroyed in the thread that used them, the source first (members go in
      // reverse order).
      struct Owned {
        std::unique_ptr<render::Renderer> renderer;
        FrameSource source;
      };
      auto owned = std::make_shared<Owned>();
      owned->renderer = std::move(made).value();
      owned->source = sourceFor(*owned->renderer);
      return FrameSource([owned](const core::FrameTime& ft) { return owned->source(ft); });
    };
  }
  return prepared;
}

Result<std::vector<std::string>> Session::animate(AnimateArgs a, std::ostream& progressOut) {
  auto prepared = prepareAnimation(std::move(a));
  if (!prepared) return prepared.error();
  std::vector<std::string> lines = std::move(prepared->lines);
  const std::shared_ptr<const TyingSetup>& setup = prepared->setup;
  const std::optional<std::string>& motionJson = prepared->motionJson;
  InterruptGuard guard;
  auto report = runAnimation(prepared->job, prepared->frames, progressOut, prepared->moreFrames);
  if (!report) return report.error();
  if (setup) lines.push_back(setup->summary);
  written_.insert(written_.end(), report->files.begin(), report->files.end());
  if (setup && motionJson) {
    // The motion every frame was drawn from, as certified (docs/json.md).
    if (auto ok = render::writeFileAtomic(*motionJson, core::motionJson(setup->planned).dump() + "\n"); !ok)
      return ok.error();
    written_.push_back(*motionJson);
  }
  lines.insert(lines.end(), report->summary.begin(), report->summary.end());
  if (setup && motionJson) lines.push_back("wrote " + outputName(*motionJson) + " (the certified motion)");
  return lines;
}

Result<GoldenResult> Session::checkGolden(GoldenRequest rq) {
  auto img = image();
  if (!img) return img.error();
  auto r = renderer();
  if (!r) return r.error();
  const render::RendererInfo& info = (*r)->info();
  rq.sidecar.glRenderer = info.glRenderer;
  rq.sidecar.glVersion = info.glVersion;
  rq.sidecar.backend = info.backend;
  rq.sidecar.width = img->width;
  rq.sidecar.height = img->height;
  rq.sidecar.msaa = scene_.samples;
  rq.sidecar.knotbench = KNOTBENCH_VERSION;
  return app::checkGolden(*img, rq);
}

}  // namespace knot::app
