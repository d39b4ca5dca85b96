#include "gnuplot_plotter.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace overmps::compare {

namespace fs = std::filesystem;

namespace {
std::string quote(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}
std::string shellQuote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}
}  // namespace

GnuplotPlotter::GnuplotPlotter(fs::path dir) : dir_(std::move(dir)) { fs::create_directories(dir_); }

std::string GnuplotPlotter::safe(const std::string& s) {
  std::string o;
  for (char c : s) o += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') ? c : '_';
  return o;
}

std::string GnuplotPlotter::terminal() {
  static std::string term;
  if (term.empty()) {
    term = "png";
    if (FILE* p = popen("gnuplot -e 'set terminal' 2>&1", "r")) {
      char buf[512];
      std::string all;
      while (fgets(buf, sizeof buf, p)) all += buf;
      pclose(p);
      if (all.find("pngcairo") != std::string::npos) term = "pngcairo";
    }
  }
  return term == "pngcairo" ? "pngcairo size 1000,600 font 'Sans,10'" : "png size 1000,600";
}

std::string GnuplotPlotter::timeHistory(const std::string& name, const std::string& title, const std::string& ylabel,
                                        const std::vector<std::pair<std::string, const TimeSeries*>>& series,
                                        std::optional<std::pair<double, double>> xrange) {
  std::ofstream gp(dir_ / (name + ".gp"));
  gp << "set terminal " << terminal() << "\nset termoption noenhanced\nset output " << quote(name + ".png") << "\n";
  gp << "set title " << quote(title) << " noenhanced\nset xlabel 't [s]'\nset ylabel " << quote(ylabel)
     << "\nset grid\nset key outside right top noenhanced\n";
  if (xrange) gp << "set xrange [" << xrange->first << ":" << xrange->second << "]\n";
  std::string plot;
  for (const auto& [label, s] : series) {
    std::string dat = name + "_" + safe(label) + ".dat";
    std::ofstream d(dir_ / dat);
    d << "# t value   (" << label << ")\n";
    d.precision(9);
    for (std::size_t i = 0; i < s->size(); ++i) d << s->t[i] << " " << s->v[i] << "\n";
    plot +=
        (plot.empty() ? "plot " : ", \\\n     ") + quote(dat) + " using 1:2 with lines lw 1.5 title " + quote(label);
  }
  if (plot.empty()) plot = "set label 1 'no data' at graph 0.5,0.5 center\nplot NaN notitle";
  gp << plot << "\n";
  scripts_.push_back(name + ".gp");
  return name + ".png";
}

std::string GnuplotPlotter::depthMap(const std::string& name, const std::string& title, const DepthMap& m,
                                     bool symmetric) {
  std::string dat = name + ".dat";
  std::ofstream d(dir_ / dat);
  d << "# x_centre y_centre h [m]\n";
  double amax = 0;
  for (int i = 0; i < m.grid.nx(); ++i) {
    for (int j = 0; j < m.grid.ny(); ++j) {
      double v = m.at(i, j);
      if (std::isfinite(v)) amax = std::max(amax, std::abs(v));
      d << m.grid.xc(i) << " " << m.grid.yc(j) << " " << v << "\n";
    }
    d << "\n";
  }
  if (amax <= 0) amax = 1e-3;
  std::ofstream gp(dir_ / (name + ".gp"));
  gp << "set terminal "
     << (terminal().rfind("pngcairo", 0) == 0 ? "pngcairo size 1100,450 font 'Sans,10'" : "png size 1100,450")
     << "\nset termoption noenhanced\nset output " << quote(name + ".png") << "\n";
  gp << "set title " << quote(title) << " noenhanced\nset xlabel 'x [m]'\nset ylabel 'y [m]'\n";
  gp << "set size ratio -1\nset xrange [" << m.grid.x0 << ":" << m.grid.x1 << "]\nset yrange [" << m.grid.y0 << ":"
     << m.grid.y1 << "]\nset cblabel 'h [m]'\n";
  if (symmetric)
    gp << "set palette defined (-1 'blue', 0 'white', 1 'red')\nset cbrange [" << -amax << ":" << amax << "]\n";
  else
    gp << "set palette rgbformulae 33,13,10\nset cbrange [0:" << amax << "]\n";
  gp << "plot " << quote(dat) << " using 1:2:3 with image notitle\n";
  scripts_.push_back(name + ".gp");
  return name + ".png";
}

std::string GnuplotPlotter::scatter(const std::string& name, const std::string& title, const std::string& xlabel,
                                    const std::string& ylabel, const std::vector<Point>& pts, bool logx) {
  std::string dat = name + ".dat";
  std::ofstream d(dir_ / dat);
  d << "# x y label\n";
  for (const auto& p : pts) d << p.x << " " << p.y << " " << quote(p.label) << "\n";
  std::ofstream gp(dir_ / (name + ".gp"));
  gp << "set terminal " << terminal() << "\nset termoption noenhanced\nset output " << quote(name + ".png") << "\n";
  gp << "set title " << quote(title) << " noenhanced\nset xlabel " << quote(xlabel) << "\nset ylabel " << quote(ylabel)
     << "\nset grid\nset offsets graph 0.1, graph 0.25, graph 0.1, graph 0.1\n";
  if (logx) gp << "set logscale x\n";
  const std::string front = name + "-front.dat";
  std::ofstream fd(dir_ / front);
  fd << "# x y label: the Pareto front (no point is better in both)\n";
  for (const auto& p : paretoFront(pts)) fd << p.x << " " << p.y << " " << quote(p.label) << "\n";
  if (pts.empty())
    gp << "set label 1 'no data' at graph 0.5,0.5 center\nplot NaN notitle\n";
  else
    gp << "plot " << quote(dat) << " using 1:2 with points pt 7 ps 1.5 notitle, \\\n     " << quote(dat)
       << " using 1:2:3 with labels offset 1,1 left noenhanced notitle, \\\n     " << quote(front)
       << " using 1:2 with steps lw 1 dt 2 lc rgb 'gray40' title 'Pareto front'\n";
  scripts_.push_back(name + ".gp");
  return name + ".png";
}

std::vector<GnuplotPlotter::Point> GnuplotPlotter::paretoFront(std::vector<Point> pts) {
  std::sort(pts.begin(), pts.end(),
            [](const Point& a, const Point& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<Point> front;
  double best = INFINITY;
  for (const auto& p : pts)
    if (p.y < best) front.push_back(p), best = p.y;
  return front;
}

bool GnuplotPlotter::render() {
  if (std::system("gnuplot --version >/dev/null 2>&1") != 0) {
    errors_.push_back("gnuplot not found: PNGs not drawn (scripts and data are in " + dir_.string() + ")");
    scripts_.clear();
    return false;
  }
  bool ok = true;
  for (const auto& s : scripts_) {
    std::string cmd =
        "cd " + shellQuote(dir_.string()) + " && gnuplot " + shellQuote(s) + " >" + shellQuote(s + ".log") + " 2>&1";
    if (std::system(cmd.c_str()) != 0) {
      ok = false;
      errors_.push_back("gnuplot failed on " + (dir_ / s).string() + " (see " + s + ".log)");
    } else {
      std::error_code ec;
      if (fs::file_size(dir_ / (s + ".log"), ec) == 0) fs::remove(dir_ / (s + ".log"), ec);
    }
  }
  scripts_.clear();
  return ok;
}

}  // namespace overmps::compare
