"""How calls read from Python: argument errors, feet and legs by name,
readable friction cones, typed results with a repr, notebook figures."""
import numpy as np
import pytest

import actpoly

FEET = {"LF": [0.35, 0.25, -0.55], "RF": [0.35, -0.25, -0.55], "LH": [-0.35, 0.25, -0.55],
        "RH": [-0.35, -0.25, -0.55]}


@pytest.fixture(scope="module")
def stance():
    return actpoly.robot_stance(actpoly.make_hyq(), FEET)


def test_a_missing_argument_is_named_as_python_names_it(stance):
    with pytest.raises(TypeError, match=r"^region_by_projection\(\): missing a required argument: 'mass'$"):
        actpoly.region_by_projection(stance)
    with pytest.raises(TypeError, match=r"^HPolytope.__init__\(\): missing a required argument: 'b'$"):
        actpoly.HPolytope(np.eye(3))
    with pytest.raises(TypeError, match=r"got an unexpected keyword argument 'masss'"):
        actpoly.region(actpoly.compute_cwc(stance).h_rep, masss=85.0)
    with pytest.raises(TypeError, match=r"^Stance.feasible_forces\(\): missing a required argument: 'contact'$"):
        stance.feasible_forces()


def test_a_wrong_shape_is_a_value_error_and_a_wrong_type_a_type_error(stance):
    with pytest.raises(ValueError, match=r"com must have shape \(3,\), got \(4,\)"):
        actpoly.required_wrench(85.0, [0, 0, 0, 1])
    with pytest.raises(ValueError, match=r"wrench must have shape \(6,\), got \(3,\)"):
        actpoly.contains_lifted(stance, np.zeros(3))
    with pytest.raises(TypeError, match=r"stance must be Stance, got float"):
        actpoly.compute_fwp(1.0)
    with pytest.raises(TypeError, match=r"mass must be float, got str"):
        actpoly.region_by_projection(stance, "85")
    with pytest.raises(ValueError, match=r"wrenches must be 6 x n"):
        actpoly.contains_batch(actpoly.compute_cwc(stance).h_rep, np.zeros((5, 4)))
    with pytest.raises(ValueError, match=r"method \"fast\""):
        actpoly.compute_fwp(stance, method="fast")
    # Calls that match are not touched: the library's own messages come through.
    with pytest.raises(ValueError, match="mu"):
        actpoly.FrictionCone(mu=0.0)


def test_feet_as_a_dict_or_pairs_and_legs_by_name(stance):
    pairs = actpoly.robot_stance(actpoly.make_hyq(), list(FEET.items()))
    assert stance.contact_names == pairs.contact_names == ["LF", "RF", "LH", "RH"]
    assert np.array_equal(stance.feasible_forces("RH").h_rep.A, pairs.feasible_forces(3).h_rep.A)
    assert np.array_equal(stance.position("LH"), FEET["LH"])
    assert stance.wrench_map("LF").shape == (6, 3)
    with pytest.raises(ValueError, match=r"contact 'XX': the stance has LF, RF, LH, RH"):
        stance.feasible_forces("XX")
    with pytest.raises(ValueError, match=r"contact 7: the stance has"):
        stance.actuation(7)
    with pytest.raises(ValueError, match=r"feet\['LF'\] must be 3 finite numbers"):
        actpoly.robot_stance(actpoly.make_hyq(), {"LF": [0.3, 0.2]})
    with pytest.raises(ValueError, match=r"feet\['LF'\] must be 3 finite numbers"):
        actpoly.robot_stance(actpoly.make_hyq(), {"LF": [0.3, 0.2, np.nan]})
    with pytest.raises(TypeError, match=r"feet must be a dict"):
        actpoly.robot_stance(actpoly.make_hyq(), 3.0)


def test_friction_cones_read_back_and_say_which_pyramid_they_are():
    inner = actpoly.FrictionCone()
    assert (inner.mu, inner.edges, inner.approximation, inner.f_min, inner.f_max) == (0.8, 4, "inner", 0.0, np.inf)
    assert np.array_equal(inner.normal, [0, 0, 1])
    assert inner.face_mu == pytest.approx(0.8 * np.cos(np.pi / 4))
    outer = actpoly.FrictionCone(mu=0.8, approximation="outer", normal=[0, 0, 2], f_max=900.0)
    assert outer.face_mu == 0.8 and outer.f_max == 900.0
    assert repr(inner).startswith("FrictionCone(mu=0.8, edges=4, approximation='inner' (faces at mu'=0.5656")
    assert "approximation='outer' (faces at mu'=0.8)" in repr(outer)


def test_results_are_typed_with_named_fields_and_a_repr(stance):
    w = actpoly.required_wrench(85.0, [0.0, 0.0, 0.0])
    answer = actpoly.contains_lifted(stance, w)
    assert answer.feasible and answer.forces.shape == (3, 4) and answer.slack > 0
    assert repr(answer).startswith("Containment(feasible=True, forces=<3x4>, slack=")
    fwp = actpoly.compute_fwp(stance)
    assert repr(fwp).startswith("Conversion(status='ok', dimension=6, facets=")
    margin = actpoly.margin(fwp.h_rep, w)
    assert repr(margin).startswith(f"Margin(value={margin.value!r}, facet={margin.facet}")
    region = actpoly.region_from_stance(stance, 85.0)
    assert repr(region).startswith(f"Region(status='ok', vertices=<2x{region.vertices.shape[1]}>, area=")
    assert "Robot('hyq', legs=[LF, RF, LH, RH], mass=85.0)" == repr(actpoly.make_hyq())


def test_regions_and_force_polytopes_draw_themselves_for_notebooks(stance, tmp_path):
    region = actpoly.region_from_stance(stance, 85.0)
    svg = region._repr_svg_()
    assert svg.lstrip().startswith("<?xml") and "<svg" in svg and len(svg) > 2000
    forces = stance.feasible_forces("LF")
    assert "<svg" in forces._repr_svg_()
    assert actpoly.compute_fwp(stance)._repr_svg_() is None  # 6-D: no picture, the repr stands
    actpoly.plot_regions(str(tmp_path / "r.png"), {"feasible region": region}, feet=FEET, com=[0, 0],
                         title="HyQ")
    assert (tmp_path / "r.png").stat().st_size > 5000
    with pytest.raises(ValueError, match="must end in .png or .svg"):
        actpoly.plot_force_polytope(str(tmp_path / "f.jpg"), forces)
