//! A campaign's axes: grids (`values`, `linspace`, `logspace`) and random dispersions
//! (`uniform`, `normal`, `log_normal`, truncated to their bounds), and the seeds every run's
//! draws come from, derived from the campaign seed and the point index alone so a run is the
//! same whatever order, thread or shard runs it.

use flexarm::input::{number, InputError, Source};
use flexarm::sim::output::round_significant;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Deserialize;

/// Most rejections a truncated draw may take before it is refused (bounds far in a tail).
const MAX_REJECTIONS: usize = 100_000;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawAxis {
    field: String,
    values: Option<Vec<toml::Value>>,
    linspace: Option<RawSpace>,
    logspace: Option<RawSpace>,
    uniform: Option<RawUniform>,
    normal: Option<RawNormal>,
    log_normal: Option<RawLogNormal>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSpace {
    from: f64,
    to: f64,
    count: i64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawUniform {
    min: f64,
    max: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawNormal {
    mean: f64,
    std: f64,
    min: f64,
    max: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLogNormal {
    median: f64,
    sigma: f64,
    min: f64,
    max: f64,
}

/// The value an axis gives a scenario field.
#[derive(Clone, Debug, PartialEq)]
pub enum AxisValue {
    /// A number (grids and draws are rounded to 12 significant digits: what runs.csv shows is
    /// what ran).
    Number(f64),
    /// An integer, as the campaign wrote it.
    Integer(i64),
    /// A string (`model`, `controller.estimator.kind`, …).
    Text(String),
}

impl AxisValue {
    /// The TOML value to set, given what the scenario has there now: a whole number on an
    /// integer field stays an integer.
    pub fn toml_for(&self, existing: Option<&toml_edit::Value>) -> toml_edit::Value {
        match self {
            AxisValue::Number(x) => match existing {
                Some(toml_edit::Value::Integer(_)) if x.fract() == 0.0 && x.abs() < 9.0e15 => {
                    toml_edit::Value::from(*x as i64)
                }
                _ => toml_edit::Value::from(*x),
            },
            AxisValue::Integer(i) => toml_edit::Value::from(*i),
            AxisValue::Text(s) => toml_edit::Value::from(s.as_str()),
        }
    }

    /// The value as a number, if it is one.
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            AxisValue::Number(x) => Some(*x),
            AxisValue::Integer(i) => Some(*i as f64),
            AxisValue::Text(_) => None,
        }
    }
}

impl std::fmt::Display for AxisValue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            AxisValue::Number(x) => write!(f, "{}", number(*x)),
            AxisValue::Integer(i) => write!(f, "{i}"),
            AxisValue::Text(s) => write!(f, "{s}"),
        }
    }
}

/// A random axis's distribution, truncated to `[min, max]` by rejection.
#[derive(Clone, Debug, PartialEq)]
pub enum Distribution {
    /// Uniform on [min, max].
    Uniform { min: f64, max: f64 },
    /// Normal(mean, std²) restricted to [min, max].
    Normal {
        mean: f64,
        std: f64,
        min: f64,
        max: f64,
    },
    /// exp(ln median + sigma·N(0, 1)) restricted to [min, max].
    LogNormal {
        median: f64,
        sigma: f64,
        min: f64,
        max: f64,
    },
}

impl Distribution {
    /// The bounds of the values drawn.
    pub fn bounds(&self) -> (f64, f64) {
        match *self {
            Distribution::Uniform { min, max }
            | Distribution::Normal { min, max, .. }
            | Distribution::LogNormal { min, max, .. } => (min, max),
        }
    }

    /// One draw, rounded to 12 significant digits (checked to keep a draw within the bounds).
    pub fn draw(&self, rng: &mut ChaCha8Rng) -> f64 {
        let (lo, hi) = self.bounds();
        let x = match *self {
            Distribution::Uniform { min, max } => min + (max - min) * rng.gen::<f64>(),
            Distribution::Normal { mean, std, .. } => {
                truncated(rng, lo, hi, |r| mean + std * standard_normal(r))
            }
            Distribution::LogNormal { median, sigma, .. } => {
                truncated(rng, lo, hi, |r| median * (sigma * standard_normal(r)).exp())
            }
        };
        round_significant(x).clamp(lo, hi)
    }

