#include "app/lang/script_target.hpp"

namespace knot::app {

const std::vector<CommandInfo>& scriptCommands() {
  static const std::vector<CommandInfo> list = {
      {"knot", &ScriptTarget::knot, "knot NAME | gauss \"CODE\" | dt \"CODE\" [cut=N]",
       "choose the knot: a catalog name or a code", true},
      {"layout", &ScriptTarget::layout, "layout balanced [relax=N] [bends=on|off] [tail=L] | paper [rerouting=tight|loose] [step=...] | compact | minimal | aligned [from=M] [sequence=N]", "choose how the diagram is drawn", true},
      {"lift", &ScriptTarget::lift, "lift polygonal | smooth [samples=N]", "choose how the diagram is lifted to 3D",
       true},
      {"view", &ScriptTarget::view, "view diagram|lift|both|top", "choose what an image shows", true},
      {"show", &ScriptTarget::show, "show PART...", "show parts: diagram rope fingers labels cells grid axes ...",
       true},
      {"hide", &ScriptTarget::hide, "hide PART...", "hide parts of the scene", true},
      {"camera", &ScriptTarget::camera,
       "camera [orbit=DEG] [elevation=DEG] [distance=D] [fov=DEG] [fit] [ortho|persp] [reset]",
       "place the camera", true},
      {"style", &ScriptTarget::style,
       "style [rope=COLOUR] [radius=R] [background=COLOUR] [diagram=COLOUR] [gradient=on|off] ...",
       "set colours, widths and the rope radius", true},
      {"size", &ScriptTarget::size, "size WxH | size W H", "set the image size in pixels", true},
      {"msaa", &ScriptTarget::msaa, "msaa 0|2|4|off", "set multisample anti-aliasing", true},
      {"render", &ScriptTarget::render, "render \"FILE.png\"", "render the scene to a PNG", false},
      {"export", &ScriptTarget::exportScene, "export [svg|obj|glb|stl|ply|json] \"FILE\"",
       "write the diagram, the rope mesh or the analysis", false},
      {"print", &ScriptTarget::print, "print ITEM... (crossings segments bounds code ... or text)",
       "print analysis values or text", false},
      {"expect", &ScriptTarget::expect, "expect golden \"NAME.png\" [tolerance=default|strict|exact] ...",
       "compare a render with a golden frame", false},
      {"animate", &ScriptTarget::animate,
       "animate MOTION \"OUT\"... [frames=N|A-B] [fps=F] [duration=S] [easing=E] [angle=DEG] ...",
       "render an animation to MP4, GIF, WebM or PNG frames (docs/animation.md)", false, true},
      {"camkey", &ScriptTarget::camkey, "camkey TIME [orbit=DEG] [elevation=DEG] [distance=D] [fov=DEG] | clear",
       "add a key-framed camera pose for 'animate keys'", false},
      {"keyframe", &ScriptTarget::keyframe, "keyframe TIME \"NAME\" [caption=\"TEXT\"] [hold=S] | clear",
       "add a named keyframe, shown as a caption by 'animate'", false},
  };
  return list;
}

const CommandInfo* findScriptCommand(const std::string& name) {
  for (const CommandInfo& c : scriptCommands())
    if (name == c.name) return &c;
  return nullptr;
}

std::vector<std::string> scriptCommandNames() {
  std::vector<std::string> out = {"set", "for", "include"};
  for (const CommandInfo& c : scriptCommands()) out.push_back(c.name);
  return out;
}

}  // namespace knot::app
