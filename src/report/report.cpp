#include "report/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <unistd.h>

#include "io/atomic_file.h"
#include "io/base64.h"
#include "base/error.h"
#include "io/temp_files.h"
#include "report/archive_figures.h"
#include "report/claims.h"
#include "report/frame_render.h"
#include "report/gnuplot.h"
#include "report/html.h"
#include "report/missing.h"
#include "report/paths.h"
#include "report/recordings.h"
#include "report/render.h"
#include "report/replay.h"
#include "report/run_scale.h"
#include "report/settings.h"
#include "report/trajectory_file.h"

namespace evovox::report {

namespace fs = std::filesystem;

namespace {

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
  return "data:image/png;base64," + io::base64_encode({reinterpret_cast<const unsigned char*>(png.data()), png.size()});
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

// The folders of a report that was killed (.report.tmp-PID, .report.old-PID), whose process is gone.
void remove_stale_report_folders(const fs::path& dir) {
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    for (const std::string prefix : {".report.tmp-", ".report.old-"}) {
      if (name.rfind(prefix, 0) != 0) continue;
      const std::string digits = name.substr(prefix.size());
      if (!digits.empty() && digits.size() <= 9 && digits.find_first_not_of("0123456789") == std::string::npos &&
          !io::process_alive(std::stol(digits)))
        fs::remove_all(e.path(), ec);
    }
  }
}

// DIR/report is replaced only if it is a report: a file or a folder of the user's is left alone.
void check_replaceable(const fs::path& out) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(out, ec);
  if (!fs::exists(status)) return;
  if (!fs::is_directory(status) || !fs::exists(out / "report.html"))
    throw OutputError(out.string() +
                      ": exists and is not a report folder of evovox report (no report.html in "
                      "it); move it away to write the report");
}

}  // namespace

std::string report_html(const Results& results, const PageSections& sections) {
  const std::vector<std::string> envs = results.environments();
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<title>evovox report: " << html_escape(results.dir) << "</title>\n"
    << "<style>body{font-family:sans-serif;margin:2em;max-width:1400px}"
       "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}"
       "th{background:#eee}td.l{text-align:left}figure{margin:1.5em 0}img{max-width:100%;border:1px solid #ddd}"
       "figcaption{color:#444}table{max-width:100%}td code{overflow-wrap:anywhere}</style>\n</head>\n<body>\n";
  h << "<h1>evovox report</h1>\n<p>Results folder: <code>" << html_escape(results.dir) << "</code>; "
    << results.conditions.size() << " condition(s), " << results.runs.size() << " run(s).</p>\n";

  h << sections.experiment;
  h << "<h2>Runs</h2>\n<table id=\"runs\">\n<tr><th>condition</th><th>run</th><th>generations</th>";
  for (const std::string& e : envs) h << "<th>final best fitness, " << html_escape(e) << "</th>";
  for (const std::string& e : envs) h << "<th>voxels (muscle / passive), " << html_escape(e) << "</th>";
  h << "</tr>\n";
  for (const RunData& run : results.runs) {
    char index[16];
    std::snprintf(index, sizeof index, "%03d", run.index);
    h << "<tr><td class=\"l\">" << html_escape(run.condition) << "</td><td>" << index << "</td><td>"
      << (run.rows.empty() ? std::string("") : std::to_string(run.rows.back().generation)) << "</td>";
    for (int pass = 0; pass < 2; ++pass)
      for (const std::string& e : envs) {
        const int i = run.env_index(e);
        h << "<td>";
        if (i >= 0 && !run.rows.empty()) {
          const EnvGeneration& g = run.rows.back().env[i];
          if (pass == 0) h << fixed(g.best, 4);
          else if (std::isfinite(g.counts[0]))
            h << fixed(g.counts[0], 0) << " (" << fixed(muscle(g.counts), 0) << " / " << fixed(passive(g.counts), 0)
              << ")";
        }
        h << "</td>";
      }
    h << "</tr>\n";
  }
  h << "</table>\n";
  if (!sections.missing.empty()) {
    h << "<h2>What is missing</h2>\n<ul id=\"missing\">\n";
    for (const std::string& m : sections.missing) h << "<li>" << html_escape(m) << "</li>\n";
    h << "</ul>\n";
  }
  h << sections.comparison;

  const auto section = [&](const char* title, const std::vector<EmbeddedImage>& images, bool svg) {
    if (images.empty()) return;
    h << "<h2>" << title << "</h2>\n";
    for (const EmbeddedImage& im : images) {
      h << "<figure id=\"" << html_escape(im.name) << "\"><img alt=\"" << html_escape(im.caption) << "\" src=\""
        << data_uri(im.png) << "\">\n<figcaption>" << html_escape(im.caption);
      if (svg) {
        const std::string stem = im.name.substr(0, im.name.rfind('.'));
        h << " (files: <code>" << html_escape(stem) << ".svg</code>, <code>" << html_escape(stem) << ".dat</code>)";
      }
      h << "</figcaption></figure>\n";
    }
  };
  section("Figures", sections.figures, true);
  section("Morphologies of the best robot", sections.morphologies, false);
  if (!sections.recordings.empty() || !sections.paths.empty()) {
    h << "<h2>Trajectories of the best robots</h2>\n" << sections.recordings;
    section("Paths (top view)", sections.paths, true);
  }
  section("Last frame of each recording", sections.frames, false);
  h << sections.replay;
  h << "<p>Written by <code>evovox report</code>.</p>\n</body>\n</html>\n";
  return h.str();
}