    fn describe(&self) -> String {
        match *self {
            Distribution::Uniform { min, max } => format!("uniform on [{min}, {max}]"),
            Distribution::Normal {
                mean,
                std,
                min,
                max,
            } => format!("normal (mean {mean}, std {std}) within [{min}, {max}]"),
            Distribution::LogNormal {
                median,
                sigma,
                min,
                max,
            } => format!("log-normal (median {median}, sigma {sigma}) within [{min}, {max}]"),
        }
    }
}

/// A draw of `sample` that lies in [lo, hi] (rejection; the acceptance probability is
/// checked to be reasonable when the axis is read).
fn truncated(
    rng: &mut ChaCha8Rng,
    lo: f64,
    hi: f64,
    mut sample: impl FnMut(&mut ChaCha8Rng) -> f64,
) -> f64 {
    for _ in 0..MAX_REJECTIONS {
        let x = sample(rng);
        if (lo..=hi).contains(&x) {
            return x;
        }
    }
    // Unreachable for accepted axes (at least one in 1000 draws lands inside); the bound is
    // a draw of its own kind.
    lo
}

/// A standard normal draw.
fn standard_normal(rng: &mut ChaCha8Rng) -> f64 {
    rng.sample(rand_distr::StandardNormal)
}

/// What an axis does.
#[derive(Clone, Debug, PartialEq)]
pub enum AxisKind {
    /// Every value, crossed with the other grid axes; `log` for logspace (plots on a log axis).
    Grid { values: Vec<AxisValue>, log: bool },
    /// One draw per point.
    Random(Distribution),
}

/// One axis: the scenario field it sets and how.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// Dotted scenario field path.
    pub field: String,
    /// Grid or random.
    pub kind: AxisKind,
}

impl Axis {
    /// A grid axis's values.
    pub fn grid_values(&self) -> Option<&[AxisValue]> {
        match &self.kind {
            AxisKind::Grid { values, .. } => Some(values),
            AxisKind::Random(_) => None,
        }
    }

    /// The values the campaign is checked at: a short grid's every value, a long one's ends,
    /// a dispersion's bounds.
    pub(super) fn probes(&self) -> Vec<AxisValue> {
        match &self.kind {
            AxisKind::Grid { values, .. } if values.len() <= 32 => values.clone(),
            AxisKind::Grid { values, .. } => {
                vec![values[0].clone(), values[values.len() - 1].clone()]
            }
            AxisKind::Random(d) => {
                let (lo, hi) = d.bounds();
                vec![AxisValue::Number(lo), AxisValue::Number(hi)]
            }
        }
    }

    /// The value the other axes are checked with.
    pub(super) fn probe_centre(&self) -> AxisValue {
        match &self.kind {
            AxisKind::Grid { values, .. } => values[0].clone(),
            AxisKind::Random(d) => {
                let (lo, hi) = d.bounds();
                let c = match *d {
                    Distribution::Uniform { min, max } => 0.5 * (min + max),
                    Distribution::Normal { mean, .. } => mean,
                    Distribution::LogNormal { median, .. } => median,
                };
                AxisValue::Number(c.clamp(lo, hi))
            }
        }
    }

    /// One line for the manifest and the report.
    pub fn describe(&self) -> String {
        match &self.kind {
            AxisKind::Grid { values, log } => format!(
                "{} {} values: {}",
                if *log { "logspace," } else { "grid," },
                values.len(),
                values
                    .iter()
                    .map(ToString::to_string)
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            AxisKind::Random(d) => d.describe(),
        }
    }
}

/// SplitMix64's output function: a bijective 64-bit mix.
fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The seed of point `point` of a campaign seeded `seed`.
pub fn point_seed(seed: u64, point: u64) -> u64 {
    splitmix64(seed ^ splitmix64(point))
}

/// The random stream of a point's draws.
pub fn point_rng(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed)
}

