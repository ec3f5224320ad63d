// makeRenderer() for the phongcheck executable: the renderer plug-in loaded
// on first use (renderer_plugin.h), in the worker process that draws.
#include "harness/core/plugin_path.h"
#include "harness/render/renderer.h"
#include "harness/render/renderer_plugin.h"

#include <dlfcn.h>

namespace phongcheck {
namespace {

using Make = decltype(&phongcheck_make_renderer);

// The plug-in's entry, or why there is none; loaded once. Lazy binding:
// libLLVM's symbols are bound as used (~15 ms less than RTLD_NOW here).
const std::pair<Make, std::string>& plugin() {
  static const auto loaded = []() -> std::pair<Make, std::string> {
    const auto path = pluginPath("PHONGCHECK_RENDER_PLUGIN", "libphongcheck_render.so");
    void* handle = dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL);
    if (!handle) return {nullptr, std::string("cannot load the renderer plug-in: ") + dlerror()};
    auto make = reinterpret_cast<Make>(dlsym(handle, "phongcheck_make_renderer"));
    if (!make) return {nullptr, "the renderer plug-in " + path.string() + " lacks phongcheck_make_renderer"};
    return {make, ""};
  }();
  return loaded;
}

}  // namespace

std::string preloadRenderer() { return plugin().second; }

RendererOrError makeRenderer(const RendererOptions& options) {
  const auto& [make, error] = plugin();
  RendererOrError out;
  if (!make) {
    out.error = error;
    return out;
  }
  make(&options, &out);
  return out;
}

}  // namespace phongcheck
