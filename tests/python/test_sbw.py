"""The strut-braced wing from Python: the configuration's fields and the reference analysis
(coarse options so that it runs in seconds)."""
import math

import pytest

import brace
from brace import sbw


def fast_options():
    o = sbw.ReferenceOptions(k_method=False, cantilever=False, mach=0.5)
    g = o.generator
    g.wing_elements_inboard, g.wing_elements_outboard, g.strut_elements = 8, 4, 4
    g.wing_chordwise_boxes, g.wing_spanwise_boxes_inboard, g.wing_spanwise_boxes_outboard = 4, 8, 5
    g.strut_chordwise_boxes, g.strut_spanwise_boxes = 2, 6
    o.generator = g
    o.velocities = [40.0 + 10.0 * i for i in range(47)]
    o.reduced_frequencies = [0.0, 0.05, 0.1, 0.2, 0.35, 0.5, 0.8, 1.2]
    o.mode_counts = [10, 20]
    assert sbw.ReferenceOptions(mode_counts=[]).mode_counts == []
    return o


def test_seed_reference_fields():
    c = sbw.SbwConfiguration.seed_reference()
    c.validate()
    # seed Table 2.1: junction 74.52 ft, offset 2.74 ft (docs/sbw-reference.md, the header's choices)
    assert c.junction_y == pytest.approx(74.52 * 0.3048, rel=1e-3)
    assert c.offset_length == pytest.approx(2.74 * 0.3048, rel=1e-3)
    assert c.wing_material.youngs_modulus == 71.7e9
    c.junction_eta = 0.6
    assert c.junction_eta == 0.6
    c2 = c.copy()
    c2.junction_eta = 1.5
    assert c.junction_eta == 0.6
    with pytest.raises(brace.ArgumentError) as e:
        c2.validate()
    print(e.value)
    assert "junction_eta" in str(e.value)
    assert "half_span=" in repr(c)


def test_reference_analysis_fast(tmp_path):
    c = sbw.SbwConfiguration.seed_reference()
    lines = []
    r = sbw.run_reference_analysis(c, fast_options(), progress=lines.append)
    print(r.report)
    assert lines and r.report
    assert r.trim.status == "success" and math.isfinite(r.trim.alpha)
    assert r.buckling_status == "success" and r.buckling_factor > 1.0
    wp = r.with_preload
    assert wp.label == "with P Kg" and wp.modes.status == "success" and wp.mach == 0.5
    assert wp.pk.branches and wp.pk.status in ("success", "no_solution", "not_converged")
    if wp.flutter_speed is not None:
        assert 40.0 <= wp.flutter_speed <= 500.0
    # the mode-count check (options.mode_counts, here [10, 20]): the headline's count first
    mc = wp.mode_convergence
    assert mc is not None and [c["n_modes"] for c in mc["counts"]] == [10, 20]
    assert mc["counts"][0]["flutter_speed"] == wp.flutter_speed and "V_f with 10/20 modes" in mc["summary"]
    assert r.model.n_nodes > 0 and r.wing_nodes
    brace.plot.mode_shape(r.model, wp.modes, which=(0, 1), component="z", along="y", nodes=r.wing_nodes,
                          path=tmp_path / "sbw_modes.png")
    brace.plot.vg(wp, path=tmp_path / "sbw_vg.png")
    assert (tmp_path / "sbw_modes.png").exists() and (tmp_path / "sbw_vg.png").exists()


def test_build_model():
    m = sbw.build_model(sbw.SbwConfiguration.seed_reference(), wing_elements_inboard=6, wing_elements_outboard=3,
                        strut_elements=3)
    assert m["structure"].n_beams > 0 and m["mesh"].n_panel > 0 and len(m["splines"]) == 2
    assert m["total_mass"] > 0 and "strut" in m["report"]
