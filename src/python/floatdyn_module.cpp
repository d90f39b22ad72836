// The Python module `floatdyn`: the application layer seen from Python. It calls what the CLI commands call
// (src/cli/command_support.hpp's load_model and catenary request, src/system's static_report, check_model and
// run_simulation, src/cli/report_json.hpp's JSON), so a model gives the same numbers and the same one-line
// errors as `floatdyn statics|check|run|catenary`; InputError and the CLI's usage errors become ValueError.
//
//   import floatdyn
//   model = floatdyn.Model("deck.yaml", sets=["simulation.dt=0.05"])    # or floatdyn.Model({...}) from a dict
//   model.statics()["fairlead_tension"]                                  # numpy array, N, one per line
//   r = model.run(duration=10.0)                                         # r["time"], r["position"] (n x 6), ...
//   floatdyn.catenary(span=800, height=180, length=850, ea=7.5e8, weight=700)
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <charconv>
#include <csignal>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "floatdyn_version.hpp"
#include "src/cli/command_support.hpp"
#include "src/cli/output_path.hpp"
#include "src/cli/report_json.hpp"
#include "src/io/input_error.hpp"
#include "src/system/equivalent_drag.hpp"
#include "src/system/model_check.hpp"
#include "src/system/model_statics.hpp"
#include "src/system/simulation.hpp"

namespace py = pybind11;

