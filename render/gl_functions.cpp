#include "render/gl_functions.hpp"

namespace knot::render {

std::vector<std::string> GlFunctions::load(void* (*getProc)(const char*)) {
  std::vector<std::string> missing;
#define KNOT_GL_LOAD(type, name)                                   \
  name = reinterpret_cast<type>(getProc("gl" #name));              \
  if (!name) missing.push_back("gl" #name);
  KNOT_GL_FUNCTIONS(KNOT_GL_LOAD)
#undef KNOT_GL_LOAD
  return missing;
}

}  // namespace knot::render
