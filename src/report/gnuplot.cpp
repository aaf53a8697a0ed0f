#include "report/gnuplot.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace evovox::report {

namespace fs = std::filesystem;

namespace {

std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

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
