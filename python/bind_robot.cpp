// Genomes, growth and robots (docs/python.md, "Robots"): the same functions as `evovox develop`.
#include <algorithm>
#include <cmath>
#include <vector>

#include <pybind11/stl.h>

#include "base/error.h"
#include "base/text.h"
#include "develop/body.h"
#include "develop/encoding.h"
#include "develop/grow.h"
#include "develop/materials.h"
#include "develop/random_robot.h"
#include "develop/robot_from_grid.h"
#include "experiment/config.h"
#include "io/robot_json.h"
#include "module.h"
#include "task/scene.h"

namespace evovox::python {

namespace {

Genome genome_of(const py::array_t<double, py::array::c_style | py::array::forcecast>& weights) {
  if (weights.ndim() != 1) throw InputError("Genome: weights: expected a 1-D array of 245 numbers");
  return {develop::genome_from_weights(std::vector<double>(weights.data(), weights.data() + weights.size()), "Genome")};
}

py::array_t<double> weights_of(const Genome& g) {
  return py::array_t<double>(static_cast<py::ssize_t>(g.weights.size()), g.weights.data());
}

Cppn cppn_of(const py::array_t<double, py::array::c_style | py::array::forcecast>& genes) {
  if (genes.ndim() != 1) throw InputError("Cppn: genes: expected a 1-D array of 157 numbers");
  return {develop::cppn_genome_from_genes(std::vector<double>(genes.data(), genes.data() + genes.size()), "Cppn")};
}

py::array_t<double> genes_of(const Cppn& c) {
  return py::array_t<double>(static_cast<py::ssize_t>(c.genes.size()), c.genes.data());
}

// As `evovox develop --seed N [--encoding E]`: the first genome of the seed's stream that develops
// a valid body (docs/model.md §4.5), or with `first` the stream's first genome whatever it grows;
// a Genome, or a Cppn for encoding="cppn".
py::object random_genome(std::uint64_t seed, bool first, const std::string& encoding) {
  develop::DevelopConfig config;
  config.encoding = develop::kEncodingNames.parse(encoding, "evovox.random_genome: encoding");
  Rng rng(seed);
  const std::vector<double> genes =
      first ? develop::random_genes(rng, config.encoding) : develop::random_valid_genes(rng, config).genes;
  if (config.encoding == develop::Encoding::Cppn) return py::cast(Cppn{develop::cppn_genome_from_genes(genes, "Cppn")});
  return py::cast(Genome{develop::genome_from_weights(genes, "Genome")});
}

// The [develop] keys of an experiment config (docs/evolve.md), checked as a config file's.
develop::DevelopConfig develop_settings(const py::kwargs& settings) {
  toml::table root;
  root.insert("develop", settings_table(settings, "evovox.develop"));
  return experiment::experiment_from_toml(root, "evovox.develop").develop;
}

develop::Robot develop_robot(const Genome& genome, const py::kwargs& settings) {
  const develop::DevelopConfig config = develop_settings(settings);
  if (config.encoding != develop::Encoding::Developmental) {
    throw InputError("evovox.develop: develop.encoding: a Genome is developmental; a cppn body needs a Cppn");
  }
  py::gil_scoped_release release;
  return develop::make_robot(develop::Grower(config).grow(genome.weights).body, &genome.weights);
}

// A Cppn paints its body whatever develop.encoding says, unless the settings name the other.
develop::Robot develop_cppn(const Cppn& cppn, const py::kwargs& settings) {
  develop::DevelopConfig config = develop_settings(settings);
  if (settings.contains("encoding") && config.encoding != develop::Encoding::Cppn) {
    throw InputError("evovox.develop: develop.encoding: a Cppn is a cppn genome; a developmental body needs a Genome");
  }
  config.encoding = develop::Encoding::Cppn;
  const std::vector<double> genes(cppn.genes.begin(), cppn.genes.end());
  py::gil_scoped_release release;
  return develop::make_robot(develop::develop_body(genes, config), genes, 0.01, develop::paper_palette());
}

// Robot.from_array: a 3-D integer array of material codes (-1 empty, 0..3 palette index).
develop::Robot robot_from_array(const py::array& materials, double voxel_size) {
  const std::string source = "Robot.from_array";
  if (materials.ndim() != 3) {
    throw InputError(source + ": materials: expected a 3-D array (X, Y, Z), got " + std::to_string(materials.ndim()) +
                     "-D");
  }
  const char kind = materials.dtype().kind();
  if (kind != 'i' && kind != 'u') {
    throw InputError(source + ": materials: expected an integer array of material codes, got dtype " +
                     std::string(py::str(materials.dtype())));
  }
  if (!(voxel_size > 0) || !std::isfinite(voxel_size)) {
    throw InputError(source + ": voxel_size: expected a positive number, got " + format_double(voxel_size));
  }
  const auto codes = py::array_t<int, py::array::c_style | py::array::forcecast>::ensure(materials);
  const std::array<int, 3> shape = {static_cast<int>(std::min<py::ssize_t>(materials.shape(0), 100000)),
                                    static_cast<int>(std::min<py::ssize_t>(materials.shape(1), 100000)),
                                    static_cast<int>(std::min<py::ssize_t>(materials.shape(2), 100000))};
  return develop::robot_from_grid(shape, std::vector<int>(codes.data(), codes.data() + codes.size()), source,
                                  voxel_size);
}

py::array_t<int> cells_of(const develop::Robot& r) {
  py::array_t<int> out({static_cast<py::ssize_t>(r.cells.size()), py::ssize_t{4}});
  auto a = out.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    const develop::RobotCell& c = r.cells[static_cast<std::size_t>(i)];
    a(i, 0) = c.x, a(i, 1) = c.y, a(i, 2) = c.z, a(i, 3) = c.material;
  }
  return out;
}

py::dict counts_of(const develop::Robot& r) {
  py::dict d;
  const std::vector<int> counts = develop::material_counts(r);
  for (std::size_t m = 0; m < counts.size(); ++m) d[py::str(r.palette[m].name)] = counts[m];
  return d;
}

// Laid out by hand: clang-format 14 breaks calls with lambda arguments before their first argument.
// clang-format off
void bind_genome(py::module_& m) {
  py::class_<Genome>(m, "Genome",
                              "The 245 weights of the growth network, each in [-1, 1] (docs/model.md §4.1).")
      .def(py::init(&genome_of), py::arg("weights"), "From 245 numbers in [-1, 1]; others raise ValueError.")
      .def_property_readonly("weights", &weights_of, "The weights as a float64 array (a copy).")
      .def("__len__", [](const Genome& g) { return g.weights.size(); });
  py::class_<Cppn>(m, "Cppn",
                   "The 157 genes of the CPPN encoding, each in [-1, 1] (docs/develop.md, \"CPPN encoding\").")
      .def(py::init(&cppn_of), py::arg("genes"), "From 157 numbers in [-1, 1]; others raise ValueError.")
      .def_property_readonly("genes", &genes_of, "The genes as a float64 array (a copy).")
      .def_readonly_static("gene_count", &develop::kCppnGeneCount)
      .def("__len__", [](const Cppn& c) { return c.genes.size(); });
  m.def("random_genome", &random_genome, py::arg("seed"), py::arg("first") = false,
        py::arg("encoding") = "developmental",
        "The genome `evovox develop --seed SEED [--encoding E]` grows: the first of the seed's stream whose body "
        "is valid (docs/model.md §4.5); first=True: the stream's first genome, valid or not (--first). A Genome, "
        "or a Cppn for encoding=\"cppn\".");
  m.def("develop", &develop_robot, py::arg("genome"),
        "Grow a genome into a Robot with the paper's palette. Settings are the [develop] keys of an experiment "
        "config (docs/evolve.md), e.g. develop(g, steps=50); a bad key or value raises ValueError.");
  m.def("develop", &develop_cppn, py::arg("genome"),
        "Paint a Cppn's body (the largest piece of the cells it fills) over the design space of "
        "design_size (a [develop] key) with the paper's palette.");
}
// clang-format on

// Laid out by hand: clang-format 14 breaks calls with lambda arguments before their first argument.
// clang-format off
void bind_robot_class(py::module_& m) {
  py::class_<develop::Robot>(m, "Robot", "A robot: a grown body, its palette and genome (docs/develop.md).")
      .def_static("read", &io::read_robot, py::arg("path"), "Read a robot file (evovox develop -o).")
      .def_static("from_array", &robot_from_array, py::arg("materials"), py::arg("voxel_size") = 0.01,
                  "A robot of the paper's palette from a 3-D integer array (X, Y, Z) of material codes: -1 empty, "
                  "0..3 the palette index (hard muscle, soft muscle, bone, fat), as a robot file's cells. The body "
                  "must be one face-connected piece with a muscle voxel; else ValueError.")
      .def("write", [](const develop::Robot& r, const std::string& path) { io::write_robot(r, path); },
           py::arg("path"), "Write the robot file, as `evovox develop -o` does (atomically).")
      .def("to_scene", [](const develop::Robot& r, const std::string& env, const py::kwargs& settings) {
            return task::build_scene(r, environment(env), task_config(settings, "paper", "Robot.to_scene")).def;
          }, py::arg("env") = "ground",
          "The evaluation scene (docs/task.md): the robot and the box in environment `env`; keyword arguments "
          "are task keys as for evaluate().")
      .def_property_readonly("cells", &cells_of, "Cells as an (n, 4) int array of x, y, z, material (palette index).")
      .def_property_readonly("materials", [](const develop::Robot& r) {
            std::vector<std::string> names;
            for (const develop::RobotMaterial& mat : r.palette) names.push_back(mat.name);
            return names;
          }, "The palette's material names.")
      .def_property_readonly("counts", &counts_of, "Voxels of each material, by name.")
      .def_property_readonly("body_hash", [](const develop::Robot& r) { return hex64(develop::body_hash(r.cells)); },
                             "The body hash (16 hex digits), as in the robot file and evaluation caches.")
      .def_property_readonly("validity", [](const develop::Robot& r) {
            return std::string(develop::validity_name(develop::check_validity(r)));
          }, "'valid', or why the body is not (docs/model.md §4.5).")
      .def_property_readonly("design_space", [](const develop::Robot& r) { return r.design_space; })
      .def_property_readonly("voxel_size", [](const develop::Robot& r) { return r.voxel_size; }, "m")
      .def_property_readonly("genome", [](const develop::Robot& r) -> py::object {
            if (r.genome.empty()) return py::none();
            if (r.genome.size() == develop::kCppnGeneCount) {
              return py::cast(Cppn{develop::cppn_genome_from_genes(r.genome, "Robot.genome")});
            }
            return py::cast(Genome{develop::genome_from_weights(r.genome, "Robot.genome")});
          }, "The Genome that grew it, the Cppn that painted it (157 genes), or None.")
      .def("__len__", [](const develop::Robot& r) { return r.cells.size(); }, "The number of voxels.")
      .def("__eq__", [](const develop::Robot& a, const develop::Robot& b) { return a == b; });
}
// clang-format on

}  // namespace

// Laid out by hand: clang-format 14 breaks calls with lambda arguments before their first argument.
// clang-format off
void bind_robot(py::module_& m) {
  bind_genome(m);
  bind_robot_class(m);
}
// clang-format on

}  // namespace evovox::python
