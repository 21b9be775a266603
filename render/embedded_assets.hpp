#pragma once
// Files from assets/ (meshes), embedded at build time (cmake/embed_files.cmake), so the
// binary runs from any directory.

#include <string>

namespace knot::render {

// The text of assets/<name> (e.g. "fingertip.ply"), or an empty string if unknown.
std::string embeddedAsset(const std::string& name);

}  // namespace knot::render
