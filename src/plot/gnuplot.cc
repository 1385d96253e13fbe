#include "plot/gnuplot.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace heavesim::plot {

namespace {

// %.9g keeps every digit a plot can show; NaN stays a gap
void AppendNumber(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "NaN";
    return;
  }
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  out += b;
}

std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::string Quote(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string Preamble(const std::string& png_path, const PlotOptions& o) {
  const std::string size = std::to_string(o.width_px) + "," + std::to_string(o.height_px);
  const std::string font = Quote("DejaVu Sans," + std::to_string(o.font_pt));
  std::string s;
  // pngcairo draws anti-aliased lines; libgd's png terminal is the fallback
  s += "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n";
  s += "  set terminal pngcairo size " + size + " noenhanced font " + font + " linewidth 1.2\n";
  s += "} else {\n";
  s += "  set terminal png size " + size + " noenhanced font " + font + "\n";
  s += "}\n";
  s += "set output " + Quote(png_path) + "\n";
  // the legend above the axes, where it hides no data; panels share the left margin
  s += "set encoding utf8\nset grid lc rgb '#d0d0d0'\nset key outside top center horizontal samplen 3\n";
  s += "set tics nomirror\nset lmargin 12\nset rmargin 4\n";
  return s;
}

std::string FigureScript(const Figure& f, const std::string& png_path, const PlotOptions& options) {
  std::string s = Preamble(png_path, options);
  // the data, one block per series
  int block = 0;
  for (const Panel& p : f.panels)
    for (const Series& series : p.series) {
      s += "$s" + std::to_string(block++) + " << EOD\n";
      for (std::size_t i = 0; i < series.x.size() && i < series.y.size(); ++i) {
        AppendNumber(s, series.x[i]);
        s += ' ';
        AppendNumber(s, series.y[i]);
        s += '\n';
      }
      s += "EOD\n";
    }
  // a multiplot even for one panel: its title sits above the legend
  s += "set multiplot layout " + std::to_string(f.panels.size()) + ",1 title " + Quote(f.title) + "\n";
  block = 0;
  for (std::size_t k = 0; k < f.panels.size(); ++k) {
    const Panel& p = f.panels[k];
    s += "set ylabel " + Quote(p.ylabel) + "\n";
    // the time label under the last panel only
    s += (k + 1 == f.panels.size() ? "set xlabel " + Quote(f.xlabel) : std::string("unset xlabel")) + "\n";
    s += "plot ";
    for (std::size_t i = 0; i < p.series.size(); ++i) {
      const Series& series = p.series[i];
      if (i) s += ", \\\n     ";
      s += "$s" + std::to_string(block++) + " using 1:2 with lines " + series.style + " " +
           (series.title.empty() ? std::string("notitle") : "title " + Quote(series.title));
    }
    s += "\n";
  }
  s += "unset multiplot\n";
  s += "set output\n";
  return s;
}

namespace {

// starts `program` (a name is looked up on PATH by posix_spawnp itself, a path with a '/'
// is used as it is) with stdout and stderr sent to `log_path`; 0 or the errno of the spawn
int Spawn(const std::string& program, const std::vector<std::string>& args, const std::string& log_path,
          int* exit_status) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  if (rc == 0) waitpid(pid, &status, 0);
  *exit_status = status;
  return rc;
}

}  // namespace

std::string FindGnuplot(const PlotOptions& options, std::string* error) {
  // ask gnuplot for its version: posix_spawnp searches PATH, and fails if nothing runs
  const std::string& name = options.gnuplot;
  int status = 0;
  const int rc = Spawn(name, {"--version"}, "/dev/null", &status);
  if (rc == 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0) return name;
  const char* path = std::getenv("PATH");
  const std::string why = rc != 0 ? std::strerror(rc) : "it did not run (exit status " + std::to_string(status) + ")";
  if (name.find('/') != std::string::npos) {
    *error = "gnuplot not found at " + name + ": " + why + " (install gnuplot-nox: apt-get install gnuplot-nox)";
  } else {
    *error = name + " not found on PATH (" + std::string(path ? path : "") + "): " + why +
             "; plots need gnuplot: apt-get install gnuplot-nox";
  }
  return "";
}

bool RunGnuplot(const std::string& gnuplot, const std::string& script, const std::string& png_path,
                std::string* error) {
  // the script and gnuplot's messages go through two temporary files
  static std::atomic<int> counter{0};
  const auto tmp = std::filesystem::temp_directory_path();
  const std::string stem = "heavesim_plot_" + std::to_string(getpid()) + "_" + std::to_string(counter++);
  const auto script_path = tmp / (stem + ".gp");
  const auto log_path = tmp / (stem + ".log");
  {
    std::ofstream out(script_path);
    out << script;
    if (!out) {
      *error = "cannot write " + script_path.string();
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::remove(png_path, ec);
  int status = 0;
  const int rc = Spawn(gnuplot, {script_path.string()}, log_path.string(), &status);
  const std::string log = ReadAll(log_path);
  std::filesystem::remove(script_path, ec);
  std::filesystem::remove(log_path, ec);
  if (rc != 0) {
    *error = "cannot start " + gnuplot + ": " + std::strerror(rc);
    return false;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    *error = "gnuplot failed on " + png_path + ":\n" + log;
    return false;
  }
  if (!std::filesystem::exists(png_path) || std::filesystem::file_size(png_path) == 0) {
    *error = "gnuplot wrote no " + png_path + (log.empty() ? "" : ":\n" + log);
    return false;
  }
  return true;
}

}  // namespace heavesim::plot
