"""A first hour with flexarm from Python, as a notebook would go.

1. Load the paper's model and evaluate its mass matrix over a grid of joint angles (one
   batched call), then plot the condition number of M at the paper's 6 kg payload.
2. Run the paper's W-ANN scenario and plot the WRLSM payload estimate against the truth.

    python runtime/python/examples/tour.py [OUT_DIR]

The figures need matplotlib (pip install matplotlib); without it the numbers are printed
and the figures skipped.
"""

import os
import sys

import numpy as np

import flexarm

try:
    import matplotlib

    if "MPLBACKEND" not in os.environ:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    plt = None

out = sys.argv[1] if len(sys.argv) > 1 else "flexarm-tour"
os.makedirs(out, exist_ok=True)

# 1. M over a grid of θ1, θ2 with the links straight (q = 0) and the base at rest.
model = flexarm.Model("shen2023")
print(model, "coordinates:", ", ".join(model.coordinates))
theta = np.linspace(-np.pi, np.pi, 121)
t1, t2 = np.meshgrid(theta, theta, indexing="ij")
states = np.zeros((t1.size, model.dof))
states[:, model.coordinates.index("theta1")] = t1.ravel()
states[:, model.coordinates.index("theta2")] = t2.ravel()
m = model.mass_matrix(states, payload=6.0)  # (14641, 9, 9), one call
condition = np.linalg.cond(m).reshape(t1.shape)
worst = np.unravel_index(condition.argmax(), condition.shape)
print(
    f"cond(M) at 6 kg over {t1.size} joint configurations: {condition.min():.4g} to "
    f"{condition.max():.4g} (largest at θ1 = {theta[worst[0]]:.2f}, θ2 = {theta[worst[1]]:.2f} rad)"
)

# 2. The W-ANN run of the paper's profile (its law read faithfully) and of the improved one
#    (the same architecture engineered): true payload 6 kg, nominal 1 kg. Both bend link 2
#    beyond the small-deflection model's range on this arm, and say so (ValidityWarning).
runs = {}
for profile in ["paper", "improved"]:
    scenario = os.path.join(flexarm.SOURCE_TREE, "scenarios", profile, "w-ann-dm5.toml")
    run = runs[profile] = flexarm.simulate(scenario)
    m_hat = run["m_hat"]
    print(
        f"{profile}: payload estimate {m_hat[0]:.3g} kg at t = 0, {m_hat[-1]:.4g} kg at "
        f"t = {run['t'][-1]:g} s (true {run['payload'][-1]:g} kg); peak |w|/l "
        f"{max(run.summary['peak_deflection_ratio']):.3g}, valid = {run.summary['valid']}"
    )

if plt is None:
    print("matplotlib is not installed (pip install matplotlib): figures skipped")
    sys.exit(0)

fig, ax = plt.subplots(figsize=(5.5, 4.5))
mesh = ax.pcolormesh(t1, t2, np.log10(condition), shading="auto", cmap="viridis")
fig.colorbar(mesh, ax=ax, label="log10 cond(M)")
ax.set_xlabel("θ1 (rad)")
ax.set_ylabel("θ2 (rad)")
ax.set_title("shen2023: condition number of M at 6 kg")
fig.tight_layout()
fig.savefig(os.path.join(out, "condition_number.png"), dpi=120)

fig, ax = plt.subplots(figsize=(6, 3.5))
ax.plot(runs["paper"]["t"], runs["paper"]["payload"], "k--", label="true payload")
for profile, run in runs.items():
    ax.plot(run["t"], run["m_hat"], label=f"WRLSM estimate m̂, {profile} profile")
ax.set_xlabel("t (s)")
ax.set_ylabel("mass (kg)")
ax.set_title("W-ANN at ΔM = 5")
ax.legend()
fig.tight_layout()
fig.savefig(os.path.join(out, "payload_estimate.png"), dpi=120)
print(f"wrote {out}/condition_number.png and {out}/payload_estimate.png")
