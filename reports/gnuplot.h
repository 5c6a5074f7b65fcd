#pragma once

// Drives gnuplot (Debian gnuplot-nox) to draw SVG figures: each figure's data and script are
// written to a work folder, gnuplot runs there, its exit status is checked, and the SVG is moved
// to its destination. The work folder is removed when the runner goes.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace quadtune::reports {

// A figure for gnuplot: a script that writes 'figure.svg' in its working folder, reading the data
// files it names (file name, contents) from there.
struct GnuplotFigure {
  std::string script;
  std::vector<std::pair<std::string, std::string>> data_files;
};

// A string as a gnuplot single-quoted literal.
std::string gnuplot_quote(const std::string& text);

// The SVG terminal and style every figure starts with: size in pixels, white background, no
// enhanced text (optimizer names hold underscores).
std::string gnuplot_preamble(int width, int height);

class GnuplotRunner {
 public:
  // Creates `work_dir`; throws std::runtime_error if it cannot.
  explicit GnuplotRunner(std::filesystem::path work_dir, std::string executable = "gnuplot");
  ~GnuplotRunner();
  GnuplotRunner(const GnuplotRunner&) = delete;
  GnuplotRunner& operator=(const GnuplotRunner&) = delete;

  // Draws `figure` into `svg_path`. Throws std::runtime_error with gnuplot's first error line if it
  // fails or writes no SVG.
  void render(const GnuplotFigure& figure, const std::filesystem::path& svg_path);

 private:
  std::filesystem::path work_dir_;
  std::string executable_;
  int count_ = 0;
};

}  // namespace quadtune::reports
