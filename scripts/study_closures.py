"""Loop closures of a `parkmap run` against the simulator's truth, for the study scripts."""
import csv
import json
import math
import os


def closures(run_dir, truth_file):
    """Loop closures of a run (closures.csv) against the truth: (count, wrong, worst error m).
    Wrong: the measured relative pose is more than 1 m off the true one (a bay off)."""
    path = f"{run_dir}/closures.csv"
    if not os.path.exists(path):
        return 0, 0, 0.0
    traj = json.load(open(truth_file))["trajectory"]
    n = wrong = 0
    worst = 0.0
    for c in csv.DictReader(open(path)):
        a, b = traj[int(c["from_scan"])], traj[int(c["to_scan"])]
        ca, sa = math.cos(a["theta_rad"]), math.sin(a["theta_rad"])
        dx, dy = b["x_m"] - a["x_m"], b["y_m"] - a["y_m"]
        tx, ty = ca * dx + sa * dy, -sa * dx + ca * dy
        err = math.hypot(float(c["x_m"]) - tx, float(c["y_m"]) - ty)
        n += 1
        wrong += err > 1.0
        worst = max(worst, err)
    return n, wrong, worst
