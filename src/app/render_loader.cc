// The program's side of the render module (app/render_command.h): loaded on first use only.
#include <string_view>

#include "app/render_command.h"
#include "common/parse_number.h"
#include "common/shared_module.h"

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
  return LoadModuleTable<RenderCommands>("heavesim-render.so", "heavesim_render_commands");
}

}  // namespace heavesim
