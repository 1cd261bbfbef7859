#include "brace/io/yaml/flutter_chain.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <set>

#include "brace/aeroelastic/atmosphere.hpp"
#include "brace/aeroelastic/flutter.hpp"
#include "brace/aeroelastic/flutter_chain.hpp"
#include "brace/core/text.hpp"
#include "brace/core/timing.hpp"
#include "brace/io/results/vtk.hpp"
#include "brace/structure/assembly.hpp"

namespace brace::io {

namespace {

using aeroelastic::FlutterMethod;
using aeroelastic::Progress;

InputError located(SourceLocation where, const std::string& source, const std::string& rule) {
  where.file = source;
  return InputError(where, rule);
}

// The unsteady method of the `gaf` section.
aero::UnsteadyAeroOptions unsteady_options(const GafInput& g, const FlutterReference& ref) {
  aero::UnsteadyAeroOptions o;
  o.method = g.method;
  o.reference_semichord = ref.semichord;
  o.integrals = g.integrals;
  o.gauss_points = g.gauss_points;
  o.strip = g.strip;
  o.reference = ref.aero;
  return o;
}

// One solve of a condition: its labels (a FlutterCase without result) and its velocities (TAS).
struct Solve {
  const FlutterConditionInput* condition = nullptr;
  FlutterCase labels;
  std::vector<double> velocities;
};

std::vector<Solve> plan_solves(const AeroelasticInput& ae, const std::vector<int>& mode_numbers) {
  std::vector<Solve> out;
  std::set<std::string> tags;
  for (const auto& c : ae.flutter)
    for (FlutterMethod m : c.methods) {
      const bool velocity_method = m == FlutterMethod::kPK || m == FlutterMethod::kPRational;
      const std::string base = fmt::format("{}_M{:g}_{}", aeroelastic::to_string(m), c.mach, file_safe(c.name));
      auto add = [&](Solve s, const std::string& suffix) {
        s.condition = &c;
        FlutterCase& l = s.labels;
        l.condition = c.name, l.method = m, l.mach = c.mach, l.matched = c.matched, l.equivalent = c.equivalent;
        l.mode_numbers = mode_numbers;
        l.tag = base + suffix;
        for (int n = 2; !tags.insert(l.tag).second; ++n) l.tag = base + suffix + "_" + std::to_string(n);
        out.push_back(std::move(s));
      };
      if (c.matched) {
        Solve s;
        s.labels.densities = c.densities, s.labels.altitudes = c.altitudes, s.velocities = c.velocities;
        add(s, "");
        continue;
      }
      for (std::size_t i = 0; i < c.densities.size(); ++i) {
        Solve s;
        s.labels.densities = {c.densities[i]};
        if (!c.altitudes.empty()) s.labels.altitudes = {c.altitudes[i]};
        if (velocity_method)
          for (double v : c.velocities)
            s.velocities.push_back(c.equivalent ? aeroelastic::true_airspeed_from_equivalent(v, c.densities[i]) : v);
        std::string suffix;
        if (c.densities.size() > 1)
          suffix =
              c.altitudes.empty() ? fmt::format("_rho{:g}", c.densities[i]) : fmt::format("_h{:g}", c.altitudes[i]);
        add(s, suffix);
      }
    }
  return out;
}

// Step 1, modes from the structure: solve_modes, spline transfer, modal model.
void modes_from_structure(const AeroelasticInput& ae, const geometry::Mesh& mesh, const StructureInput& st,
                          FlutterChainResult& run, const Progress& say) {
  Stopwatch watch;
  const structure::AssembledModel am(st.model);
  const structure::ModesOptions& mo = ae.modes.options;
  if (!mo.preload_case.empty()) {
    try {
      (void)am.model().load_case(mo.preload_case);
    } catch (const Error& e) {
      throw located(ae.modes.location, ae.source, std::string("modes.preload: ") + e.what());
    }
  }
  const structure::ModesResult& modes = run.modes.emplace(structure::solve_modes(am, mo));
  const int n_got = static_cast<int>(modes.omega_squared.size());
  int needed = mo.n_modes;
  if (!ae.modes.selected.empty()) needed = *std::max_element(ae.modes.selected.begin(), ae.modes.selected.end()) + 1;
  if (n_got < needed || (modes.status != Status::kSuccess && modes.status != Status::kPartial))
    throw located(ae.modes.location, ae.source,
                  fmt::format("modes: {} modes requested but the structure gives {} ({}: {})", needed, n_got,
                              brace::to_string(modes.status), modes.message));
  // Issue 19 item 1: rigid-body modes (zero frequency within the solver's model-scaled
  // tolerance, ModesOptions::rigid_body_fraction) have no place in a flutter model of a
  // supported structure: their roots hover about p = 0 and every sign change of their
  // rounding-level damping would be a "crossing". A YAML model has no SUPORT (a NASTRAN deck
  // does: brace nastran), so it is refused with the modes named.
  {
    std::vector<int> rigid;
    for (int i = 0; i < n_got; ++i)
      if (modes.rigid_body[static_cast<std::size_t>(i)]) rigid.push_back(i);
    if (!rigid.empty()) {
      std::string list;
      double f_max = 0.0;
      for (int i : rigid) {
        list += (list.empty() ? "" : ", ") + std::to_string(i + 1);
        f_max = std::max(f_max, std::abs(modes.frequency_hz[i]));
      }
      throw located(
          ae.modes.location, ae.source,
          fmt::format("modes: {} of the {} modes are rigid-body modes (mode(s) {}, |f| <= {:.3g} Hz): {}; a flutter "
                      "model needs an elastic structure held by supports. Add supports (supports: [{{node: ...}}]), "
                      "or, for a free-flying model with its rigid-body modes kept (NASTRAN SUPORT), use a deck "
                      "(brace nastran)",
                      rigid.size(), n_got, list, f_max,
                      st.model.supports.empty() ? "the model has no supports (free-free)"
                                                : "the supports leave the structure free to move (a mechanism)"));
    }
  }
  run.seconds.modes = watch.restart();
  say(fmt::format("modes: {} by {}{} in {:.2f} s", n_got, modes.method,
                  mo.preload_case.empty() ? "" : ", preloaded by '" + mo.preload_case + "'", run.seconds.modes));
  const aeroelastic::SplineTransfer transfer = build_spline_transfer(ae, mesh, st);
  say(fmt::format("spline transfer: {} splines, {} boxes, {} nodes in {:.2f} s", transfer.spline_names.size(),
                  transfer.n_panel, transfer.n_node, watch.seconds()));
  run.spline_names = transfer.spline_names;
  run.modal_model = aeroelastic::modal_model_from_modes(modes, transfer, ae.modes.selected);
  run.seconds.splines = watch.seconds();
  // Issue 19 item 2: a spline that moves none of its boxes in any mode (its structural points
  // do not move, e.g. only supported nodes) gives zero aerodynamic forces there: an input error
  // naming the spline, not a flutter or divergence "answer". Motion is measured against the
  // largest structural modal displacement (mass-normalised modes), the slopes over the
  // reference semichord.
  const aeroelastic::ModalModel& mm = run.modal_model;
  const double phi_scale = mm.structural_shapes.size() > 0 ? mm.structural_shapes.cwiseAbs().maxCoeff() : 0.0;
  if (phi_scale > 0.0 && mm.shapes.h.cols() > 0) {
    std::vector<double> moved(transfer.spline_names.size(), 0.0);
    for (Eigen::Index p = 0; p < mm.shapes.h.rows(); ++p) {
      const auto s = static_cast<std::size_t>(transfer.spline_of_panel[static_cast<std::size_t>(p)]);
      moved[s] = std::max({moved[s], mm.shapes.h.row(p).cwiseAbs().maxCoeff(),
                           run.reference.semichord * mm.shapes.dhdx.row(p).cwiseAbs().maxCoeff()});
    }
    for (std::size_t s = 0; s < moved.size(); ++s) {
      if (moved[s] > 1e-10 * phi_scale) continue;
      SourceLocation where = ae.modes.location;
      for (const auto& sp : ae.splines)
        if (sp.name == transfer.spline_names[s]) where = sp.location;
      throw located(where, ae.source,
                    fmt::format("spline '{}' moves none of its boxes in any of the {} modes (largest normal "
                                "displacement {:.3g} against {:.3g} in the structure): its structural points do not "
                                "move (supported nodes only?) or do not reach the moving structure; its boxes "
                                "would have no aerodynamic force. Attach it to nodes that move",
                                transfer.spline_names[s], mm.shapes.h.cols(), moved[s], phi_scale));
    }
  }
}

}  // namespace

FlutterReference flutter_reference(const AeroelasticInput& ae, const AeroInput& aero, const geometry::Mesh& mesh) {
  FlutterReference r;
  if (aero.reference) {
    r.aero = *aero.reference;
  } else {
    const auto pr = geometry::planform_reference(mesh);
    r.aero.area = pr.area, r.aero.chord = pr.chord, r.aero.span = pr.span;
  }
  r.chord = ae.gaf.reference_chord ? *ae.gaf.reference_chord : r.aero.chord;
  r.semichord = 0.5 * r.chord;
  return r;
}

FlutterModeShapeFiles write_flutter_mode_vtk(const std::filesystem::path& dir, const std::string& stem,
                                             const std::string& title, const FlutterChainInput& in,
                                             const FlutterChainResult& run, const Eigen::VectorXcd& q) {
  FlutterModeShapeFiles files;
  const aeroelastic::ModalModel& mm = run.modal_model;
  const AeroelasticInput& ae = *in.aeroelastic;
  std::complex<double> scale = 1.0;  // of the normalised shape against the modal sum
  if (ae.modes.source == AeroelasticModesInput::Source::kStructure) {
    const Eigen::VectorXcd u0 = mm.structural_shapes.cast<std::complex<double>>() * q;
    const Eigen::VectorXcd u = normalise_shape(u0, true);
    Eigen::Index i0 = 0;
    u0.cwiseAbs().maxCoeff(&i0);
    scale = u0.cwiseAbs().maxCoeff() > 0.0 ? u[i0] / u0[i0] : 1.0;
    files.structure_vtk = stem + "_structure.vtk";
    write_structure_shape_vtk(dir / files.structure_vtk, in.structure->model, u, title);
  } else {
    Eigen::VectorXcd full = q;  // the participation of every column of the points' file
    if (!ae.modes.selected.empty()) {
      full = Eigen::VectorXcd::Zero(ae.modes.points.dz.cols());
      for (std::size_t k = 0; k < ae.modes.selected.size(); ++k)
        full[ae.modes.selected[k]] = q[static_cast<Eigen::Index>(k)];
    }
    const Eigen::VectorXcd dz0 = ae.modes.points.dz.cast<std::complex<double>>() * full;
    const Eigen::VectorXcd dz = normalise_shape(dz0, false);
    Eigen::Index i0 = 0;
    dz0.cwiseAbs().maxCoeff(&i0);
    scale = dz0.cwiseAbs().maxCoeff() > 0.0 ? dz[i0] / dz0[i0] : 1.0;
    files.points_vtk = stem + "_points.vtk";
    write_points_shape_vtk(dir / files.points_vtk, ae.modes.points.points, dz, title);
  }
  const geometry::Mesh& mesh = *in.mesh;
  const Eigen::VectorXcd h = scale * (mm.shapes.h.cast<std::complex<double>>() * q);
  files.aero_vtk = stem + "_aero.vtk";
  write_mesh_vtk(dir / files.aero_vtk, mesh, {{"h_re", h.real()}, {"h_im", h.imag()}},
                 mesh.symmetry != geometry::Symmetry::kNone);
  return files;
}

std::string describe_atmosphere(const FlutterCase& c) {
  if (c.matched)
    return fmt::format("matched point, M {} at {} altitudes {:g}..{:g} m", c.mach, c.altitudes.size(),
                       c.altitudes.back(), c.altitudes.front());
  if (!c.altitudes.empty()) return fmt::format("ISA {:g} m (rho {:.6g} kg/m^3)", c.altitudes[0], c.densities[0]);
  return fmt::format("rho {:.6g} kg/m^3", c.densities[0]);
}

FlutterChainResult run_flutter_chain(const FlutterChainInput& in, const Progress& progress) {
  auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  if (in.aeroelastic == nullptr || !in.aeroelastic->present)
    throw InputError({in.path, 0, 0, "aeroelastic"}, "the model has no 'aeroelastic' section: nothing to flutter");
  if (in.aero == nullptr || in.mesh == nullptr)
    throw InputError({in.path, 0, 0, "aerodynamics"}, "the model has no 'aerodynamics' section");
  const AeroelasticInput& ae = *in.aeroelastic;
  const geometry::Mesh& mesh = *in.mesh;
  const bool from_structure = ae.modes.source == AeroelasticModesInput::Source::kStructure;
  if (from_structure && in.structure == nullptr)
    throw InputError({in.path, 0, 0, "aeroelastic.modes"}, "modes from the structure, but the model has no 'nodes'");
  FlutterChainResult run;
  run.reference = flutter_reference(ae, *in.aero, mesh);

  // 1. modes
  if (from_structure) {
    modes_from_structure(ae, mesh, *in.structure, run, say);
  } else {
    const Stopwatch watch;
    try {
      run.modal_model = aeroelastic::modal_model_from_points(ae.modes.points, mesh);
    } catch (const ArgumentError& e) {
      throw located(ae.modes.location, ae.source, std::string("modes: ") + e.what());
    }
    run.modal_model = aeroelastic::select_modes(run.modal_model, ae.modes.selected);
    run.seconds.modes = watch.seconds();
  }
  aeroelastic::ModalModel& mm = run.modal_model;
  mm.structure.structural_damping = ae.damping;
  for (int i : mm.mode_index) run.mode_numbers.push_back(i + 1);
  const double h_scale = mm.shapes.h.size() > 0 ? mm.shapes.h.cwiseAbs().maxCoeff() : 0.0;
  for (int c = 0; c < mm.shapes.n_mode(); ++c)
    if (mm.shapes.h.col(c).cwiseAbs().maxCoeff() <= 1e-9 * h_scale)
      run.notes.push_back(fmt::format("mode {} does not move the boxes (in-plane or not splined): no aerodynamic force",
                                      run.mode_numbers[static_cast<std::size_t>(c)]));

  // 2-4. Q(k) per Mach, divergence, the flutter solves: the aeroelastic chain
  const std::vector<Solve> solves = plan_solves(ae, run.mode_numbers);
  aeroelastic::FlutterChainOptions co;
  co.gaf.aero = unsteady_options(ae.gaf, run.reference);
  co.gaf.reduced_frequencies = ae.gaf.reduced_frequencies;
  for (double mach : ae.gaf.mach_numbers) co.tables.push_back({mach, {}, aeroelastic::GafInterpolation::kLinear});
  co.divergence = ae.divergence;
  for (const Solve& s : solves) {
    const FlutterConditionInput& c = *s.condition;
    aeroelastic::FlutterSolveRequest q;
    q.mach = c.mach;
    q.options.method = s.labels.method;
    q.options.velocities = s.velocities;
    q.options.densities = s.labels.densities;
    q.options.reduced_frequencies = c.reduced_frequencies;
    q.options.n_track_modes = c.n_track_modes;
    q.options.max_iterations = c.max_iterations;
    q.options.tolerance = c.tolerance;
    q.label = fmt::format("'{}' {} ({})", c.name, aeroelastic::to_string(s.labels.method), describe_atmosphere(s.labels));
    co.solves.push_back(std::move(q));
  }
  aeroelastic::FlutterChainResult chain;
  try {
    chain = aeroelastic::run_flutter_chain(mm, mesh, co, nullptr, say);
  } catch (const aeroelastic::FlutterChainError& e) {
    if (e.stage == aeroelastic::FlutterChainError::Stage::kGaf)
      throw located(ae.gaf.location, ae.source, std::string("gaf: ") + e.what());
    const FlutterConditionInput& c = *solves[e.index].condition;
    throw located(c.location, ae.source, "flutter condition '" + c.name + "': " + e.what());
  }
  run.gaf = std::move(chain.gaf);
  run.seconds.gaf = chain.gaf_seconds;
  run.seconds.cases = chain.solve_seconds;
  std::stable_sort(chain.divergence.begin(), chain.divergence.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });  // by Mach, as run.gaf
  for (auto& [mach, result] : chain.divergence) {
    FlutterChainDivergence d{mach, std::move(result), {}};
    for (const auto& c : ae.flutter)
      if (c.mach == mach)
        for (double r : c.densities)
          if (std::find(d.densities.begin(), d.densities.end(), r) == d.densities.end()) d.densities.push_back(r);
    run.divergence.push_back(std::move(d));
  }
  for (std::size_t i = 0; i < solves.size(); ++i) {
    FlutterCase fc = solves[i].labels;
    fc.result = std::move(chain.solves[i]);
    run.cases.push_back(std::move(fc));
  }
  return run;
}

}  // namespace brace::io
