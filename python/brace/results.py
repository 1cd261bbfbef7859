"""Plain dataclasses for the inputs and results of brace's analyses.

The compiled module (brace._brace) fills these; every array is a numpy array, every unit is
SI (m, kg, s, N, Pa, rad, Hz) unless a field says otherwise. A numerical outcome is the
``status`` field ("success", "not_converged", "singular", "not_positive_definite",
"no_solution", "partial": brace::Status), never an exception; ``message`` says why and
``report`` is the one-line summary the CLI prints.

Fields are documented with the C++ header they mirror (include/brace/...).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional

import numpy as np

__all__ = [
    "ModesResult", "StaticResult", "BucklingResult", "SpanLoad", "VlmResult", "StabilityDerivatives",
    "ControlDerivatives", "ModalStructure", "ModalShapes", "ModalModel", "GafTable", "FlutterBranch",
    "FlutterCrossing", "FlutterResult", "DivergenceResult", "TrimResult", "AtmosphereState", "FlutterCase",
    "DivergenceCase", "FlutterAnalysis", "DeckMode", "DeckFlutterCase", "DeckSubcase", "DeckResult",
    "SbwFlutterCase", "SbwReferenceResult", "StudyResult", "EnvelopeCurve", "FlutterEnvelope",
]


def _empty(shape=(0,), dtype=float):
    return field(default_factory=lambda: np.zeros(shape, dtype=dtype))


# --- structure (structure/eigen_analysis.hpp, static_analysis.hpp) ------------------------
@dataclass
class ModesResult:
    """Normal modes: (K + K_G) phi = omega^2 M phi (structure::ModesResult)."""
    status: str = "success"
    message: str = ""
    method: str = ""                                  #: "spectra shift-invert Lanczos" or "dense"
    omega_squared: np.ndarray = _empty()              #: [rad^2/s^2], ascending
    frequency_hz: np.ndarray = _empty()               #: sign(w^2) sqrt|w^2| / 2 pi [Hz]
    shapes: np.ndarray = _empty((0, 0))               #: full DOFs (6 per node, node frames) x modes, phi^T M phi = 1
    rigid_body: np.ndarray = _empty(dtype=bool)
    n_iterations: int = 0
    max_residual: float = 0.0                         #: max ||K phi - w^2 M phi|| / ||K phi||
    singular_free_dof: int = -1
    report: str = ""


@dataclass
class StaticResult:
    """Linear static solution K u = f (structure::StaticResult)."""
    status: str = "success"
    message: str = ""
    displacement: np.ndarray = _empty()               #: full DOFs, node frames [m, rad]
    reaction: np.ndarray = _empty()                   #: K u - f [N, N m]
    element_end_forces: np.ndarray = _empty((0, 12))  #: per beam, local axes [A (6), B (6)] [N, N m]
    axial_force: np.ndarray = _empty()                #: per beam, tension positive [N]
    residual_norm: float = 0.0
    report: str = ""


@dataclass
class BucklingResult:
    """Linear buckling (K + lambda K_G) phi = 0 (structure::BucklingResult)."""
    status: str = "success"
    message: str = ""
    load_factors: np.ndarray = _empty()               #: ascending, positive
    shapes: np.ndarray = _empty((0, 0))               #: full DOFs x modes, max |component| = 1
    history: List[np.ndarray] = field(default_factory=list)  #: per mode: load factor at each iteration
    report: str = ""


# --- aerodynamics (aero/vortex_lattice.hpp) ------------------------------------------------
@dataclass
class SpanLoad:
    """Spanwise strips of a VLM solution (aero::StripLoad), one entry per strip."""
    surface: np.ndarray = _empty(dtype=int)           #: surface index of each strip
    y: np.ndarray = _empty()                          #: mid-span point of the strip's quarter chord [m]
    z: np.ndarray = _empty()                          #: [m]
    chord: np.ndarray = _empty()                      #: [m]
    width: np.ndarray = _empty()                      #: [m]
    cl: np.ndarray = _empty()                         #: section lift coefficient
    cl_c: np.ndarray = _empty()                       #: cl * c [m]


@dataclass
class ControlDerivatives:
    name: str = ""
    CL: float = 0.0
    CD: float = 0.0
    CY: float = 0.0
    Cl: float = 0.0
    Cm: float = 0.0
    Cn: float = 0.0


@dataclass
class StabilityDerivatives:
    """Per radian (aero::StabilityDerivatives)."""
    CL_alpha: float = 0.0
    CD_alpha: float = 0.0
    Cm_alpha: float = 0.0
    CY_beta: float = 0.0
    Cl_beta: float = 0.0
    Cn_beta: float = 0.0
    x_neutral_point: float = 0.0                      #: [m]
    controls: List[ControlDerivatives] = field(default_factory=list)


@dataclass
class VlmResult:
    """Steady vortex-lattice solution of one flight condition (aero::VlmSolution)."""
    status: str = "success"
    message: str = ""
    name: str = ""                                    #: condition name (model files), else ""
    mach: float = 0.0
    alpha: float = 0.0                                #: [rad]
    beta: float = 0.0                                 #: [rad]
    gamma: np.ndarray = _empty()                      #: circulation per panel [m^2/s]
    delta_cp: np.ndarray = _empty()                   #: lower - upper pressure coefficient per panel
    panel_force: np.ndarray = _empty((3, 0))          #: 3 x n [N]
    CL: float = 0.0
    CD_near_field: float = 0.0
    CY: float = 0.0
    CD_trefftz: float = 0.0
    CL_trefftz: float = 0.0
    Cl: float = 0.0
    Cm: float = 0.0
    Cn: float = 0.0
    span_efficiency: float = 0.0
    force: np.ndarray = _empty((3,))                  #: [N], aero frame
    moment: np.ndarray = _empty((3,))                 #: [N m] about the moment point
    x_center_of_pressure: float = 0.0                 #: [m]
    strips: SpanLoad = field(default_factory=SpanLoad)
    derivatives: Optional[StabilityDerivatives] = None
    report: str = ""


# --- aeroelastic (generalized_forces.hpp, modal_model.hpp, flutter.hpp, divergence.hpp) ----
@dataclass
class ModalStructure:
    """Generalized mass, stiffness, viscous damping and g(f) table (aeroelastic::ModalStructure)."""
    mass: np.ndarray = _empty((0, 0))                 #: [kg m^2 per unit^2], SPD
    stiffness: np.ndarray = _empty((0, 0))            #: [N m per unit^2]
    damping: np.ndarray = _empty((0, 0))              #: viscous [N m s per unit^2]; empty = none
    damping_frequency_hz: np.ndarray = _empty()       #: TABDMP1 frequencies [Hz]
    damping_g: np.ndarray = _empty()                  #: structural damping g at each frequency

    @property
    def n_mode(self) -> int:
        return int(np.asarray(self.mass).shape[0])


@dataclass
class ModalShapes:
    """Mode shapes on the aerodynamic boxes, n_panel x n_mode each (aeroelastic::ModalShapes)."""
    h: np.ndarray = _empty((0, 0))                    #: normal displacement at the 3/4-chord points [m]
    dhdx: np.ndarray = _empty((0, 0))                 #: streamwise slope there [rad]
    h_load: np.ndarray = _empty((0, 0))               #: normal displacement at the 1/4-chord force points [m]


@dataclass
class ModalModel:
    """A modal aeroelastic model (aeroelastic::ModalModel)."""
    structure: ModalStructure = field(default_factory=ModalStructure)
    shapes: ModalShapes = field(default_factory=ModalShapes)
    frequency_hz: np.ndarray = _empty()
    mode_index: np.ndarray = _empty(dtype=int)        #: index of each mode in its source (0-based)
    structural_shapes: np.ndarray = _empty((0, 0))    #: full DOFs x modes (structural source)


@dataclass
class GafTable:
    """Q(k) at one Mach number, F = q Q(k) u (aeroelastic::GafTable, NASTRAN's QHH)."""
    mach: float = 0.0
    reference_semichord: float = 0.5                  #: b = REFC / 2 [m]
    k: np.ndarray = _empty()                          #: reduced frequencies, increasing
    q: np.ndarray = _empty((0, 0, 0), dtype=complex)  #: n_k x n_mode x n_mode, complex

    @property
    def n_mode(self) -> int:
        return int(np.asarray(self.q).shape[1]) if np.asarray(self.q).ndim == 3 and len(self.q) else 0


@dataclass
class FlutterBranch:
    """One root followed through the sweep (aeroelastic::FlutterBranch), one entry per point."""
    mode: int = 0                                     #: index of the structural mode it starts from (0-based)
    velocity: np.ndarray = _empty()                   #: true airspeed [m/s]
    density: np.ndarray = _empty()                    #: [kg/m^3]
    eas: np.ndarray = _empty()                        #: equivalent airspeed [m/s]
    reduced_frequency: np.ndarray = _empty()
    frequency_hz: np.ndarray = _empty()
    damping_g: np.ndarray = _empty()
    p: np.ndarray = _empty(dtype=complex)             #: root [1/s]
    shape: np.ndarray = _empty((0, 0), dtype=complex)  #: n_point x n_mode modal participation
    converged: np.ndarray = _empty(dtype=bool)
    real_root: np.ndarray = _empty(dtype=bool)
    extrapolated: np.ndarray = _empty(dtype=bool)
    iterations: np.ndarray = _empty(dtype=int)


@dataclass
class FlutterCrossing:
    """A change of sign of g (aeroelastic::FlutterCrossing)."""
    kind: str = "flutter"                             #: "flutter", "restabilises", "divergence"
    branch: int = 0                                   #: index into FlutterResult.branches (0-based)
    velocity: float = 0.0                             #: [m/s]
    eas: float = 0.0                                  #: [m/s]
    density: float = 0.0                              #: [kg/m^3]
    frequency_hz: float = 0.0
    reduced_frequency: float = 0.0


@dataclass
class FlutterResult:
    """A flutter solution (aeroelastic::FlutterResult). status "no_solution": no crossing in range."""
    status: str = "success"
    message: str = ""
    method: str = "pk"                                #: "pk", "k", "ke", "p"
    branches: List[FlutterBranch] = field(default_factory=list)
    crossings: List[FlutterCrossing] = field(default_factory=list)
    notes: List[str] = field(default_factory=list)
    rational_fit_error: float = 0.0
    largest_real_root: np.ndarray = _empty()
    report: str = ""

    @property
    def first_flutter(self) -> Optional[FlutterCrossing]:
        """The lowest flutter crossing, or None."""
        for c in self.crossings:
            if c.kind == "flutter":
                return c
        return None

    @property
    def first_divergence(self) -> Optional[FlutterCrossing]:
        for c in self.crossings:
            if c.kind == "divergence":
                return c
        return None


@dataclass
class DivergenceResult:
    """Roots of K u = q Q(0) u (aeroelastic::DivergenceResult)."""
    status: str = "success"
    message: str = ""
    dynamic_pressures: np.ndarray = _empty()          #: q_D ascending [Pa]
    shapes: List[np.ndarray] = field(default_factory=list)

    def speed(self, density: float) -> float:
        """V_D = sqrt(2 q_D / rho) of the lowest root [m/s]; 0 without a root."""
        if len(self.dynamic_pressures) == 0:
            return 0.0
        return math.sqrt(2.0 * float(self.dynamic_pressures[0]) / density)


@dataclass
class TrimResult:
    """Static aeroelastic trim (aeroelastic::TrimResult)."""
    status: str = "success"
    message: str = ""
    alpha: float = 0.0                                #: [rad]
    lift: float = 0.0                                 #: [N]
    displacement: np.ndarray = _empty()
    axial_force: np.ndarray = _empty()
    strut_force: float = 0.0
    strut_engaged: bool = False
    strut_gap: float = 0.0
    panel_normal_force: np.ndarray = _empty()
    residual_history: np.ndarray = _empty()
    iterations: int = 0
    implied_slack_load_factor: float = 0.0            #: the SLF the gap implies (negative: pre-tension)
    target_iterations: int = 0                        #: trims of a strut-force-target search
    report: str = ""


@dataclass
class AtmosphereState:
    """The ISA at one altitude (aeroelastic::AtmosphereState)."""
    geometric_altitude: float = 0.0                   #: Z [m]
    geopotential_altitude: float = 0.0                #: H [m']
    temperature: float = 0.0                          #: [K]
    pressure: float = 0.0                             #: [Pa]
    density: float = 0.0                              #: [kg/m^3]
    speed_of_sound: float = 0.0                       #: [m/s]
    dynamic_viscosity: float = 0.0                    #: [Pa s]
    kinematic_viscosity: float = 0.0                  #: [m^2/s]
    report: str = ""


# --- the model-file flutter chain (what `brace flutter MODEL.yaml` runs) -----------------
@dataclass
class FlutterCase:
    """One solve of a model's flutter condition (io::FlutterCase)."""
    condition: str = ""
    tag: str = ""                                     #: "<method>_M<mach>_<condition>[_h<alt>|_rho<rho>]"
    method: str = "pk"
    mach: float = 0.0
    matched: bool = False
    equivalent: bool = False
    densities: np.ndarray = _empty()                  #: [kg/m^3]
    altitudes: np.ndarray = _empty()                  #: geopotential [m'] when given as altitudes
    mode_numbers: List[int] = field(default_factory=list)  #: 1-based mode of each modal coordinate
    result: FlutterResult = field(default_factory=FlutterResult)


@dataclass
class DivergenceCase:
    mach: float = 0.0
    result: DivergenceResult = field(default_factory=DivergenceResult)
    densities: np.ndarray = _empty()                  #: of the flutter conditions at this Mach
    speeds: np.ndarray = _empty()                     #: V_D at each density [m/s]


@dataclass
class FlutterAnalysis:
    """Everything `brace flutter MODEL.yaml` computes, without the files."""
    model: str = ""
    modes_source: str = "structure"                   #: "structure" or "points"
    modes: Optional[ModesResult] = None               #: structural modes (source "structure")
    mode_numbers: List[int] = field(default_factory=list)
    frequencies_hz: np.ndarray = _empty()             #: of the modes in the flutter model
    modal_model: ModalModel = field(default_factory=ModalModel)
    gaf: List[GafTable] = field(default_factory=list)
    divergence: List[DivergenceCase] = field(default_factory=list)
    cases: List[FlutterCase] = field(default_factory=list)
    mesh: Any = None                                  #: brace.Mesh of the aerodynamic boxes
    seconds: Dict[str, float] = field(default_factory=dict)

    def case(self, condition: str, method: str = "pk") -> FlutterCase:
        """The first solve of a condition by a method; KeyError listing the solves if absent."""
        for c in self.cases:
            if c.condition == condition and c.method == method:
                return c
        raise KeyError(f"no solve of condition '{condition}' by {method}; solves: "
                       + ", ".join(f"'{c.condition}' {c.method}" for c in self.cases))


# --- NASTRAN decks (io/nastran/solve.hpp) --------------------------------------------------
@dataclass
class DeckMode:
    mode: int = 0                                     #: 1-based
    eigenvalue: float = 0.0                           #: omega^2 [rad^2/s^2]
    frequency_hz: float = 0.0
    generalized_mass: float = 0.0                     #: in the METHOD's normalisation
    generalized_stiffness: float = 0.0
    rigid_body: bool = False


@dataclass
class DeckFlutterCase:
    """One (Mach, density) solve of a FLUTTER request; velocities in deck units (not / VREF)."""
    subcase: int = 0
    flutter_id: int = 0
    method: str = ""                                  #: as on the FLUTTER card
    mach: float = 0.0
    density_ratios: np.ndarray = _empty()
    vref: float = 1.0
    reference_density: float = 1.0
    result: FlutterResult = field(default_factory=FlutterResult)
    notes: List[str] = field(default_factory=list)


@dataclass
class DeckSubcase:
    id: int = 1
    title: str = ""
    modes: ModesResult = field(default_factory=ModesResult)  #: mass-normalised
    mode_table: List[DeckMode] = field(default_factory=list)
    flutter: List[DeckFlutterCase] = field(default_factory=list)
    gaf: List[GafTable] = field(default_factory=list)
    modes_source: str = "brace"
    grid_ids: np.ndarray = _empty(dtype=int)          #: grid of each 6-row block of modes.shapes


@dataclass
class DeckResult:
    """What `brace nastran DECK` computes (io::nastran::DeckResult); `summary` is its printout."""
    deck_path: str = ""
    sol: str = ""
    aerodynamics: str = "dlm"
    p_method: bool = False
    subcases: List[DeckSubcase] = field(default_factory=list)
    notes: List[str] = field(default_factory=list)
    n_grid: int = 0
    n_element: int = 0
    n_box: int = 0
    summary: str = ""

    @property
    def flutter(self) -> List[DeckFlutterCase]:
        """Every flutter solve of every subcase."""
        return [f for s in self.subcases for f in s.flutter]


# --- the strut-braced wing (sbw/reference_analysis.hpp) ------------------------------------
@dataclass
class SbwFlutterCase:
    """One aeroelastic model of the SBW reference analysis (sbw::FlutterCase)."""
    label: str = ""                                   #: "with P Kg", "without P Kg", "cantilever"
    modes: ModesResult = field(default_factory=ModesResult)
    pk: FlutterResult = field(default_factory=FlutterResult)
    k: FlutterResult = field(default_factory=FlutterResult)
    mach: float = 0.0
    flutter_speed: Optional[float] = None             #: lowest hard PK flutter crossing [m/s TAS]
    flutter_frequency: Optional[float] = None         #: [Hz]
    divergence_speed: Optional[float] = None          #: [m/s]
    flutter_branch: int = -1
    aero_valid: bool = True                           #: the matched Mach was not capped
    #: every PK flutter crossing classified: dicts {class ("hard" / "hump"), mode, branch, velocity,
    #: frequency_hz, peak_damping, peak_velocity, restabilises_at, rises_to_sweep_end,
    #: extrapolated, criterion_velocity, description} (aeroelastic/flutter_metrics.hpp)
    crossings: List[dict] = field(default_factory=list)
    criterion_damping: float = 0.03                   #: MIL-A-8870C damping margin g
    criterion_velocity: Optional[float] = None        #: where a branch's g rises through -criterion [m/s]
    #: per mode: {mode (0-based), frequency_hz, name, kinetic / strain: {axial, torsion,
    #: vertical_bending, in_plane_bending, other}, components: {name: (kinetic, strain)}}
    mode_energy: List[dict] = field(default_factory=list)
    #: the mode-count check (ReferenceOptions.mode_counts): {counts: [{n_modes, flutter_speed,
    #: flutter_frequency, flutter_mode (1-based)}], max_change, flagged, settled, summary}; None
    #: when not run
    mode_convergence: Optional[dict] = None


@dataclass
class SbwReferenceResult:
    """sbw::ReferenceResult: trim, buckling margin, modes and flutter with/without P Kg."""
    model: Any = None                                 #: brace.StructureModel of the SBW beam model
    model_report: str = ""
    wing_nodes: List[int] = field(default_factory=list)
    strut_nodes: List[int] = field(default_factory=list)
    trim: TrimResult = field(default_factory=TrimResult)
    variant_trim: Optional[TrimResult] = None         #: with ReferenceOptions.strut_force_variant
    variant_force: float = 0.0                        #: its 1 g strut force [N]
    trim_velocity: float = 0.0
    trim_density: float = 0.0
    buckling_status: str = "success"
    buckling_factor: float = 0.0
    with_preload: SbwFlutterCase = field(default_factory=SbwFlutterCase)
    without_preload: SbwFlutterCase = field(default_factory=SbwFlutterCase)
    cantilever: SbwFlutterCase = field(default_factory=SbwFlutterCase)
    analysis_density: float = 0.0
    speed_of_sound: float = 0.0
    reference_chord: float = 0.0
    dive_speed: float = 0.0
    seconds: Dict[str, float] = field(default_factory=dict)
    notes: List[str] = field(default_factory=list)
    report: str = ""


# --- design studies (study/*.hpp; present when the study module is built) ------------------
@dataclass
class StudyResult:
    """The table of a design study (study::StudyResult): one row per finished point. A missing
    output (no crossing in range, a failed stage) is NaN in `outputs`; the point's `status`
    ("success", "partial", "failed") and `reason` say why."""
    name: str = ""
    parameter_names: List[str] = field(default_factory=list)
    output_names: List[str] = field(default_factory=list)
    index: List[int] = field(default_factory=list)
    parameters: np.ndarray = _empty((0, 0))           #: n_point x n_parameter (SI)
    outputs: np.ndarray = _empty((0, 0))              #: n_point x n_output (SI), NaN = missing
    status: List[str] = field(default_factory=list)
    reason: List[str] = field(default_factory=list)
    reference_speed: Optional[float] = None           #: V_ref of the flutter ratios [m/s]
    complete: bool = False
    n_failed: int = 0
    n_partial: int = 0
    threads: int = 1
    seconds: float = 0.0
    csv: str = ""                                     #: the table as `brace study` writes it
    report: str = ""

    def output(self, name: str) -> np.ndarray:
        """The column of an output (NaN where missing); KeyError listing the outputs."""
        if name not in self.output_names:
            raise KeyError(f"no output '{name}'; outputs: {', '.join(self.output_names)}")
        return self.outputs[:, self.output_names.index(name)]


@dataclass
class EnvelopeCurve:
    """One flutter boundary (case x fuel state) over altitude (study::EnvelopeCurve); NaN = no crossing."""
    kind: str = ""                                    #: "with P Kg", "without P Kg", "cantilever"
    label: str = ""
    fuel_mass: float = 0.0                            #: [kg] half wing
    requirement: str = ""
    altitude: np.ndarray = _empty()                   #: geometric [m]
    flutter_tas: np.ndarray = _empty()                #: [m/s]
    flutter_eas: np.ndarray = _empty()                #: [m/s]
    flutter_frequency: np.ndarray = _empty()          #: [Hz]
    flutter_mach: np.ndarray = _empty()
    divergence_tas: np.ndarray = _empty()
    required_eas: np.ndarray = _empty()               #: the 25.629 speed this curve is held to [m/s]
    margin: np.ndarray = _empty()                     #: V_f / V_req - 1
    status: List[str] = field(default_factory=list)
    message: List[str] = field(default_factory=list)
    aero_valid: List[bool] = field(default_factory=list)
    min_margin: Optional[float] = None
    min_margin_altitude: Optional[float] = None


@dataclass
class FlutterEnvelope:
    """What `brace envelope` computes (study::FlutterEnvelopeResult)."""
    curves: List[EnvelopeCurve] = field(default_factory=list)
    altitude: np.ndarray = _empty()                   #: of the required speeds [m]
    cruise_eas: np.ndarray = _empty()
    dive_eas: np.ndarray = _empty()
    nominal_eas: np.ndarray = _empty()                #: 25.629(b)(1)
    failure_eas: np.ndarray = _empty()                #: 25.629(b)(2)
    reference_chord: float = 0.0
    fuel_masses: List[float] = field(default_factory=list)
    notes: List[str] = field(default_factory=list)
    report: str = ""
