#include "reports/figure.hpp"

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <stdexcept>

namespace pneumap {

void write_file(const std::string& dir, const std::string& name, const std::string& text) {
  const std::filesystem::path p = std::filesystem::path(dir) / name;
  std::filesystem::create_directories(p.parent_path());
  std::ofstream f(p);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + p.string());
}

std::string both_terminals(const std::string& stem, int width, int height, const std::string& plot) {
  return both_terminals(stem, width, height, plot, plot);
}

std::string both_terminals(const std::string& stem, int width, int height, const std::string& png_plot,
                           const std::string& svg_plot) {
  return fmt::format(
      "set terminal pngcairo size {0},{1} noenhanced font 'sans,10'\n"
      "set output '{2}.png'\n"
      "{3}\n"
      "set terminal svg size {0},{1} dynamic noenhanced font 'sans,10' background rgb 'white'\n"
      "set output '{2}.svg'\n"
      "{4}\n"
      "unset output\n",
      width, height, stem, png_plot, svg_plot);
}

std::string figure_script(const std::string& what, const std::string& stem, const std::string& data, int width,
                          int height, const std::string& plot) {
  return fmt::format("# {}, drawn by `gnuplot {}.gp` in this folder.\n"
                     "# Written by pneumap report; restyle freely. Data: {}.\n",
                     what, stem, data) +
         both_terminals(stem, width, height, plot);
}

}  // namespace pneumap
