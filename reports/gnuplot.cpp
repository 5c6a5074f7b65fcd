#include "quadtune/reports/gnuplot.h"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "quadtune/util/file_text.h"

namespace quadtune::reports {
namespace {

namespace fs = std::filesystem;

std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string first_error_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t^") == std::string::npos) continue;
    if (line.find("line ") != std::string::npos || line.find("rror") != std::string::npos)
      return line;
    if (last.empty()) last = line;
  }
  return last.empty() ? "no message" : last;
}

}  // namespace

std::string gnuplot_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string gnuplot_preamble(int width, int height) {
  std::ostringstream s;
  s << "set terminal svg size " << width << "," << height
    << " noenhanced font 'DejaVu Sans,12' background '#ffffff'\n"
    << "set output 'figure.svg'\n"
    << "set encoding utf8\nset grid lc rgb '#dddddd'\nset key outside right top\n"
    << "set datafile missing 'nan'\n";
  return s.str();
}

GnuplotRunner::GnuplotRunner(fs::path work_dir, std::string executable)
    : work_dir_(std::move(work_dir)), executable_(std::move(executable)) {
  std::error_code error;
  fs::create_directories(work_dir_, error);
  if (error) throw std::runtime_error("cannot create " + work_dir_.string());
}

GnuplotRunner::~GnuplotRunner() {
  std::error_code ignored;
  fs::remove_all(work_dir_, ignored);
}

void GnuplotRunner::render(const GnuplotFigure& figure, const fs::path& svg_path) {
  // Each figure in its own folder, so one figure's files never meet another's.
  const fs::path dir = work_dir_ / ("figure-" + std::to_string(++count_));
  fs::create_directories(dir);
  for (const auto& [name, contents] : figure.data_files) write_file_text(dir / name, contents);
  write_file_text(dir / "figure.gp", figure.script);
  const fs::path log = dir / "gnuplot.log";
  const std::string command = "cd " + shell_quote(dir.string()) + " && " + executable_ +
                              " figure.gp >" + shell_quote(log.string()) + " 2>&1";
  const int raw = std::system(command.c_str());
  const int status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  const fs::path svg = dir / "figure.svg";
  if (status != 0)
    throw std::runtime_error("gnuplot failed (exit status " + std::to_string(status) + ") on " +
                             svg_path.filename().string() + ": " + first_error_line(log));
  if (!fs::exists(svg) || fs::file_size(svg) == 0)
    throw std::runtime_error("gnuplot wrote no SVG for " + svg_path.filename().string());
  fs::rename(svg, svg_path);
  fs::remove_all(dir);
}

}  // namespace quadtune::reports
