//! The `[controller]` and `[path]` tables: checked against the model's shape, unset fields at
//! their documented defaults (the paper's values, docs/model.md §4).

use super::schema::{
    RawController, RawControllerKind, RawDesign, RawEstimator, RawEstimatorKind,
    RawInverseDynamics, RawLqr, RawManifold, RawNetwork, RawRates, RawStartup, RawTd,
};
use super::Scenario;
use crate::control::design::{Design, DesignRequest, Designer};
use crate::control::path::Path;
use crate::control::payload_estimator::{ChangeDetection, EstimatorSettings, Regression};
use crate::control::settings::{
    ControllerSettings, InverseDynamics, LqrSettings, Manifold, NetworkSettings, Startup,
};
use crate::control::tracking_differentiator::{
    paper_defaults, CascadeParams, CascadedTd, TdParams,
};
use crate::input::{number, InputError};
use crate::model::Shape;

/// Field checks of one scenario's controller table.
struct Check<'a> {
    sc: &'a Scenario,
    joints: usize,
}

impl Check<'_> {
    fn error(&self, field: &str, msg: String) -> InputError {
        self.sc.error(field, msg)
    }

    /// One finite value per joint, positive (or non-negative when `positive` is false).
    fn per_joint(&self, field: &str, v: &[f64], positive: bool) -> Result<Vec<f64>, InputError> {
        if v.len() != self.joints {
            return Err(self.error(
                field,
                format!(
                    "needs {} values (one per joint), got {}",
                    self.joints,
                    v.len()
                ),
            ));
        }
        for (i, &x) in v.iter().enumerate() {
            if !x.is_finite() || (positive && x <= 0.0) || x < 0.0 {
                return Err(self.error(
                    &format!("{field}[{i}]"),
                    format!(
                        "must be a finite number {} 0, got {x}",
                        if positive { ">" } else { ">=" }
                    ),
                ));
            }
        }
        Ok(v.to_vec())
    }

    fn scalar(&self, field: &str, v: f64, lo: f64, hi: f64) -> Result<f64, InputError> {
        if v.is_finite() && v >= lo && v <= hi {
            Ok(v)
        } else {
            Err(self.error(field, format!("must be in [{lo}, {hi}], got {}", number(v))))
        }
    }
}

