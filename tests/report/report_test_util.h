// Helpers for the report tests: a scratch copy of the fixed results folder, PNG pixels via
// cairo's PNG reader, and .dat blocks.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cairo.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "report/paths.h"
#include "support/results_files.h"
#include "support/run_command.h"

namespace evovox::test {

// A scratch copy of tests/data/report/experiment, removed at the end of the test.
struct ScratchResults {
  std::filesystem::path path;
  explicit ScratchResults(const std::string& name)
      : path(std::filesystem::temp_directory_path() / ("evovox-report-" + name + "-" + std::to_string(getpid()))) {
    std::filesystem::remove_all(path);
    std::filesystem::copy(std::string(EVOVOX_TEST_DATA) + "/report/experiment", path,
                          std::filesystem::copy_options::recursive);
  }
  ~ScratchResults() { std::filesystem::remove_all(path); }
  std::string str() const { return path.string(); }
  std::string report(const std::string& file) const { return (path / "report" / file).string(); }
};

struct Pixels {
  int width = 0, height = 0;
  std::vector<std::uint32_t> rgb;  // 0xRRGGBB, row by row
  std::uint32_t at(int x, int y) const { return rgb[static_cast<std::size_t>(y) * width + x]; }
  std::size_t distinct() const { return std::set<std::uint32_t>(rgb.begin(), rgb.end()).size(); }
  std::size_t not_background(std::uint32_t background = 0xffffff) const {
    std::size_t n = 0;
    for (std::uint32_t p : rgb) n += p != background;
    return n;
  }
  std::size_t count(std::uint32_t colour) const {
    std::size_t n = 0;
    for (std::uint32_t p : rgb) n += p == colour;
    return n;
  }
};

// Empty pixels (width 0) if the file is not a readable PNG.
inline Pixels read_png(const std::string& path) {
  Pixels px;
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    cairo_surface_flush(s);
    px.width = cairo_image_surface_get_width(s);
    px.height = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    for (int y = 0; y < px.height; ++y)
      for (int x = 0; x < px.width; ++x)
        px.rgb.push_back(reinterpret_cast<const std::uint32_t*>(data + y * stride)[x] & 0xffffff);
  }
  cairo_surface_destroy(s);
  return px;
}

inline int channel(std::uint32_t p, int shift) { return static_cast<int>((p >> shift) & 0xff); }

// True if p is within `tolerance` of (r, g, b) in every channel.
inline bool near(std::uint32_t p, int r, int g, int b, int tolerance = 12) {
  return std::abs(channel(p, 16) - r) <= tolerance && std::abs(channel(p, 8) - g) <= tolerance &&
         std::abs(channel(p, 0) - b) <= tolerance;
}

// The rows (numbers) of each data block of a .dat file; blocks are separated by blank lines.
inline std::vector<std::vector<std::vector<double>>> dat_blocks(const std::string& text) {
  std::vector<std::vector<std::vector<double>>> blocks(1);
  std::stringstream in(text);
  bool blank = false;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) {
      blank = true;
      continue;
    }
    if (line[0] == '#') continue;
    if (blank && !blocks.back().empty()) blocks.emplace_back();
    blank = false;
    std::stringstream ls(line);
    std::vector<double> row;
    for (double v; ls >> v;) row.push_back(v);
    blocks.back().push_back(row);
  }
  return blocks;
}

using Command = CommandResult;
inline Command run(const std::string& command) { return run_command(command); }

// True if no two of the numbers' boxes overlap and none overlaps a target's square.
inline bool labels_clear(const std::vector<report::TargetMark>& marks, double scale) {
  for (std::size_t i = 0; i < marks.size(); ++i) {
    const report::Box2 box = report::target_label_box(marks[i], scale);
    for (const report::TargetMark& m : marks)
      if (box.overlaps(report::target_square(m, scale))) return false;
    for (std::size_t j = 0; j < i; ++j)
      if (box.overlaps(report::target_label_box(marks[j], scale))) return false;
  }
  return true;
}

}  // namespace evovox::test