/// Checks axis `k` of a campaign.
pub(super) fn check(src: &Source, k: usize, raw: RawAxis) -> Result<Axis, InputError> {
    let field = |f: &str| format!("axes[{k}].{f}");
    if !super::field_path::is_well_formed(&raw.field) {
        return Err(src.error(
            &field("field"),
            format!(
                "{:?} is not a scenario field path (dotted keys with optional [index], e.g. plant.payload, controller.kv[1], sensors.joint_noise)",
                raw.field
            ),
        ));
    }
    let given: Vec<&str> = [
        ("values", raw.values.is_some()),
        ("linspace", raw.linspace.is_some()),
        ("logspace", raw.logspace.is_some()),
        ("uniform", raw.uniform.is_some()),
        ("normal", raw.normal.is_some()),
        ("log_normal", raw.log_normal.is_some()),
    ]
    .into_iter()
    .filter_map(|(n, g)| g.then_some(n))
    .collect();
    if given.len() != 1 {
        return Err(src.error(
            &format!("axes[{k}]"),
            format!(
                "needs exactly one of values, linspace, logspace (grids) or uniform, normal, log_normal (random), got {}",
                if given.is_empty() { "none".to_string() } else { given.join(", ") }
            ),
        ));
    }
    let finite = |name: &str, x: f64| -> Result<f64, InputError> {
        if x.is_finite() {
            Ok(x)
        } else {
            Err(src.error(
                &field(name),
                format!("must be a finite number, got {}", number(x)),
            ))
        }
    };
    let bounds = |name: &str, min: f64, max: f64| -> Result<(), InputError> {
        finite(&format!("{name}.min"), min)?;
        finite(&format!("{name}.max"), max)?;
        if min < max {
            Ok(())
        } else {
            Err(src.error(
                &field(&format!("{name}.max")),
                format!("must be above min = {min}, got {max}"),
            ))
        }
    };
    let kind = if let Some(values) = raw.values {
        if values.is_empty() || values.len() > MAX_VALUES {
            return Err(src.error(
                &field("values"),
                format!("needs 1 to {MAX_VALUES} values, got {}", values.len()),
            ));
        }
        let mut out = Vec::with_capacity(values.len());
        for (i, v) in values.iter().enumerate() {
            out.push(match v {
                toml::Value::Float(x) => AxisValue::Number(finite(&format!("values[{i}]"), *x)?),
                toml::Value::Integer(n) => AxisValue::Integer(*n),
                toml::Value::String(s) => AxisValue::Text(s.clone()),
                other => {
                    return Err(src.error(
                        &field(&format!("values[{i}]")),
                        format!("must be a number or a string, got a {}", other.type_str()),
                    ))
                }
            });
        }
        if out.iter().enumerate().any(|(i, a)| out[..i].contains(a)) {
            return Err(src.error(
                &field("values"),
                "has a value twice; grid values must differ",
            ));
        }
        AxisKind::Grid {
            values: out,
            log: false,
        }
    } else if let Some(s) = raw.linspace.as_ref().or(raw.logspace.as_ref()) {
        let log = raw.logspace.is_some();
        let name = if log { "logspace" } else { "linspace" };
        let (from, to) = (
            finite(&format!("{name}.from"), s.from)?,
            finite(&format!("{name}.to"), s.to)?,
        );
        if !(2..=MAX_VALUES as i64).contains(&s.count) {
            return Err(src.error(
                &field(&format!("{name}.count")),
                format!(
                    "must be a whole number of values from 2 to {MAX_VALUES}, got {}",
                    s.count
                ),
            ));
        }
        if from == to {
            return Err(src.error(
                &field(&format!("{name}.to")),
                format!("must differ from from = {from}"),
            ));
        }
        if log && !(from > 0.0 && to > 0.0) {
            return Err(src.error(
                &field(name),
                format!("spans positive values (from and to are the end values, not exponents), got from = {from}, to = {to}"),
            ));
        }
        let n = s.count as usize;
        let values = (0..n)
            .map(|i| {
                let f = i as f64 / (n - 1) as f64;
                let x = if i + 1 == n {
                    to
                } else if log {
                    from * (to / from).powf(f)
                } else {
                    from + (to - from) * f
                };
                AxisValue::Number(round_significant(x))
            })
            .collect();
        AxisKind::Grid { values, log }
    } else if let Some(u) = raw.uniform {
        bounds("uniform", u.min, u.max)?;
        AxisKind::Random(Distribution::Uniform {
            min: u.min,
            max: u.max,
        })
    } else if let Some(nd) = raw.normal {
        bounds("normal", nd.min, nd.max)?;
        finite("normal.mean", nd.mean)?;
        if !(nd.std.is_finite() && nd.std > 0.0) {
            return Err(src.error(
                &field("normal.std"),
                format!("must be a standard deviation > 0, got {}", number(nd.std)),
            ));
        }
        if !(nd.min..=nd.max).contains(&nd.mean) {
            return Err(src.error(
                &field("normal.mean"),
                format!(
                    "must lie within [min, max] = [{}, {}], got {}",
                    nd.min, nd.max, nd.mean
                ),
            ));
        }
        AxisKind::Random(Distribution::Normal {
            mean: nd.mean,
            std: nd.std,
            min: nd.min,
            max: nd.max,
        })
    } else {
        let ln = raw.log_normal.expect("one kind is given");
        bounds("log_normal", ln.min, ln.max)?;
        if !(ln.median.is_finite() && ln.median > 0.0) {
            return Err(src.error(
                &field("log_normal.median"),
                format!("must be > 0, got {}", number(ln.median)),
            ));
        }
        if !(ln.sigma.is_finite() && ln.sigma > 0.0) {
            return Err(src.error(
                &field("log_normal.sigma"),
                format!(
                    "must be > 0 (the standard deviation of ln x), got {}",
                    number(ln.sigma)
                ),
            ));
        }
        if !(ln.min..=ln.max).contains(&ln.median) {
            return Err(src.error(
                &field("log_normal.median"),
                format!(
                    "must lie within [min, max] = [{}, {}], got {}",
                    ln.min, ln.max, ln.median
                ),
            ));
        }
        AxisKind::Random(Distribution::LogNormal {
            median: ln.median,
            sigma: ln.sigma,
            min: ln.min,
            max: ln.max,
        })
    };
    if let AxisKind::Random(d) = &kind {
        // Bounds that hold the centre keep at least the share of a ±(half-width) interval,
        // which for a width of 1e-3 standard deviations is still 4e-4: far above 1/MAX_REJECTIONS.
        let (lo, hi) = d.bounds();
        let narrow = match *d {
            Distribution::Normal { std, .. } => (hi - lo) / std < 1e-3,
            Distribution::LogNormal { sigma, .. } => (hi / lo).ln() / sigma < 1e-3,
            Distribution::Uniform { .. } => false,
        };
        if narrow {
            let name = match d {
                Distribution::Normal { .. } => "normal.max",
                _ => "log_normal.max",
            };
            return Err(src.error(
                &field(name),
                "the bounds are narrower than 1e-3 standard deviations; use values = [...] for a fixed value",
            ));
        }
    }
    Ok(Axis {
        field: raw.field,
        kind,
    })
}