/// The controller settings of scenario `sc` on a model of shape `shape`.
pub(super) fn settings(
    sc: &Scenario,
    c: &RawController,
    shape: &Shape,
    designer: &dyn Designer,
) -> Result<ControllerSettings, InputError> {
    let ck = Check {
        sc,
        joints: shape.joints,
    };
    let computed_torque = c.kind == RawControllerKind::ComputedTorque;
    if computed_torque {
        for (field, present) in [
            ("controller.estimator", c.estimator.is_some()),
            ("controller.network", c.network.is_some()),
            ("controller.lqr", c.lqr.is_some()),
            ("controller.epsilon_m", c.epsilon_m.is_some()),
        ] {
            if present {
                return Err(ck.error(field, "not used by kind = \"computed-torque\" (nominal mass, no network, no LQR, no robust term); remove it".into()));
            }
        }
    }
    // Checked in file order, so the first bad field is the one reported.
    let nominal = ck.scalar("controller.nominal_payload", c.nominal_payload, 0.0, 1e4)?;
    let period = 1.0 / sc.run.control_rate;
    let path = match &sc.path {
        None => Path::Paper,
        Some(raw) => Path::from_raw(raw, &sc.source(), &sc.directory(), shape.joints)?,
    };
    let design = match c.design.unwrap_or(RawDesign::Manual) {
        RawDesign::Manual => None,
        RawDesign::FromModel => Some(
            designer
                .design(&DesignRequest {
                    nominal_payload: nominal,
                    path: &path,
                    joints: shape.joints,
                    duration: sc.horizon,
                    period,
                })
                .map_err(|e| ck.error("controller.design", e.to_string()))?,
        ),
    };
    let gain = |field: &str, v: &Option<Vec<f64>>, designed: Option<&Vec<f64>>| match (v, designed)
    {
        (Some(v), _) => ck.per_joint(field, v, true),
        (None, Some(d)) => Ok(d.clone()),
        (None, None) => Err(ck.error(
            field,
            "is required (one value per joint), or set design = \"from-model\"".into(),
        )),
    };
    let lambda = gain(
        "controller.lambda",
        &c.lambda,
        design.as_ref().map(|d| &d.lambda),
    )?;
    let kv = gain("controller.kv", &c.kv, design.as_ref().map(|d| &d.kv))?;
    if let Some(d) = &design {
        if c.lambda.is_none() && c.kv.is_none() && sc.run.control_rate < d.min_control_rate {
            return Err(ck.sc.error(
                "control_rate",
                format!(
                    "is {} Hz and the from-model design's gains need at least {:.0} Hz on model {} (the zero-order hold and the fastest mode, docs/model.md §9); set control_rate = {} or set lambda and kv",
                    sc.run.control_rate,
                    d.min_control_rate,
                    sc.model,
                    (d.min_control_rate / 500.0).ceil() * 500.0
                ),
            ));
        }
    }
    let epsilon_m = ck.scalar(
        "controller.epsilon_m",
        c.epsilon_m
            .unwrap_or(if computed_torque { 0.0 } else { 0.05 }),
        0.0,
        1e6,
    )?;
    let boundary_layer = ck.scalar(
        "controller.boundary_layer",
        c.boundary_layer.unwrap_or(0.0),
        0.0,
        1e3,
    )?;
    let td = td(&ck, c.td.as_ref(), period, design.as_ref())?;
    let (estimator, estimator_every) = match (&c.estimator, computed_torque) {
        (Some(est), false) => estimator(&ck, est, nominal, shape, design.as_ref())?,
        _ => (None, 1),
    };
    let network = match (&c.network, computed_torque) {
        (Some(n), false) => network(&ck, n)?,
        _ => None,
    };
    let lqr = match (&c.lqr, computed_torque) {
        (Some(l), false) => lqr(&ck, l, shape, period, design.as_ref())?,
        _ => None,
    };
    let startup = match &c.startup {
        None | Some(RawStartup::None) => Startup::None,
        Some(RawStartup::Blend { duration }) => Startup::Blend {
            duration: ck.scalar("controller.startup.duration", *duration, period, 1e3)?,
        },
    };
    Ok(ControllerSettings {
        lambda,
        kv,
        epsilon_m,
        boundary_layer,
        nominal_payload: nominal,
        estimator,
        estimator_every,
        network,
        lqr,
        measured_rates: c.rates.unwrap_or(RawRates::Td) == RawRates::Measured,
        td,
        period,
        path,
        startup,
        inverse_dynamics: match (c.inverse_dynamics, &design) {
            (Some(RawInverseDynamics::Slow), _) => InverseDynamics::Slow,
            (Some(RawInverseDynamics::Full), _) => InverseDynamics::Full,
            (None, Some(d)) => d.law(),
            (None, None) => InverseDynamics::Slow,
        },
        design,
    })
}

/// Per-joint TD cascades; by default the paper's (joint 1's on joint 1, joint 2's on every
/// further joint), each checked against the sample period.
fn td(
    ck: &Check,
    raw: Option<&RawTd>,
    period: f64,
    design: Option<&Design>,
) -> Result<Vec<CascadeParams>, InputError> {
    let td = match (raw, design) {
        (None, None) => paper_defaults(ck.joints),
        (None, Some(d)) => d
            .td(ck.joints)
            .map_err(|e| ck.error("controller.design", e))?,
        (Some(t), _) => {
            let r1 = ck.per_joint("controller.td.stage1_r", &t.stage1_r, true)?;
            let h1 = ck.per_joint("controller.td.stage1_h0", &t.stage1_h0, true)?;
            let r2 = ck.per_joint("controller.td.stage2_r", &t.stage2_r, true)?;
            let h2 = ck.per_joint("controller.td.stage2_h0", &t.stage2_h0, true)?;
            let p = |r: f64, h: f64, field: &str| {
                TdParams::new(r, h).map_err(|err| ck.error(field, err.to_string()))
            };
            (0..ck.joints)
                .map(|i| {
                    Ok(CascadeParams {
                        stage1: p(r1[i], h1[i], "controller.td.stage1_r")?,
                        stage2: p(r2[i], h2[i], "controller.td.stage2_r")?,
                    })
                })
                .collect::<Result<_, InputError>>()?
        }
    };
    for (i, p) in td.iter().enumerate() {
        // The discrete TD needs h0 ≥ the sample period (it is unstable below h/2).
        CascadedTd::new(*p, period).map_err(|err| {
            ck.error(
                "controller.td",
                format!(
                    "joint {}: {err} (control_rate = {} Hz)",
                    i + 1,
                    ck.sc.run.control_rate
                ),
            )
        })?;
    }
    Ok(td)
}