namespace {

// The table of the recorded robots: which robot, its settings, and what the recording scored.
// `path` relative to the results folder `dir` where it lies in it (shorter table cells).
std::string in_results(const std::string& path, const std::string& dir) {
  const fs::path rel = fs::path(path).lexically_relative(dir);
  return rel.empty() || *rel.begin() == ".." ? path : rel.string();
}

std::string recordings_table(const std::vector<Recording>& plan, const std::vector<task::EvaluationResult>& results,
                             const std::string& dir) {
  std::ostringstream h;
  h << "<p>The final best robot of each condition in each of its environments (from the run with the highest "
       "final best fitness), re-evaluated with its run's task settings and recorded; the final best ground robot "
       "of condition both in its other environments too (paper Fig. 10); the multi-target test (paper Fig. 12) "
       "with the best robot of each environment. Trajectory files: <code>trajectories/</code>; paths relative to the "
       "results folder.</p>\n"
       "<table id=\"recordings\">\n<tr><th>recording</th><th>condition</th><th>environment</th><th>run</th>"
       "<th>generation</th><th>robot file</th><th>voxels</th><th>simulated (s)</th><th>fitness</th>"
       "<th>D_box</th><th>D_robot</th><th>task settings</th></tr>\n";
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const Recording& r = plan[i];
    const task::EvaluationResult& e = results[i];
    char run[16];
    std::snprintf(run, sizeof run, "%03d", r.best.run);
    h << "<tr><td class=\"l\">" << html_escape(r.name) << "</td><td class=\"l\">" << html_escape(r.best.condition)
      << "</td><td class=\"l\">" << html_escape(r.env.name) << (r.multi_target ? " (multi-target)" : "")
      << (r.same_robot ? " (the best " + html_escape(r.best.env) + " robot)" : "") << "</td><td>" << run << "</td><td>"
      << r.best.generation << "</td><td class=\"l\"><code>" << html_escape(in_results(r.best.robot_path, dir))
      << "</code></td><td>" << e.voxels << "</td><td>" << fixed(e.t_end, 3) << "</td><td>"
      << (e.diverged ? std::string("diverged") : fixed(e.fitness, 4)) << "</td><td>" << fixed(e.d_box, 3) << "</td><td>"
      << fixed(e.d_robot, 3) << "</td><td class=\"l\"><code>" << html_escape(in_results(r.config_source, dir))
      << "</code></td></tr>\n";
  }
  h << "</table>\n";
  return h.str();
}

}  // namespace

