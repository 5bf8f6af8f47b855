"""pytest suite of the Python bindings (run by scripts/test through ctest)."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

import actpoly
import actpoly.plot

SOURCE = os.environ.get("ACTPOLY_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
FEET = [("LF", [0.35, 0.25, -0.55]), ("RF", [0.35, -0.25, -0.55]), ("LH", [-0.35, 0.25, -0.55]),
        ("RH", [-0.35, -0.25, -0.55])]


def cube(d):
    return actpoly.HPolytope(np.vstack([np.eye(d), -np.eye(d)]), np.ones(2 * d))


def same_rows(P, Q, tol=1e-9):
    """The rows (a, b) of P and Q are the same set."""
    rows_p = np.hstack([P.A, P.b[:, None]])
    rows_q = np.hstack([Q.A, Q.b[:, None]])
    if rows_p.shape != rows_q.shape:
        return False
    return all(np.min(np.abs(rows_q - r).max(axis=1)) < tol for r in rows_p)


def test_conversions_take_and_give_numpy_arrays():
    v = actpoly.to_v_representation(cube(3))
    assert v.status == "ok"
    assert isinstance(v.v_rep.vertices, np.ndarray)
    assert v.v_rep.vertices.shape == (3, 8)
    h = actpoly.to_h_representation(actpoly.VPolytope(v.v_rep.vertices), "cdd_exact")
    assert h.h_rep.A.shape == (6, 3)
    assert same_rows(h.h_rep, cube(3))
    assert [len(f) for f in h.facet_vertices] == [4] * 6
    assert "dd" in actpoly.known_backends()


def test_bad_input_is_a_value_error_with_the_library_message():
    with pytest.raises(ValueError, match="mu"):
        actpoly.FrictionCone(mu=-1.0)
    with pytest.raises(ValueError, match="unknown backend"):
        actpoly.to_v_representation(cube(2), "nonesuch")
    with pytest.raises(ValueError, match="robot 'hyq' has no leg 'XX'"):
        actpoly.make_hyq().leg("XX")
    with pytest.raises(ValueError, match="outside the reachable range"):
        actpoly.HyQLeg("LF").inverse_kinematics(np.array([0.37, 0.2, -1.5]))


def test_callback_leg_of_python_functions_matches_the_analytic_hyq_leg():
    hyq = actpoly.HyQLeg("LH")
    leg = actpoly.CallbackLeg("LH", lambda q: hyq.compute(q)[0], lambda q: hyq.compute(q)[1], hyq.q_min,
                              hyq.q_max, hyq.tau_min, hyq.tau_max)
    rng = np.random.default_rng(3)
    for _ in range(10):
        q = rng.uniform(hyq.q_min, hyq.q_max)
        p, J, g = leg.compute(q)
        p_ref, J_ref, _ = hyq.compute(q)
        assert np.allclose(p, p_ref, atol=1e-15) and np.allclose(J, J_ref, atol=1e-15)
        assert np.all(g == 0)


def test_urdf_leg_dynamics_reduce_to_gravity_at_rest():
    robot = actpoly.load_urdf_robot(os.path.join(SOURCE, "robots", "hyq.urdf"), "trunk", [("LF", "lf_foot")])
    leg = robot.leg("LF")
    q = np.array([0.0, 0.7, -1.4])
    _, _, g = leg.compute(q)
    assert np.array_equal(leg.compute_dynamics(q, np.zeros(3), np.zeros(3)), g)
    assert leg.has_inertia
    moving = leg.compute_dynamics(q, np.zeros(3), np.array([0.0, 10.0, 0.0]))
    assert not np.allclose(moving, g)
    with pytest.raises(ValueError, match="no link inertias"):
        actpoly.make_hyq().leg("LF").compute_dynamics(q, np.ones(3), np.zeros(3))


def test_the_shipped_trot_is_its_scripts_output_and_feasible_throughout(tmp_path):
    # examples/trajectories/make_trot.py writes hyq_trot.json from the gait.
    script = os.path.join(SOURCE, "examples", "trajectories", "make_trot.py")
    shipped = os.path.join(SOURCE, "examples", "trajectories", "hyq_trot.json")
    written = tmp_path / "trot.json"
    subprocess.run([sys.executable, script, str(written)], check=True)
    assert written.read_text() == open(shipped).read()
    result = actpoly.check_trajectory_file(shipped)
    assert result["feasible"] and result["first_infeasible"] is None
    assert len(result["samples"]) == 201 and result["min_margin"] > 10.0  # N
    # Two feet alone at most samples: without the CoM's sway (the ZMP off the
    # diagonal) the same steps cannot be made.
    trot = json.loads(open(shipped).read())
    for sample in trot["samples"]:
        sample["com"][1] = sample["base_position"][1] = 0.0
        sample["com_acceleration"] = [0.0, 0.0, 0.0]
    straight = tmp_path / "straight.json"
    straight.write_text(json.dumps(trot))
    samples = actpoly.check_trajectory_file(str(straight))["samples"]
    assert sum(s["feasible"] for s in samples) == sum(len(s["feet"]) == 4 for s in trot["samples"])


def test_the_hop_passes_its_flight_and_the_hover_fails_at_lift_off(tmp_path):
    # examples/trajectories/make_hop.py writes hyq_hop.json and hyq_hover.json.
    folder = os.path.join(SOURCE, "examples", "trajectories")
    hop, hover = tmp_path / "hop.json", tmp_path / "hover.json"
    subprocess.run([sys.executable, os.path.join(folder, "make_hop.py"), str(hop), "--hover", str(hover)], check=True)
    assert hop.read_text() == open(os.path.join(folder, "hyq_hop.json")).read()
    assert hover.read_text() == open(os.path.join(folder, "hyq_hover.json")).read()
    result = actpoly.check_trajectory_file(str(hop))
    flying = [not s["contacts"] for s in result["samples"]]
    assert result["feasible"] and sum(flying) == result["samples_without_margin"] == 24
    assert all(s["feasible"] and s["margin"] is None for s, f in zip(result["samples"], flying) if f)
    failed = actpoly.check_trajectory_file(str(hover))
    assert not failed["feasible"] and failed["first_infeasible"] == pytest.approx(0.1)
    assert failed["first_reason"].startswith("no foot is in contact (a flight phase)")


def test_the_solo_push_off_fails_only_once_its_motors_speeds_count(tmp_path):
    # examples/trajectories/make_push_off.py writes solo_push_off.json.
    folder = os.path.join(SOURCE, "examples", "trajectories")
    shipped = os.path.join(folder, "solo_push_off.json")
    written = tmp_path / "push_off.json"
    subprocess.run([sys.executable, os.path.join(folder, "make_push_off.py"), str(written)], check=True)
    assert written.read_text() == open(shipped).read()
    result = actpoly.check_trajectory_file(shipped)
    assert not result["feasible"] and 0.05 < result["first_infeasible"] < 0.15
    assert "KFE torque" in result["first_reason"]  # a knee, at its speed's torque limit
    push_off = json.loads(open(shipped).read())

    def check(change):
        variant = json.loads(json.dumps(push_off))
        variant["robot"]["urdf"] = os.path.join(folder, variant["robot"]["urdf"])
        change(variant)
        path = tmp_path / "variant.json"
        path.write_text(json.dumps(variant))
        return actpoly.check_trajectory_file(str(path))

    def statically(variant):  # each stance held still
        variant["leg_dynamics"] = False
        for sample in variant["samples"]:
            sample["com_acceleration"] = [0.0, 0.0, 0.0]

    def without_motor_lines(variant):
        del variant["torque_speed"]

    assert check(statically)["feasible"]
    assert check(without_motor_lines)["feasible"]  # the CoM's and legs' inertia alone: still feasible
    assert check(lambda variant: None)["first_reason"] == result["first_reason"]


def test_a_legs_force_map_has_no_value_out_of_reach_and_the_stance_at_its_centre():
    hyq = actpoly.make_hyq()
    m = actpoly.leg_force_map(hyq, "LF", FEET, 85.0, cells=9, half_width=0.3)
    assert m["max_normal_force"].shape == (9, 9) and m["x"].shape == (9,)
    reachable = ~np.isnan(m["max_normal_force"])
    assert np.array_equal(reachable, ~np.isnan(m["margin"]))
    assert 20 < reachable.sum() < 81
    assert np.isclose(m["x"][4], dict(FEET)["LF"][0]) and np.isclose(m["z"][4], dict(FEET)["LF"][2])
    stance = actpoly.robot_stance(hyq, FEET)
    lifted = actpoly.contains_lifted(stance, actpoly.required_wrench(85.0, [0.0, 0.0, 0.0]))
    assert lifted.feasible and m["margin"][4, 4] > 0.0
    with pytest.raises(ValueError, match="not in the stance"):
        actpoly.leg_force_map(hyq, "XX", FEET, 85.0)


def test_trajectories_from_arrays_and_files_agree():
    path = os.path.join(SOURCE, "examples", "trajectories", "hyq_crawl_pushed_out.json")
    result = actpoly.check_trajectory_file(path)
    assert result["first_infeasible"] == 0.35
    n = len(result["samples"])
    t = np.array([s["t"] for s in result["samples"]])
    c = 0.1 - 0.015 * np.arange(n)
    com = np.vstack([c, c, np.zeros(n)])
    feet = {leg: np.tile(np.array(p)[:, None], (1, n)) for leg, p in FEET[:3]}
    check = actpoly.check_trajectory(actpoly.make_hyq(), t, com, feet, 85.0)
    assert check.first_infeasible == 0.35
    assert check.feasible.dtype == bool and check.feasible[0] and not check.feasible[-1]
    finite = np.isfinite(check.margin)
    expected = np.array([s["margin"] if s["margin"] is not None else np.inf for s in result["samples"]])
    assert np.allclose(check.margin[finite], expected[finite])
    # Points as rows are read as columns when that is the only reading.
    rows = actpoly.check_trajectory(actpoly.make_hyq(), t, com.T, {leg: p.T for leg, p in feet.items()}, 85.0)
    assert np.array_equal(rows.margin, check.margin)
    assert "TrajectoryCheck(samples=%d" % n in repr(check)
    assert np.isnan(check.exact_margin).all()
    exact = actpoly.check_trajectory(actpoly.make_hyq(), t, com, feet, 85.0, exact_margin=True)
    assert exact.fwp_computations == 1  # the three feet never move: one FWP for every sample
    # The joint angles IK found, given back as a planner's: the same answers.
    q = {leg: np.tile(actpoly.make_hyq().leg(leg).inverse_kinematics(np.array(p))[:, None], (1, n))
         for leg, p in FEET[:3]}
    given = actpoly.check_trajectory(actpoly.make_hyq(), t, com, feet, 85.0, joint_positions=q)
    assert np.allclose(given.margin[finite], check.margin[finite], rtol=1e-9)
    with pytest.raises(ValueError, match="from where joint_positions"):
        actpoly.check_trajectory(actpoly.make_hyq(), t, com, feet, 85.0, joint_positions={"LF": q["LF"] + 0.1})
    assert np.array_equal(exact.margin, check.margin)
    fwp = actpoly.compute_fwp(actpoly.robot_stance(actpoly.make_hyq(), FEET[:3]))
    assert exact.exact_margin[0] == pytest.approx(actpoly.margin(fwp.h_rep, actpoly.required_wrench(85.0, com[:, 0])).value)


def test_urdf_robot_loads_with_leg_gravity():
    robot = actpoly.load_urdf_robot(os.path.join(SOURCE, "robots", "hyq.urdf"), "trunk",
                                    [("LF", "lf_foot"), ("RF", "rf_foot"), ("LH", "lh_foot"), ("RH", "rh_foot")])
    assert robot.leg_names == ["LF", "RF", "LH", "RH"]
    assert robot.mass == pytest.approx(85.0)
    q = robot.leg("LF").inverse_kinematics(np.array([0.35, 0.25, -0.55]))
    p, _, g = robot.leg("LF").compute(q)
    assert np.allclose(p, [0.35, 0.25, -0.55], atol=1e-9)
    assert np.linalg.norm(g) > 1.0
    # g is linear in the gravity vector: the same leg on Mars, and with the
    # base turned upside down.
    _, _, g_mars = robot.leg("LF").compute(q, gravity=[0.0, 0.0, -3.71])
    assert np.allclose(g_mars, g * 3.71 / 9.81, rtol=1e-12, atol=1e-12)
    _, _, g_flipped = robot.leg("LF").compute(q, gravity=[0.0, 0.0, 9.81])
    assert np.allclose(g_flipped, -g, rtol=1e-12, atol=1e-12)


def test_three_leg_fwp_matches_the_generic_hull_and_queries_agree():
    stance = actpoly.robot_stance(actpoly.make_hyq(), FEET[:3])
    fwp = actpoly.compute_fwp(stance)
    generic = actpoly.compute_fwp(stance, method="generic", backend="qhull")
    assert fwp.status == "ok" and fwp.dimension == 6
    assert same_rows(fwp.h_rep, generic.h_rep, 1e-6)
    rng = np.random.default_rng(7)
    W = np.vstack([rng.normal(0, 150, (3, 60)), rng.normal(0, 60, (3, 60))])
    W[2] += 600.0
    inside = actpoly.contains_batch(fwp.h_rep, W)
    assert 0 < sum(inside) < W.shape[1]
    index = actpoly.ContainmentIndex(fwp.h_rep, np.array([0, 0, 600.0, 0, 0, 0]))
    assert inside.dtype == bool and inside.shape == (60,)
    assert np.array_equal(index.contains_batch(W), inside)
    assert np.array_equal(actpoly.contains_batch(fwp.h_rep, W.T), inside)  # rows: the only reading of 60 x 6
    for j in range(W.shape[1]):
        if abs(actpoly.margin(fwp.h_rep, W[:, j]).value) < 1e-6:
            continue  # on the boundary either answer is right
        answer = actpoly.contains_lifted(stance, W[:, j])
        assert answer.feasible == inside[j]
        if answer.feasible:
            assert answer.forces.shape == (3, 3)
            total = sum(stance.wrench_map(i) @ answer.forces[:, i] for i in range(3))
            assert np.allclose(total, W[:, j], atol=1e-6)


def test_binding_limits_name_the_tight_rows_of_every_contact():
    stance = actpoly.robot_stance(actpoly.make_hyq(), FEET[:3])
    fwp = actpoly.compute_fwp(stance)
    top = int(np.argmax(fwp.h_rep.A[:, 2]))  # the facet of the largest upward force
    limits = actpoly.binding_limits_on_facet(stance, fwp.h_rep.A[top])
    assert [b.contact for b in limits] == ["LF", "RF", "LH"]
    # Each contact's face on that facet lies on the boundary of its force set.
    assert all(b.torque_limits + b.friction_faces >= 1 for b in limits)
    # margin names the same limits for the facet it finds closest.
    w = actpoly.required_wrench(85.0, [0.05, 0.0, 0.0])
    margin = actpoly.margin(fwp.h_rep, w, stance=stance)
    closest = fwp.h_rep.b - fwp.h_rep.A @ w
    assert margin.facet == int(np.argmin(closest)) and margin.value == pytest.approx(closest.min())
    on_facet = actpoly.binding_limits_on_facet(stance, fwp.h_rep.A[margin.facet])
    assert [(b.contact, b.torque_limits, b.friction_faces) for b in margin.binding] == \
        [(b.contact, b.torque_limits, b.friction_faces) for b in on_facet]
    assert actpoly.margin(fwp.h_rep, w).binding == []


def test_regions_are_nested_and_plots_are_drawn(tmp_path):
    import matplotlib.pyplot as plt

    stance = actpoly.robot_stance(actpoly.make_hyq(), FEET)
    sets = {"feasible": actpoly.compute_fwp(stance), "support": actpoly.compute_cwc(stance),
            "actuation": actpoly.compute_awp(stance)}
    regions = {name: actpoly.region(s.h_rep, 85.0) for name, s in sets.items()}
    assert all(r.status == "ok" for r in regions.values())
    assert regions["feasible"].area <= regions["support"].area + 1e-12
    assert regions["feasible"].area <= regions["actuation"].area + 1e-12
    fig = plt.figure(figsize=(10, 5))
    actpoly.plot.regions(fig.add_subplot(1, 2, 1), {n + " region": r for n, r in regions.items()},
                         feet=np.array([p for _, p in FEET])[:, :2], com=(0, 0))
    actpoly.plot.force_polytope(fig.add_subplot(1, 2, 2, projection="3d"), stance.feasible_forces("LF"),
                                stance.cone_edges("LF"))
    path = tmp_path / "plots.png"
    fig.savefig(path)
    image = plt.imread(path)
    assert image.shape[:2] == (500, 1000)
    assert image[..., :3].std() > 0.05  # not blank


def test_analyze_scenario_returns_result_json_as_a_dict():
    result = actpoly.analyze_scenario(os.path.join(SOURCE, "examples", "scenarios", "hyq_stance.json"))
    assert len(result["contacts"]) == 4
    assert result["fwp"]["dimension"] == 6 and result["fwp"]["n_facets"] > 1000
    assert all(q["feasible"] == q["lp_feasible"] for q in result["com_queries"])
    assert result["feasible_region"]["area"] > 0


def test_vertex_methods_agree_with_the_exact_h_rep():
    J = np.array([[0.0, -0.35, -0.3], [0.3, 0.0, 0.0], [0.05, 0.1, 0.2]])
    g, tau = np.array([1.0, -2.0, 0.5]), np.array([50.0, 100.0, 100.0])
    exact = actpoly.actuation_polytope(J, g, -tau, tau)
    assert exact.status == "ok" and exact.v_rep.vertices.shape == (3, 8)
    for method in ("vertex_mapping", "pseudo_inverse", "chiacchio"):
        V = actpoly.actuation_vertices(J, g, -tau, tau, method)
        assert V.shape == (3, 8), method
        for v in V.T:
            assert np.min(np.abs(exact.v_rep.vertices - v[:, None]).max(axis=0)) < 1e-9, method
    with pytest.raises(ValueError, match="vertex_mapping"):
        actpoly.actuation_vertices(np.eye(3)[:, :2], np.zeros(2), -np.ones(2), np.ones(2), "vertex_mapping")


def test_warm_lifted_lp_and_projection_regions_agree_with_the_h_rep_routes():
    stance = actpoly.robot_stance(actpoly.make_hyq(), FEET)
    fwp = actpoly.compute_fwp(stance)
    lp = actpoly.LiftedLp(stance)
    for com in ([0, 0, 0], [0.1, 0.05, 0], [0.3, 0.0, 0], [-0.2, 0.1, 0]):
        w = actpoly.required_wrench(85.0, com)
        warm = lp.contains(w)
        assert warm.feasible == actpoly.contains_batch(fwp.h_rep, w[:, None])[0]
        assert warm.feasible == actpoly.contains_lifted(stance, w).feasible
        assert type(warm) is type(actpoly.contains_lifted(stance, w))
    by_projection = actpoly.region_by_projection(stance, 85.0)
    by_preimage = actpoly.region(fwp.h_rep, 85.0, stance.reference_point)
    assert by_projection.status == by_preimage.status == "ok"
    assert by_projection.vertices.shape == by_preimage.vertices.shape
    assert abs(by_projection.area - by_preimage.area) < 1e-6 * by_preimage.area
    from_stance = actpoly.region_from_stance(stance, 85.0)
    assert from_stance.status == "ok" and from_stance.message == ""
    assert from_stance.vertices.shape == by_preimage.vertices.shape
    assert abs(from_stance.area - by_preimage.area) < 1e-9 * by_preimage.area
    with pytest.raises(ValueError, match="limits"):
        actpoly.region_by_projection(stance, 85.0, limits="torque")


def test_stance_optimiser_improves_the_margin_and_reports_it():
    hyq = actpoly.make_hyq()
    feet = [("LF", [0.32, 0.21, -0.5]), ("RF", [0.3, -0.2, -0.52]), ("LH", [-0.31, 0.2, -0.49]),
            ("RH", [-0.3, -0.22, -0.51])]
    start = np.array([0.12, 0.08, 0.0])
    result = actpoly.optimise_stance(hyq, feet, 85.0, start, max_evaluations=15, tolerance=1e-3)
    assert result.margin >= result.initial_margin
    assert result.evaluations <= 15 and len(result.joint_positions) == 4
    again = actpoly.static_margin(hyq, dict(feet), 85.0, start, shift=result.com - start)
    assert abs(again - result.margin) < 1e-9
    assert actpoly.static_margin(hyq, feet, 85.0, start, shift=[0, 0, 0.6]) == -np.inf


def test_scenarios_load_edit_and_save(tmp_path):
    scenario = actpoly.load_scenario(os.path.join(SOURCE, "examples", "scenarios", "hyq_stance.json"))
    assert scenario["robot"] == "hyq" and len(scenario["contacts"]) == 4
    assert scenario["contacts"][0]["torque_max"] == [50.0, 100.0, 100.0]
    scenario["contacts"][0]["mu"] = 0.3
    path = tmp_path / "edited.json"
    actpoly.save_scenario(scenario, str(path))
    assert actpoly.load_scenario(str(path))["contacts"][0]["mu"] == 0.3
    scenario["contacts"][0]["mu"] = -1.0
    with pytest.raises(ValueError, match=r"contacts\[0\]\.mu"):
        actpoly.save_scenario(scenario, str(tmp_path / "bad.json"))
    assert not (tmp_path / "bad.json").exists()
