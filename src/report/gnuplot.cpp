#include "report/gnuplot.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.h"

namespace evovox::report {

namespace fs = std::filesystem;

std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string gnuplot_plot(const std::vector<std::string>& parts) {
  // gnuplot refuses a plot with no defined point ("all points y value undefined"): an empty panel
  // draws a constant below fixed ranges instead, and says so.
  if (parts.empty())
    return "set label 1 \"no data\" at graph 0.5, graph 0.5 center\nset xrange [0:1]\nset yrange [0:1]\n"
           "plot -1 notitle\nunset label 1\nset autoscale\n";
  std::string out = "plot ";
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? ", \\\n     " : "") + parts[i];
  return out + "\n";
}

void draw_gnuplot(const std::string& dir, const std::string& name, const std::string& dat, const std::string& script) {
  io::write_file_atomic((fs::path(dir) / (name + ".dat")).string(), dat);
  io::write_file_atomic((fs::path(dir) / (name + ".gp")).string(), script);
  run_gnuplot(dir, name);
}

std::string gnuplot_outputs(const std::string& name, int width, int height, const std::string& body) {
  std::ostringstream script;
  script << "set terminal pngcairo noenhanced size " << width << "," << height
         << " font \"sans,10\" background rgb \"white\"\n"
         << "set output " << gnuplot_quoted(name + ".png") << "\n"
         << body << "set output\n";
  script << "set terminal svg noenhanced size " << width << "," << height
         << " dynamic font \"sans,10\" background rgb \"white\"\n"
         << "set output " << gnuplot_quoted(name + ".svg") << "\n"
         << body << "set output\n";
  return script.str();
}

std::string gnuplot_quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string gnuplot_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

void run_gnuplot(const std::string& dir, const std::string& name) {
  const std::string log = name + ".gnuplot.log";
  const std::string command =
      "cd " + shell_quoted(dir) + " && gnuplot " + shell_quoted(name + ".gp") + " > " + shell_quoted(log) + " 2>&1";
  const int status = std::system(command.c_str());
  const fs::path log_path = fs::path(dir) / log;
  if (status != 0) {
    std::ifstream in(log_path);
    std::stringstream text;
    text << in.rdbuf();
    std::error_code ec;
    fs::remove(log_path, ec);
    throw std::runtime_error("gnuplot failed on " + (fs::path(dir) / (name + ".gp")).string() +
                             " (is gnuplot installed? scripts/setup.sh installs it): " + text.str());
  }
  std::error_code ec;
  fs::remove(log_path, ec);
  for (const char* ext : {".png", ".svg"})
    if (!fs::is_regular_file(fs::path(dir) / (name + ext)))
      throw std::runtime_error("gnuplot did not write " + (fs::path(dir) / (name + ext)).string());
}

}  // namespace evovox::report
