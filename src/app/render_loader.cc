// The program's side of the render module (app/render_command.h): loaded on first use only.
#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>
#include <string_view>

#include "app/render_command.h"
#include "app/this_program.h"
#include "common/parse_number.h"

namespace heavesim {

bool ParseSize(const std::string& text, int* width, int* height) {
  // WxH, both whole numbers (std::from_chars: no locale)
  const std::string_view s(text);
  const auto x = s.find('x');
  int w = 0, h = 0;
  if (x == std::string_view::npos || !ParseInt(s.substr(0, x), &w) || !ParseInt(s.substr(x + 1), &h) || w < 16 ||
      h < 16 || w > 7680 || h > 4320 || w % 2 || h % 2)
    return false;
  *width = w;
  *height = h;
  return true;
}

const RenderCommands& LoadRenderCommands() {
  static const RenderCommands* loaded = [] {
    const std::string path = (std::filesystem::path(ThisProgramPath()).parent_path() / "heavesim-render.so").string();
    // never unloaded: the observers it makes live until the program ends
    void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!module) throw std::runtime_error("cannot load the renderer " + path + ": " + dlerror());
    using Entry = const RenderCommands* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(module, "heavesim_render_commands"));
    const RenderCommands* commands = entry ? entry() : nullptr;
    if (!commands || commands->version != RenderCommands::kVersion)
      throw std::runtime_error(path + " is not this build's renderer (rebuild heavesim)");
    return commands;
  }();
  return *loaded;
}

}  // namespace heavesim
