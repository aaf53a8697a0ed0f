// Voxel renders with cairo: a shaded isometric picture of a robot body (painter's algorithm, the
// three visible faces of each cube shaded differently) in the paper's colours (hard muscle red,
// soft muscle orange, bone blue, fat cyan), and the morphology panel of the best robot across
// generations for up to five runs (paper Figs. 8–9).
#pragma once
#include <string>
#include <vector>

#include <cairo.h>

#include "develop/robot.h"
#include "report/results_reader.h"

namespace evovox::report {

struct Rgb {
  double r = 0.5, g = 0.5, b = 0.5;
};

// The paper's colour of a material named "hard muscle", "soft muscle", "bone" or "fat"; else the
// palette entry's rgba.
Rgb material_colour(const develop::RobotMaterial& material);

// Isometric projection seen from (+x, +y, +z), z up: cell corner (x, y, z) lands at
// (ox + s·(x − y)·cos 30°, oy + s·((x + y)/2 − z)) in pixels.
struct IsoView {
  double scale = 10.0, ox = 0.0, oy = 0.0;
  void project(double x, double y, double z, double& u, double& v) const;
};

// The view that fits the box [lo, hi] (cell corners) into the rectangle (x, y, w, h), centred.
IsoView fit_view(const double lo[3], const double hi[3], double x, double y, double w, double h);
// The view that fits the occupied cells; the one that fits the whole design space (so that
// robots drawn with it share one scale).
IsoView fit_cells(const std::vector<develop::RobotCell>& cells, double x, double y, double w, double h);
IsoView fit_design_space(const develop::Robot& robot, double x, double y, double w, double h);

// The view at `scale` with the occupied cells' box centred in the rectangle (x, y, w, h).
IsoView centre_cells(const std::vector<develop::RobotCell>& cells, double scale, double x, double y, double w,
                     double h);
// The largest scale at which every one of `robots` fits a w × h rectangle (robots drawn at it fill
// their cells as far as the largest allows, and sizes still compare across cells).
double shared_scale(const std::vector<develop::Robot>& robots, double w, double h);

// The top face of each cube has the material colour, the +x face 75 % and the +y face 55 % of it;
// thin darker edges. Faces touching another voxel are skipped.
void draw_body(cairo_t* cr, const develop::Robot& robot, const IsoView& view);

// PNG bytes of a surface; writes them atomically.
std::string png_bytes(cairo_surface_t* surface);
void write_png(cairo_surface_t* surface, const std::string& path);

// A picture of one robot, fitted to a white width × height image.
void write_body_png(const develop::Robot& robot, const std::string& path, int width = 400, int height = 400);

// The generations shown in the morphology panel: `columns` evenly spaced from 0 to last.
std::vector<int> panel_generations(int last, int columns);

// The best robot in `env` at evenly spaced generations (columns) for the first `max_runs` runs of
// `condition` (rows), every robot at the shared_scale of the panel's robots, under a key of the
// materials' colours; one PNG; returns false (and writes nothing) when no run has a best robot file.
bool write_morphology_panel(const Results& results, const std::string& condition, const std::string& env,
                            const std::string& path, int max_runs = 5, int columns = 6);

}  // namespace evovox::report
