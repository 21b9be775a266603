#pragma once
// The target interface of the command language: one method per command (pbrt-v4's
// ParserTarget model). The Interpreter executes commands; the CheckTarget only
// validates them. A later `animate` command adds one method here and one entry to
// scriptCommands(); its timeline plugs into the Interpreter.

#include <string>
#include <vector>

#include "app/lang/param_dict.hpp"

namespace knot::app {

// Receives the commands of a script, with their arguments in a ParamDict. Methods read
// what they need, call ParamDict::finish() before acting, and throw ScriptError.
class ScriptTarget {
 public:
  virtual ~ScriptTarget() = default;

  // knot NAME | knot gauss "CODE" | knot dt "CODE" [cut=N]: the knot to work on.
  virtual void knot(ParamDict& p) = 0;
  // layout balanced|paper|compact|minimal [...]: how the diagram is drawn.
  virtual void layout(ParamDict& p) = 0;
  // lift polygonal|smooth [...]: how the diagram is lifted to 3D.
  virtual void lift(ParamDict& p) = 0;
  // view diagram|lift|both|top: what an image shows.
  virtual void view(ParamDict& p) = 0;
  // show PART…: turns parts on (diagram, rope, fingers, labels, cells, grid, axes, …).
  virtual void show(ParamDict& p) = 0;
  // hide PART…: turns parts off.
  virtual void hide(ParamDict& p) = 0;
  // camera [orbit=…] [elevation=…] [distance=…] [fit] [ortho|persp] …
  virtual void camera(ParamDict& p) = 0;
  // style [rope=COLOUR] [radius=…] [background=COLOUR] …
  virtual void style(ParamDict& p) = 0;
  // size WxH: the image size.
  virtual void size(ParamDict& p) = 0;
  // msaa N|off: multisample anti-aliasing.
  virtual void msaa(ParamDict& p) = 0;
  // render "file.png": renders the scene to a PNG.
  virtual void render(ParamDict& p) = 0;
  // export [svg|obj|glb|stl|ply|json] "file": writes the scene in another format.
  virtual void exportScene(ParamDict& p) = 0;
  // print ITEM…: analysis values (crossings, segments, bounds, …) or text.
  virtual void print(ParamDict& p) = 0;
  // expect golden "name.png" [tolerance=…]: compares a render with a golden frame.
  virtual void expect(ParamDict& p) = 0;
  // animate MOTION "out.mp4"... [frames=N|A-B] [fps=F] [duration=S] …: renders an animation.
  virtual void animate(ParamDict& p) = 0;
  // camkey TIME [orbit=…] [elevation=…] [distance=…] [fov=…]: a camera key for `animate keys`.
  virtual void camkey(ParamDict& p) = 0;
  // keyframe TIME "NAME" [caption="…"] [hold=S]: a named keyframe shown as a caption.
  virtual void keyframe(ParamDict& p) = 0;
};

// One command of the language, for dispatch, "did you mean" and help.
struct CommandInfo {
  const char* name;
  void (ScriptTarget::*method)(ParamDict&);
  const char* usage;    // one line: "camera [orbit=DEG] …"
  const char* summary;  // one line: what it does
  bool changesScene;    // the REPL re-renders its preview after it
  bool keepsTemplates = false;  // string arguments keep their %d (frame templates, filled per frame)
};

// Every command, in documentation order (docs/language.md).
const std::vector<CommandInfo>& scriptCommands();

// The command called `name`, or nullptr.
const CommandInfo* findScriptCommand(const std::string& name);

// Names of the commands and keywords, for "did you mean".
std::vector<std::string> scriptCommandNames();

}  // namespace knot::app
