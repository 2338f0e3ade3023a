/// \file gnuplot_scripts.cpp
/// The gnuplot scripts of `fuzzy surface` (docs/cli.md): the control surface and the terms of a
/// variable, with their data inline and their images written relative to gnuplot's working directory.
#include <sstream>
#include <string>

#include "fuzzy/analysis.hpp"
#include "fuzzy/membership.hpp"

namespace fuzzy {
namespace {

std::string gp_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    out += c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

/// A label for a double-quoted, noenhanced gnuplot string.
std::string gp_label(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string gp_outputs(const std::string& plot, const std::string& stem, const PlotTerminals& t) {
  std::string s;
  bool first = true;
  auto emit = [&](const std::string& terminal, const std::string& ext) {
    s += "set terminal " + terminal + "\n";
    s += "set output " + gp_quote(stem + ext) + "\n";
    s += first ? plot + "\n" : "replot\n";
    s += "unset output\n";
    first = false;
  };
  if (!t.png.empty()) emit(t.png + " size 960,720", ".png");
  if (t.svg) emit("svg size 960,720 dynamic background rgb 'white'", ".svg");
  if (first) s += plot + "\n";  // no file terminal: draw on the default one
  return s;
}

}  // namespace

std::string gnuplot_surface_script(const Surface& s, std::size_t output, const std::string& stem,
                                   const PlotTerminals& terminals) {
  const std::size_t col = s.inputs + output;
  if (col >= s.columns.size()) throw Error("no output " + std::to_string(output) + " in the surface");
  std::ostringstream g;
  const std::string& out = s.columns[col];
  g << "# Control surface of '" << out << "', written by `fuzzy surface`. Run: gnuplot " << stem << ".gp\n";
  g << "$surface << EOD\n";
  for (std::size_t r = 0; r < s.rows.size(); ++r) {
    if (s.inputs == 2 && r > 0 && r % static_cast<std::size_t>(s.grid) == 0) g << "\n";
    for (std::size_t c = 0; c < s.inputs; ++c) g << format_number(s.rows[r][c]) << " ";
    g << format_number(s.rows[r][col]) << "\n";
  }
  g << "EOD\n";
  std::string plot;
  if (s.inputs == 2) {
    g << "set title " << gp_label(out + "(" + s.columns[0] + ", " + s.columns[1] + ")") << " noenhanced\n";
    g << "set xlabel " << gp_label(s.columns[0]) << " noenhanced\n";
    g << "set ylabel " << gp_label(s.columns[1]) << " noenhanced\n";
    g << "set zlabel " << gp_label(out) << " noenhanced\n";
    g << "set xyplane at 0\nset ticslevel 0\nset view 60, 35\nset grid\n";
    g << "set pm3d depthorder border lc rgb '#404040' lw 0.3\n";
    g << "set palette rgbformulae 33,13,10\n";
    g << "set cblabel " << gp_label(out) << " noenhanced\n";
    // contour lines on the base, each labelled with its level
    g << "set contour base\nset cntrparam levels 10\n";
    g << "set cntrlabel onecolor format '%.3g' font ',8' start 3 interval 25\nset key off\n";
    plot =
        "splot $surface using 1:2:3 with pm3d notitle, $surface using 1:2:3 with lines nosurface lc rgb "
        "'#303030' notitle, $surface using 1:2:3 with labels nosurface notitle";
  } else {
    g << "set title " << gp_label(out + "(" + s.columns[0] + ")") << " noenhanced\n";
    g << "set xlabel " << gp_label(s.columns[0]) << " noenhanced\n";
    g << "set ylabel " << gp_label(out) << " noenhanced\n";
    g << "set grid\nset key off\n";
    plot = "plot $surface using 1:2 with lines lw 2";
  }
  g << gp_outputs(plot, stem, terminals);
  return g.str();
}

std::string gnuplot_terms_script(const std::string& variable, double lo, double hi,
                                 std::span<const Term> terms, const std::string& stem,
                                 const PlotTerminals& terminals) {
  std::ostringstream g;
  g << "# Terms of '" << variable << "', written by `fuzzy surface`. Run: gnuplot " << stem << ".gp\n";
  g << "$terms << EOD\n" << variable;
  for (const Term& t : terms) g << " " << t.display_name();
  g << "\n";
  for (double x : sample_points(terms, lo, hi, 400)) {
    g << format_number(x);
    for (const Term& t : terms) g << " " << format_number(membership(t.mf, x));
    g << "\n";
  }
  g << "EOD\n";
  g << "set title " << gp_label("terms of " + variable) << " noenhanced\n";
  g << "set xlabel " << gp_label(variable) << " noenhanced\n";
  g << "set ylabel 'membership'\n";
  g << "set xrange [" << format_number(lo) << ":" << format_number(hi) << "]\nset yrange [0:1.05]\n";
  g << "set grid\nset key outside right top noenhanced\n";
  const std::string plot = "plot for [i=2:" + std::to_string(terms.size() + 1) +
                           "] $terms using 1:i with lines lw 2 title columnheader(i)";
  g << gp_outputs(plot, stem, terminals);
  return g.str();
}

}  // namespace fuzzy