namespace {

// What the page sections of make_report share: its inputs, read before anything is written, and
// what has been made so far (docs/report.md lists the sections in this order).
struct Report {
  Results results;
  ReportOptions options;
  std::vector<Replay> given;    // --replay files
  std::vector<Recording> plan;  // the report's own recordings (recordings.h)
  std::string three, no_three;  // the three.js module, or why there is none
  fs::path tmp;                 // the folder being written
  bool cut = false;             // --up-to left out later generations
  PageSections page;
  ReportFiles files;
  std::vector<task::EvaluationResult> evaluated;  // per entry of plan
  std::vector<TrajectoryFile> trajectories;       // per entry of plan
  std::vector<Replay> replays;                    // the page's replays, in menu order
};

// A gnuplot figure (NAME.png, .svg, .dat, .gp) shown in `images`.
void embed_plot(Report& r, std::vector<EmbeddedImage>& images, const std::string& name, const std::string& caption) {
  images.push_back({name + ".png", read_binary(r.tmp / (name + ".png")), caption});
  for (const char* ext : {".png", ".svg", ".dat", ".gp"}) r.files.files.push_back(name + ext);
}

// A PNG file shown in `images`.
void embed_png(Report& r, std::vector<EmbeddedImage>& images, const std::string& name, const std::string& caption) {
  images.push_back({name, read_binary(r.tmp / name), caption});
  r.files.files.push_back(name);
}

// Every input read and checked (results, --replay files, robots and configs of the recordings,
// three.js) before anything is simulated or written.
Report read_inputs(const std::string& dir, const ReportOptions& options) {
  Report r;
  r.results = read_results(dir);
  r.options = options;
  if (options.up_to >= 0) r.cut = keep_up_to(r.results, options.up_to);
  for (const std::string& path : options.replays) r.given.push_back(read_replay(path));
  RecordingOptions recording_options;
  recording_options.multi_target_duration = options.multi_target_duration;
  if (options.record) r.plan = plan_recordings(r.results, recording_options);
  if (!r.given.empty() || !options.three.empty()) {
    r.three = read_binary(find_three(options.three));
  } else if (!r.plan.empty()) {
    try {
      r.three = read_binary(find_three(""));
    } catch (const InputError& e) {
      r.no_three = e.what();
      r.files.warnings.push_back("no 3D replay in report.html: " + r.no_three);
    }
  }
  return r;
}

// The temporary folder DIR/.report.tmp-PID, made empty.
fs::path open_folder(const std::string& dir) {
  check_replaceable(fs::path(dir) / "report");
  remove_stale_report_folders(dir);
  const fs::path tmp = fs::path(dir) / (".report.tmp-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(tmp, ec);
  if (!fs::create_directories(tmp, ec) || ec)
    throw OutputError(tmp.string() + ": cannot create the folder (" + ec.message() + ")");
  return tmp;
}

void add_missing(Report& r) {
  r.page.missing = missing_parts(r.results);
  if (r.options.record) {
    const std::vector<std::string> more = missing_recordings(r.results, r.plan, r.options.multi_target_duration != 0);
    r.page.missing.insert(r.page.missing.end(), more.begin(), more.end());
  }
  r.files.missing = r.page.missing;
}

std::string scale_text(const RunScale& s) {
  std::ostringstream h;
  h << s.runs << (s.runs == 1 ? " run" : " runs") << " per condition, population " << s.population << ", "
    << s.generations << " generations, " << s.duration << " s simulated per evaluation";
  return h.str();
}

// The settings of DIR/config.toml that differ from the paper's, as a table.
std::string settings_table(const Settings& settings) {
  if (settings.differ.empty()) return "<p>Every setting is the paper's.</p>\n";
  std::ostringstream h;
  h << "<p>Settings that differ from the paper's (the defaults of the key tables, docs/evolve.md):</p>\n"
       "<table id=\"settings\">\n<tr><th>key</th><th>this experiment</th><th>the paper</th></tr>\n";
  for (const SettingDiff& d : settings.differ)
    h << "<tr><td class=\"l\"><code>" << html_escape(d.key) << "</code></td><td class=\"l\">" << html_escape(d.value)
      << "</td><td class=\"l\">" << html_escape(d.paper) << "</td></tr>\n";
  h << "</table>\n<p>A claim about an environment in which a setting other than the scale (runs, seed, conditions, "
       "generations) or the outputs differs is not compared with the paper.</p>\n";
  return h.str();
}

// What the experiment was: its conditions and scale, and the settings that are not the paper's.
void add_experiment(Report& r) {
  const Settings settings = read_settings(r.results);
  const RunScale scale = run_scale(r.results), paper = paper_scale();
  std::ostringstream h;
  h << "<h2>The experiment</h2>\n<p>";
  if (settings.known && scale.known)
    h << "Conditions " << html_escape(settings.conditions) << "; " << scale_text(scale) << " (<code>"
      << html_escape(settings.source) << "</code>). ";
  else
    h << "No readable <code>config.toml</code>: the settings of these runs are unknown, and the claims below are "
         "compared as if they were the paper's. ";
  h << "The paper: " << scale_text(paper) << ".</p>\n";
  if (r.cut)
    h << "<p>As the results stood at generation " << r.options.up_to
      << " (<code>--up-to</code>): the later generations are left out of every figure and table.</p>\n";
  if (settings.known) h << settings_table(settings);
  r.page.experiment = h.str();
}

// The paper's claims against these runs (claims.h), where the paper's settings are in force.
void add_comparison(Report& r) {
  std::vector<ClaimRow> rows = check_claims(r.results);
  compare_where_in_force(rows, read_settings(r.results));
  r.page.comparison = "<h2>The paper's claims</h2>\n" + claims_html(rows);
  io::write_file_atomic((r.tmp / "claims.md").string(), claims_markdown(rows));
  r.files.files.push_back("claims.md");
}

// Each condition's heat map of the best elite fitness per cell of its runs' archive.csv.
void add_heat_maps(Report& r, const evolve::MapElitesGrid& grid, int cells) {
  for (const std::string& c : r.results.conditions) {
    const std::string name = "archive_" + c;
    const std::vector<double> best = best_per_cell(r.results, c, cells);
    const bool filled = std::any_of(best.begin(), best.end(), [](double v) { return std::isfinite(v); });
    draw_gnuplot(
        r.tmp.string(), name, heat_map_dat(best, grid),
        heat_map_script(name, "MAP-Elites archive, condition " + c + ": best elite fitness per cell", grid, filled));
    embed_plot(r, r.page.figures, name,
               "The best elite fitness (the lowest over the environments) per cell over the runs' archive.csv; "
               "white: no run filled the cell.");
  }
}

// A MAP-Elites experiment's heat map of each condition's archive and its coverage (archive_figures.h).
void add_archive_figures(Report& r) {
  const std::optional<evolve::MapElitesGrid> grid = map_elites_grid(r.results);
  if (!grid) return;
  const int cells = grid->bins[0] * grid->bins[1];
  if (r.cut) {  // archive.csv is a run's archive at its last generation, not at generation --up-to
    r.files.warnings.push_back("no MAP-Elites heat maps: archive.csv holds the runs' last generation, after --up-to " +
                               std::to_string(r.options.up_to));
  } else {
    add_heat_maps(r, *grid, cells);
  }
  const Figure coverage = coverage_figure(r.results, cells);
  draw_figure(coverage, r.tmp.string());
  embed_plot(r, r.page.figures, coverage.name, "MAP-Elites coverage. " + band_note(coverage));
}

// Figs. 4–7.
void add_figures(Report& r) {
  for (const Figure& f : build_figures(r.results)) {
    draw_figure(f, r.tmp.string());
    embed_plot(r, r.page.figures, f.name, "Paper " + f.paper + ". " + band_note(f));
  }
  add_archive_figures(r);
}

// Figs. 8–9.
void add_morphologies(Report& r) {
  for (const std::string& c : r.results.conditions)
    for (const std::string& e : r.results.environments()) {
      const std::string name = "morphology_" + c + "_" + e + ".png";
      if (!write_morphology_panel(r.results, c, e, (r.tmp / name).string())) continue;
      embed_png(r, r.page.morphologies, name,
                "Paper Figs. 8\u20139. Rows: runs (up to five); columns: evenly spaced generations. Every robot of "
                "the panel at one scale, the largest filling its cell, so that sizes compare.");
    }
}

// The recordings into trajectories/, their table, and their trajectories read back.
void add_recordings(Report& r) {
  if (r.plan.empty()) return;
  const fs::path traj_dir = r.tmp / "trajectories";
  std::error_code ec;
  fs::create_directories(traj_dir, ec);
  if (ec) throw OutputError(traj_dir.string() + ": cannot create the folder (" + ec.message() + ")");
  r.evaluated = record(r.plan, traj_dir.string(), r.options.threads);
  r.page.recordings = recordings_table(r.plan, r.evaluated, r.results.dir);
  for (const Recording& rec : r.plan) {
    const std::string path = (traj_dir / (rec.name + ".json")).string();
    r.files.files.push_back("trajectories/" + rec.name + ".json");
    Replay replay = read_replay(path);
    replay.name = rec.name + ".json";
    r.replays.push_back(std::move(replay));
    r.trajectories.push_back(read_trajectory(path));
  }
}

// What the path figures' markers mean.
const std::string kPathMarkers =
    "Black: the robot's centre of mass; coloured: each box's centre; open circle: the start of a path, filled "
    "circle: its end.";

// Fig. 11: one figure per environment, one panel per condition.
void add_path_figures(Report& r) {
  for (const std::string& env : r.results.environments()) {
    PathFigure f;
    f.name = "trajectories_" + env;
    f.title = "Paths of the final best robot (black) and the box, " + env + ", top view";
    for (std::size_t i = 0; i < r.plan.size(); ++i)
      if (!r.plan[i].multi_target && !r.plan[i].same_robot && r.plan[i].env.name == env)
        f.panels.push_back(path_panel("condition " + r.plan[i].best.condition + " (run " +
                                          std::to_string(r.plan[i].best.run) + ", gen " +
                                          std::to_string(r.plan[i].best.generation) + ")",
                                      r.trajectories[i], r.plan[i].density()));
    if (f.panels.empty()) continue;
    f.shared_axes = true;
    f.one_key = true;
    draw_path_figure(f, r.tmp.string());
    embed_plot(r, r.page.paths, f.name, "Paper Fig. 11. " + kPathMarkers);
  }
}

// Fig. 10: one robot of condition both in each of its environments, side by side.
void add_same_robot_figure(Report& r) {
  const std::vector<std::size_t> same = same_robot_recordings(r.plan);
  if (same.empty()) return;
  const BestRobot& b = r.plan[same[0]].best;
  PathFigure f;
  f.name = "same_robot";
  f.title = "One robot in each environment: the final best " + b.env + " robot of condition " + b.condition + " (run " +
            std::to_string(b.run) + ", gen " + std::to_string(b.generation) + "), top view";
  for (std::size_t i : same) f.panels.push_back(path_panel(r.plan[i].env.name, r.trajectories[i], r.plan[i].density()));
  f.shared_axes = true;
  f.one_key = true;
  draw_path_figure(f, r.tmp.string());
  embed_plot(r, r.page.paths, f.name, "Paper Fig. 10. Both panels over the same ranges. " + kPathMarkers);
}

// Fig. 12: the multi-target test of the best robot of each environment, a panel each.
void add_multi_target_figure(Report& r) {
  PathFigure f;
  f.name = "multi_target";
  for (std::size_t i = 0; i < r.plan.size(); ++i) {
    if (!r.plan[i].multi_target) continue;
    char title[200];
    std::snprintf(title, sizeof title, "%s (%.3g s): best %s robot of condition %s", r.plan[i].env.name.c_str(),
                  r.plan[i].task.duration, r.plan[i].best.env.c_str(), r.plan[i].best.condition.c_str());
    f.panels.push_back(path_panel(title, r.trajectories[i], r.plan[i].density(), true));
  }
  if (f.panels.empty()) return;
  f.title = "Multi-target test";
  f.one_key = true;
  draw_path_figure(f, r.tmp.string());
  std::string schedule;
  for (const TargetMark& m : f.panels.front().targets) schedule += (schedule.empty() ? "" : ", ") + m.label;
  embed_plot(r, r.page.paths, f.name,
             "Paper Fig. 12. Grey squares: each target box where it starts, numbered in the order of the schedule (" +
                 schedule + "). " + kPathMarkers);
}

// The last frame of each recording, in its deformed pose.
void add_frames(Report& r) {
  for (std::size_t i = 0; i < r.plan.size(); ++i) {
    const TrajectoryFile& t = r.trajectories[i];
    const int last = static_cast<int>(t.frames.size()) - 1;
    const std::string name = "frame_" + r.plan[i].name + ".png";
    const int w = 640, h = 480;
    write_frame_png(t, last, follow_camera(fit_camera(t, w, h), t, last), w, h,
                    frame_heading(r.plan[i]) + " / " + frame_label(t, last), (r.tmp / name).string());
    embed_png(r, r.page.frames, name, "Last frame: " + r.plan[i].title);
  }
}

// The 3D replay of the recordings, then of the --replay files.
void add_replay(Report& r) {
  for (Replay& replay : r.given) r.replays.push_back(std::move(replay));
  if (r.replays.empty()) return;
  if (r.no_three.empty()) r.page.replay = replay_section(r.replays, r.three);
  else
    r.page.replay = "<h2>Replay</h2>\n<p>No 3D replay: " + html_escape(r.no_three) +
                    ". The trajectory files are in <code>trajectories/</code>.</p>\n";
}

void write_page(Report& r) {
  io::write_file_atomic((r.tmp / "report.html").string(), report_html(r.results, r.page));
  r.files.files.push_back("report.html");
}

// The page sections in the order they are made.
using Section = void (*)(Report&);
constexpr Section kSections[] = {
    add_missing,           add_experiment,   add_comparison,          add_figures, add_morphologies, add_recordings,
    add_same_robot_figure, add_path_figures, add_multi_target_figure, add_frames,  add_replay,       write_page};

// Moves the complete folder `tmp` to `out`, replacing an old report as a whole.
void swap_into_place(const std::string& dir, TempDir& tmp, const fs::path& out) {
  const fs::path old = fs::path(dir) / (".report.old-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(old, ec);
  if (fs::exists(out)) {
    fs::rename(out, old, ec);
    if (ec) throw OutputError(out.string() + ": cannot replace the old report (" + ec.message() + ")");
  }
  fs::rename(tmp.path, out, ec);
  if (ec) {
    std::error_code ec2;
    if (fs::exists(old)) fs::rename(old, out, ec2);
    throw OutputError(out.string() + ": cannot write the report (" + ec.message() + ")");
  }
  tmp.keep = true;
  fs::remove_all(old, ec);
}

}  // namespace

ReportFiles make_report(const std::string& dir, const ReportOptions& options) {
  Report r = read_inputs(dir, options);
  TempDir tmp{open_folder(dir)};
  r.tmp = tmp.path;
  r.files.dir = (fs::path(dir) / "report").string();
  for (const Section section : kSections) section(r);
  swap_into_place(dir, tmp, r.files.dir);
  return r.files;
}

}  // namespace evovox::report
