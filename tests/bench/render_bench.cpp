// Frame time of the off-screen renderer at 1280×720 with 4× MSAA: the double-coin lift
// (8_18, the paper's §3.2 example) as a shaded rope with a fingertip at every grasp vertex,
// against a floor: a minimal OSMesa program that draws the very same triangles with the
// same shaders and MSAA, from buffers uploaded once, and reads the pixels back. And the
// cost of the depth cues: a frame of the double coin's weave with and without shadows
// (and the outline), as a ratio. And the parts of the double coin's shadowed lift frame with
// fingertips, each left out in turn through the options a user has.
// Run: build/tests/bench/render_bench  (figures in docs/performance.md)

#include <GL/osmesa.h>
#include <benchmark/benchmark.h>

#include <chrono>
#include <iostream>

#include "bench/bench_cpu.hpp"
#include "bench/bench_main.hpp"
#include "core/pipeline/pipeline.hpp"
#include "render/camera.hpp"
#include "render/embedded_shaders.hpp"
#include "render/gl_functions.hpp"
#include "render/motion_view.hpp"
#include "render/renderer.hpp"
#include "render/views.hpp"

namespace {

using namespace knot;

constexpr int kWidth = 1280, kHeight = 720;

// The scene of the benchmark: the double-coin lift view (no grid, so both programs draw
// only triangles of the mesh shader).
struct Setup {
  render::Scene scene;
  render::Camera camera;
  std::string layout;
};

const Setup& setup() {
  static const Setup s = [] {
    Setup out;
    core::BuildSpec spec;
    spec.knot.text = "double-coin";
    auto built = core::build(spec);
    if (!built) throw std::runtime_error(built.error().message);
    out.layout = core::layoutMethodName(built->layout);
    const core::Lift& lift = built->lift;
    render::ViewOptions o;
    o.width = kWidth;
    o.height = kHeight;
    o.grid = false;
    out.scene = render::liftScene(lift, o);
    out.camera = render::liftCamera(out.scene, o, double(kWidth) / kHeight);
    return out;
  }();
  return s;
}

void BM_RendererDoubleCoinLift(benchmark::State& state) {
  auto r = render::Renderer::create();
  if (!r) {
    state.SkipWithError(r.error().message.c_str());
    return;
  }
  render::RenderSettings rs;
  rs.width = kWidth;
  rs.height = kHeight;
  rs.samples = 4;
  const Setup& s = setup();
  std::size_t triangles = 0;
  const auto meshes = render::frameMeshes(s.scene, s.camera, kWidth, kHeight);
  for (const auto& m : meshes.value()) triangles += m.mesh.triangleCount();
  (void)(*r)->render(s.scene, s.camera, rs);  // first frame: shader and driver warm-up
  for (auto _ : state) {
    auto img = (*r)->render(s.scene, s.camera, rs);
    benchmark::DoNotOptimize(img);
  }
  state.counters["triangles"] = double(triangles);
  state.SetLabel(s.layout + " layout, " + (*r)->info().glRenderer);
}

// The floor: one OSMesa context, a 4× MSAA FBO, the mesh program, static buffers holding
// the frame's triangles, one draw per mesh, a blit, glFinish, the pixels.
void BM_FloorMinimalOsmesa(benchmark::State& state) {
  const int attrs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                       OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attrs, nullptr);
  std::vector<std::uint8_t> buffer(std::size_t(kWidth) * kHeight * 4);
  if (!ctx || !OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, kWidth, kHeight)) {
    state.SkipWithError("no OSMesa context");
    return;
  }
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  render::GlFunctions gl;
  gl.load([](const char* n) { return reinterpret_cast<void*>(OSMesaGetProcAddress(n)); });
  const Setup& s = setup();
  const auto meshes = render::frameMeshes(s.scene, s.camera, kWidth, kHeight).value();

  // Program. The mesh shaders #include shadow_lib.glsl, which is spliced in as the
  // renderer does (without it the program does not link and nothing would be drawn).
  auto shader = [&](GLenum type, const std::string& file) {
    std::string src = render::embeddedShader(file);
    const std::string directive = "#include \"";
    for (std::size_t at = src.find(directive); at != std::string::npos; at = src.find(directive, at)) {
      const std::size_t close = src.find('"', at + directive.size());
      const std::string text = render::embeddedShader(src.substr(at + directive.size(), close - at - directive.size()));
      src.replace(at, close + 1 - at, text);
      at += text.size();
    }
    const char* p = src.c_str();
    GLuint sh = gl.CreateShader(type);
    gl.ShaderSource(sh, 1, &p, nullptr);
    gl.CompileShader(sh);
    return sh;
  };
  const GLuint prog = gl.CreateProgram();
  gl.AttachShader(prog, shader(GL_VERTEX_SHADER, "mesh.vert"));
  gl.AttachShader(prog, shader(GL_FRAGMENT_SHADER, "mesh.frag"));
  gl.LinkProgram(prog);
  GLint linked = 0;
  gl.GetProgramiv(prog, GL_LINK_STATUS, &linked);
  if (!linked) {
    state.SkipWithError("the floor's mesh program does not link");
    return;
  }
  gl.UseProgram(prog);
  const Eigen::Matrix4d view = s.camera.viewMatrix();
  // Same depth range as the renderer: it does not change the work.
  const Eigen::Matrix4f v = view.cast<float>();
  const Eigen::Matrix4f p = s.camera.projectionMatrix(double(kWidth) / kHeight, 10.0).cast<float>();
  const Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
  const Eigen::Matrix3f nm = view.topLeftCorner<3, 3>().cast<float>();
  auto loc = [&](const char* n) { return gl.GetUniformLocation(prog, n); };
  gl.UniformMatrix4fv(loc("u_model"), 1, GL_FALSE, model.data());
  gl.UniformMatrix4fv(loc("u_view"), 1, GL_FALSE, v.data());
  gl.UniformMatrix4fv(loc("u_projection"), 1, GL_FALSE, p.data());
  gl.UniformMatrix3fv(loc("u_normalMatrix"), 1, GL_FALSE, nm.data());
  gl.Uniform1i(loc("u_lit"), 1);
  gl.Uniform1i(loc("u_orthographic"), 0);
  const Eigen::Vector3d key = s.scene.lights.key.direction.normalized(), rim = s.scene.lights.rim.direction.normalized();
  gl.Uniform3f(loc("u_keyDirection"), float(key.x()), float(key.y()), float(key.z()));
  gl.Uniform3f(loc("u_keyColor"), 1, 1, 1);
  gl.Uniform3f(loc("u_rimDirection"), float(rim.x()), float(rim.y()), float(rim.z()));
  gl.Uniform3f(loc("u_rimColor"), 0.87f, 0.91f, 1.0f);
  gl.Uniform1f(loc("u_ambient"), 0.28f);
  gl.Uniform1f(loc("u_diffuse"), 0.72f);
  gl.Uniform1f(loc("u_specular"), 0.3f);
  gl.Uniform1f(loc("u_shininess"), 40);
  gl.Uniform1f(loc("u_rim"), 0.45f);

  // Static buffers, uploaded once.
  struct Draw {
    GLuint vao;
    GLsizei count;
  };
  std::vector<Draw> draws;
  std::size_t triangles = 0;
  for (const auto& m : meshes) {
    std::vector<float> data;
    for (std::size_t i = 0; i < m.mesh.positions.size(); ++i) {
      const auto& q = m.mesh.positions[i];
      const auto& n = m.mesh.normals[i];
      const auto& c = m.mesh.colors[i];
      data.insert(data.end(), {q.x(), q.y(), q.z(), n.x(), n.y(), n.z(), c.r, c.g, c.b, c.a});
    }
    GLuint vao = 0, vbo = 0, ebo = 0;
    gl.GenVertexArrays(1, &vao);
    gl.BindVertexArray(vao);
    gl.GenBuffers(1, &vbo);
    gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
    for (int a = 0; a < 3; ++a) {
      gl.EnableVertexAttribArray(GLuint(a));
      gl.VertexAttribPointer(GLuint(a), a == 2 ? 4 : 3, GL_FLOAT, GL_FALSE, 10 * sizeof(float),
                             reinterpret_cast<const void*>(std::uintptr_t(a * 3) * sizeof(float)));
    }
    gl.GenBuffers(1, &ebo);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m.mesh.indices.size() * 4), m.mesh.indices.data(), GL_STATIC_DRAW);
    draws.push_back({vao, GLsizei(m.mesh.indices.size())});
    triangles += m.mesh.triangleCount();
  }

  // 4× MSAA target.
  GLuint fbo = 0, rb[2] = {0, 0};
  gl.GenRenderbuffers(2, rb);
  gl.BindRenderbuffer(GL_RENDERBUFFER, rb[0]);
  gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, kWidth, kHeight);
  gl.BindRenderbuffer(GL_RENDERBUFFER, rb[1]);
  gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH_COMPONENT24, kWidth, kHeight);
  gl.GenFramebuffers(1, &fbo);
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
  gl.Enable(GL_DEPTH_TEST);
  std::vector<std::uint8_t> pixels(buffer.size());
  auto frame = [&] {
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.Viewport(0, 0, kWidth, kHeight);
    gl.ClearColor(1, 1, 1, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (const Draw& d : draws) {
      gl.BindVertexArray(d.vao);
      gl.DrawElements(GL_TRIANGLES, d.count, GL_UNSIGNED_INT, nullptr);
    }
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    gl.BlitFramebuffer(0, 0, kWidth, kHeight, 0, 0, kWidth, kHeight, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl.Finish();
    pixels = buffer;
  };
  frame();  // warm-up
  for (auto _ : state) {
    frame();
    benchmark::DoNotOptimize(pixels.data());
  }
  state.counters["triangles"] = double(triangles);
  OSMesaDestroyContext(ctx);
}

// The depth cues' cost: the middle frame of the double coin's weave (the paper's code, as
// `make demo` weaves it: rope, fingers, posts and the grid) drawn plain, with shadows (the
// default of tying animations), and with shadows and the outline, each timed on its own
// within every iteration; the counters give each frame's time and the ratios.
void BM_DepthCuesWeaveFrame(benchmark::State& state) {
  auto r = render::Renderer::create();
  if (!r) {
    state.SkipWithError(r.error().message.c_str());
    return;
  }
  core::BuildSpec spec;
  spec.knot.text = "double-coin-paper";
  auto planned = core::planMotionFor(spec, core::MotionSpec{core::MotionKind::Weave, 30});
  if (!planned) {
    state.SkipWithError(planned.error().message.c_str());
    return;
  }
  const core::Motion& motion = planned->planned.motion;
  const render::MotionStage stage = render::motionStage(motion);
  const core::MotionState st = motion.at(motion.duration() / 2);
  render::RenderSettings rs;
  rs.width = kWidth;
  rs.height = kHeight;
  rs.samples = 4;
  std::vector<render::Scene> scenes;
  for (int cue = 0; cue < 3; ++cue) {
    render::ViewOptions o;
    o.width = kWidth;
    o.height = kHeight;
    o.shadows = cue >= 1;
    o.outline = cue == 2;
    scenes.push_back(render::motionScene(st, stage, o));
  }
  render::Camera cam;
  cam.elevationDeg = 30;
  cam = render::fitToScene(cam, scenes[0], double(kWidth) / kHeight);
  for (const render::Scene& sc : scenes) (void)(*r)->render(sc, cam, rs);  // warm-up
  double ms[3] = {0, 0, 0};
  for (auto _ : state) {
    for (int cue = 0; cue < 3; ++cue) {
      const auto t0 = std::chrono::steady_clock::now();
      auto img = (*r)->render(scenes[std::size_t(cue)], cam, rs);
      benchmark::DoNotOptimize(img);
      ms[cue] += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    }
  }
  const double n = double(state.iterations());
  state.counters["plain_ms"] = ms[0] / n;
  state.counters["shadows_ms"] = ms[1] / n;
  state.counters["outline_ms"] = ms[2] / n;
  state.counters["shadows_ratio"] = ms[1] / ms[0];
  state.counters["shadows_outline_ratio"] = ms[2] / ms[0];
  state.SetLabel("double-coin-paper weave, middle frame, " + (*r)->info().glRenderer);
}

// The double coin's lift view at 1280x720 from its still camera (shadows, a fingertip at
// every grasp vertex, the grid, 4x MSAA), and the same frame with one part left out, through
// the options a user has (--no-shadows, --no-fingers, --no-grid, --samples 1): each variant
// timed on its own within every iteration, as wall and process CPU per frame, and the
// CPU ratio to the full frame.
void BM_LiftFrameParts(benchmark::State& state) {
  auto r = render::Renderer::create();
  if (!r) {
    state.SkipWithError(r.error().message.c_str());
    return;
  }
  auto built = core::build([] {
    core::BuildSpec spec;
    spec.knot.text = "double-coin";
    return spec;
  }());
  if (!built) {
    state.SkipWithError(built.error().message.c_str());
    return;
  }
  struct Variant {
    const char* name;
    bool shadows, fingers, grid;
    int samples;
  };
  static const Variant variants[] = {{"full", true, true, true, 4},         {"no_shadows", false, true, true, 4},
                                     {"no_fingers", true, false, true, 4},  {"no_grid", true, true, false, 4},
                                     {"one_sample", true, true, true, 1},   {"plain_one_sample", false, true, true, 1}};
  constexpr int kVariants = int(std::size(variants));
  std::vector<render::Scene> scenes;
  std::vector<render::RenderSettings> settings;
  render::Camera camera;
  for (const Variant& v : variants) {
    render::ViewOptions o;
    o.width = kWidth;
    o.height = kHeight;
    o.shadows = v.shadows;
    o.fingers = v.fingers;
    o.grid = v.grid;
    scenes.push_back(render::liftScene(built->lift, o));
    if (scenes.size() == 1) camera = render::liftCamera(scenes[0], o, double(kWidth) / kHeight);
    render::RenderSettings rs;
    rs.width = kWidth;
    rs.height = kHeight;
    rs.samples = v.samples;
    settings.push_back(rs);
  }
  for (int i = 0; i < kVariants; ++i) (void)(*r)->render(scenes[std::size_t(i)], camera, settings[std::size_t(i)]);
  double wall[kVariants] = {}, cpu[kVariants] = {};
  for (auto _ : state) {
    for (int i = 0; i < kVariants; ++i) {
      const double c0 = bench::processCpuSeconds();  // every thread: llvmpipe's do most of it
      const auto t0 = std::chrono::steady_clock::now();
      auto img = (*r)->render(scenes[std::size_t(i)], camera, settings[std::size_t(i)]);
      benchmark::DoNotOptimize(img);
      wall[i] += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      cpu[i] += 1e3 * (bench::processCpuSeconds() - c0);
    }
  }
  const double n = double(state.iterations());
  for (int i = 0; i < kVariants; ++i) {
    const std::string name = variants[i].name;
    state.counters[name + "_cpu_ms"] = cpu[i] / n;
    state.counters[name + "_ms"] = wall[i] / n;
    if (i > 0) state.counters[name + "_cpu_ratio"] = cpu[i] / cpu[0];
  }
  state.SetLabel("double-coin lift, 1280x720, " + (*r)->info().glRenderer);
}

BENCHMARK(BM_RendererDoubleCoinLift)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_LiftFrameParts)->Unit(benchmark::kMillisecond)->MinTime(5.0)->UseRealTime();
BENCHMARK(BM_DepthCuesWeaveFrame)->Unit(benchmark::kMillisecond)->MinTime(5.0);
BENCHMARK(BM_FloorMinimalOsmesa)->Unit(benchmark::kMillisecond)->MinTime(3.0);

}  // namespace

KNOT_BENCHMARK_MAIN()
