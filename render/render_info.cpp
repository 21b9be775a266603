#include "render/embedded_shaders.hpp"
