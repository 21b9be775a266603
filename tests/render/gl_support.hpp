#pragma once
// One OSMesa renderer shared by the GL tests of a test binary.

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "render/renderer.hpp"

namespace knot::test {

// The shared renderer; a failure to create it fails the calling test.
inline render::Renderer& sharedRenderer() {
  static std::unique_ptr<render::Renderer> r = [] {
    auto made = render::Renderer::create(render::GlBackend::OSMesa);
    if (!made) ADD_FAILURE() << made.error().message;
    return made ? std::move(made).value() : nullptr;
  }();
  if (!r) throw std::runtime_error("no renderer");
  return *r;
}

}  // namespace knot::test