/// The estimator and its update interval; a frozen estimator's settings are still checked.
#[allow(clippy::type_complexity)]
fn estimator(
    ck: &Check,
    est: &RawEstimator,
    nominal: f64,
    shape: &Shape,
    design: Option<&Design>,
) -> Result<(Option<(Regression, EstimatorSettings)>, usize), InputError> {
    let frozen = est.kind == RawEstimatorKind::Frozen;
    if frozen && est.row_weights.is_some() {
        return Err(ck.error(
            "controller.estimator.row_weights",
            "not used by kind = \"frozen\" (the estimate stays at the nominal mass); remove it"
                .into(),
        ));
    }
    let every = est.every.unwrap_or(1);
    if !(1..=1_000_000).contains(&every) {
        return Err(ck.error(
            "controller.estimator.every",
            format!("must be an integer >= 1, got {every}"),
        ));
    }
    // Time between estimator updates.
    let period = every as f64 / ck.sc.run.control_rate;
    if est.window.is_some() && est.kind != RawEstimatorKind::MomentumChange {
        return Err(ck.error(
            "controller.estimator.window",
            "is the differencing window of kind = \"momentum-change\" only; remove it".into(),
        ));
    }
    let kind = match est.kind {
        RawEstimatorKind::Wrlsm => Regression::EquationsOfMotion,
        RawEstimatorKind::Momentum | RawEstimatorKind::Frozen => Regression::Momentum,
        RawEstimatorKind::MomentumChange => {
            let window = ck.scalar(
                "controller.estimator.window",
                est.window.unwrap_or(0.1),
                period,
                100.0,
            )?;
            Regression::MomentumChange {
                lag: (window / period).round() as usize,
            }
        }
    };
    if kind.uses_momentum() && est.kind != RawEstimatorKind::Frozen && !shape.free_floating {
        return Err(ck.error(
            "controller.estimator.kind",
            format!(
                "\"momentum\" and \"momentum-change\" regress the base momentum and model {} has a fixed base; use \"wrlsm\"",
                ck.sc.model
            ),
        ));
    }
    let detection = match &est.detection {
        None => None,
        Some(d) => Some(ChangeDetection {
            drift: ck.scalar("controller.estimator.detection.drift", d.drift, 0.0, 1e4)?,
            threshold: ck.scalar(
                "controller.estimator.detection.threshold",
                d.threshold,
                1e-12,
                1e6,
            )?,
            covariance: ck.scalar(
                "controller.estimator.detection.covariance",
                d.covariance.unwrap_or(1e6),
                1e-12,
                1e15,
            )?,
            period,
        }),
    };
    let rows = if kind.uses_momentum() {
        shape.base
    } else {
        shape.dof
    };
    let row_weights = est.row_weights.clone().unwrap_or_else(|| vec![1.0; rows]);
    if row_weights.len() != rows {
        return Err(ck.error(
            "controller.estimator.row_weights",
            format!(
                "needs {rows} weights (one per regression row), got {}",
                row_weights.len()
            ),
        ));
    }
    if row_weights.iter().any(|w| !(w.is_finite() && *w >= 0.0)) {
        return Err(ck.error(
            "controller.estimator.row_weights",
            "weights must be finite and >= 0".into(),
        ));
    }
    let range = est.range.unwrap_or([0.0, 100.0]);
    if !(range[0].is_finite() && range[1].is_finite() && 0.0 <= range[0] && range[0] < range[1]) {
        return Err(ck.error(
            "controller.estimator.range",
            format!("must be [min, max] with 0 <= min < max, got {range:?}"),
        ));
    }
    let settings = EstimatorSettings {
        initial: nominal,
        covariance: ck.scalar(
            "controller.estimator.covariance",
            est.covariance.unwrap_or(2000.0),
            1e-12,
            1e12,
        )?,
        forgetting: ck.scalar(
            "controller.estimator.forgetting",
            est.forgetting.unwrap_or(1.0),
            0.5,
            1.0,
        )?,
        row_weights,
        min_excitation: ck.scalar(
            "controller.estimator.min_excitation",
            est.min_excitation
                .unwrap_or(design.map_or(1e-12, |d| d.min_excitation)),
            0.0,
            1e6,
        )?,
        max_covariance: ck.scalar(
            "controller.estimator.max_covariance",
            est.max_covariance.unwrap_or(1e8),
            1e-12,
            1e15,
        )?,
        range: (range[0], range[1]),
        detection,
    };
    if frozen {
        Ok((None, 1))
    } else {
        Ok((Some((kind, settings)), every as usize))
    }
}

