#!/usr/bin/env python3
"""The HyQ demo in Python: the stance, its wrench polytopes, CoM queries and
the regions figure (written to the path given, default hyq_demo_python.png).

    PYTHONPATH=build/python MPLBACKEND=Agg python3 examples/python/hyq_demo.py
"""
import sys

import matplotlib.pyplot as plt
import numpy as np

import actpoly
import actpoly.plot

feet = {"LF": [0.35, 0.25, -0.55], "RF": [0.35, -0.25, -0.55],
        "LH": [-0.35, 0.25, -0.55], "RH": [-0.35, -0.25, -0.55]}
hyq = actpoly.make_hyq()  # 50/100/100 N·m, 85 kg
stance = actpoly.robot_stance(hyq, feet, actpoly.FrictionCone(mu=0.8))
fwp = actpoly.compute_fwp(stance)
cwc = actpoly.compute_cwc(stance)
awp = actpoly.compute_awp(stance)
print(f"AWP {awp.h_rep.num_inequalities} facets, FWP {fwp.h_rep.num_inequalities}, CWC {cwc.h_rep.num_inequalities}")

for com in ([0.0, 0.0, 0.0], [0.1, 0.05, 0.0], [0.3, 0.0, 0.0]):
    w = actpoly.required_wrench(hyq.mass, np.array(com))
    margin = actpoly.margin(fwp.h_rep, w)
    feasible = actpoly.contains_lifted(stance, w).feasible
    assert feasible == fwp.h_rep.contains(w), "the H-rep and the lifted LP disagree"
    print(f"CoM {com}: feasible {feasible}, margin {margin.value:.1f} N")

regions = {name + " region": actpoly.region(s.h_rep, hyq.mass, stance.reference_point)
           for name, s in (("support", cwc), ("actuation", awp), ("feasible", fwp))}
fig, ax = plt.subplots(figsize=(8, 6))
actpoly.plot.regions(ax, regions, feet=np.array(list(feet.values()))[:, :2], com=(0.0, 0.0))
ax.set_title("HyQ: feasible, support and actuation regions of the CoM (z = 0 m)")
path = sys.argv[1] if len(sys.argv) > 1 else "hyq_demo_python.png"
fig.tight_layout()
fig.savefig(path)
print("figure:", path)