/// Most values of one grid axis.
const MAX_VALUES: usize = super::campaign::MAX_AXIS_VALUES;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeds_differ_per_point_and_repeat() {
        let s: Vec<u64> = (0..1000).map(|p| point_seed(7, p)).collect();
        let mut sorted = s.clone();
        sorted.sort_unstable();
        sorted.dedup();
        assert_eq!(sorted.len(), s.len());
        assert_eq!(point_seed(7, 3), s[3]);
        assert_ne!(point_seed(8, 3), s[3]);
    }

    #[test]
    fn truncated_draws_stay_in_bounds_with_the_right_moments() {
        let d = Distribution::Normal {
            mean: 1.0,
            std: 0.1,
            min: 0.9,
            max: 1.3,
        };
        let mut rng = point_rng(1);
        let x: Vec<f64> = (0..20_000).map(|_| d.draw(&mut rng)).collect();
        assert!(x.iter().all(|v| (0.9..=1.3).contains(v)));
        // Truncated at −1σ and +3σ: mean = μ + σ(φ(−1) − φ(3))/(Φ(3) − Φ(−1)) = 1.02828;
        // the sample mean's standard error is below σ/√n = 7e-4, so 5 of them is 3.5e-3.
        let mean = x.iter().sum::<f64>() / x.len() as f64;
        assert!((mean - 1.028_28).abs() < 3.5e-3, "{mean}");
        let u = Distribution::Uniform {
            min: -1.0,
            max: 1.0,
        };
        let y: Vec<f64> = (0..20_000).map(|_| u.draw(&mut rng)).collect();
        let below = y.iter().filter(|v| **v < 0.0).count() as f64 / y.len() as f64;
        // Binomial standard error 0.0035; 5 of them.
        assert!((below - 0.5).abs() < 0.018, "{below}");
    }
}
