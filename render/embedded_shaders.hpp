#pragma once
// GLSL sources from shaders/, embedded at build time (cmake/embed_files.cmake).

#include <string>

namespace knot::render {

// The text of shaders/<name> (e.g. "rope.vert"), or an empty string if unknown.
std::string embeddedShader(const std::string& name);

}  // namespace knot::render