/// The RBF network (None when disabled; its settings are checked either way).
fn network(ck: &Check, n: &RawNetwork) -> Result<Option<NetworkSettings>, InputError> {
    let units = n.units.unwrap_or(25);
    if !(1..=10_000).contains(&units) {
        return Err(ck.error(
            "controller.network.units",
            format!("must be an integer from 1 to 10000, got {units}"),
        ));
    }
    let range =
        |field: &str, r: Option<[f64; 2]>, positive: bool| -> Result<(f64, f64), InputError> {
            let r = r.unwrap_or([0.0, 0.1]);
            if r[0].is_finite() && r[1].is_finite() && r[0] < r[1] && (!positive || r[0] >= 0.0) {
                Ok((r[0], r[1]))
            } else {
                Err(ck.error(
                    field,
                    format!(
                        "must be [low, high] with low < high{}, got {r:?}",
                        if positive { " and low >= 0" } else { "" }
                    ),
                ))
            }
        };
    let settings = NetworkSettings {
        units: units as usize,
        gamma: ck.scalar(
            "controller.network.gamma",
            n.gamma.unwrap_or(10.0),
            0.0,
            1e9,
        )?,
        centre_range: range("controller.network.centre_range", n.centre_range, false)?,
        width_range: range("controller.network.width_range", n.width_range, true)?,
        seed: n.seed.unwrap_or(1),
    };
    Ok(n.enabled.then_some(settings))
}

/// The LQR of eq. 45 (None when disabled; its settings are checked either way). Defaults:
/// the paper's Q = diag(100, 10, …) and R = diag(100, 10, …).
fn lqr(
    ck: &Check,
    l: &RawLqr,
    shape: &Shape,
    period: f64,
    design: Option<&Design>,
) -> Result<Option<LqrSettings>, InputError> {
    if l.enabled && shape.modes == 0 {
        return Err(ck.error(
            "controller.lqr.enabled",
            format!(
                "the LQR damps the modal coordinates and model {} has none (all-rigid links); set enabled = false or remove [controller.lqr]",
                ck.sc.model
            ),
        ));
    }
    let nx = 2 * shape.modes;
    let paper_diagonal = |n: usize| -> Vec<f64> {
        std::iter::once(100.0)
            .chain(std::iter::repeat(10.0))
            .take(n)
            .collect()
    };
    let q =
        l.q.clone()
            .unwrap_or_else(|| design.map_or_else(|| paper_diagonal(nx), |d| d.lqr_q.clone()));
    let r = l
        .r
        .clone()
        .unwrap_or_else(|| design.map_or_else(|| paper_diagonal(ck.joints), |d| d.lqr_r.clone()));
    if q.len() != nx || q.iter().any(|x| !(x.is_finite() && *x >= 0.0)) {
        return Err(ck.error(
            "controller.lqr.q",
            format!(
                "needs {nx} finite values >= 0 (the diagonal of Q for L = [z − z̄; μż]), got {q:?}"
            ),
        ));
    }
    if r.len() != ck.joints || r.iter().any(|x| !(x.is_finite() && *x > 0.0)) {
        return Err(ck.error(
            "controller.lqr.r",
            format!(
                "needs {} finite values > 0 (the diagonal of R), got {r:?}",
                ck.joints
            ),
        ));
    }
    let update_period = ck.scalar(
        "controller.lqr.update_period",
        l.update_period.unwrap_or(period),
        period * 0.999,
        1e6,
    )?;
    let settings = LqrSettings {
        q,
        r,
        update_every: ((update_period / period).round() as usize).max(1),
        manifold: match l.manifold.unwrap_or(RawManifold::Eq8) {
            RawManifold::Eq8 => Manifold::Equation8,
            RawManifold::Zero => Manifold::Zero,
        },
    };
    Ok(l.enabled.then_some(settings))
}
