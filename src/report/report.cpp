#include "report/report.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <unistd.h>

#include "io/atomic_file.h"
#include "io/base64.h"
#include "io/error.h"
#include "report/render.h"
#include "report/replay.h"

namespace evovox::report {

namespace fs = std::filesystem;

namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string read_binary(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string data_uri(const std::string& png) {
  return "data:image/png;base64," +
         io::base64_encode({reinterpret_cast<const unsigned char*>(png.data()), png.size()});
}

// Removes the temporary folder unless release()d.
struct TempDir {
  fs::path path;
  bool keep = false;
  ~TempDir() {
    if (keep) return;
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

}  // namespace

std::string report_html(const Results& results, const std::vector<EmbeddedImage>& figures,
                        const std::vector<EmbeddedImage>& morphologies, const std::string& replay) {
  const std::vector<std::string> envs = results.environments();
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<title>evovox report: " << escape(results.dir) << "</title>\n"
    << "<style>body{font-family:sans-serif;margin:2em;max-width:1400px}"
       "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}"
       "th{background:#eee}td.l{text-align:left}figure{margin:1.5em 0}img{max-width:100%;border:1px solid #ddd}"
       "figcaption{color:#444}</style>\n</head>\n<body>\n";
  h << "<h1>evovox report</h1>\n<p>Results folder: <code>" << escape(results.dir) << "</code>; "
    << results.conditions.size() << " condition(s), " << results.runs.size() << " run(s).</p>\n";

  h << "<h2>Runs</h2>\n<table id=\"runs\">\n<tr><th>condition</th><th>run</th><th>generations</th>";
  for (const std::string& e : envs) h << "<th>final best fitness, " << escape(e) << "</th>";
  for (const std::string& e : envs) h << "<th>voxels (muscle / passive), " << escape(e) << "</th>";
  h << "</tr>\n";
  for (const RunData& run : results.runs) {
    char index[16];
    std::snprintf(index, sizeof index, "%03d", run.index);
    h << "<tr><td class=\"l\">" << escape(run.condition) << "</td><td>" << index << "</td><td>"
      << (run.rows.empty() ? std::string("") : std::to_string(run.rows.back().generation)) << "</td>";
    for (int pass = 0; pass < 2; ++pass)
      for (const std::string& e : envs) {
        const int i = run.env_index(e);
        h << "<td>";
        if (i >= 0 && !run.rows.empty()) {
          const EnvGeneration& g = run.rows.back().env[i];
          if (pass == 0)
            h << fixed(g.best, 4);
          else if (std::isfinite(g.counts[0]))
            h << fixed(g.counts[0], 0) << " (" << fixed(muscle(g.counts), 0) << " / " << fixed(passive(g.counts), 0) << ")";
        }
        h << "</td>";
      }
    h << "</tr>\n";
  }
  h << "</table>\n";

  const auto section = [&](const char* title, const std::vector<EmbeddedImage>& images, bool svg) {
    if (images.empty()) return;
    h << "<h2>" << title << "</h2>\n";
    for (const EmbeddedImage& im : images) {
      h << "<figure id=\"" << escape(im.name) << "\"><img alt=\"" << escape(im.caption) << "\" src=\""
        << data_uri(im.png) << "\">\n<figcaption>" << escape(im.caption);
      if (svg) {
        const std::string stem = im.name.substr(0, im.name.rfind('.'));
        h << " (files: <code>" << escape(stem) << ".svg</code>, <code>" << escape(stem) << ".dat</code>)";
      }
      h << "</figcaption></figure>\n";
    }
  };
  section("Figures", figures, true);
  section("Morphologies of the best robot", morphologies, false);
  h << replay;
  h << "<p>Written by <code>evovox report</code>.</p>\n</body>\n</html>\n";
  return h.str();
}

ReportFiles make_report(const std::string& dir, const ReportOptions& options) {
  const Results results = read_results(dir);
  std::vector<Replay> replays;
  for (const std::string& path : options.replays) replays.push_back(read_replay(path));
  std::string three;
  if (!replays.empty()) three = read_binary(find_three(options.three));
  const fs::path out = fs::path(dir) / "report";
  TempDir tmp{fs::path(dir) / (".report.tmp-" + std::to_string(::getpid()))};
  std::error_code ec;
  fs::remove_all(tmp.path, ec);
  if (!fs::create_directories(tmp.path, ec) || ec)
    throw io::InputError(tmp.path.string() + ": cannot create the folder (" + ec.message() + ")");

  ReportFiles files;
  files.dir = out.string();
  std::vector<EmbeddedImage> figure_images, morphology_images;
  for (const Figure& f : build_figures(results)) {
    draw_figure(f, tmp.path.string());
    figure_images.push_back({f.name + ".png", read_binary(tmp.path / (f.name + ".png")), f.title});
    for (const char* ext : {".png", ".svg", ".dat", ".gp"}) files.files.push_back(f.name + ext);
  }
  for (const std::string& c : results.conditions)
    for (const std::string& e : results.environments()) {
      const std::string name = "morphology_" + c + "_" + e + ".png";
      if (!write_morphology_panel(results, c, e, (tmp.path / name).string())) continue;
      morphology_images.push_back({name, read_binary(tmp.path / name),
                                   "Best robot in " + e + " at evenly spaced generations, condition " + c +
                                       " (rows: runs, up to five)"});
      files.files.push_back(name);
    }
  io::write_file_atomic((tmp.path / "report.html").string(), report_html(results, figure_images, morphology_images,
                                                                        replays.empty() ? std::string() : replay_section(replays, three)));
  files.files.push_back("report.html");

  // Swap the complete folder into place.
  const fs::path old = fs::path(dir) / (".report.old-" + std::to_string(::getpid()));
  fs::remove_all(old, ec);
  if (fs::exists(out)) {
    fs::rename(out, old, ec);
    if (ec) throw io::InputError(out.string() + ": cannot replace the old report (" + ec.message() + ")");
  }
  fs::rename(tmp.path, out, ec);
  if (ec) {
    std::error_code ec2;
    if (fs::exists(old)) fs::rename(old, out, ec2);
    throw io::InputError(out.string() + ": cannot write the report (" + ec.message() + ")");
  }
  tmp.keep = true;
  fs::remove_all(old, ec);
  return files;
}

}  // namespace evovox::report
