// NASTRAN decks: reading (io/nastran/reader.hpp), the translated structure
// (io/nastran/translate.hpp) and the solution run of `brace nastran DECK` (io/nastran/solve.hpp).
#include <sstream>

#include "brace/io/nastran/reader.hpp"
#include "brace/io/nastran/solve.hpp"
#include "brace/io/nastran/translate.hpp"
#include "common.hpp"

namespace brace::python {

namespace {
namespace nas = io::nastran;

struct Deck {
  std::shared_ptr<const nas::Deck> deck;
};

std::vector<std::string> note_texts(const std::vector<nas::Note>& notes, const std::vector<std::string>& files) {
  std::vector<std::string> out;
  for (const auto& n : notes) {
    const auto where = nas::locate(files, n.source);
    out.push_back((n.source.line > 0 ? where.to_string() + ": " : std::string()) + n.text);
  }
  return out;
}

Deck read(const std::string& path, bool skip_unsupported) {
  nas::ReadOptions ro;
  ro.skip_unsupported = skip_unsupported;
  auto d = std::make_shared<nas::Deck>();
  {
    py::gil_scoped_release release;
    *d = nas::read_deck_file(path, ro);
  }
  return Deck{d};
}

py::object result_to_py(const nas::DeckResult& r, const std::vector<std::string>& files) {
  py::dict d;
  d["deck_path"] = r.deck_path;
  d["sol"] = r.sol;
  d["aerodynamics"] = std::string(aero::to_string(r.aerodynamics));
  d["p_method"] = r.p_method;
  py::list subcases;
  for (const auto& s : r.subcases) {
    py::dict x;
    x["id"] = s.request.id;
    x["title"] = s.request.title;
    x["modes"] = to_py(s.modes);
    py::list table, flutter, gaf;
    for (const auto& md : s.mode_table) {
      py::dict e;
      e["mode"] = md.mode, e["eigenvalue"] = md.eigenvalue, e["frequency_hz"] = md.frequency_hz;
      e["generalized_mass"] = md.generalized_mass, e["generalized_stiffness"] = md.generalized_stiffness;
      e["rigid_body"] = md.rigid_body;
      table.append(make("DeckMode", e));
    }
    for (const auto& f : s.flutter) {
      py::dict e;
      e["subcase"] = f.subcase, e["flutter_id"] = f.flutter_id, e["method"] = f.method, e["mach"] = f.mach;
      e["density_ratios"] = Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(
          f.density_ratios.data(), static_cast<Eigen::Index>(f.density_ratios.size())));
      e["vref"] = f.vref, e["reference_density"] = f.reference_density;
      e["result"] = to_py(f.result);
      e["notes"] = f.notes;
      flutter.append(make("DeckFlutterCase", e));
    }
    for (const auto& t : s.gaf) gaf.append(to_py(t));
    x["mode_table"] = table;
    x["flutter"] = flutter;
    x["gaf"] = gaf;
    x["modes_source"] = s.modes_source;
    x["grid_ids"] = py::array_t<int>(static_cast<py::ssize_t>(s.grid_ids.size()), s.grid_ids.data());
    subcases.append(make("DeckSubcase", x));
  }
  d["subcases"] = subcases;
  d["notes"] = note_texts(r.notes, files);
  d["n_grid"] = r.n_grid, d["n_element"] = r.n_element, d["n_box"] = r.n_box;
  std::ostringstream os;
  nas::print_summary(os, r, files);
  d["summary"] = os.str();
  return make("DeckResult", d);
}

}  // namespace

void bind_nastran(py::module_& m) {
  py::class_<Deck>(m, "Deck", "A NASTRAN deck as read (io::nastran::Deck): executive, case control, bulk data.")
      .def_property_readonly(
          "files", [](const Deck& d) { return d.deck->files; }, "[0] the main file, then INCLUDEs")
      .def_property_readonly(
          "sol", [](const Deck& d) { return d.deck->executive.sol; }, "SOL as written")
      .def_property_readonly(
          "notes", [](const Deck& d) { return note_texts(d.deck->notes, d.deck->files); },
          "what was read but ignored, located")
      .def(
          "validate", [](const Deck& d) { d.deck->validate(); }, "raises InputError listing dangling references")
      .def(
          "structure",
          [](const Deck& d, int spc_set) {
            std::vector<nas::Note> notes;
            auto in = std::make_shared<io::StructureInput>();
            in->source = d.deck->files.empty() ? std::string() : d.deck->files.front();
            in->name = in->source;
            in->model = nas::translate_structure(*d.deck, {spc_set}, notes).model;
            return StructureModel{in, nullptr};
          },
          py::arg("spc_set") = 0,
          "The translated structural model (deck units; global = the aerodynamic system) with an SPC set (0 = none) "
          "as a StructureModel.")
      .def("__repr__", [](const Deck& d) {
        return "<brace.Deck '" + (d.deck->files.empty() ? std::string() : d.deck->files.front()) + "': SOL " +
               d.deck->executive.sol + ">";
      });

  m.def("read_deck", &read, py::arg("path"), py::arg("skip_unsupported") = false,
        "Reads a NASTRAN deck and its INCLUDE files. Raises InputError listing every problem, each located "
        "'file:line: CARD id field n: rule'. skip_unsupported lists unmodelled cards in `notes` instead.");
  m.def(
      "run_deck",
      [](py::object deck, const std::string& aerodynamics, bool p_method, const py::object& progress,
         bool skip_unsupported) {
        Deck d = py::isinstance<Deck>(deck) ? deck.cast<Deck>() : read(py::str(deck), skip_unsupported);
        nas::DeckRunOptions o;
        o.aerodynamics = unsteady_method_from_name("run_deck: aerodynamics", aerodynamics);
        o.p_method = p_method;
        if (!progress.is_none()) {
          auto cb = std::make_shared<py::object>(progress);
          o.progress = [cb](const std::string& s) {
            py::gil_scoped_acquire acquire;
            (*cb)(s);
          };
        }
        nas::DeckResult r;
        {
          py::gil_scoped_release release;
          d.deck->validate();
          r = nas::run_deck(*d.deck, o);
        }
        return result_to_py(r, d.deck->files);
      },
      py::arg("deck"), py::arg("aerodynamics") = "dlm", py::arg("p_method") = false, py::arg("progress") = py::none(),
      py::arg("skip_unsupported") = false,
      "What `brace nastran DECK` computes: SOL 103 modes or SOL 145 flutter (K, KE, PK, PKNL) of a Deck or a path. "
      "aerodynamics: one of brace's unsteady methods ('dlm', NASTRAN's, the default; 'dlm_quartic', 'strip', "
      "'seed_dlm', 'dhm', 'dpm'); p_method: solve PK requests by the rational "
      "p-method. Returns DeckResult (velocities in deck units, summary = the NASTRAN-like printout).");
}

}  // namespace brace::python