namespace floatdyn::python {

namespace {

// The name a model given as a dict goes by in error messages; its relative paths, `extends` too, are relative
// to the working directory (the reader takes them relative to this name's folder, which is empty).
constexpr const char* dict_source = "<dict>";

// A number as the command line would spell it: the shortest text that reads back as the same double (2.1,
// not 2.1000000000000001), so that messages echo it as the user wrote it.
std::string number_text(double x) {
  char buffer[32];
  const std::to_chars_result end = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, end.ptr);
}

// A 1-D numpy array that takes over `values` (no copy).
py::array_t<double> array_of(std::vector<double>&& values) {
  auto* owned = new std::vector<double>(std::move(values));
  py::capsule release(owned, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  return py::array_t<double>({static_cast<py::ssize_t>(owned->size())}, {static_cast<py::ssize_t>(sizeof(double))},
                             owned->data(), release);
}

// An n x 6 numpy array that takes over `rows` (no copy: a Vector6 is six contiguous doubles).
py::array_t<double> array_of(std::vector<Vector6>&& rows) {
  static_assert(sizeof(Vector6) == body_dofs * sizeof(double));
  auto* owned = new std::vector<Vector6>(std::move(rows));
  py::capsule release(owned, [](void* p) { delete static_cast<std::vector<Vector6>*>(p); });
  const auto n = static_cast<py::ssize_t>(owned->size());
  return py::array_t<double>({n, static_cast<py::ssize_t>(body_dofs)},
                             {static_cast<py::ssize_t>(sizeof(Vector6)), static_cast<py::ssize_t>(sizeof(double))},
                             owned->empty() ? nullptr : owned->front().data(), release);
}

py::array_t<double> array_of(const Vector6& x) { return array_of(std::vector<double>(x.data(), x.data() + 6)); }

py::object parsed_json(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

std::vector<std::string> joined(std::vector<std::string> first, const std::vector<std::string>& second) {
  first.insert(first.end(), second.begin(), second.end());
  return first;
}

// A model file (path) or a dict, with the --set overrides every call applies before its own.
class Model {
 public:
  Model(const py::object& source, std::vector<std::string> sets) : sets_(std::move(sets)) {
    if (py::isinstance<py::dict>(source)) {
      // JSON is YAML: the dict's text goes through the reader as a file's would (json.dumps writes floats
      // with repr, exactly).
      text_ = py::module_::import("json").attr("dumps")(source).cast<std::string>();
    } else if (py::isinstance<py::str>(source) || py::hasattr(source, "__fspath__")) {
      path_ = py::module_::import("os").attr("fspath")(source).cast<std::string>();
    } else {
      throw py::type_error("floatdyn.Model: expected the path of a model file or a dict");
    }
    load({});  // bad input is reported here, not at the first call
  }

  std::string file() const { return path_ ? *path_ : dict_source; }

  // The model with this Model's overrides and then `extra`; the effective text as the CLI stores it.
  std::pair<ModelDescription, std::string> load(const std::vector<std::string>& extra) const {
    const std::vector<std::string> sets = joined(sets_, extra);
    py::gil_scoped_release unlocked;
    if (path_) return cli::load_model(*path_, sets);
    return cli::load_model(YamlReader::from_text_with_extends(text_, dict_source), sets);
  }

  py::dict statics(const std::vector<std::string>& sets) const {
    const ModelDescription model = load(sets).first;
    StaticReport report;
    {
      py::gil_scoped_release unlocked;
      report = static_report(model);
    }
    std::vector<std::string> names;
    std::vector<double> fairlead, anchor, seabed;
    for (const LineOutput& l : report.lines) {
      names.push_back(l.name);
      fairlead.push_back(l.fairlead_tension);
      anchor.push_back(l.anchor_tension);
      seabed.push_back(l.seabed_length);
    }
    std::vector<std::string> unrestrained;
    for (int i : report.unrestrained) unrestrained.push_back(CoupledSystem::coordinate_label(i));
    py::dict out;
    out["offset"] = array_of(report.offset);
    out["line_names"] = names;
    out["fairlead_tension"] = array_of(std::move(fairlead));
    out["anchor_tension"] = array_of(std::move(anchor));
    out["seabed_length"] = array_of(std::move(seabed));
    out["residual"] = report.residual_norm;
    out["unrestrained"] = unrestrained;
    out["prescribed"] = report.prescribed;
    return out;
  }

  py::object check(std::optional<double> current, const std::vector<std::string>& sets) const {
    if (current) {  // read as `check --current` reads it, before the model
      std::vector<std::string> words{"check", "--current", number_text(*current)};
      std::vector<char*> argv{words[0].data(), words[1].data(), words[2].data()};
      cli::Arguments args(3, argv.data(), 1, "python: floatdyn.Model.check");
      args.positive("--current", "current speed at the surface, m/s");
    }
    const ModelDescription model = load(sets).first;
    std::string json;
    {
      py::gil_scoped_release unlocked;
      const ModelCheck c = check_model(model);
      const EquivalentDrag drag = current ? equivalent_drag(model, *current) : EquivalentDrag{};
      json = cli::check_json(c, current ? &drag : nullptr);
    }
    return parsed_json(json);
  }

  py::dict run(std::optional<double> duration, std::optional<std::string> output,
               const std::vector<std::string>& sets) const {
    std::vector<std::string> all = sets;
    if (duration) all.push_back("simulation.duration=" + number_text(*duration));
    const auto [model, text] = load(all);
    RunOptions options;
    options.model_text = text;
    options.command_line = "python: floatdyn.Model(" + (path_ ? *path_ : std::string(dict_source)) + ").run";
    options.keep_series = true;
    if (output) {
      cli::check_output_path(*output, cli::model_input_files(path_ ? *path_ : dict_source, text));
      options.output_path = *output;
    }
    // Ctrl-C: Python's SIGINT handler only records the signal while the run holds no interpreter lock; the
    // run asks Python between output rows, ends there as the CLI does on SIGINT (every row written, the
    // file's status "interrupted at t = ..."), and KeyboardInterrupt is raised once the run has returned.
    options.poll_interrupt = [] {
      py::gil_scoped_acquire locked;
      if (PyErr_CheckSignals() == 0) return 0;
      PyErr_Clear();  // raised again below, after the run has ended cleanly
      return SIGINT;
    };
    RunSummary summary;
    {
      py::gil_scoped_release unlocked;
      summary = run_simulation(model, options);
    }
    if (summary.interrupted_by != 0) {
      const std::string where = options.output_path.empty() ? "" : "; the rows up to it are in " + options.output_path;
      PyErr_SetString(PyExc_KeyboardInterrupt,
                      ("floatdyn: run interrupted at t = " + number_text(summary.end_time) + " s" + where).c_str());
      throw py::error_already_set();
    }
    RunSeries& s = summary.series;
    py::dict tensions;
    for (size_t i = 0; i < s.line_names.size(); ++i)
      tensions[py::str(s.line_names[i])] = array_of(std::move(s.fairlead_tension[i]));
    py::dict out;
    out["time"] = array_of(std::move(s.time));
    out["position"] = array_of(std::move(s.position));
    out["velocity"] = array_of(std::move(s.velocity));
    out["wave_elevation"] = array_of(std::move(s.elevation));
    out["fairlead_tension"] = tensions;
    out["integrator"] = summary.integrator;
    out["wall_time"] = summary.wall_time;
    return out;
  }

 private:
  std::optional<std::string> path_;
  std::string text_;  // the dict as JSON, when not a file
  std::vector<std::string> sets_;
};

// floatdyn catenary with the same options: the values are spelt as the command line and read by its parser.
py::object catenary(double span, double height, double length, double ea, double weight, std::optional<double> cb) {
  std::vector<std::string> words{"catenary",         "--span", number_text(span),  "--height", number_text(height),
                                 "--length",         number_text(length),          "--ea",     number_text(ea),
                                 "--weight",         number_text(weight)};
  if (cb) words.insert(words.end(), {"--cb", number_text(*cb)});
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  cli::Arguments args(static_cast<int>(argv.size()), argv.data(), 1, "python: floatdyn.catenary");
  const cli::CatenaryRequest request = cli::catenary_request(args);
  args.finish();
  return parsed_json(cli::catenary_json(cli::solve_catenary_request(request)));
}

}  // namespace

}  // namespace floatdyn::python

PYBIND11_MODULE(floatdyn, m) {
  using namespace floatdyn;
  using floatdyn::python::Model;
  m.doc() = "floatdyn: coupled time-domain simulator of floating offshore wind turbines (the CLI's commands)";
  m.attr("__version__") = version_string;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const cli::UsageError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  py::class_<Model>(m, "Model", "A floatdyn model: the path of a model file, or a dict of the same keys")
      .def(py::init<const py::object&, std::vector<std::string>>(), py::arg("source"),
           py::arg("sets") = std::vector<std::string>{},
           "Reads and checks the model; `sets` are --set assignments (\"simulation.dt=0.05\") for every call")
      .def_property_readonly("file", &Model::file, "the model file's path (\"<dict>\" for a dict)")
      .def("effective_text", [](const Model& self, const std::vector<std::string>& sets) { return self.load(sets).second; },
           py::arg("sets") = std::vector<std::string>{}, "the model after every --set, as YAML (what a run stores)")
      .def("statics", &Model::statics, py::arg("sets") = std::vector<std::string>{},
           "static equilibrium in still water (floatdyn statics): offset [m, rad] and line tensions [N]")
      .def("check", &Model::check, py::arg("current") = py::none(), py::arg("sets") = std::vector<std::string>{},
           "what `floatdyn check --json` prints, as a dict")
      .def("run", &Model::run, py::arg("duration") = py::none(), py::arg("output") = py::none(),
           py::arg("sets") = std::vector<std::string>{},
           "time-domain run (floatdyn run): numpy arrays time [s], position and velocity (n x 6), wave_elevation "
           "and fairlead_tension per line [N]; with `output` it also writes the HDF5 file of floatdyn run -o");
  m.def("catenary", &floatdyn::python::catenary, py::arg("span"), py::arg("height"), py::arg("length"), py::arg("ea"), py::arg("weight"),
        py::arg("cb") = py::none(),
        "one elastic catenary line (floatdyn catenary --json): span, height, length [m], ea [N], weight [N/m] in "
        "water, cb seabed friction");
}
