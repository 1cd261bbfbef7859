// brace export-nastran: write a structural model (YAML) as a NASTRAN bulk-data deck that
// brace's own NASTRAN reader and translator read back to the same model (export.hpp).
#include <iostream>
#include <memory>

#include "brace/io/yaml/aero_yaml.hpp"
#include "brace/io/yaml/aeroelastic_yaml.hpp"
#include "brace/io/nastran/export.hpp"
#include "brace/io/nastran/writer.hpp"
#include "brace/io/yaml/structure_yaml.hpp"
#include "cli_common.hpp"

namespace brace::cli {

namespace {
namespace nas = brace::io::nastran;

struct ExportArguments {
  std::string model, out;
  int sol = 103;
  int n_modes = 0;  // 0: the model's modes request, else 10
  bool coupled = false, lumped = false;
  bool small_field = false;
  bool no_cg_offsets = false;
  bool with_aero = false;
};

int run_export(const ExportArguments& a) {
  const io::StructureInput input = io::read_structure_yaml_file(a.model);
  nas::ExportOptions o;
  o.sol = a.sol;
  o.n_modes = a.n_modes > 0 ? a.n_modes : (input.modes ? input.modes->options.n_modes : 10);
  o.coupled_mass = !a.lumped;
  o.title = input.name;
  o.write_cg_offsets = !a.no_cg_offsets;
  nas::Deck deck;
  if (a.with_aero) {
    // The aerodynamic model and the splines of the same file (aerodynamics, aeroelastic.splines).
    const io::AeroInput aero_in = io::read_aero_yaml_file(a.model);
    const io::AeroelasticInput ae = io::read_aeroelastic_yaml_file(a.model);
    const geometry::Mesh mesh = io::build_mesh(aero_in);
    const io::ResolvedSplines splines = io::resolve_splines(ae, mesh, input);
    nas::AeroExport aero;
    aero.surfaces = aero_in.surfaces;
    aero.symmetry = aero_in.symmetry;
    aero.surface_splines = splines.surface;
    aero.beam_splines = splines.beam;
    aero.reference_chord = ae.gaf.reference_chord ? *ae.gaf.reference_chord
                           : aero_in.reference    ? aero_in.reference->chord
                                                  : geometry::planform_reference(mesh).chord;
    deck = nas::to_deck(input.model, aero, o);
  } else {
    deck = nas::to_deck(input.model, o);
  }
  nas::WriteOptions w;
  w.format = a.small_field ? nas::WriteOptions::Format::kSmall : nas::WriteOptions::Format::kLarge;
  w.significant_digits = 17;  // every digit a field holds (large field: 11 to 15)
  nas::write_deck_file(a.out, deck, w);
  for (const nas::Note& n : deck.notes) std::cerr << "brace export-nastran: note: " << n.text << "\n";
  std::cerr << "brace export-nastran: wrote " << a.out << " (SOL " << o.sol << ", " << deck.bulk.grids.size()
            << " grids, " << deck.bulk.cbars.size() + deck.bulk.cbeams.size() << " bars/beams, "
            << deck.bulk.crods.size() << " rods, " << deck.bulk.cquad4s.size() + deck.bulk.ctria3s.size()
            << " shells)\n";
  return kExitSuccess;
}

}  // namespace

void register_export_nastran(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand(
      "export-nastran",
      "write a structural model as a NASTRAN deck (GRID, CBAR/CBEAM, CROD, CQUAD4/CTRIA3, CONM2, CMASS2, CELAS2, "
      "RBE2, SPC1; SOL 103) that `brace nastran` reads back to the same model; what the deck cannot hold is an "
      "error (centre-of-gravity offsets, rotary inertia) or a note (load cases)");
  auto a = std::make_shared<ExportArguments>();
  sub->add_option("model", a->model, "the model file (.yaml)")->required()->check(CLI::ExistingFile);
  sub->add_option("out", a->out, "the deck to write (.bdf), atomically")->required();
  sub->add_option("--sol", a->sol, "solution: 103 normal modes (default), 145 flutter (structural part only)")
      ->check(CLI::IsMember({103, 145}));
  sub->add_option("--modes", a->n_modes, "modes to ask for (EIGRL ND; default: the model's modes.n_modes, else 10)")
      ->check(CLI::PositiveNumber);
  auto* coupled = sub->add_flag("--coupled-mass", a->coupled, "PARAM COUPMASS 1: brace's consistent mass (default)");
  auto* lumped = sub->add_flag("--lumped-mass", a->lumped, "no COUPMASS: NASTRAN's lumped mass");
  coupled->excludes(lumped);
  sub->add_flag("--small-field", a->small_field,
                "small-field cards (8 columns; a card whose reals need more digits is still written in large field)");
  sub->add_flag("--no-cg-offsets", a->no_cg_offsets,
                "refuse beam centre-of-gravity offsets instead of writing them as PBEAM M1/M2 with all the mass as "
                "NSM (the default, read back exactly by brace nastran)");
  sub->add_flag("--with-aero", a->with_aero,
                "also write the aerodynamic model and its splines (the file's aerodynamics and aeroelastic.splines "
                "sections): AERO, CAERO1, PAERO1, AEFACT, SPLINE1/SPLINE2, SET1");
  sub->callback([a, &exit_code] {
    check_output_file(a->out, "brace export-nastran");
    exit_code = run_export(*a);
  });
}

}  // namespace brace::cli
